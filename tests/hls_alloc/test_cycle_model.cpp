// Cycle model of one solve (hls/alloc/cycle_model.hpp).
#include <gtest/gtest.h>

#include <cstdio>

#include "alloc/cycle_model.hpp"

namespace {

using namespace tva::hls;

TEST(CycleModel, SolveFitsTheBudget) {
  constexpr int c = solve_cycles();
  std::printf("[cycles] set-up %d + (I+N+1) T P + L = %d x %d x %d + %d + final %d = %d cycles (budget %d)\n",
              setup_cycles(), FxConfig::iterations + 1, FxConfig::eval_interval, FxConfig::particles,
              FxConfig::eval_latency, kFinalCycles, c, kCycleBudget);
  EXPECT_LE(c, kCycleBudget);
  // The set-up table in the header (rtl/setup/tva_setup.sv): the request register, 8 prologue
  // steps, then 45 + 4 H = 57 engine steps per wheel (38 for the model with Kx, 7 more for the
  // secant stiffness), wheel 3's MzX_3 the last output. The solve's count itself follows from
  // the configuration (above); the RTL's count is measured equal to it on every solve
  // (tests/rtl/top, tests/rtl/board).
  EXPECT_EQ(static_cast<int>(kSetupPrologueSteps.size()), 8);
  EXPECT_EQ(setup_wheel_steps(), 45 + 4 * tva::kHorizon);
  EXPECT_EQ(setup_cycles(),
            1 + static_cast<int>(kSetupPrologueSteps.size()) + tva::kWheels * setup_wheel_steps());
  EXPECT_EQ(FxConfig::eval_interval, 2 * tva::kHorizon);  // half a horizon step per clock
  EXPECT_EQ(FxConfig::eval_latency, static_cast<int>(kEvalStages.size()));
}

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
