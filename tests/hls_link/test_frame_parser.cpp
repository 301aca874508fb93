// test_frame_parser.cpp - hls/link/frame.hpp: encode_frame's layout, FrameParser's argument
// checks, and the resynchronisation rule on streams of good frames mixed with garbage, truncated
// frames, frames with 1..3 flipped bits or bursts, dropped and inserted bytes and flushes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <random>
#include <stdexcept>
#include <vector>

#include "link/crc16.hpp"
#include "link/frame.hpp"
#include "link_stream.hpp"

namespace {

namespace l = tva::hls::link;
using tva::test::link::StreamBuilder;

std::vector<std::uint8_t> random_payload(std::mt19937_64& rng, int n) {
  std::vector<std::uint8_t> p(static_cast<std::size_t>(n));
  for (auto& b : p) b = static_cast<std::uint8_t>(rng());
  return p;
}

// Feeds bytes; returns (index of the byte that completed it, frame) for every accepted frame.
struct Accepted {
  std::size_t at;
  l::Frame frame;
};
std::vector<Accepted> run(l::FrameParser& p, const std::vector<std::uint8_t>& s,
                          const std::vector<std::size_t>& flush_before = {}) {
  std::vector<Accepted> out;
  std::size_t fi = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    while (fi < flush_before.size() && flush_before[fi] == i) {
      p.flush();
      ++fi;
    }
    if (auto f = p.push(s[i])) out.push_back({i, *f});
  }
  return out;
}

TEST(LinkFrame, EncodeFrameLayout) {
  std::mt19937_64 rng(1);
  for (const int n : {l::kRequestPayloadBytes, l::kResponsePayloadBytes, 1, 255}) {
    const auto pay = random_payload(rng, n);
    const auto f = l::encode_frame(0x3C, pay);
    ASSERT_EQ(f.size(), static_cast<std::size_t>(l::kHeaderBytes + n + l::kCrcBytes));
    EXPECT_EQ(f[0], 0xA5);  // SOF
    EXPECT_EQ(f[1], 0x3C);  // SEQ
    EXPECT_EQ(f[2], n);     // LEN
    for (int k = 0; k < n; ++k) ASSERT_EQ(f[static_cast<std::size_t>(3 + k)], pay[static_cast<std::size_t>(k)]);
    // CRC over SEQ..PAYLOAD, high byte first.
    const std::uint16_t c = l::crc16(std::span<const std::uint8_t>(f).subspan(1, static_cast<std::size_t>(2 + n)));
    EXPECT_EQ(f[f.size() - 2], c >> 8);
    EXPECT_EQ(f[f.size() - 1], c & 0xFF);
    EXPECT_EQ(l::crc16(std::span<const std::uint8_t>(f).subspan(1)), 0);
  }
  // A hand-checked frame: seq 0, LEN 1, payload 0x00 -> CRC of {00 01 00} from 0xFFFF.
  const std::vector<std::uint8_t> one{0x00};
  const auto f = l::encode_frame(0, one);
  const std::vector<std::uint8_t> body{0x00, 0x01, 0x00};
  const std::uint16_t c = l::crc16(body);
  EXPECT_EQ(f, (std::vector<std::uint8_t>{0xA5, 0x00, 0x01, 0x00, static_cast<std::uint8_t>(c >> 8),
                                         static_cast<std::uint8_t>(c & 0xFF)}));
  EXPECT_THROW(l::encode_frame(0, std::vector<std::uint8_t>(256)), std::invalid_argument);
}

TEST(LinkFrame, ParserRejectsBadSizes) {
  EXPECT_THROW(l::FrameParser(0), std::invalid_argument);
  EXPECT_THROW(l::FrameParser(-3), std::invalid_argument);
  EXPECT_THROW(l::FrameParser(256), std::invalid_argument);
  EXPECT_NO_THROW(l::FrameParser(255));
  EXPECT_EQ(l::FrameParser(l::kRequestPayloadBytes).frame_bytes(), l::kRequestFrameBytes);
}

