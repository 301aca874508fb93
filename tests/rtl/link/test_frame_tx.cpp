// test_frame_tx.cpp - tva_frame_tx (the board's response encoder, PayloadBytes = 10) against
// hls/link FrameTxModel, every output after every edge, under random start timing (also while
// busy), payload arriving late or in bursts (also offered outside the payload phase), sink stalls
// of any length and asynchronous resets; the bytes handed over are encode_frame(seq, payload)
// frame after frame. Also: the header goes out before any payload, the timing with a ready sink,
// and a deliberately wrong model (CRC init 0x7FFF) is caught.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <deque>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "Vtva_frame_tx.h"
#include "link/frame.hpp"
#include "link/frame_tx_model.hpp"
#include "rtl_sim.hpp"

namespace {

namespace l = tva::hls::link;
constexpr int kP = l::kResponsePayloadBytes;

class TxBench {
 public:
  explicit TxBench(std::uint16_t crc_init = l::kCrcInit) : sim_("frame_tx"), m_(crc_init) {
    set({});
    sim_.reset();
  }
  void set(const l::FrameTxIn& in) {
    sim_->start_i = in.start;
    sim_->seq_i = in.seq;
    sim_->pay_valid_i = in.pay_valid;
    sim_->pay_i = in.pay;
    sim_->byte_ready_i = in.byte_ready;
  }
  // Outputs before the next edge (registers only: the same whatever the inputs).
  l::FrameTxOut rtl_out() {
    l::FrameTxOut o;
    o.ready = sim_->ready_o;
    o.pay_ready = sim_->pay_ready_o;
    o.byte_valid = sim_->byte_valid_o;
    o.byte = sim_->byte_o;
    return o;
  }
  // One edge; "" if every output equals the model's after it.
  std::string edge(const l::FrameTxIn& in) {
    set(in);
    sim_.tick();
    m_.clock(in);
    return compare();
  }
  std::string reset_pulse() {
    sim_->rst_ni = 0;
    sim_->eval();
    m_.reset();
    std::string d = compare();
    sim_.tick();
    if (d.empty()) d = compare();
    sim_->rst_ni = 1;
    sim_->eval();
    return d;
  }
  std::string compare() {
    const l::FrameTxOut a = rtl_out();
    const l::FrameTxOut b = m_.out();
    std::ostringstream os;
    if (a.ready != b.ready) os << "ready " << a.ready << " model " << b.ready;
    else if (a.pay_ready != b.pay_ready) os << "pay_ready " << a.pay_ready << " model " << b.pay_ready;
    else if (a.byte_valid != b.byte_valid) os << "byte_valid " << a.byte_valid << " model " << b.byte_valid;
    else if (a.byte != b.byte) os << "byte " << int(a.byte) << " model " << int(b.byte);
    else return {};
    os << " at cycle " << sim_.cycle();
    return os.str();
  }
  std::uint64_t cycle() const { return sim_.cycle(); }

