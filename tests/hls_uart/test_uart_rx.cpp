// test_uart_rx.cpp - the receiver model (hls/uart/uart_rx.hpp) against its written timing and
// behaviour: exact latency, every byte at +-3 % baud mismatch at both link settings, glitches,
// framing errors, breaks, idle, a line stuck low at reset, reset in the middle of a character;
// and a receiver sampling at the start of each bit told apart from the design.
#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>

#include "link/protocol.hpp"
#include "uart/uart_rx.hpp"
#include "uart_scenarios.hpp"

namespace {

namespace hu = tva::hls::uart;
namespace l = tva::hls::link;
using namespace tva::test::uart;

constexpr int kSlow = l::kClocksPerBitSlow;
constexpr int kFast = l::kClocksPerBitFast;
constexpr int kMin = l::kMinClocksPerBit;
constexpr double kMismatch = 0.03;

// Votes at the first cycles of each bit instead of the middle (a deliberately broken receiver).
struct BitStartSampling {
  static hu::BitCount first(const hu::ClocksPerBit&) { return 1; }
  static hu::BitCount middle(const hu::ClocksPerBit&) { return 2; }
  static hu::BitCount last(const hu::ClocksPerBit&) { return 3; }
};

template <class Rx = hu::UartRx>
std::string run_plan(int t, RxPlan plan) {
  Rx rx(t);
  const RxLog log = run_rx(rx, plan);
  return plan_mismatch(log, plan);
}

// Characters whose bytes cover about 10^6 cycles at the setting.
int chars_for(int t) { return 1'000'000 / (hu::kCharBits * t) + 20; }

TEST(UartRxModel, LatencyIsExactAtEverySetting) {
  // Matched baud: valid_o after edge L + 2 + 9 T + floor(T/2), every character.
  for (int t : {kMin, 9, 13, kFast, kSlow}) {
    RxPlan p = stream_plan(t, 0.0, 11 + static_cast<std::uint64_t>(t), 200);
    EXPECT_EQ(run_plan(t, std::move(p)), "");
  }
  EXPECT_EQ(valid_edge(0, kSlow), 4125);
  EXPECT_EQ(valid_edge(0, kFast), 515);
  EXPECT_EQ(valid_edge(0, kMin), 78);
}

TEST(UartRxModel, EveryByteArrivesAtPlusMinus3PercentMismatch) {
  for (int t : {kSlow, kFast, kMin}) {
    for (double e : {-kMismatch, 0.0, kMismatch}) {
      for (std::uint64_t seed : {1u, 2u, 3u}) {
        RxPlan p = stream_plan(t, e, seed * 97 + static_cast<std::uint64_t>(t), chars_for(t));
        EXPECT_EQ(run_plan(t, std::move(p)), "") << "seed " << seed;
      }
    }
  }
}

TEST(UartRxModel, MinimumSettingAtPlusMinus3PercentMismatch) {
  // 8 clocks per bit (one clock = 12.5 % of a bit): streams, glitches between characters,
  // framing errors and breaks, all with exact edges.
  for (double e : {-kMismatch, 0.0, kMismatch}) {
    for (std::uint64_t seed : {5u, 6u}) {
      EXPECT_EQ(run_plan(kMin, stream_plan(kMin, e, seed, 5000)), "");
      EXPECT_EQ(run_plan(kMin, frame_error_plan(kMin, e, seed, 2000)), "");
      EXPECT_EQ(run_plan(kMin, break_plan(kMin, e, seed, 200)), "");
      EXPECT_EQ(run_plan(kMin, glitchy_stream_plan(kMin, e, seed, 2000)), "");
    }
  }
}

TEST(UartRxModel, GlitchShorterThanHalfABitNeverMakesAByte) {
  for (int t : {kMin, 9, kFast, kSlow}) {
    EXPECT_EQ(run_plan(t, glitch_plan(t, 3)), "");
  }
  for (int t : {kSlow, kFast}) {
    for (double e : {-kMismatch, 0.0, kMismatch}) {
      EXPECT_EQ(run_plan(t, glitchy_stream_plan(t, e, 4, t == kSlow ? 150 : 800)), "");
    }
  }
}

TEST(UartRxModel, MajorityVoteOutvotesOneNoisySample) {
  for (int t : {kFast, kSlow}) {
    EXPECT_EQ(run_plan(t, spike_plan(t, 61, true)), "");
    EXPECT_EQ(run_plan(t, spike_plan(t, 62, false)), "");  // two of three samples: the bit flips
  }
}

TEST(UartRxModel, LowStopBitIsAFramingError) {
  for (int t : {kSlow, kFast}) {
    for (double e : {-kMismatch, 0.0, kMismatch}) {
      EXPECT_EQ(run_plan(t, frame_error_plan(t, e, 21, t == kSlow ? 150 : 800)), "");
    }
  }
}

TEST(UartRxModel, HeldLowLineIsABreakWithoutBytes) {
  for (int t : {kSlow, kFast}) {
    for (double e : {-kMismatch, 0.0, kMismatch}) {
      EXPECT_EQ(run_plan(t, break_plan(t, e, 31, t == kSlow ? 12 : 60)), "");
    }
  }
}

TEST(UartRxModel, LineStuckLowAtResetGivesNoByteNoError) {
  for (int t : {kMin, kFast, kSlow}) EXPECT_EQ(run_plan(t, stuck_low_plan(t, 41)), "");
}

TEST(UartRxModel, IdleRisesOneCharacterTimeAfterTheLastRisingEdge) {
  for (int t : {kMin, kFast, kSlow}) EXPECT_EQ(run_plan(t, idle_plan(t, 51, 40)), "");
}

TEST(UartRxModel, ResetMidCharacterRecovers) {
  for (int t : {kMin, kFast, kSlow}) {
    for (std::uint64_t seed = 0; seed < 40; ++seed) {
      hu::UartRx rx(t);
      EXPECT_EQ(reset_mid_char(rx, t, kMismatch * ((seed % 3) - 1.0), seed), "");
    }
  }
}

TEST(UartRxModel, BrokenSamplingIsDetected) {
  // A receiver voting at the start of each bit: the exact-latency check fails at matched baud,
  // and at +3 % (slow sender) the bytes themselves come out wrong.
  EXPECT_NE(run_plan<hu::UartRxT<BitStartSampling>>(kFast, stream_plan(kFast, 0.0, 1, 50)), "");
  RxPlan p = stream_plan(kFast, kMismatch, 2, 200);
  p.check_valid_edges = false;
  const std::string why = run_plan<hu::UartRxT<BitStartSampling>>(kFast, std::move(p));
  EXPECT_NE(why, "");
  EXPECT_NE(why.find("byte"), std::string::npos) << why;
}

TEST(UartRxModel, RejectsSettingsOutsideThePort) {
  EXPECT_THROW(hu::UartRx(kMin - 1), std::invalid_argument);
  EXPECT_THROW(hu::UartRx(1 << l::kClocksPerBitWidth), std::invalid_argument);
  EXPECT_NO_THROW(hu::UartRx((1 << l::kClocksPerBitWidth) - 1));
  hu::UartRx rx(kFast);
  EXPECT_THROW(rx.set_clocks_per_bit(0), std::invalid_argument);
  EXPECT_EQ(rx.clocks_per_bit(), kFast);
}

}  // namespace