TEST(LinkFrame, OneFrameIsFoundAtItsLastByteOnly) {
  std::mt19937_64 rng(2);
  l::FrameParser p(l::kRequestPayloadBytes);
  const auto pay = random_payload(rng, l::kRequestPayloadBytes);
  const auto f = l::encode_frame(9, pay);
  for (std::size_t i = 0; i + 1 < f.size(); ++i) ASSERT_FALSE(p.push(f[i]).has_value()) << i;
  const auto got = p.push(f.back());
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->seq, 9);
  EXPECT_EQ(got->payload, pay);
  EXPECT_EQ(p.frames(), 1u);
  EXPECT_EQ(p.bad_crc(), 0u);
  EXPECT_EQ(p.fill(), 0);  // cleared
  // A frame of the other size is no candidate for this parser.
  const auto r = l::encode_frame(1, random_payload(rng, l::kResponsePayloadBytes));
  for (const auto b : r) EXPECT_FALSE(p.push(b).has_value());
  EXPECT_EQ(p.bad_crc(), 0u);
}

TEST(LinkFrame, GoodFrameDirectlyAfterGarbageIsFound) {
  std::mt19937_64 rng(3);
  int cases = 0;
  for (const int n : {l::kRequestPayloadBytes, l::kResponsePayloadBytes}) {
    const int fb = l::kHeaderBytes + n + l::kCrcBytes;
    // (a) Every truncation of a frame, then a good frame, no gap.
    for (int t = 1; t < fb; ++t) {
      l::FrameParser p(n);
      std::vector<std::uint8_t> s;
      // Cut before a byte that is not kSof: a frame whose cut-off byte is kSof would be rebuilt
      // by the next frame's SOF (a valid frame on the wire).
      do {
        s = l::encode_frame(0x11, random_payload(rng, n));
      } while (s[static_cast<std::size_t>(t)] == l::kSof);
      s.resize(static_cast<std::size_t>(t));
      const auto pay = random_payload(rng, n);
      const auto g = l::encode_frame(0x22, pay);
      s.insert(s.end(), g.begin(), g.end());
      const auto acc = run(p, s);
      ASSERT_EQ(acc.size(), 1u) << "payload " << n << " truncated at " << t;
      EXPECT_EQ(acc[0].at, s.size() - 1);
      EXPECT_EQ(acc[0].frame.payload, pay);
      ++cases;
    }
    // (b) Garbage made of SOF / LEN bytes and random bytes, 0..200 bytes, then a good frame.
    for (int len = 0; len <= 200; ++len) {
      l::FrameParser p(n);
      std::vector<std::uint8_t> s;
      for (int k = 0; k < len; ++k) {
        const auto r = rng() % 3;
        s.push_back(r == 0 ? l::kSof : (r == 1 ? static_cast<std::uint8_t>(n) : static_cast<std::uint8_t>(rng())));
      }
      const auto pay = random_payload(rng, n);
      const auto g = l::encode_frame(0x33, pay);
      s.insert(s.end(), g.begin(), g.end());
      const auto acc = run(p, s);
      ASSERT_EQ(acc.size(), 1u) << "payload " << n << " garbage " << len;
      EXPECT_EQ(acc[0].at, s.size() - 1);
      EXPECT_EQ(acc[0].frame.payload, pay);
      ++cases;
    }
    // (c) A frame with one flipped bit (each position), then the good frame.
    for (int b = 0; b < 8 * fb; ++b) {
      l::FrameParser p(n);
      std::vector<std::uint8_t> s = l::encode_frame(0x44, random_payload(rng, n));
      s[static_cast<std::size_t>(b / 8)] ^= static_cast<std::uint8_t>(1u << (b % 8));
      const auto pay = random_payload(rng, n);
      const auto g = l::encode_frame(0x55, pay);
      s.insert(s.end(), g.begin(), g.end());
      const auto acc = run(p, s);
      ASSERT_EQ(acc.size(), 1u) << "payload " << n << " flipped bit " << b;
      EXPECT_EQ(acc[0].at, s.size() - 1);
      EXPECT_EQ(acc[0].frame.payload, pay);
      ++cases;
    }
  }
  std::printf("[frame parser] %d streams: good frame found directly after the garbage\n", cases);
}

