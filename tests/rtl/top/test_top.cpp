// The RTL allocator top (rtl/top/tva_pso_mpc) against the C simulation (hls::PsoMpc), bit for bit
// and cycle by cycle: four torques and the status of every solve, the global best after every
// iteration in order, and the cycle count of the C++ cycle model, over closed-loop, realistic
// random and edge-case requests solved in sequences with warm starts carried; and the RTL top in
// the plant loop, equal to the C simulation at every step.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "alloc/csim_allocator.hpp"
#include "alloc/cycle_model.hpp"
#include "alloc/quality.hpp"
#include "closed_loop.hpp"
#include "report.hpp"
#include "alloc_test_util.hpp"
#include "rtl/rtl_allocator.hpp"
#include "scenario.hpp"

namespace {

using namespace tva;
using C = hls::FxConfig;


std::string describe(const AllocRequest& r) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "kappa {%.6g %.6g %.6g %.6g} fz {%.6g %.6g %.6g %.6g} mu %.6g v %.6g mz_ref %.6g "
                "tt %.6g t_prev {%.6g %.6g %.6g %.6g}",
                r.kappa[0], r.kappa[1], r.kappa[2], r.kappa[3], r.fz[0], r.fz[1], r.fz[2], r.fz[3],
                r.mu, r.v, r.mz_ref, r.tt, r.t_prev[0], r.t_prev[1], r.t_prev[2], r.t_prev[3]);
  return buf;
}

// Solves one sequence on both models; returns false (with the first difference reported) on a
// mismatch. `reset_at` (if < size) resets both models before that request.
struct Counts {
  std::size_t solves = 0, iterations = 0;
};
void run_sequence(const std::string& what, const std::vector<AllocRequest>& reqs, Counts& n,
                  std::size_t reset_at = static_cast<std::size_t>(-1)) {
  hls::PsoMpc csim;
  rtl::RtlAllocator rtl;
  for (std::size_t k = 0; k < reqs.size(); ++k) {
    if (k == reset_at) {
      csim.reset();
      rtl.reset();
    }
    validate(reqs[k], hls::kVp);
    const hls::FxRequest q = hls::quantise_request<C>(reqs[k]);
    const hls::FxResponse want = csim.run(q);
    const hls::FxResponse got = rtl.solve(q);
    ASSERT_EQ(rtl.last_cycles(), static_cast<std::uint64_t>(hls::solve_cycles()))
        << what << " request " << k << ": cycles per solve";
    ASSERT_EQ(rtl.last_trace().size(), static_cast<std::size_t>(C::iterations + 1))
        << what << " request " << k << ": trace entries";
    for (int it = 0; it <= C::iterations; ++it) {
      const rtl::IterTrace& t = rtl.last_trace()[static_cast<std::size_t>(it)];
      ASSERT_EQ(t.gbest, csim.trace_gbest(it))
          << what << " request " << k << " iteration " << it << " (cycle " << t.cycle
          << "): gbest particle; " << describe(reqs[k]);
      ASSERT_EQ(t.cost_raw, hls::to_raw(csim.trace_gbest_cost(it)))
          << what << " request " << k << " iteration " << it << " (cycle " << t.cycle
          << "): gbest cost; " << describe(reqs[k]);
    }
    for (int i = 0; i < kWheels; ++i) {
      ASSERT_EQ(hls::to_raw(got.tc[i]), hls::to_raw(want.tc[i]))
          << what << " request " << k << " wheel " << i << " (response at cycle "
          << rtl.total_cycles() << "): rtl " << got.tc[i].to_double()
          << " Nm, csim " << want.tc[i].to_double() << " Nm; " << describe(reqs[k]);
    }
    ASSERT_EQ(static_cast<unsigned>(got.status.to_uint()), static_cast<unsigned>(want.status.to_uint()))
        << what << " request " << k << ": status";
    ++n.solves;
    n.iterations += static_cast<std::size_t>(C::iterations + 1);
  }
}

// The requests of a closed-loop run of `scenario` with mpc_csim, in order.
std::vector<AllocRequest> closed_loop_requests(const char* scenario) {
  return run_one(scenario_by_name(scenario), "mpc_csim", PsoConfig{}, ControlParams{}, true).requests;
}

// 4,000 solves; the suite's budget on two cores sets the count (about 35 s at 4e5 cycles/s).
TEST(RtlTop, EqualsCsimOnFourThousandRequests) {
  const VehicleParams p{};
  Counts n;
  for (const char* sc : {"dlc_mu0.8_80kmh", "dlc_mu0.3_60kmh"}) {
    run_sequence(sc, closed_loop_requests(sc), n);
    if (HasFatalFailure()) return;
  }
  run_sequence("realistic", realistic_requests(600, 4242, p), n, 300);
  if (HasFatalFailure()) return;
  run_sequence("edge", test::edge_requests(400, 77), n, 200);
  if (HasFatalFailure()) return;
  std::printf("[rtl_top] %zu solves equal bit for bit, %zu iterations' global bests equal, %d cycles each\n",
              n.solves, n.iterations, hls::solve_cycles());
  EXPECT_GE(n.solves, 4000u);
}

// Every scenario with the RTL top in the plant loop (called directly): its torques equal the C
// simulation's at every step, and every solve takes the cycle model's count.
TEST(RtlTop, ClosedLoopEqualsCsimAtEveryStep) {
  std::vector<Scenario> scs = standard_scenarios();
  scs.push_back(full_pedal_scenario(0.1));  // every wheel spinning: saturated slips
  for (const Scenario& sc : scs) {
    rtl::RtlAllocator core;
    const RunResult r = run_with(sc, core);
    const RunResult c = run_one(sc, "mpc_csim");
    const TorqueComparison cmp = compare_torques(r.trace, c.trace);
    EXPECT_FALSE(cmp.length_differs) << sc.name;
    EXPECT_EQ(cmp.steps_mismatched, 0u) << sc.name << ": first mismatch at step " << cmp.first_mismatch;
    EXPECT_GE(cmp.steps_compared, 1500u) << sc.name;
    EXPECT_EQ(core.min_cycles(), static_cast<std::uint64_t>(hls::solve_cycles())) << sc.name;
    EXPECT_EQ(core.max_cycles(), static_cast<std::uint64_t>(hls::solve_cycles())) << sc.name;
    EXPECT_EQ(r.metrics.j1e, c.metrics.j1e) << sc.name;
    std::printf("[rtl_top] %s: %zu steps equal, %llu solves x %d cycles, %.3g cycles/s in the loop\n",
                sc.name.c_str(), cmp.steps_compared, static_cast<unsigned long long>(core.solves()),
                hls::solve_cycles(), static_cast<double>(core.total_cycles()) / r.wall_s);
  }
}

}  // namespace
