// Cycle model of one solve (hls/alloc/cycle_model.hpp).
#include <gtest/gtest.h>

#include <cstdio>

#include "alloc/cycle_model.hpp"

namespace {

using namespace tva::hls;

TEST(CycleModel, SolveFitsTheBudget) {
  constexpr int c = solve_cycles();
  std::printf("[cycles] set-up %d + (I+N+1)(T P+L) = %d x (%d x %d + %d) + final %d = %d cycles (budget %d)\n",
              setup_cycles(), FxConfig::iterations + 1, FxConfig::eval_interval, FxConfig::particles,
              FxConfig::eval_latency, kFinalCycles, c, kCycleBudget);
  EXPECT_EQ(c, setup_cycles() +
                   (FxConfig::iterations + 1) *
                       (FxConfig::eval_interval * FxConfig::particles + FxConfig::eval_latency) +
                   kFinalCycles);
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

TEST(CycleModel, ScalesWithSwarmSize) {
  using Big = FxConfigT<20, 18>;
  EXPECT_EQ(iteration_cycles<Big>(), Big::eval_interval * Big::particles + Big::eval_latency);
  EXPECT_EQ(static_cast<int>(kEvalStages.size()), FxConfig::eval_latency);
}

}  // namespace
