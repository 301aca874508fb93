// Closed loop on the paper's two scenarios: none, sca, mpc_golden and mpc_exact run through, and
// the project's acceptance test on mu = 0.3 (none loses yaw stability; sca and mpc_golden
// complete; mpc_golden beats sca on J1e, J2e and J3e). Also: request recording, a spinning wheel
// as a state of the run, full pedal on mu = 0.1, and the traction scenario's pedal demand.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "report.hpp"

namespace tva {
namespace {

// Runs are cached per (scenario, allocator): several tests read the same run.
const RunResult& run_cached(const std::string& scenario, const std::string& allocator) {
  static std::map<std::string, RunResult> cache;
  const std::string key = scenario + "/" + allocator;
  auto it = cache.find(key);
  if (it == cache.end()) {
    it = cache.emplace(key, run_one(scenario_by_name(scenario), allocator)).first;
  }
  return it->second;
}

void print(const RunResult& r) {
  const Metrics& m = r.metrics;
  std::printf("%-16s %-10s J1e %.5g J2e %.5g J3e %.5g max|beta| %.2f deg max|kappa| %.3f "
              "cones %d  %s, %s\n",
              r.scenario.name.c_str(), r.allocator.c_str(), m.j1e, m.j2e, m.j3e,
              m.max_abs_beta_deg, m.max_abs_kappa, m.cone_hits, m.verdict.c_str(),
              m.yaw_stable ? "yaw stable" : "yaw unstable");
}

class EveryAllocator : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(EveryAllocator, RunsTheWholeScenario) {
  const auto& [scenario, allocator] = GetParam();
  const Scenario sc = scenario_by_name(scenario);
  const RunResult* r = nullptr;
  ASSERT_NO_THROW(r = &run_cached(scenario, allocator));
  print(*r);
  EXPECT_FALSE(r->stopped);
  EXPECT_TRUE(r->aborted.empty()) << r->aborted;
  EXPECT_EQ(static_cast<int>(r->trace.size()), sc.steps());
  for (const TraceRow& row : r->trace) {
    for (int i = 0; i < kWheels; ++i) {
      ASSERT_LE(std::abs(row.tc[i]), VehicleParams{}.te_max + 1e-9) << "t = " << row.t;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Scenarios, EveryAllocator,
    ::testing::Combine(::testing::Values("dlc_mu0.8_80kmh", "dlc_mu0.3_60kmh"),
                       ::testing::Values("none", "sca", "mpc_golden", "mpc_exact")),
    [](const auto& info) {
      std::string n = std::get<0>(info.param) + "_" + std::get<1>(info.param);
      for (char& c : n) {
        if (c == '.') c = '_';
      }
      return n;
    });

TEST(HighFriction, EveryAllocatorCompletes) {
  for (const char* a : {"none", "sca", "mpc_golden"}) {
    const RunResult& r = run_cached("dlc_mu0.8_80kmh", a);
    EXPECT_TRUE(r.metrics.completed) << a << ": " << r.metrics.verdict;
  }
}

TEST(LowFriction, WithoutControlTheVehicleLosesYawStability) {
  const RunResult& r = run_cached("dlc_mu0.3_60kmh", "none");
  print(r);
  EXPECT_FALSE(r.metrics.yaw_stable) << "max|beta| " << r.metrics.max_abs_beta_deg
                                     << " deg, bound " << r.metrics.beta_bound_deg << " deg";
}

TEST(LowFriction, ScaAndMpcComplete) {
  for (const char* a : {"sca", "mpc_golden"}) {
    const RunResult& r = run_cached("dlc_mu0.3_60kmh", a);
    EXPECT_TRUE(r.metrics.completed) << a << ": " << r.metrics.verdict;
  }
}

// The project's acceptance test.
TEST(LowFriction, MpcGoldenBeatsScaOnAllThreeIndices) {
  const Metrics& sca = run_cached("dlc_mu0.3_60kmh", "sca").metrics;
  const Metrics& mpc = run_cached("dlc_mu0.3_60kmh", "mpc_golden").metrics;
  std::printf("improvement mpc_golden over sca: J1e %.1f %%, J2e %.1f %%, J3e %.1f %% "
              "(paper 47 / 41 / 86 %%)\n",
              improvement_pct(sca.j1e, mpc.j1e), improvement_pct(sca.j2e, mpc.j2e),
              improvement_pct(sca.j3e, mpc.j3e));
  EXPECT_LT(mpc.j1e, sca.j1e);
  EXPECT_LT(mpc.j2e, sca.j2e);
  EXPECT_LT(mpc.j3e, sca.j3e);
}

TEST(ClosedLoop, RecordsRequestsThatValidate) {
  const Scenario sc = scenario_by_name("dlc_mu0.3_60kmh");
  const RunResult r = run_one(sc, "sca", PsoConfig{}, ControlParams{}, true);
  ASSERT_EQ(r.requests.size(), r.trace.size());
  const VehicleParams vp{};
  for (std::size_t k = 0; k < r.requests.size(); ++k) {
    ASSERT_NO_THROW(validate(r.requests[k], vp)) << k;
    // t_prev is the previous period's command.
    const Wheels& prev = k == 0 ? r.tc_initial : r.trace[k - 1].tc;
    ASSERT_EQ(r.requests[k].t_prev, prev) << k;
    ASSERT_DOUBLE_EQ(r.requests[k].mz_ref, r.trace[k].mz_ref);
  }
}

TEST(ClosedLoop, AWheelSpinningUpIsAStateNotAnEnd) {
  // A driver with a 0.5 s preview on mu = 0.3 with sca: a rear wheel spins up far beyond the
  // slip the protocol carries (kRequestKappaSat). The run goes on to its duration, every
  // request stays valid, and the metrics count the spin.
  ControlParams cp{};
  cp.driver.preview_time = 0.5;
  const Scenario sc = scenario_by_name("dlc_mu0.3_60kmh");
  RunResult r;
  ASSERT_NO_THROW(r = run_one(sc, "sca", PsoConfig{}, cp, true));
  EXPECT_TRUE(r.aborted.empty()) << r.aborted;
  EXPECT_FALSE(r.metrics.aborted);
  EXPECT_EQ(static_cast<int>(r.trace.size()), sc.steps());
  EXPECT_EQ(r.requests.size(), r.trace.size());
  EXPECT_GT(r.metrics.max_abs_kappa, 1.0);
  EXPECT_GT(r.metrics.spin_time_max_s, 0.5);
  EXPECT_GT(r.metrics.slip_penalty_active_steps, 0);
}

// Full pedal on mu = 0.1 for 15 s: every wheel spins up far beyond the slip the protocol
// carries, and every allocator still answers every period within the box and with the sum; the
// run ends at its duration and the metrics count the spin. (The RTL allocators: tests/rtl/top
// and tests/rtl/board, against mpc_csim step by step.)
TEST(ClosedLoop, FullPedalOnIceRunsToTheEndWithEveryAllocator) {
  const Scenario sc = full_pedal_scenario(0.1);
  const VehicleParams vp{};
  for (const char* a : {"none", "sca", "mpc_golden", "mpc_exact", "mpc_csim"}) {
    RunResult r;
    ASSERT_NO_THROW(r = run_one(sc, a, PsoConfig{}, ControlParams{}, true)) << a;
    EXPECT_TRUE(r.aborted.empty()) << a << ": " << r.aborted;
    EXPECT_FALSE(r.metrics.aborted) << a;
    ASSERT_EQ(static_cast<int>(r.trace.size()), sc.steps()) << a;
    EXPECT_GT(r.metrics.max_abs_kappa, kRequestKappaSat) << a;
    EXPECT_GT(r.metrics.spin_time_max_s, 5.0) << a;
    EXPECT_GT(r.metrics.slip_penalty_active_steps, 500) << a;
    for (std::size_t k = 0; k < r.trace.size(); ++k) {
      ASSERT_NO_THROW(validate(r.requests[k], vp)) << a << " step " << k;
      double sum = 0.0;
      for (double t : r.trace[k].tc) {
        ASSERT_LE(std::abs(t), vp.te_max) << a << " step " << k;
        sum += t;
      }
      ASSERT_NEAR(sum, clamp_total(r.trace[k].tt, vp).tt, 0.01) << a << " step " << k;
    }
  }
}

// The traction scenario is critical in the paper's sense: without control a wheel spins past
// kappa = 0.3; one grid step less pedal and the equal split still carries it (the scenario's
// demand is the smallest such, tb/scenario.cpp). Every wheel state is a plant state: no abort.
TEST(CriticalCondition, TheTractionDemandIsTheSmallestThatSpinsTheUncontrolledCar) {
  const Scenario sc = scenario_by_name(kTractionScenario);
  EXPECT_DOUBLE_EQ(sc.pedal.position, grip_pedal(sc.mu, kCriticalTractionShare));
  const RunResult& at = run_cached(kTractionScenario, "none");
  EXPECT_TRUE(at.aborted.empty()) << at.aborted;
  EXPECT_GT(at.metrics.max_abs_kappa, 0.3);
  // The demand is more than the road carries beside the lane change's lateral forces: no
  // allocation that meets the sum of eq. (24) keeps every wheel gripping there.
  EXPECT_GT(run_cached(kTractionScenario, "mpc_exact").metrics.demand_beyond_road_steps, 50);
  Scenario below = sc;
  below.pedal.position = grip_pedal(sc.mu, kCriticalTractionShare - kCriticalShareGrid);
  const RunResult r = run_one(below, "none");
  EXPECT_TRUE(r.aborted.empty()) << r.aborted;
  EXPECT_LE(r.metrics.max_abs_kappa, 0.3);
  std::printf("none: max|kappa| %.3f at %.2f mu M g Re, %.3f at %.2f\n", at.metrics.max_abs_kappa,
              kCriticalTractionShare, r.metrics.max_abs_kappa, kCriticalTractionShare - kCriticalShareGrid);
}

TEST(ClosedLoop, NoneRunsWithoutSteeringCompensation) {
  const RunResult& r = run_cached("dlc_mu0.8_80kmh", "none");
  for (const TraceRow& row : r.trace) ASSERT_DOUBLE_EQ(row.delta_f, 0.0);
  const RunResult& s = run_cached("dlc_mu0.8_80kmh", "sca");
  double max_df = 0.0;
  for (const TraceRow& row : s.trace) max_df = std::max(max_df, std::abs(row.delta_f));
  EXPECT_GT(max_df, 0.0);
}

}  // namespace
}  // namespace tva