TEST(LinkFrame, BrokenCrcIsNeverAccepted) {
  // Broken input: frames whose CRC was computed from another init value are all rejected.
  std::mt19937_64 rng(4);
  l::FrameParser p(l::kRequestPayloadBytes);
  int aligned_rejections = 0;
  for (int t = 0; t < 1000; ++t) {
    std::vector<std::uint8_t> f = l::encode_frame(static_cast<std::uint8_t>(t), random_payload(rng, l::kRequestPayloadBytes));
    const std::uint16_t c = l::crc16(std::span<const std::uint8_t>(f).subspan(1, f.size() - 3), 0x0000);
    f[f.size() - 2] = static_cast<std::uint8_t>(c >> 8);
    f[f.size() - 1] = static_cast<std::uint8_t>(c & 0xFF);
    for (std::size_t k = 0; k + 1 < f.size(); ++k) ASSERT_FALSE(p.push(f[k]).has_value());
    const std::uint64_t before = p.bad_crc();
    ASSERT_FALSE(p.push(f.back()).has_value());
    aligned_rejections += p.bad_crc() == before + 1 ? 1 : 0;
  }
  EXPECT_EQ(p.frames(), 0u);
  // Each frame's own window is rejected (other candidates, from an SOF and a LEN byte inside a
  // payload, may add a few).
  EXPECT_EQ(aligned_rejections, 1000);
  EXPECT_GE(p.bad_crc(), 1000u);
}

TEST(LinkFrame, FlushDropsTheFrameInProgress) {
  std::mt19937_64 rng(5);
  const int n = l::kResponsePayloadBytes;
  const auto a = l::encode_frame(1, random_payload(rng, n));
  const auto b = l::encode_frame(2, random_payload(rng, n));
  std::vector<std::uint8_t> s = a;
  s.insert(s.end(), b.begin(), b.end());
  for (std::size_t at = 1; at < a.size(); ++at) {
    l::FrameParser p(n);
    const auto acc = run(p, s, {at});  // flush in the middle of frame a
    ASSERT_EQ(acc.size(), 1u) << at;
    EXPECT_EQ(acc[0].frame.seq, 2);
    EXPECT_EQ(p.flushes(), 1u);
  }
  l::FrameParser p(n);
  EXPECT_EQ(run(p, s, {0, a.size()}).size(), 2u);  // between frames: both found
}

// Strict stream: kSof appears only as the first byte of frames and never in garbage, and no
// truncated / dropped / inserted frames, so every candidate window is a frame (good or with
// 1..3 flipped bits or a burst <= 16 bits): the CRC decides every candidate, and its guarantee
// makes the outcome exact.
TEST(LinkFrame, StrictStreamEveryGoodFrameOnceNoCorruptedFrame) {
  for (const int n : {l::kRequestPayloadBytes, l::kResponsePayloadBytes}) {
    StreamBuilder s(100 + static_cast<std::uint64_t>(n));
    s.set_sof_only_at_frame_start(true);
    tva::test::link::random_mix(s, {n, n == l::kRequestPayloadBytes ? l::kResponsePayloadBytes : l::kRequestPayloadBytes},
                                40000, /*with_misaligned=*/false);
    // Flushes between segments: before some good frames.
    std::vector<std::size_t> flushes;
    for (std::size_t k = 0; k < s.good().size(); k += 97) flushes.push_back(s.good()[k].begin);
    l::FrameParser p(n);
    const auto acc = run(p, s.bytes(), flushes);
    std::size_t gi = 0, expected = 0;
    for (const auto& g : s.good()) expected += g.frame.payload.size() == static_cast<std::size_t>(n) ? 1 : 0;
    for (const auto& a : acc) {
      while (gi < s.good().size() &&
             (s.good()[gi].end < a.at || s.good()[gi].frame.payload.size() != static_cast<std::size_t>(n))) {
        ASSERT_FALSE(s.good()[gi].end < a.at && s.good()[gi].frame.payload.size() == static_cast<std::size_t>(n))
            << "good frame ending at " << s.good()[gi].end << " missed";
        ++gi;
      }
      ASSERT_LT(gi, s.good().size()) << "accepted a window ending at " << a.at << " that is no good frame";
      ASSERT_EQ(s.good()[gi].end, a.at) << "accepted a window ending at " << a.at << " that is no good frame";
      ASSERT_EQ(s.good()[gi].frame, a.frame);
      ++gi;
    }
    EXPECT_EQ(acc.size(), expected);
    std::size_t must_reject = 0, flips = 0, bursts = 0;
    for (const auto& c : s.corrupt()) {
      if (c.payload_bytes == n && c.header_intact) {
        ++must_reject;
        if (c.flipped_bits <= 3) ++flips; else ++bursts;
      }
    }
    EXPECT_EQ(p.bad_crc(), must_reject);
    EXPECT_GT(must_reject, 5000u);
    std::printf("[frame parser] strict, payload %d: %zu bytes, %zu good frames found exactly once, "
                "%zu corrupted candidates (%zu with 1..3 flipped bits, %zu bursts) all rejected\n",
                n, s.bytes().size(), acc.size(), must_reject, flips, bursts);
  }
}

