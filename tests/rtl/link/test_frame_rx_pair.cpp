// test_frame_rx_pair.cpp - tva_frame_rx at both payload sizes (bench top tva_frame_rx_pair: the
// request decoder, PayloadBytes = 25, and a response-size one, 10, on the same byte stream)
// against hls/link FrameRxModelT<25> / <10>, every output after every edge, on 210,000 request
// and 60,000 response frames (and as many again of the other size) of random traffic (good frames of both sizes, garbage, truncated
// frames, 1..3 flipped bits, bursts, dropped and inserted bytes), bytes back to back or with
// gaps, random flushes (some with a byte at the same edge) and asynchronous resets; and the same
// bench against a deliberately wrong model (CRC init 0xFFFE), which it must catch.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>

#include "Vtva_frame_rx_pair.h"
#include "link/frame_rx_model.hpp"
#include "link_stream.hpp"
#include "rtl_sim.hpp"

namespace {

namespace l = tva::hls::link;
using tva::test::link::StreamBuilder;
constexpr int kReq = l::kRequestPayloadBytes;
constexpr int kRsp = l::kResponsePayloadBytes;

// Byte k of a Verilator wide signal (32-bit words, little endian).
template <class Wide>
std::uint8_t byte_of(const Wide& w, int k) {
  return static_cast<std::uint8_t>((w[k / 4] >> (8 * (k % 4))) & 0xFFu);
}

class PairBench {
 public:
  explicit PairBench(std::uint16_t req_crc_init = l::kCrcInit)
      : sim_("frame_rx_pair"), req_(req_crc_init) {
    sim_->byte_valid_i = 0;
    sim_->byte_i = 0;
    sim_->flush_i = 0;
    sim_.reset();
    req_.reset();
    rsp_.reset();
  }

  // One edge with these inputs; returns "" if every output equals the models, else the first
  // difference.
  std::string edge(const l::FrameRxIn& in) {
    sim_->byte_valid_i = in.byte_valid;
    sim_->byte_i = in.byte;
    sim_->flush_i = in.flush;
    sim_.tick();
    req_.clock(in);
    rsp_.clock(in);
    frames_req_ += req_.out().frame_valid ? 1 : 0;
    frames_rsp_ += rsp_.out().frame_valid ? 1 : 0;
    bad_req_ += req_.out().bad ? 1 : 0;
    bad_rsp_ += rsp_.out().bad ? 1 : 0;
    return compare();
  }

  // Asynchronous reset in the middle of a cycle, held over one edge.
  std::string reset_pulse() {
    sim_->rst_ni = 0;
    sim_->eval();
    req_.reset();
    rsp_.reset();
    std::string d = compare();
    if (!d.empty()) return "during reset: " + d;
    sim_->byte_valid_i = 1;  // ignored in reset
    sim_.tick();
    d = compare();
    sim_->rst_ni = 1;
    sim_->eval();
    return d;
  }

  // Fast check of every output; the message is built only on a difference.
  bool equal() {
    const auto& a = req_.out();
    const auto& b = rsp_.out();
    auto& m = sim_.model();
    if (m.req_frame_valid_o != a.frame_valid || m.req_seq_o != a.seq || m.req_bad_o != a.bad ||
        m.req_bad_count_o != a.bad_count || m.rsp_frame_valid_o != b.frame_valid ||
        m.rsp_seq_o != b.seq || m.rsp_bad_o != b.bad || m.rsp_bad_count_o != b.bad_count) {
      return false;
    }
    for (int k = 0; k < kReq; ++k) {
      if (byte_of(m.req_payload_o, k) != a.payload[static_cast<std::size_t>(k)]) return false;
    }
    for (int k = 0; k < kRsp; ++k) {
      if (byte_of(m.rsp_payload_o, k) != b.payload[static_cast<std::size_t>(k)]) return false;
    }
    return true;
  }

  std::string compare() {
    if (equal()) return {};
    std::ostringstream os;
    const auto& a = req_.out();
    const auto& b = rsp_.out();
    auto& m = sim_.model();
    if (m.req_frame_valid_o != a.frame_valid) os << "req frame_valid " << int(m.req_frame_valid_o) << " model " << a.frame_valid;
    else if (m.req_seq_o != a.seq) os << "req seq " << int(m.req_seq_o) << " model " << int(a.seq);
    else if (m.req_bad_o != a.bad) os << "req bad " << int(m.req_bad_o) << " model " << a.bad;
    else if (m.req_bad_count_o != a.bad_count) os << "req bad_count " << m.req_bad_count_o << " model " << a.bad_count;
    else if (m.rsp_frame_valid_o != b.frame_valid) os << "rsp frame_valid " << int(m.rsp_frame_valid_o) << " model " << b.frame_valid;
    else if (m.rsp_seq_o != b.seq) os << "rsp seq " << int(m.rsp_seq_o) << " model " << int(b.seq);
    else if (m.rsp_bad_o != b.bad) os << "rsp bad " << int(m.rsp_bad_o) << " model " << b.bad;
    else if (m.rsp_bad_count_o != b.bad_count) os << "rsp bad_count " << m.rsp_bad_count_o << " model " << b.bad_count;
    else {
      for (int k = 0; k < kReq; ++k) {
        if (byte_of(m.req_payload_o, k) != a.payload[static_cast<std::size_t>(k)]) {
          os << "req payload byte " << k << " " << int(byte_of(m.req_payload_o, k)) << " model "
             << int(a.payload[static_cast<std::size_t>(k)]);
          break;
        }
      }
      for (int k = 0; k < kRsp && os.tellp() == 0; ++k) {
        if (byte_of(m.rsp_payload_o, k) != b.payload[static_cast<std::size_t>(k)]) {
          os << "rsp payload byte " << k << " " << int(byte_of(m.rsp_payload_o, k)) << " model "
             << int(b.payload[static_cast<std::size_t>(k)]);
        }
      }
    }
    if (os.tellp() == 0) return {};
    os << " at cycle " << sim_.cycle();
    return os.str();
  }

