// The condensed cost (golden/alloc/condensed_cost.hpp) against the MPC cost it condenses
// (MpcModel::cost): the quadratic form and its Cholesky factor, the response form of the slip
// states, on realistic, friction-limit (slip penalty acting) and hostile requests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "alloc/condensed_cost.hpp"
#include "alloc/mpc_model.hpp"
#include "alloc/quality.hpp"
#include "alloc/torque_space.hpp"
#include "alloc_test_util.hpp"

namespace tva {
namespace {

using test::Uniform;

// Random coordinates: a plan of the plane sum = tt_c, the box not imposed (the condensed form
// holds everywhere), or a repaired plan (the points the PSO evaluates).
Coords random_coords(Uniform& u, const MpcModel& m, bool repaired) {
  Coords z{};
  for (double& c : z) c = u(-900.0, 900.0);
  if (!repaired) return z;
  Plan p = CondensedCost(m).plan_of(z);
  for (Wheels& t : p) repair_torques(t, m.tt(), m.params().te_max);
  return CondensedCost::coords_of(p);
}

void expect_condensed_equals_model(const std::vector<AllocRequest>& reqs, std::uint64_t seed,
                                   int* slip_active) {
  const VehicleParams p{};
  Uniform u(seed);
  for (const AllocRequest& r : reqs) {
    const MpcModel m(r, p);
    const CondensedCost cc(m);
    for (int k = 0; k < 8; ++k) {
      const Coords z = random_coords(u, m, k % 2 == 1);
      const Plan plan = cc.plan_of(z);
      const CostTerms t = m.cost_terms(plan);
      const double j = m.cost(plan);
      const double tol = 1e-9 * std::max(1.0, std::abs(j));
      ASSERT_NEAR(cc.cost(z), j, tol);
      ASSERT_NEAR(cc.cost_factored(z), j, tol);
      ASSERT_NEAR(cc.quadratic(z), t.tracking + t.energy + t.rate + t.terminal, tol);
      ASSERT_NEAR(cc.slip(z), t.slip, 1e-9 * std::max(1.0, t.slip));
      const SlipTrajectory xs = cc.slips(z), xm = m.predict(plan);
      for (int s = 0; s <= kHorizon; ++s)
        for (int i = 0; i < kWheels; ++i) ASSERT_NEAR(xs[s][i], xm[s][i], 1e-12);
      if (t.slip > 0.0) ++*slip_active;
    }
  }
}

TEST(CondensedCost, EqualsTheModelCostOnRealisticRequests) {
  const VehicleParams p{};
  int active = 0;
  expect_condensed_equals_model(realistic_requests(400, 11, p), 1, &active);
}

TEST(CondensedCost, EqualsTheModelCostWhereTheSlipPenaltyActs) {
  const VehicleParams p{};
  int active = 0;
  expect_condensed_equals_model(test::friction_limit_requests(400, 12, p), 2, &active);
  EXPECT_GT(active, 400 * 8 / 4) << "the dead zone must act on a good share of these points";
}

TEST(CondensedCost, EqualsTheModelCostOnHostileRequests) {
  const VehicleParams p{};
  int active = 0;
  expect_condensed_equals_model(test::stress_requests(400, 13, p), 3, &active);
}

TEST(CondensedCost, FormIsSymmetricPositiveDefiniteAndItsFactorIsTriangular) {
  const VehicleParams p{};
  for (const AllocRequest& r : test::stress_requests(200, 14, p)) {
    const MpcModel m(r, p);
    const CondensedCost cc(m);
    const auto& h = cc.H();
    EXPECT_LE((h - h.transpose()).cwiseAbs().maxCoeff(), 1e-12 * h.cwiseAbs().maxCoeff());
    // H >= r0 I: the energy term alone (M has orthonormal columns).
    const Eigen::SelfAdjointEigenSolver<CondensedCost::Mat> es(h);
    EXPECT_GE(es.eigenvalues().minCoeff(), m.config().w.r0 * (1.0 - 1e-9));
    const auto& rr = cc.R();
    for (int a = 0; a < kCondensedDims; ++a)
      for (int b = 0; b < a; ++b) EXPECT_EQ(rr(a, b), 0.0);
    EXPECT_LE((rr.transpose() * rr - h).cwiseAbs().maxCoeff(), 1e-9 * h.cwiseAbs().maxCoeff());
  }
}

TEST(CondensedCost, CoordinatesAndPlansRoundTrip) {
  const VehicleParams p{};
  const MpcModel m(test::nominal_request(p), p);
  const CondensedCost cc(m);
  Uniform u(15);
  for (int k = 0; k < 100; ++k) {
    const Coords z = random_coords(u, m, false);
    const Plan plan = cc.plan_of(z);
    for (const Wheels& t : plan) EXPECT_NEAR(t[0] + t[1] + t[2] + t[3], m.tt(), 1e-9);
    const Coords back = CondensedCost::coords_of(plan);
    for (int d = 0; d < kCondensedDims; ++d) EXPECT_NEAR(back[d], z[d], 1e-9);
  }
}

// The unconstrained minimiser of the quadratic part, -H^-1 f, is where its gradient vanishes:
// the model's own gradient there (slip penalty inactive: a request far from the limits) is zero
// along the plane's coordinates.
TEST(CondensedCost, QuadraticMinimiserIsAStationaryPointOfTheModelCost) {
  const VehicleParams p{};
  AllocRequest r = test::nominal_request(p);
  r.mu = 1.0;
  r.tt = 300.0;
  r.mz_ref = 200.0;
  const MpcModel m(r, p);
  const CondensedCost cc(m);
  const CondensedCost::Vec zeta = -cc.H().ldlt().solve(cc.f());
  Coords z{};
  for (int d = 0; d < kCondensedDims; ++d) z[d] = zeta(d) * kTorqueScale;
  Plan grad;
  const Plan plan = cc.plan_of(z);
  m.cost_grad(plan, grad);
  ASSERT_EQ(cc.slip(z), 0.0);
  for (int j = 0; j < kHorizon; ++j) {
    const StepCoords gc = torques_to_coords(grad[j]);  // gradient along e_yaw, e_fr, e_diag
    for (double g : gc) EXPECT_NEAR(g, 0.0, 1e-9);
  }
  // and no other coordinates do better
  Uniform u(16);
  for (int k = 0; k < 50; ++k) {
    Coords y = z;
    for (double& c : y) c += u(-5.0, 5.0);
    EXPECT_GE(cc.quadratic(y), cc.quadratic(z) - 1e-9);
  }
}

}  // namespace
}  // namespace tva
