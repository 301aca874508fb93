// test_rtl_uart_rx.cpp - tva_uart_rx against hls/uart UartRx at every output after every edge, at
// the two link settings and the minimum: >= 10^6 cycles of a random line (characters back to
// back, idle gaps, glitches either side of half a bit, noise spikes, framing errors, breaks,
// resets) at -3 %, 0 and +3 % baud mismatch, and >= 10^6 cycles fed by the model transmitter;
// the functional scenarios of the model tests run on the RTL (in lockstep, so they check both);
// a deliberately broken model (votes at the start of each bit) is told apart.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>

#include "link/protocol.hpp"
#include "uart/uart_rx.hpp"
#include "uart/uart_tx.hpp"
#include "uart_lockstep.hpp"
#include "uart_scenarios.hpp"

namespace {

namespace hu = tva::hls::uart;
namespace l = tva::hls::link;
using namespace tva::test::uart;

constexpr int kSlow = l::kClocksPerBitSlow;
constexpr int kFast = l::kClocksPerBitFast;
constexpr int kMin = l::kMinClocksPerBit;
constexpr double kMismatch = 0.03;
constexpr long long kCycles = 1'200'000;

struct BitStartSampling {
  static hu::BitCount first(const hu::ClocksPerBit&) { return 1; }
  static hu::BitCount middle(const hu::ClocksPerBit&) { return 2; }
  static hu::BitCount last(const hu::ClocksPerBit&) { return 3; }
};

struct Seen {
  long long bytes = 0, frame_errs = 0, breaks = 0, idles = 0;
};

// The random line through RTL and model; returns the first difference (empty: none).
template <class Model = hu::UartRx>
std::string random_line(int t, double mismatch, std::uint64_t seed, long long cycles, Seen& seen,
                        LineStats* stats = nullptr) {
  RxLockstep<Model> dut(t, "uart_rx_random_" + std::to_string(t));
  RandomLine line(t * (1 + mismatch), seed);
  std::mt19937_64 rng(seed ^ 0x5a5a);
  hu::RxOut last{};
  for (long long c = 0; c < cycles; ++c) {
    const std::uint64_t r = rng();
    hu::RxOut o;
    if ((r & 0x3ffff) == 0) {
      dut.reset();  // asynchronous pulse between two edges
      o = dut.clock(hu::RxIn{line.next()});
    } else if (((r >> 20) & 0x3ffff) == 0) {
      o = dut.clock_in_reset(hu::RxIn{line.next()});
    } else {
      o = dut.clock(hu::RxIn{line.next()});
    }
    if (!dut.mismatch().empty()) return dut.mismatch();
    seen.bytes += o.valid;
    seen.frame_errs += o.frame_err;
    seen.breaks += o.brk && !last.brk;
    seen.idles += o.idle && !last.idle;
    last = o;
  }
  if (stats) *stats = line.stats();
  return {};
}

class RtlUartRxSetting : public ::testing::TestWithParam<int> {};

TEST_P(RtlUartRxSetting, RandomLineEqualsModelAtEveryEdge) {
  const int t = GetParam();
  // At least kCycles, and at least about 700 character times (3 M cycles at the slow setting).
  const long long cycles = std::max(kCycles, 700LL * hu::kCharBits * t);
  for (double e : {-kMismatch, 0.0, kMismatch}) {
    Seen seen;
    LineStats st;
    const std::string diff = random_line(t, e, 1000 + static_cast<std::uint64_t>(t), cycles, seen, &st);
    EXPECT_EQ(diff, "") << "T=" << t << " mismatch " << e;
    std::printf("[rtl uart rx] T=%d mismatch %+.2f: %lld cycles, line: %lld chars, %lld glitches, "
                "%lld noisy, %lld framing errors, %lld breaks; out: %lld bytes, %lld frame_err, "
                "%lld break, %lld idle\n",
                t, e, cycles, st.chars, st.glitches, st.noisy, st.frame_errors, st.breaks,
                seen.bytes, seen.frame_errs, seen.breaks, seen.idles);
    // The bench reached every output.
    EXPECT_GT(seen.bytes, 100);
    EXPECT_GT(seen.frame_errs, 0);
    EXPECT_GT(seen.breaks, 0);
    EXPECT_GT(seen.idles, 0);
  }
}

TEST_P(RtlUartRxSetting, FedByTheModelTransmitterEqualsModel) {
  const int t = GetParam();
  RxLockstep<> dut(t, "uart_rx_from_tx_" + std::to_string(t));
  hu::UartTx tx(t);
  TxSource src(2000 + static_cast<std::uint64_t>(t));
  std::vector<std::uint8_t> sent, got;
  bool wire = true;
  for (long long c = 0; c < kCycles; ++c) {
    const hu::TxIn in = src.next(tx.out().ready);
    if (in.valid && tx.out().ready) sent.push_back(in.data);
    const hu::RxOut o = dut.clock(hu::RxIn{wire});
    wire = tx.clock(in).tx;
    ASSERT_EQ(dut.mismatch(), "") << "T=" << t;
    if (o.valid) got.push_back(o.data);
    ASSERT_FALSE(o.frame_err || o.brk) << "T=" << t << " edge " << c;
  }
  ASSERT_LE(sent.size() - got.size(), 1u);
  sent.resize(got.size());
  EXPECT_EQ(got, sent);
  EXPECT_GT(got.size(), static_cast<std::size_t>(kCycles / (hu::kCharBits * t) / 2));
}

template <class Fn>
void on_rtl(int t, const char* name, Fn&& plan_of) {
  RxLockstep<> dut(t, std::string("uart_rx_") + name + "_" + std::to_string(t));
  RxPlan plan = plan_of();
  const RxLog log = run_rx(dut, plan);
  EXPECT_EQ(dut.mismatch(), "") << name;
  EXPECT_EQ(plan_mismatch(log, plan), "");
}

TEST_P(RtlUartRxSetting, FunctionalScenariosOnTheRtl) {
  const int t = GetParam();
  const bool minimum = t == kMin;
  const int n = 1'000'000 / (hu::kCharBits * t) + 20;
  for (double e : {-kMismatch, 0.0, kMismatch}) {
    on_rtl(t, "stream", [&] { return stream_plan(t, e, 7, n); });
    on_rtl(t, "glitchy", [&] { return glitchy_stream_plan(t, e, 8, n / 2); });
    on_rtl(t, "frame_err", [&] { return frame_error_plan(t, e, 9, n / 2); });
    on_rtl(t, "break", [&] { return break_plan(t, e, 10, minimum ? 100 : 10); });
  }
  on_rtl(t, "glitch", [&] { return glitch_plan(t, 11); });
  on_rtl(t, "stuck_low", [&] { return stuck_low_plan(t, 12); });
  on_rtl(t, "idle", [&] { return idle_plan(t, 13, 30); });
  if (t / 8 >= 2) {
    on_rtl(t, "spike1", [&] { return spike_plan(t, 14, true); });
    on_rtl(t, "spike2", [&] { return spike_plan(t, 15, false); });
  }
  for (std::uint64_t seed = 0; seed < 12; ++seed) {
    RxLockstep<> dut(t, "uart_rx_reset_" + std::to_string(t));
    EXPECT_EQ(reset_mid_char(dut, t, kMismatch * ((seed % 3) - 1.0), seed), "");
    EXPECT_EQ(dut.mismatch(), "");
  }
}

INSTANTIATE_TEST_SUITE_P(UartSettings, RtlUartRxSetting, ::testing::Values(kSlow, kFast, kMin),
                         [](const ::testing::TestParamInfo<int>& i) {
                           return i.param == kSlow ? std::string("Slow434")
                                  : i.param == kFast ? std::string("Fast54")
                                                     : std::string("Min8");
                         });

TEST(RtlUartRx, BrokenModelIsDetected) {
  // The same bench against a model that votes at the start of each bit: the comparison must
  // report a difference, at the exact baud and at +3 %.
  for (double e : {0.0, kMismatch}) {
    Seen seen;
    const std::string diff = random_line<hu::UartRxT<BitStartSampling>>(kFast, e, 5, 200'000, seen);
    EXPECT_NE(diff, "") << "mismatch " << e;
    std::printf("[rtl uart rx] broken model, mismatch %+.2f: first difference: %s\n", e, diff.c_str());
  }
  // And the real model, same line, agrees.
  Seen seen;
  EXPECT_EQ(random_line(kFast, 0.0, 5, 200'000, seen), "");
}

TEST(RtlUartRx, WrongSettingOnThePortIsDetected) {
  // Broken input: the RTL's clks_per_bit_i one above the model's setting. The comparison must
  // report the difference within the first character.
  RxLockstep<> dut(kFast, "uart_rx_wrong_setting");
  dut.set_rtl_clocks_per_bit(kFast + 1);
  RxPlan plan = stream_plan(kFast, 0.0, 6, 20);
  run_rx(dut, plan);
  EXPECT_NE(dut.mismatch(), "");
  std::printf("[rtl uart rx] wrong setting: first difference: %s\n", dut.mismatch().c_str());
}

}  // namespace
