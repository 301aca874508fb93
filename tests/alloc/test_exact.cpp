// Exact solver: optimality (KKT), agreement with a second NLopt method, and PSO vs exact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlopt.hpp>
#include <vector>

#include "alloc/exact.hpp"
#include "alloc/mpc_allocators.hpp"
#include "alloc/pso.hpp"
#include "alloc/quality.hpp"
#include "alloc/torque_space.hpp"
#include "alloc_test_util.hpp"

namespace tva {
namespace {

double sum4(const Wheels& t) { return (t[0] + t[1]) + (t[2] + t[3]); }

// Second opinion with a different method: an augmented Lagrangian for the three sum equalities
// (NLopt AUGLAG_EQ) around MMA (method of moving asymptotes) with the bounds. Variables in kNm,
// objective divided by its value at the start (as in ExactSolver).
struct AuglagData {
  const MpcModel* m;
  double scale;
};
struct AuglagStep {
  int j;
  double tt;
};

double auglag_objective(unsigned n, const double* z, double* g, void* data) {
  const auto* d = static_cast<const AuglagData*>(data);
  Plan u{};
  for (unsigned k = 0; k < n; ++k) u[k / kWheels][k % kWheels] = z[k] * kTorqueScale;
  if (!g) return d->scale * d->m->cost(u);
  Plan gr;
  const double f = d->m->cost_grad(u, gr);
  for (unsigned k = 0; k < n; ++k) g[k] = d->scale * gr[k / kWheels][k % kWheels] * kTorqueScale;
  return d->scale * f;
}

double auglag_sum(unsigned n, const double* z, double* g, void* data) {
  const auto* s = static_cast<const AuglagStep*>(data);
  if (g)
    for (unsigned k = 0; k < n; ++k) g[k] = (static_cast<int>(k) / kWheels == s->j) ? 1.0 : 0.0;
  const double* w = z + s->j * kWheels;
  return w[0] + w[1] + w[2] + w[3] - s->tt;
}

double auglag_cost(const MpcModel& m, const Plan& start) {
  constexpr int n = kHorizon * kWheels;
  AuglagData d{&m, 1.0 / std::max(1.0, m.cost(start))};
  nlopt::opt opt(nlopt::AUGLAG_EQ, n);
  nlopt::opt local(nlopt::LD_MMA, n);
  local.set_ftol_rel(1e-15);
  local.set_xtol_rel(1e-13);
  local.set_maxeval(100000);  // 20000 stops short on an instance with J ~ 5e8 (slip 5)
  opt.set_local_optimizer(local);
  const double ub = m.params().te_max / kTorqueScale;
  opt.set_lower_bounds(std::vector<double>(n, -ub));
  opt.set_upper_bounds(std::vector<double>(n, ub));
  opt.set_min_objective(auglag_objective, &d);
  std::array<AuglagStep, kHorizon> s{};
  for (int j = 0; j < kHorizon; ++j) {
    s[j] = {j, m.tt() / kTorqueScale};
    opt.add_equality_constraint(auglag_sum, &s[j], 1e-12);
  }
  opt.set_ftol_rel(1e-15);
  opt.set_xtol_rel(1e-13);
  opt.set_maxeval(1000000);
  std::vector<double> z(n);
  for (int k = 0; k < n; ++k) z[k] = start[k / kWheels][k % kWheels] / kTorqueScale;
  double f = 0;
  try {
    opt.optimize(z, f);
  } catch (const nlopt::roundoff_limited&) {
  }
  Plan u;
  for (int k = 0; k < n; ++k) u[k / kWheels][k % kWheels] = z[k] * kTorqueScale;
  repair_plan(u, m.tt(), m.params().te_max);
  return m.cost(u);
}

TEST(Exact, FeasibleAndKkt) {
  // Optimality (KKT) for min J s.t. sum_i T_ij = Tt, |T_ij| <= Te, checked per step j: moving
  // dt from a wheel that can go down to one that can go up changes J by (g_up - g_down) dt,
  // which must be >= 0 at the optimum. So max g over the wheels that can go down ("lo") must not
  // exceed min g over the wheels that can go up ("hi").
  const VehicleParams p;
  const ExactSolver ex(p);
  auto reqs = test::stress_requests(300, 41, p);
  const auto real = test::realistic_like(300, 42, p);
  reqs.insert(reqs.end(), real.begin(), real.end());
  int checked = 0;
  for (const auto& r : reqs) {
    const MpcModel m(r, p);
    const ExactResult res = ex.solve(m);
    Plan g;
    m.cost_grad(res.plan, g);
    for (int j = 0; j < kHorizon; ++j) {
      EXPECT_NEAR(sum4(res.plan[j]), m.tt(), 1e-6);
      double gmax = 0.0;
      for (double x : g[j]) gmax = std::max(gmax, std::abs(x));
      const double tol = 1e-5 * gmax + 1e-9;
      const double bound_tol = 1e-6;  // [Nm] from the bound counts as at the bound
      double lo = -INFINITY, hi = INFINITY;
      for (int i = 0; i < kWheels; ++i) {
        const double t = res.plan[j][i];
        EXPECT_LE(std::abs(t), p.te_max);
        const bool at_hi = t >= p.te_max - bound_tol, at_lo = t <= -p.te_max + bound_tol;
        if (!at_hi) hi = std::min(hi, g[j][i]);  // can go up
        if (!at_lo) lo = std::max(lo, g[j][i]);  // can go down
      }
      EXPECT_LE(lo, hi + tol) << "step " << j << " kappa " << r.kappa[0] << " " << r.kappa[1] << " " << r.kappa[2] << " " << r.kappa[3] << " mu " << r.mu << " plan " << res.plan[j][0] << " " << res.plan[j][1] << " " << res.plan[j][2] << " " << res.plan[j][3];
      ++checked;
    }
  }
  EXPECT_EQ(checked, 600 * kHorizon);
}

// SLSQP is never above the second method, and the two agree: within 1e-6 (relative) on the
// realistic instances; within 1e-5 on the hostile ones, where J ~ 1e8 is dominated by slip
// penalties (|kappa| up to 5) and AUGLAG's inner MMA stops a few 1e-6 above SLSQP.
TEST(Exact, AgreesWithAugmentedLagrangian) {
  const VehicleParams p;
  const ExactSolver ex(p);
  const ScaAllocator sca(p);
  double worst[2] = {0.0, 0.0};
  for (int set = 0; set < 2; ++set) {
    const auto reqs = set == 0 ? test::realistic_like(100, 44, p) : test::stress_requests(100, 43, p);
    const double tol = set == 0 ? 1e-6 : 1e-5;
    for (const auto& r : reqs) {
      const MpcModel m(r, p);
      const double js = ex.solve(m).cost;
      const double ja = auglag_cost(m, hold(sca.solve(m.tt(), r.mz_ref)));
      const double scale = std::max(1.0, std::abs(js));
      worst[set] = std::max(worst[set], std::abs(ja - js) / scale);
      EXPECT_LE(js, ja + 1e-9 * scale);
      EXPECT_NEAR(ja, js, tol * scale) << (set == 0 ? "realistic" : "hostile");
    }
  }
  std::printf("SLSQP vs AUGLAG_EQ+MMA: worst relative difference %.2e (realistic), %.2e (hostile)\n",
              worst[0], worst[1]);
}

TEST(Exact, NeverWorseThanPso) {
  // Without the PSO plan among its starts, the exact solver still reaches a cost at or below the
  // PSO's on hostile and on realistic instances.
  const VehicleParams p;
  const ExactSolver ex(p);
  auto reqs = test::stress_requests(500, 45, p);
  const auto real = test::realistic_like(500, 46, p);
  reqs.insert(reqs.end(), real.begin(), real.end());
  MpcGoldenAllocator pso(p);
  for (const auto& r : reqs) {
    const MpcModel m(r, p);
    pso.allocate(r);
    const double jp = pso.last().cost;
    const double je = ex.solve(m).cost;
    EXPECT_LE(je, jp + 1e-9 * std::max(1.0, jp));
  }
}

TEST(Exact, StructuredInstances) {
  const VehicleParams p;
  const ExactSolver ex(p);
  MpcGoldenAllocator pso(p);
  AllocRequest r = test::nominal_request(p);
  // Straight driving, no yaw request, even split before: the optimum is left-right symmetric
  // (no yaw moment) and puts a little more on the front axle, whose slip costs less (P_front <
  // P_rear and the front's larger load gives it a larger stiffness, hence less slip per torque).
  r.mz_ref = 0.0;
  r.tt = 800.0;
  r.t_prev = {200, 200, 200, 200};
  {
    const MpcModel m(r, p);
    const ExactResult e = ex.solve(m);
    for (const auto& w : e.plan) {
      EXPECT_NEAR(w[FL], w[FR], 1e-4);
      EXPECT_NEAR(w[RL], w[RR], 1e-4);
      EXPECT_GT(w[FL], w[RL]);
      EXPECT_NEAR(sum4(w), 800.0, 1e-6);
    }
    EXPECT_NEAR(m.yaw_moment(m.predict(e.plan)[1]), 0.0, 1e-3);
    pso.allocate(r);
    EXPECT_LE(e.cost, pso.last().cost + 1e-9);
  }
  // Mirror symmetry: Mz_ref -> -Mz_ref swaps left and right.
  r.mz_ref = 1500.0;
  r.t_prev = {150, 250, 150, 250};
  const MpcModel m1(r, p);
  AllocRequest q = r;
  q.mz_ref = -1500.0;
  q.t_prev = {250, 150, 250, 150};
  const MpcModel m2(q, p);
  const ExactResult e1 = ex.solve(m1), e2 = ex.solve(m2);
  EXPECT_NEAR(e1.cost, e2.cost, 1e-9 * e1.cost);
  for (int j = 0; j < kHorizon; ++j) {
    EXPECT_NEAR(e1.plan[j][FL], e2.plan[j][FR], 1e-3);
    EXPECT_NEAR(e1.plan[j][RL], e2.plan[j][RR], 1e-3);
  }
  // Positive yaw request: right wheels get more.
  EXPECT_GT(e1.plan[0][FR], e1.plan[0][FL]);
  EXPECT_GT(e1.plan[0][RR], e1.plan[0][RL]);
  // Saturated total: the only feasible plan.
  r.tt = 2600.0;
  const ExactResult es = ex.solve(MpcModel(r, p));
  for (const auto& w : es.plan)
    for (double t : w) EXPECT_NEAR(t, p.te_max, 1e-9);
}

TEST(Exact, ResultDoesNotDependOnHistory) {
  const VehicleParams p;
  const ExactSolver ex(p);
  const auto reqs = test::stress_requests(5, 47, p);
  const MpcModel m(reqs[0], p);
  const ExactResult a = ex.solve(m);
  for (std::size_t k = 1; k < reqs.size(); ++k) ex.solve(MpcModel(reqs[k], p));
  const ExactResult b = ex.solve(m);
  EXPECT_EQ(a.plan, b.plan);
}

// The quality target on realistic instances (golden/alloc/quality.hpp): median gap <= 1 %,
// p99 <= 5 % at the PsoConfig of mpc_config.hpp.
TEST(Quality, PsoGapOnRealisticInstances) {
  const VehicleParams p;
  const auto reqs = test::realistic_like(1000, 48, p);
  const QualityReport q = evaluate_quality(reqs, p, MpcConfig{}, PsoConfig{});
  std::printf("PSO gap over %zu realistic instances: median %.4f %%, p99 %.4f %%, max %.4f %%; "
              "controllable median %.4f %%, p99 %.4f %%\n",
              q.instances, q.gap_median_pct, q.gap_p99_pct, q.gap_max_pct, q.gap_ctrl_median_pct,
              q.gap_ctrl_p99_pct);
  EXPECT_LE(q.gap_median_pct, 1.0);
  EXPECT_LE(q.gap_p99_pct, 5.0);
  for (const auto& in : q.per_instance) EXPECT_GE(in.gap_pct, -1e-7);
}

}  // namespace
}  // namespace tva
