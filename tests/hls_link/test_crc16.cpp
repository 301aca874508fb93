// test_crc16.cpp - hls/link/crc16.hpp: the CRC-16/CCITT-FALSE check value, the table against the
// bitwise definition, the frame residue, the rolling-window identities the decoder is built on,
// and the error-detection guarantee the README states (every 1-, 2- and 3-bit error and every
// burst of up to 16 bits in the CRC span of a request and of a response frame), proved
// exhaustively through the CRC's linearity.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string_view>
#include <utility>
#include <vector>

#include "link/crc16.hpp"
#include "link/frame.hpp"

namespace {

namespace l = tva::hls::link;

std::span<const std::uint8_t> bytes_of(std::string_view s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

TEST(LinkCrc16, CheckValue) {
  // The catalogued check value of CRC-16/CCITT-FALSE.
  EXPECT_EQ(l::crc16(bytes_of("123456789")), 0x29B1);
  EXPECT_EQ(l::kCrcPoly, 0x1021);
  EXPECT_EQ(l::kCrcInit, 0xFFFF);
  // Empty input: the init value; one zero byte from init 0 stays 0.
  EXPECT_EQ(l::crc16({}), l::kCrcInit);
  const std::uint8_t z = 0;
  EXPECT_EQ(l::crc16(std::span<const std::uint8_t>(&z, 1), 0), 0);
  static_assert(l::crc16_step(0, 0) == 0);
}

TEST(LinkCrc16, TableEqualsBitwiseForEveryRegisterAndByte) {
  long long n = 0;
  for (int r = 0; r < 65536; ++r) {
    for (int b = 0; b < 256; ++b) {
      const auto rr = static_cast<std::uint16_t>(r);
      const auto bb = static_cast<std::uint8_t>(b);
      if (l::crc16_step(rr, bb) != l::crc16_step_bitwise(rr, bb)) {
        FAIL() << "r = " << r << " b = " << b;
      }
      ++n;
    }
  }
  EXPECT_EQ(n, 65536LL * 256);
  // A wrong polynomial gives another table (the check above would see it).
  EXPECT_NE(l::make_crc16_table(0x8005)[1], l::kCrc16Table[1]);
}

TEST(LinkCrc16, FrameWithItsCrcHasResidueZero) {
  std::mt19937_64 rng(7);
  for (int len = 0; len <= 64; ++len) {
    std::vector<std::uint8_t> d(static_cast<std::size_t>(len));
    for (auto& b : d) b = static_cast<std::uint8_t>(rng());
    const std::uint16_t c = l::crc16(d);
    d.push_back(static_cast<std::uint8_t>(c >> 8));
    d.push_back(static_cast<std::uint8_t>(c & 0xFF));
    EXPECT_EQ(l::crc16(d), 0) << "len " << len;
    // Low byte first is not the protocol's order: nonzero residue (unless the bytes are equal).
    if ((c >> 8) != (c & 0xFF)) {
      std::swap(d[d.size() - 1], d[d.size() - 2]);
      EXPECT_NE(l::crc16(d), 0) << "len " << len;
    }
  }
}

TEST(LinkCrc16, InitTermAndRollingWindowIdentities) {
  std::mt19937_64 rng(11);
  for (const int L : {l::kRequestFrameBytes - 1, l::kResponseFrameBytes - 1, 1, 7}) {
    // crc(D, init) = crc(D, 0) ^ crc(zeros, init) for every L-byte D.
    for (int t = 0; t < 200; ++t) {
      std::vector<std::uint8_t> d(static_cast<std::size_t>(L));
      for (auto& b : d) b = static_cast<std::uint8_t>(rng());
      ASSERT_EQ(l::crc16(d), l::crc16(d, 0) ^ l::crc16_zeros(l::kCrcInit, L));
    }
    // Sliding: rem' = step(rem, b) ^ drop(a, L) tracks crc(last L bytes, 0) over a long stream.
    std::vector<std::uint8_t> s(4000);
    for (auto& b : s) b = static_cast<std::uint8_t>(rng());
    std::uint16_t rem = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      rem = l::crc16_step(rem, s[i]);
      if (i >= static_cast<std::size_t>(L)) rem ^= l::crc16_drop(s[i - static_cast<std::size_t>(L)], L);
      const std::size_t from = i + 1 >= static_cast<std::size_t>(L) ? i + 1 - static_cast<std::size_t>(L) : 0;
      ASSERT_EQ(rem, l::crc16(std::span<const std::uint8_t>(s).subspan(from, i + 1 - from), 0))
          << "L " << L << " i " << i;
    }
    // The drop map is linear: the XOR of its rows.
    for (int a = 0; a < 256; ++a) {
      std::uint16_t x = 0;
      for (int i = 0; i < 8; ++i) {
        if ((a >> i) & 1) x ^= l::crc16_drop_row(i, L);
      }
      ASSERT_EQ(x, l::crc16_drop(static_cast<std::uint8_t>(a), L));
    }
  }
}

// Syndrome of a single flipped bit: crc(e, 0) of the error string, which the CRC adds to a
// frame's residue (linearity). `line_order` numbers the span's bits as the UART sends them (LSB
// of each byte first), otherwise as the CRC shifts them (MSB first).
std::vector<std::uint16_t> syndromes(int span_bytes, bool line_order) {
  std::vector<std::uint16_t> s(static_cast<std::size_t>(8 * span_bytes));
  std::vector<std::uint8_t> e(static_cast<std::size_t>(span_bytes), 0);
  for (int p = 0; p < 8 * span_bytes; ++p) {
    const int bit = line_order ? (p % 8) : (7 - p % 8);
    e[static_cast<std::size_t>(p / 8)] = static_cast<std::uint8_t>(1u << bit);
    s[static_cast<std::size_t>(p)] = l::crc16(e, 0);
    e[static_cast<std::size_t>(p / 8)] = 0;
  }
  return s;
}

// Undetected bursts of exactly `len` bits (first and last bit flipped, any pattern between) over
// all start positions, and the number of bursts tried.
std::pair<long long, long long> undetected_bursts(const std::vector<std::uint16_t>& s, int len) {
  const int n = static_cast<int>(s.size());
  const int inner = len >= 2 ? len - 2 : 0;
  long long bad = 0, tried = 0;
  std::vector<std::uint16_t> inner_syn(static_cast<std::size_t>(1) << inner);
  for (int start = 0; start + len <= n; ++start) {
    // Syndromes of every inner pattern, built up bit by bit (Gray-free doubling).
    inner_syn[0] = 0;
    for (int k = 0; k < inner; ++k) {
      const std::size_t half = static_cast<std::size_t>(1) << k;
      for (std::size_t m = 0; m < half; ++m) {
        inner_syn[half + m] = inner_syn[m] ^ s[static_cast<std::size_t>(start + 1 + k)];
      }
    }
    std::uint16_t ends = s[static_cast<std::size_t>(start)];
    if (len >= 2) ends ^= s[static_cast<std::size_t>(start + len - 1)];
    for (std::size_t m = 0; m < (static_cast<std::size_t>(1) << inner); ++m) {
      bad += (ends ^ inner_syn[m]) == 0 ? 1 : 0;
      ++tried;
    }
  }
  return {bad, tried};
}

void expect_detects_all_small_errors(int frame_bytes) {
  const int span = frame_bytes - 1;  // SEQ .. CRC low
  const std::vector<std::uint16_t> s = syndromes(span, false);
  const int n = 8 * span;
  long long three = 0;
  for (int i = 0; i < n; ++i) {
    ASSERT_NE(s[i], 0) << "1-bit error at " << i;
    for (int j = i + 1; j < n; ++j) {
      const std::uint16_t sij = s[i] ^ s[j];
      ASSERT_NE(sij, 0) << "2-bit error " << i << "," << j;
      for (int k = j + 1; k < n; ++k) {
        if ((sij ^ s[k]) == 0) FAIL() << "3-bit error " << i << "," << j << "," << k;
        ++three;
      }
    }
  }
  EXPECT_EQ(three, static_cast<long long>(n) * (n - 1) * (n - 2) / 6);
  // Bursts of up to 16 bits, in the CRC's bit order (guaranteed by the degree-16 generator) and
  // in the line's order (LSB first per byte: not covered by that theorem, true for these frame
  // sizes). 17 bits is where both stop: the check can see a miss.
  for (const bool line : {false, true}) {
    const std::vector<std::uint16_t> sl = syndromes(span, line);
    long long tried = 0;
    for (int len = 1; len <= 16; ++len) {
      const auto [bad, t] = undetected_bursts(sl, len);
      ASSERT_EQ(bad, 0) << (line ? "line" : "crc") << " order, burst length " << len;
      tried += t;
    }
    const auto [bad17, t17] = undetected_bursts(sl, 17);
    EXPECT_GT(bad17, 0) << "17-bit bursts: some escape a 16-bit CRC";
    std::printf("[crc16] %d-byte frame, %s bit order: %d span bits, all %lld 3-bit errors and all "
                "%lld bursts <= 16 bits detected; %lld of %lld 17-bit bursts escape\n",
                frame_bytes, line ? "line (LSB first)" : "CRC (MSB first)", n, three, tried, bad17,
                t17);
  }
}

TEST(LinkCrc16, DetectsAllErrorsOfUpToThreeBitsAndBurstsUpTo16InRequestFrames) {
  expect_detects_all_small_errors(l::kRequestFrameBytes);
}

TEST(LinkCrc16, DetectsAllErrorsOfUpToThreeBitsAndBurstsUpTo16InResponseFrames) {
  expect_detects_all_small_errors(l::kResponseFrameBytes);
}

TEST(LinkCrc16, SyndromeModelPredictsRealFrames) {
  // The syndrome argument above, checked on real frames: flipping bits changes the residue by
  // exactly the XOR of their syndromes (so a zero syndrome would mean an accepted error).
  const std::vector<std::uint16_t> s = syndromes(l::kRequestFrameBytes - 1, false);
  std::mt19937_64 rng(3);
  for (int t = 0; t < 2000; ++t) {
    std::vector<std::uint8_t> pay(l::kRequestPayloadBytes);
    for (auto& b : pay) b = static_cast<std::uint8_t>(rng());
    std::vector<std::uint8_t> f = l::encode_frame(static_cast<std::uint8_t>(t), pay);
    std::uint16_t expect = 0;
    for (int k = 0; k < 3; ++k) {
      const int p = static_cast<int>(rng() % s.size());
      f[static_cast<std::size_t>(1 + p / 8)] ^= static_cast<std::uint8_t>(0x80u >> (p % 8));
      expect ^= s[static_cast<std::size_t>(p)];
    }
    ASSERT_EQ(l::crc16(std::span<const std::uint8_t>(f).subspan(1)), expect);
  }
}

}  // namespace