  std::uint64_t cycle() const { return sim_.cycle(); }
  long long frames_req_ = 0, frames_rsp_ = 0, bad_req_ = 0, bad_rsp_ = 0;

 private:
  tva::rtl::Sim<Vtva_frame_rx_pair> sim_;
  l::FrameRxModelT<kReq> req_;
  l::FrameRxModelT<kRsp> rsp_;
};

// Drives the stream through the bench: per byte 0 idle cycles (back to back) with probability
// 1/2, else 1..3, and with probability 1/256 40..200; flushes about every 4,000 cycles (half of them with a byte);
// resets about every 500,000 cycles. Stops at the first difference (returned) or the end.
struct RunStats {
  long long cycles = 0, bytes = 0, flushes = 0, resets = 0;
};
std::string drive(PairBench& b, const std::vector<std::uint8_t>& bytes, std::uint64_t seed,
                  RunStats& st, long long max_cycles = -1) {
  std::mt19937_64 rng(seed);
  std::size_t i = 0;
  int idle = 0;
  while (i < bytes.size()) {
    if (max_cycles >= 0 && st.cycles >= max_cycles) break;
    const std::uint64_t r = rng();
    if (((r >> 40) & 0x7FFFFu) == 0) {
      ++st.resets;
      const std::string d = b.reset_pulse();
      if (!d.empty()) return d;
      continue;
    }
    l::FrameRxIn in;
    in.flush = ((r >> 20) & 4095u) == 0;
    in.byte_valid = idle == 0;
    in.byte = bytes[i];
    if (in.byte_valid) {
      ++i;
      ++st.bytes;
      const std::uint64_t g = r & 255u;
      idle = g < 128 ? 0 : (g < 255 ? 1 + static_cast<int>(g % 3) : 40 + static_cast<int>((r >> 8) % 160));
    } else {
      --idle;
      in.byte = static_cast<std::uint8_t>(r >> 32);  // byte_i is don't-care when not valid
    }
    st.flushes += in.flush ? 1 : 0;
    const std::string d = b.edge(in);
    ++st.cycles;
    if (!d.empty()) return d;
  }
  return {};
}

TEST(RtlFrameRxPair, RandomTrafficMatchesModelsEveryCycle) {
  // 210,000 request frames with the other traffic, then 60,000 response frames with theirs (so
  // that the response-size decoder sees as much).
  constexpr int kFrames = 210'000;
  constexpr int kRspFrames = 60'000;
  StreamBuilder s(424242);
  tva::test::link::random_mix(s, {kReq, kRsp}, kFrames);
  tva::test::link::random_mix(s, {kRsp, kReq}, kRspFrames);
  PairBench b;
  RunStats st;
  const std::string d = drive(b, s.bytes(), 99, st);
  ASSERT_TRUE(d.empty()) << d;
  std::size_t good_rsp = 0;
  for (const auto& g : s.good()) good_rsp += g.frame.payload.size() == static_cast<std::size_t>(kRsp) ? 1 : 0;
  const std::size_t good_req = s.good().size() - good_rsp;
  std::printf("[rtl frame_rx pair] %lld cycles, %lld bytes, %zu good request and %zu good response "
              "frames in the stream, %lld flushes, %lld resets: request decoder %lld frames / "
              "%lld rejected windows, response decoder %lld frames / %lld rejected: equal to the "
              "models every cycle\n",
              st.cycles, st.bytes, good_req, good_rsp, st.flushes, st.resets, b.frames_req_,
              b.bad_req_, b.frames_rsp_, b.bad_rsp_);
  // Flushes and resets destroy a few frames; everything else must come through.
  EXPECT_GT(b.frames_req_, static_cast<long long>(good_req) * 97 / 100);
  EXPECT_GT(b.frames_rsp_, static_cast<long long>(good_rsp) * 97 / 100);
  EXPECT_GT(b.bad_req_, 30'000);
  EXPECT_GT(b.bad_rsp_, 10'000);
  EXPECT_GT(st.resets, 5);
  EXPECT_GT(st.flushes, 1000);
}

TEST(RtlFrameRxPair, WrongModelIsCaught) {
  // The request decoder's model with CRC init 0xFFFE: a deliberately wrong specification. The
  // bench must report a difference, at the first good request frame at the latest.
  StreamBuilder s(5);
  tva::test::link::random_mix(s, {kReq, kRsp}, 50);
  PairBench b(static_cast<std::uint16_t>(l::kCrcInit ^ 0x0001));
  RunStats st;
  const std::string d = drive(b, s.bytes(), 6, st);
  ASSERT_FALSE(d.empty()) << "a model with the wrong CRC init passed the bench";
  std::printf("[rtl frame_rx pair] wrong model caught after %lld bytes: %s\n", st.bytes, d.c_str());
  EXPECT_LE(static_cast<std::size_t>(st.bytes), s.good().front().end + 1);
}

}  // namespace
