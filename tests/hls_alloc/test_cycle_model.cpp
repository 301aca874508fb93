// Cycle model of one solve (hls/alloc/cycle_model.hpp). Its counts are definitions, checked where
// they can fail: the budget by a static_assert in the header, the solve's count against the RTL's
// on every solve (tests/rtl/top, tests/rtl/board). Here: the pipeline's gbest delay, derived slot
// by slot independently of config.hpp's formula.
#include <gtest/gtest.h>

#include "alloc/cycle_model.hpp"

namespace {

using namespace tva::hls;

// The gbest delay the golden model is given (PsoConfig::gbest_delay) is the one the pipeline
// makes: the first evaluation whose move can see result e is the first whose gbest latch (edge
// ending slot T e' - 1) comes after e's write (slot T e + T + L - 2), counted here slot by slot.
TEST(CycleModel, GbestDelayIsThePipelines) {
  constexpr int t = FxConfig::eval_interval, l = FxConfig::eval_latency;
  int first_seen = 0;
  while (!(t * 0 + t + l - 2 <= t * first_seen - 2)) ++first_seen;
  EXPECT_EQ(first_seen, FxConfig::gbest_delay);
  EXPECT_EQ(first_seen, tva::PsoConfig{}.gbest_delay);
  EXPECT_GE(FxConfig::particles, first_seen);
}

}  // namespace