 private:
  tva::rtl::Sim<Vtva_frame_tx> sim_;
  l::FrameTxModel m_;
};

// Random traffic until `frames` frames are out, the first difference or `max_cycles`.
struct TxRun {
  int frames = 0, resets = 0, ignored_starts = 0;
  long long cycles = 0, stall_cycles = 0;
  std::string diff;
};
TxRun random_run(TxBench& b, int frames, std::uint64_t seed, long long max_cycles) {
  TxRun run;
  std::mt19937_64 rng(seed);
  std::deque<std::vector<std::uint8_t>> expect;  // started frames, oldest first
  std::vector<std::uint8_t> got, pay;
  int pay_next = kP;
  // Phases of the sink and the payload source change every few hundred cycles: fast, slow,
  // long stalls.
  int sink_mode = 0, src_mode = 0, phase = 0;
  while (run.frames < frames && run.cycles < max_cycles) {
    if (--phase <= 0) {
      phase = 50 + static_cast<int>(rng() % 400);
      sink_mode = static_cast<int>(rng() % 4);
      src_mode = static_cast<int>(rng() % 4);
    }
    const std::uint64_t r = rng();
    if ((r & 0x3FFFFu) == 0) {  // asynchronous reset: the frame in flight is abandoned
      run.diff = b.reset_pulse();
      if (!run.diff.empty()) return run;
      expect.clear();
      got.clear();
      pay_next = kP;
      ++run.resets;
      continue;
    }
    const l::FrameTxOut o = b.rtl_out();
    l::FrameTxIn in;
    in.start = ((r >> 20) & 7u) == 0;
    in.seq = static_cast<std::uint8_t>(r >> 24);
    const unsigned s = (r >> 32) & 15u;
    in.byte_ready = sink_mode == 0 ? true : sink_mode == 1 ? s < 8 : sink_mode == 2 ? s == 0 : s < 14;
    const unsigned q = (r >> 36) & 15u;
    const bool offer = src_mode == 0 ? true : src_mode == 1 ? q < 4 : src_mode == 2 ? q == 0 : q < 12;
    // Offered bytes: the next payload byte while one is due; otherwise junk (must be ignored).
    in.pay_valid = offer;
    in.pay = pay_next < kP ? pay[static_cast<std::size_t>(pay_next)] : static_cast<std::uint8_t>(r >> 40);
    const bool started = in.start && o.ready;
    if (in.start && !o.ready) ++run.ignored_starts;
    if (started) {
      pay.assign(kP, 0);
      for (auto& x : pay) x = static_cast<std::uint8_t>(rng());
      pay_next = 0;
      expect.push_back(l::encode_frame(in.seq, pay));
    }
    if (in.pay_valid && o.pay_ready) {
      if (pay_next >= kP) {
        run.diff = "payload taken when none was due at cycle " + std::to_string(b.cycle());
        return run;
      }
      ++pay_next;
    }
    const bool taken = o.byte_valid && in.byte_ready;
    run.stall_cycles += o.byte_valid && !in.byte_ready ? 1 : 0;
    run.diff = b.edge(in);
    ++run.cycles;
    if (!run.diff.empty()) return run;
    if (taken) {
      got.push_back(o.byte);
      if (expect.empty()) {
        run.diff = "a byte was handed over outside a frame at cycle " + std::to_string(b.cycle());
        return run;
      }
      if (got.size() == expect.front().size()) {
        if (got != expect.front()) {
          run.diff = "frame " + std::to_string(run.frames) + " differs from encode_frame";
          return run;
        }
        expect.pop_front();
        got.clear();
        ++run.frames;
      }
    }
  }
  return run;
}

TEST(RtlFrameTx, RandomStallsMatchModelAndEncodeFrame) {
  TxBench b;
  const TxRun run = random_run(b, 30000, 123, 50'000'000);
  ASSERT_TRUE(run.diff.empty()) << run.diff;
  EXPECT_EQ(run.frames, 30000);
  EXPECT_GT(run.resets, 3);
  EXPECT_GT(run.ignored_starts, 10000);
  std::printf("[rtl frame_tx] %d frames equal to encode_frame and the model every cycle: %lld "
              "cycles (%lld with the sink stalling a byte), %d starts while busy ignored, %d "
              "resets\n",
              run.frames, run.cycles, run.stall_cycles, run.ignored_starts, run.resets);
}

TEST(RtlFrameTx, WrongModelIsCaught) {
  TxBench b(static_cast<std::uint16_t>(l::kCrcInit ^ 0x8000));
  const TxRun run = random_run(b, 100, 7, 1'000'000);
  ASSERT_FALSE(run.diff.empty()) << "a model with the wrong CRC init passed the bench";
  std::printf("[rtl frame_tx] wrong model caught after %d frames: %s\n", run.frames, run.diff.c_str());
  EXPECT_EQ(run.frames, 0);  // at the first frame's CRC byte
}

TEST(RtlFrameTx, HeaderBeforePayloadAndTiming) {
  TxBench b;
  ASSERT_TRUE(b.rtl_out().ready);
  // Start with no payload: SOF, SEQ, LEN come out; then the encoder waits for the payload.
  l::FrameTxIn in;
  in.start = true;
  in.seq = 0x5C;
  in.byte_ready = true;
  std::vector<std::uint8_t> got;
  for (int e = 0; e < 100; ++e) {
    const l::FrameTxOut o = b.rtl_out();
    if (o.byte_valid) got.push_back(o.byte);
    ASSERT_EQ(b.edge(in), "");
    if (e == 0) {
      EXPECT_TRUE(b.rtl_out().byte_valid);  // SOF right after the start edge
      EXPECT_EQ(b.rtl_out().byte, l::kSof);
    }
    in.start = false;
  }
  EXPECT_EQ(got, (std::vector<std::uint8_t>{l::kSof, 0x5C, static_cast<std::uint8_t>(kP)}));
  EXPECT_TRUE(b.rtl_out().pay_ready);
  EXPECT_FALSE(b.rtl_out().ready);
  // The payload, one byte per offer; the frame completes and the encoder is ready again.
  std::vector<std::uint8_t> pay(kP);
  for (int k = 0; k < kP; ++k) pay[static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(0xF0 + k);
  int next = 0, e = 0;
  while (!b.rtl_out().ready && e < 1000) {
    const l::FrameTxOut o = b.rtl_out();
    in.pay_valid = next < kP;
    in.pay = next < kP ? pay[static_cast<std::size_t>(next)] : 0;
    if (o.byte_valid) got.push_back(o.byte);
    if (in.pay_valid && o.pay_ready) ++next;
    ASSERT_EQ(b.edge(in), "");
    ++e;
  }
  EXPECT_EQ(got, l::encode_frame(0x5C, pay));
  // With the sink always ready and the payload waiting: 2 edges per frame byte.
  in = {};
  in.start = true;
  in.seq = 1;
  in.byte_ready = true;
  in.pay_valid = true;
  in.pay = 0x33;
  e = 0;
  do {
    ASSERT_EQ(b.edge(in), "");
    in.start = false;
    ++e;
  } while (!b.rtl_out().ready && e < 1000);
  EXPECT_EQ(e, 2 * l::kResponseFrameBytes);
}

}  // namespace
