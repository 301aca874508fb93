// test_frame_rx.cpp - tva_frame_rx at its default parameter (the board's request decoder),
// directed cases, each also compared with hls/link FrameRxModel after every edge: latency 1 at
// one byte per clock, back-to-back frames, a good frame right after garbage or a truncated frame,
// frames with 1..3 flipped bits rejected, flush in a frame and flush with a byte, the payload
// held until the next frame, bad_count saturating at 0xFFFF, reset in a frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "Vtva_frame_rx.h"
#include "link/frame.hpp"
#include "link/frame_rx_model.hpp"
#include "rtl_sim.hpp"

namespace {

namespace l = tva::hls::link;
constexpr int kP = l::kRequestPayloadBytes;

template <class Wide>
std::uint8_t byte_of(const Wide& w, int k) {
  return static_cast<std::uint8_t>((w[k / 4] >> (8 * (k % 4))) & 0xFFu);
}

class RxBench {
 public:
  RxBench() : sim_("frame_rx") {
    sim_->byte_valid_i = 0;
    sim_->byte_i = 0;
    sim_->flush_i = 0;
    sim_.reset();
  }
  // One edge; checks every output against the model.
  void edge(bool valid, std::uint8_t b, bool flush = false) {
    sim_->byte_valid_i = valid;
    sim_->byte_i = b;
    sim_->flush_i = flush;
    sim_.tick();
    m_.clock({valid, b, flush});
    check();
  }
  void bytes(const std::vector<std::uint8_t>& s) {
    for (const auto b : s) edge(true, b);
  }
  void idle(int n) {
    for (int k = 0; k < n; ++k) edge(false, 0xA5);
  }
  void reset_now() {
    sim_->rst_ni = 0;
    sim_->eval();
    m_.reset();
    check();
    sim_.tick();
    check();
    sim_->rst_ni = 1;
    sim_->eval();
  }
  void check() {
    const auto& o = m_.out();
    ASSERT_EQ(sim_->frame_valid_o, o.frame_valid) << "cycle " << sim_.cycle();
    ASSERT_EQ(sim_->bad_o, o.bad) << "cycle " << sim_.cycle();
    ASSERT_EQ(sim_->bad_count_o, o.bad_count) << "cycle " << sim_.cycle();
    ASSERT_EQ(sim_->seq_o, o.seq) << "cycle " << sim_.cycle();
    for (int k = 0; k < kP; ++k) {
      ASSERT_EQ(byte_of(sim_->payload_o, k), o.payload[static_cast<std::size_t>(k)]) << "byte " << k;
    }
  }
  bool frame_valid() { return sim_->frame_valid_o != 0; }
  bool bad() { return sim_->bad_o != 0; }
  int bad_count() { return sim_->bad_count_o; }
  int seq() { return sim_->seq_o; }
  std::vector<std::uint8_t> payload() {
    std::vector<std::uint8_t> p(kP);
    for (int k = 0; k < kP; ++k) p[static_cast<std::size_t>(k)] = byte_of(sim_->payload_o, k);
    return p;
  }

