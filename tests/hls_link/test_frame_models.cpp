// test_frame_models.cpp - the cycle models of the board's frame decoder and encoder
// (hls/link/frame_rx_model.hpp, frame_tx_model.hpp) against the host side (frame.hpp): the
// decoder's rolling check accepts and rejects exactly what FrameParser's direct CRC does, byte
// for byte, with idle gaps and flushes; the encoder's bytes are encode_frame() under random
// payload arrival and sink stalls; both models' crc_init knob gives a detectably wrong model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <optional>
#include <random>
#include <vector>

#include "link/frame.hpp"
#include "link/frame_rx_model.hpp"
#include "link/frame_tx_model.hpp"
#include "link_stream.hpp"

namespace {

namespace l = tva::hls::link;
using tva::test::link::StreamBuilder;

// Drives a decoder model with the bytes of `s` (random idle gaps, occasional flushes, some of
// them together with a byte, which the model drops) and a FrameParser with the bytes the model
// takes; both must agree after every edge.
template <int P>
void rx_model_agrees(std::uint64_t seed, int frames) {
  StreamBuilder s(seed);
  const int other = P == l::kRequestPayloadBytes ? l::kResponsePayloadBytes : l::kRequestPayloadBytes;
  tva::test::link::random_mix(s, {P, other}, frames);
  l::FrameRxModelT<P> m;
  l::FrameParser p(P);
  std::mt19937_64 rng(seed ^ 0x5555);
  std::uint64_t accepted = 0, rejected = 0, edges = 0, flushes = 0, dropped = 0;
  std::size_t i = 0;
  while (i < s.bytes().size()) {
    l::FrameRxIn in;
    const std::uint64_t r = rng();
    const bool idle = (r & 7u) < 3u;  // 3 of 8 cycles idle
    in.flush = ((r >> 8) & 1023u) == 0;
    in.byte_valid = !idle;
    in.byte = s.bytes()[i];
    const std::uint64_t bad_before = p.bad_crc();
    std::optional<l::Frame> f;
    if (in.flush) {
      p.flush();
      ++flushes;
      if (in.byte_valid) {
        ++i;  // offered with the flush: dropped by the model, never seen by the parser
        ++dropped;
      }
    } else if (in.byte_valid) {
      f = p.push(in.byte);
      ++i;
    }
    const auto& o = m.clock(in);
    ++edges;
    ASSERT_EQ(o.frame_valid, f.has_value()) << "edge " << edges << " byte " << i;
    if (f) {
      ASSERT_EQ(o.seq, f->seq);
      for (int k = 0; k < P; ++k) ASSERT_EQ(o.payload[static_cast<std::size_t>(k)], f->payload[static_cast<std::size_t>(k)]);
      ++accepted;
    }
    ASSERT_EQ(o.bad, p.bad_crc() != bad_before) << "edge " << edges;
    ASSERT_EQ(o.bad_count, p.bad_crc() > 0xFFFF ? 0xFFFF : p.bad_crc());
    rejected += o.bad ? 1 : 0;
  }
  EXPECT_GT(accepted, static_cast<std::uint64_t>(frames) * 9 / 10);
  EXPECT_GT(rejected, static_cast<std::uint64_t>(frames) / 4);
  EXPECT_GT(flushes, 10u);
  std::printf("[rx model] payload %d: %llu edges, %llu frames accepted, %llu windows rejected, "
              "%llu flushes (%llu bytes dropped with them): equal to FrameParser\n",
              P, static_cast<unsigned long long>(edges), static_cast<unsigned long long>(accepted),
              static_cast<unsigned long long>(rejected), static_cast<unsigned long long>(flushes),
              static_cast<unsigned long long>(dropped));
}

TEST(LinkModels, RxModelAgreesWithFrameParserRequestSize) {
  rx_model_agrees<l::kRequestPayloadBytes>(31, 30000);
}

TEST(LinkModels, RxModelAgreesWithFrameParserResponseSize) {
  rx_model_agrees<l::kResponsePayloadBytes>(32, 30000);
}

TEST(LinkModels, RxModelWithWrongCrcInitRejectsGoodFrames) {
  l::FrameRxModel good;
  l::FrameRxModel broken(static_cast<std::uint16_t>(l::kCrcInit ^ 0x0001));
  std::mt19937_64 rng(8);
  int ok = 0, bad = 0;
  for (int t = 0; t < 100; ++t) {
    std::vector<std::uint8_t> pay(l::kRequestPayloadBytes);
    for (auto& b : pay) b = static_cast<std::uint8_t>(rng());
    for (const auto b : l::encode_frame(static_cast<std::uint8_t>(t), pay)) {
      ok += good.clock({true, b, false}).frame_valid ? 1 : 0;
      bad += broken.clock({true, b, false}).bad ? 1 : 0;
      ASSERT_FALSE(broken.out().frame_valid);
    }
  }
  EXPECT_EQ(ok, 100);
  EXPECT_EQ(bad, 100);
}

TEST(LinkModels, RxModelBadCountSaturatesAndPayloadIsHeld) {
  l::FrameRxModel m;
  std::mt19937_64 rng(9);
  std::vector<std::uint8_t> pay(l::kRequestPayloadBytes);
  for (auto& b : pay) b = static_cast<std::uint8_t>(rng());
  for (const auto b : l::encode_frame(0x77, pay)) m.clock({true, b, false});
  ASSERT_EQ(m.out().seq, 0x77);
  // Period-3 pattern SOF, x, LEN: a candidate every third byte, all with the same wrong CRC.
  const std::uint8_t pattern[3] = {l::kSof, 0x00, static_cast<std::uint8_t>(l::kRequestPayloadBytes)};
  long long bytes = 0;
  while (m.out().bad_count != 0xFFFF && bytes < 1'000'000) {
    m.clock({true, pattern[bytes % 3], false});
    ++bytes;
  }
  EXPECT_EQ(m.out().bad_count, 0xFFFF);
  for (int k = 0; k < 30; ++k) m.clock({true, pattern[(bytes + k) % 3], false});
  EXPECT_EQ(m.out().bad_count, 0xFFFF);  // saturated, not wrapped
  // The last accepted frame is still on the outputs; reset keeps it, clears the count.
  EXPECT_EQ(m.out().seq, 0x77);
  for (int k = 0; k < l::kRequestPayloadBytes; ++k) EXPECT_EQ(m.out().payload[static_cast<std::size_t>(k)], pay[static_cast<std::size_t>(k)]);
  m.reset();
  EXPECT_EQ(m.out().bad_count, 0);
  EXPECT_EQ(m.out().seq, 0x77);
  EXPECT_EQ(m.fill(), 0);
}

// The encoder model under random start timing, payload arrival and sink stalls: the handed-over
// bytes are exactly encode_frame(seq, payload) frame after frame.
TEST(LinkModels, TxModelBytesEqualEncodeFrame) {
  constexpr int P = l::kResponsePayloadBytes;
  l::FrameTxModel m;
  std::mt19937_64 rng(10);
  std::deque<std::vector<std::uint8_t>> expect;  // frames started, not yet fully out
  std::vector<std::uint8_t> got;
  std::vector<std::uint8_t> pay;
  int pay_next = P, frames = 0;  // no payload to offer before the first start
  long long edges = 0;
  l::FrameTxOut o = m.out();
  while (frames < 20000) {
    l::FrameTxIn in;
    const std::uint64_t r = rng();
    in.start = (r & 3u) == 0;
    in.seq = static_cast<std::uint8_t>(r >> 8);
    in.byte_ready = ((r >> 16) & 3u) != 0;
    in.pay_valid = pay_next < P && ((r >> 20) & 3u) != 0;
    in.pay = pay_next < P ? pay[static_cast<std::size_t>(pay_next)] : static_cast<std::uint8_t>(r >> 24);
    const bool started = in.start && o.ready;
    const bool pay_taken = in.pay_valid && o.pay_ready;
    const bool byte_taken = o.byte_valid && in.byte_ready;
    const std::uint8_t byte = o.byte;
    if (started) {
      pay.resize(P);
      for (auto& b : pay) b = static_cast<std::uint8_t>(rng());
      pay_next = 0;
      in.pay_valid = false;  // payload for the new frame from the next cycle on
      expect.push_back(l::encode_frame(in.seq, pay));
    }
    if (pay_taken) ++pay_next;
    o = m.clock(in);
    ++edges;
    if (byte_taken) {
      got.push_back(byte);
      ASSERT_FALSE(expect.empty());
      if (got.size() == expect.front().size()) {
        ASSERT_EQ(got, expect.front()) << "frame " << frames;
        expect.pop_front();
        got.clear();
        ++frames;
      }
    }
  }
  std::printf("[tx model] %d frames equal to encode_frame in %lld edges\n", frames, edges);
}

TEST(LinkModels, TxModelSendsHeaderBeforeThePayloadAndTakesTwoClocksPerByte) {
  constexpr int P = l::kResponsePayloadBytes;
  l::FrameTxModel m;
  EXPECT_TRUE(m.out().ready);
  // Start with the sink always ready and no payload: SOF, SEQ, LEN, then the encoder waits.
  std::vector<std::uint8_t> got;
  l::FrameTxOut o = m.out();
  l::FrameTxIn in;
  in.start = true;
  in.seq = 0x42;
  in.byte_ready = true;
  for (int e = 0; e < 50; ++e) {
    if (o.byte_valid && in.byte_ready) got.push_back(o.byte);
    o = m.clock(in);
    in.start = false;
  }
  EXPECT_EQ(got, (std::vector<std::uint8_t>{l::kSof, 0x42, static_cast<std::uint8_t>(P)}));
  EXPECT_TRUE(o.pay_ready);
  EXPECT_FALSE(o.ready);
  // A whole frame with the payload waiting: ready returns after 2 x frame bytes edges.
  l::FrameTxModel t;
  std::vector<std::uint8_t> pay(P);
  for (int k = 0; k < P; ++k) pay[static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(3 * k + 1);
  l::FrameTxIn a;
  a.start = true;
  a.seq = 7;
  a.byte_ready = true;
  int next = 0, edges = 0;
  got.clear();
  o = t.out();
  do {
    a.pay_valid = next < P;
    a.pay = next < P ? pay[static_cast<std::size_t>(next)] : 0;
    if (o.byte_valid) got.push_back(o.byte);
    if (a.pay_valid && o.pay_ready) ++next;
    o = t.clock(a);
    a.start = false;
    ++edges;
    if (edges == 1) {
      EXPECT_TRUE(o.byte_valid && o.byte == l::kSof);  // SOF right after the start edge
    }
  } while (!o.ready && edges < 1000);
  EXPECT_EQ(edges, 2 * l::kResponseFrameBytes);
  EXPECT_EQ(got, l::encode_frame(7, pay));
}

TEST(LinkModels, TxModelWithWrongCrcInitDiffersFromEncodeFrame) {
  l::FrameTxModel m(static_cast<std::uint16_t>(l::kCrcInit ^ 0x8000));
  std::vector<std::uint8_t> pay(l::kResponsePayloadBytes, 0x5A);
  l::FrameTxIn in;
  in.start = true;
  in.seq = 1;
  in.byte_ready = true;
  in.pay_valid = true;
  in.pay = 0x5A;
  std::vector<std::uint8_t> got;
  l::FrameTxOut o = m.out();
  for (int e = 0; e < 2 * l::kResponseFrameBytes; ++e) {
    if (o.byte_valid) got.push_back(o.byte);
    o = m.clock(in);
    in.start = false;
  }
  ASSERT_EQ(got.size(), static_cast<std::size_t>(l::kResponseFrameBytes));
  EXPECT_NE(got, l::encode_frame(1, pay));
  // Only the CRC bytes differ.
  EXPECT_TRUE(std::equal(got.begin(), got.end() - 2, l::encode_frame(1, pay).begin()));
}

}  // namespace