// Full mix: garbage with SOF and LEN bytes, truncated frames, dropped and inserted bytes. A
// window that mixes garbage with the start of the next frame is a random candidate and passes
// the CRC with probability 2^-16 (a "chance acceptance"); if one happens, the frames whose bytes
// it overlaps are legitimately lost. The check: every accepted window is a good frame or a
// chance acceptance that is NOT a corrupted frame's aligned window; every good frame not
// overlapped by a chance acceptance is found exactly once; chance acceptances stay within what
// 2^-16 per random candidate allows.
TEST(LinkFrame, MixedStreamEveryGoodFrameOnce) {
  for (const int n : {l::kRequestPayloadBytes, l::kResponsePayloadBytes}) {
    StreamBuilder s(200 + static_cast<std::uint64_t>(n));
    tva::test::link::random_mix(s, {n, n == l::kRequestPayloadBytes ? l::kResponsePayloadBytes : l::kRequestPayloadBytes},
                                40000);
    const std::size_t fb = static_cast<std::size_t>(l::kHeaderBytes + n + l::kCrcBytes);
    l::FrameParser p(n);
    const auto acc = run(p, s.bytes());
    std::vector<const tva::test::link::GoodFrame*> good;
    for (const auto& g : s.good()) {
      if (g.frame.payload.size() == static_cast<std::size_t>(n)) good.push_back(&g);
    }
    std::vector<int> found(good.size(), 0);
    std::vector<bool> shadowed(good.size(), false);
    std::vector<std::size_t> corrupt_ends;
    for (const auto& c : s.corrupt()) {
      if (c.payload_bytes == n && c.header_intact) corrupt_ends.push_back(c.end);
    }
    std::size_t gi = 0, ci = 0, chance = 0;
    for (const auto& a : acc) {
      while (gi < good.size() && good[gi]->end < a.at) ++gi;
      if (gi < good.size() && good[gi]->end == a.at) {
        ASSERT_EQ(good[gi]->frame, a.frame);
        ++found[gi];
        continue;
      }
      while (ci < corrupt_ends.size() && corrupt_ends[ci] < a.at) ++ci;
      ASSERT_FALSE(ci < corrupt_ends.size() && corrupt_ends[ci] == a.at)
          << "a corrupted frame was accepted (ends at " << a.at << ")";
      // The accepted window must be a valid frame of the stream's bytes.
      const std::vector<std::uint8_t> w(s.bytes().begin() + static_cast<long>(a.at + 1 - fb),
                                        s.bytes().begin() + static_cast<long>(a.at + 1));
      ASSERT_EQ(l::encode_frame(a.frame.seq, a.frame.payload), w);
      ++chance;
      std::printf("[frame parser] chance acceptance of bytes [%zu, %zu]: %s\n", a.at + 1 - fb, a.at,
                  s.describe(a.at + 1 - fb, a.at + 1).c_str());
      for (std::size_t k = 0; k < good.size(); ++k) {
        if (good[k]->begin <= a.at && good[k]->end >= a.at + 1 - fb) shadowed[k] = true;
      }
    }
    std::size_t lost = 0;
    for (std::size_t k = 0; k < good.size(); ++k) {
      if (shadowed[k]) {
        ASSERT_LE(found[k], 1);
        lost += found[k] == 0 ? 1 : 0;
      } else {
        ASSERT_EQ(found[k], 1) << "good frame ending at " << good[k]->end;
      }
    }
    const double random_candidates = static_cast<double>(p.bad_crc() - corrupt_ends.size() + chance);
    const double expect = random_candidates / 65536.0;
    EXPECT_LE(static_cast<double>(chance), expect + 6.0 * std::sqrt(expect) + 3.0);
    EXPECT_GT(p.bad_crc(), 10000u);
    std::printf("[frame parser] mixed, payload %d: %zu bytes, %zu good frames, %zu rejected "
                "candidates (%zu aligned corrupted frames), %zu chance acceptances (expected %.2f), "
                "%zu good frames lost to them\n",
                n, s.bytes().size(), good.size(), static_cast<std::size_t>(p.bad_crc()),
                corrupt_ends.size(), chance, expect, lost);
  }
}

}  // namespace