 private:
  tva::rtl::Sim<Vtva_frame_rx> sim_;
  l::FrameRxModel m_;
};

std::vector<std::uint8_t> payload(std::mt19937_64& rng) {
  std::vector<std::uint8_t> p(kP);
  for (auto& b : p) b = static_cast<std::uint8_t>(rng());
  return p;
}

TEST(RtlFrameRx, LatencyOneAndBackToBackFrames) {
  RxBench b;
  std::mt19937_64 rng(1);
  EXPECT_FALSE(b.frame_valid());
  EXPECT_EQ(b.bad_count(), 0);
  for (int t = 0; t < 200; ++t) {
    const auto p = payload(rng);
    const auto f = l::encode_frame(static_cast<std::uint8_t>(t), p);
    for (std::size_t k = 0; k + 1 < f.size(); ++k) {
      b.edge(true, f[k]);
      ASSERT_FALSE(b.frame_valid()) << "frame " << t << " byte " << k;
    }
    b.edge(true, f.back());  // the edge that samples the last byte: frame_valid after it
    ASSERT_TRUE(b.frame_valid()) << "frame " << t;
    EXPECT_EQ(b.seq(), t & 0xFF);
    EXPECT_EQ(b.payload(), p);
  }
  EXPECT_EQ(b.bad_count(), 0);
  b.idle(1);
  EXPECT_FALSE(b.frame_valid());  // a one-cycle pulse
}

TEST(RtlFrameRx, GoodFrameRightAfterGarbageAndTruncatedFrames) {
  RxBench b;
  std::mt19937_64 rng(2);
  int found = 0;
  for (int t = 1; t < l::kRequestFrameBytes; ++t) {
    std::vector<std::uint8_t> cut;
    do {
      cut = l::encode_frame(0x10, payload(rng));
    } while (cut[static_cast<std::size_t>(t)] == l::kSof);  // see link_stream.hpp truncated()
    cut.resize(static_cast<std::size_t>(t));
    b.bytes(cut);
    std::vector<std::uint8_t> junk;
    for (int k = 0; k < t % 5; ++k) junk.push_back(k % 2 ? static_cast<std::uint8_t>(kP) : l::kSof);
    b.bytes(junk);
    const auto p = payload(rng);
    const auto f = l::encode_frame(static_cast<std::uint8_t>(t), p);
    b.bytes(f);
    if (b.frame_valid() && b.payload() == p) ++found;
  }
  EXPECT_EQ(found, l::kRequestFrameBytes - 1);
}

TEST(RtlFrameRx, FlippedBitsAreRejected) {
  RxBench b;
  std::mt19937_64 rng(3);
  int rejected = 0;
  for (int t = 0; t < 600; ++t) {
    auto f = l::encode_frame(static_cast<std::uint8_t>(t), payload(rng));
    const int flips = 1 + t % 3;
    std::vector<int> bits;
    while (static_cast<int>(bits.size()) < flips) {
      const int bit = 8 + static_cast<int>(rng() % (8 * (f.size() - 1)));  // the CRC span
      if (std::find(bits.begin(), bits.end(), bit) == bits.end()) bits.push_back(bit);
    }
    for (const int bit : bits) f[static_cast<std::size_t>(bit / 8)] ^= static_cast<std::uint8_t>(1u << (bit % 8));
    const bool header = f[l::kLenIndex] == kP;
    const int before = b.bad_count();
    b.bytes(f);
    ASSERT_FALSE(b.frame_valid()) << "corrupted frame " << t << " accepted";
    if (header) {
      EXPECT_TRUE(b.bad());
      rejected += b.bad_count() == before + 1 ? 1 : 0;
    }
    b.bytes(l::encode_frame(0xEE, payload(rng)));  // and the next good frame is found
    ASSERT_TRUE(b.frame_valid()) << "frame after corrupted frame " << t;
  }
  EXPECT_GT(rejected, 550);
}

TEST(RtlFrameRx, FlushAndPayloadHold) {
  RxBench b;
  std::mt19937_64 rng(4);
  const auto p0 = payload(rng);
  b.bytes(l::encode_frame(1, p0));
  ASSERT_TRUE(b.frame_valid());
  // Flush in the middle of a frame: it is lost; the next one is found.
  const auto f1 = l::encode_frame(2, payload(rng));
  for (std::size_t k = 0; k < 12; ++k) b.edge(true, f1[k]);
  b.edge(false, 0, true);
  for (std::size_t k = 12; k < f1.size(); ++k) b.edge(true, f1[k]);
  EXPECT_FALSE(b.frame_valid());
  EXPECT_EQ(b.seq(), 1);  // held
  EXPECT_EQ(b.payload(), p0);
  // Flush together with a byte: that byte is dropped. The frame whose SOF came with the flush
  // is not found; the window starts over with the next byte.
  const auto p3 = payload(rng);
  const auto f3 = l::encode_frame(3, p3);
  b.edge(true, f3[0], true);
  for (std::size_t k = 1; k < f3.size(); ++k) b.edge(true, f3[k]);
  EXPECT_FALSE(b.frame_valid());
  b.idle(17);
  b.bytes(f3);
  EXPECT_TRUE(b.frame_valid());
  EXPECT_EQ(b.payload(), p3);
  // Gaps of any length inside a frame do not matter.
  const auto p4 = payload(rng);
  const auto f4 = l::encode_frame(4, p4);
  for (std::size_t k = 0; k < f4.size(); ++k) {
    b.edge(true, f4[k]);
    b.idle(static_cast<int>(k % 4) * 50);
  }
  EXPECT_EQ(b.seq(), 4);
  EXPECT_EQ(b.payload(), p4);
}

TEST(RtlFrameRx, BadCountSaturates) {
  RxBench b;
  // SOF, x, LEN repeated: a candidate (with the same wrong CRC) every third byte.
  const std::uint8_t pattern[3] = {l::kSof, 0x00, static_cast<std::uint8_t>(kP)};
  long long k = 0;
  while (b.bad_count() != 0xFFFF && k < 400'000) b.edge(true, pattern[k++ % 3]);
  EXPECT_EQ(b.bad_count(), 0xFFFF);
  for (int n = 0; n < 100; ++n) b.edge(true, pattern[k++ % 3]);
  EXPECT_EQ(b.bad_count(), 0xFFFF);
  EXPECT_GT(k, 3 * 0xFFFF);
}

TEST(RtlFrameRx, ResetInAFrame) {
  RxBench b;
  std::mt19937_64 rng(5);
  const auto p0 = payload(rng);
  b.bytes(l::encode_frame(7, p0));
  const auto f = l::encode_frame(8, payload(rng));
  for (std::size_t k = 0; k < 20; ++k) b.edge(true, f[k]);
  b.reset_now();
  for (std::size_t k = 20; k < f.size(); ++k) b.edge(true, f[k]);
  EXPECT_FALSE(b.frame_valid());
  EXPECT_EQ(b.bad_count(), 0);
  EXPECT_EQ(b.seq(), 7);  // datapath registers keep their value over reset
  EXPECT_EQ(b.payload(), p0);
  b.bytes(f);
  EXPECT_TRUE(b.frame_valid());
}

}  // namespace
