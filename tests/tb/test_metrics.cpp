// Metrics on synthetic traces with known integrals and known verdicts.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "metrics.hpp"

namespace tva {
namespace {

constexpr double kPi = std::numbers::pi;

// A straight run along the centre-line at speed v, 15 s at 0.01 s.
std::vector<TraceRow> straight_trace(const Scenario& sc, const DlcCourse& c) {
  std::vector<TraceRow> tr;
  for (int k = 0; k < sc.steps(); ++k) {
    TraceRow r;
    r.t = k * sc.ts;
    r.v = sc.v0();
    r.x = r.v * r.t;
    r.y = c.y(r.x);
    r.psi = c.heading(r.x);
    tr.push_back(r);
  }
  return tr;
}

TEST(Metrics, IntegralsOfKnownSignals) {
  // sin^2 over whole periods: the rectangle rule is exact (discrete orthogonality).
  std::vector<double> f;
  for (int k = 0; k < 1500; ++k) f.push_back(std::pow(std::sin(2 * kPi * k * 0.01 / 1.5), 2));
  EXPECT_NEAR(integrate(f, 0.01), 7.5, 1e-12);
  // Torque ramp c t on every wheel from tc0 = 0: (dTc/dt)^2 = c^2, so J3e = 4 c^2 T.
  std::vector<Wheels> tc;
  const double c = 100.0;
  for (int k = 1; k <= 1500; ++k) tc.push_back(Wheels{c * k * 0.01, c * k * 0.01, c * k * 0.01,
                                                      c * k * 0.01});
  EXPECT_NEAR(torque_rate_integral(tc, Wheels{}, 0.01), 4 * c * c * 15.0, 1e-6);
  // A single 50 Nm step on one wheel: (50 / Ts)^2 Ts = 2500 / Ts.
  std::vector<Wheels> st(10, Wheels{50, 0, 0, 0});
  EXPECT_NEAR(torque_rate_integral(st, Wheels{}, 0.01), 2500.0 / 0.01, 1e-6);
}

TEST(Metrics, KnownJ1eJ2eEnergyOnSyntheticTrace) {
  const VehicleParams vp{};
  Scenario sc = scenario_by_name("dlc_mu0.8_80kmh");
  const DlcCourse course(vp, sc.dlc_entry_x);
  std::vector<TraceRow> tr = straight_trace(sc, course);
  const double a = 0.02, w = 2 * kPi / 1.5;
  for (TraceRow& r : tr) {
    r.gamma_r = a * std::sin(w * r.t);  // e_gamma = -a sin
    r.beta = 0.01 * std::cos(w * r.t);  // e_beta = 0.01 cos
    r.delta_f = 0.003;
    r.delta = 0.003 + 0.05 * std::sin(w * r.t);  // driver's own steering 0.05 sin
    r.tc = Wheels{100, 100, 100, 100};
    r.te = r.tc;
    r.omega = Wheels{50, 50, 50, -50};  // one wheel absorbs power
    r.kappa = Wheels{0.01, -0.03, 0.02, 0.0};
  }
  const Metrics m = compute_metrics(tr, Wheels{100, 100, 100, 100}, course, sc, vp);
  EXPECT_NEAR(m.j1e, (a * a + 1e-4) * 7.5, 1e-12);
  EXPECT_NEAR(m.j2e, 0.05 * 0.05 * 7.5, 1e-12);
  EXPECT_NEAR(m.j3e, 0.0, 1e-12);
  EXPECT_NEAR(m.energy_drive_kj, 3 * 100 * 50 * 15.0 / 1000.0, 1e-9);
  EXPECT_NEAR(m.energy_net_kj, 2 * 100 * 50 * 15.0 / 1000.0, 1e-9);
  EXPECT_NEAR(m.max_abs_kappa, 0.03, 1e-15);
  EXPECT_NEAR(m.max_abs_beta_deg, 0.01 * 180 / kPi, 1e-9);
  EXPECT_TRUE(m.completed) << m.verdict;
  EXPECT_EQ(m.cone_hits, 0);
  EXPECT_DOUBLE_EQ(m.max_lane_excess_m, 0.0);
  EXPECT_TRUE(m.yaw_stable);
}

TEST(Metrics, VerdictsOnFaultyRuns) {
  const VehicleParams vp{};
  Scenario sc = scenario_by_name("dlc_mu0.3_60kmh");
  const DlcCourse course(vp, sc.dlc_entry_x);
  const std::vector<TraceRow> good = straight_trace(sc, course);
  ASSERT_TRUE(compute_metrics(good, Wheels{}, course, sc, vp).completed);

  // Skipping the side lane: the centre stays at y = 0 everywhere.
  std::vector<TraceRow> t = good;
  for (TraceRow& r : t) r.y = 0.0, r.psi = 0.0;
  Metrics m = compute_metrics(t, Wheels{}, course, sc, vp);
  EXPECT_FALSE(m.completed);
  EXPECT_FALSE(m.lanes_passed);
  // It touches no cone (lane 3's cones are 2.4 m away): why the centre criterion exists.
  EXPECT_EQ(m.cone_hits, 0);
  EXPECT_NEAR(m.max_lateral_dev_m, 3.5, 1e-9);

  // Sideslip of 5 deg for one sample: beyond the mu = 0.3 stability bound (3.37 deg), within
  // the 10 deg completion limit.
  t = good;
  t[300].beta = 5.0 * kPi / 180;
  m = compute_metrics(t, Wheels{}, course, sc, vp);
  EXPECT_TRUE(m.completed);
  EXPECT_FALSE(m.yaw_stable);
  EXPECT_NEAR(m.beta_bound_deg, std::atan(0.02 * 0.3 * kGravity) * 180 / kPi, 1e-12);
  t[300].beta = 11.0 * kPi / 180;
  EXPECT_FALSE(compute_metrics(t, Wheels{}, course, sc, vp).completed);

  // A spin: heading 40 deg off the path.
  t = good;
  t[1400].psi = 40.0 * kPi / 180;
  m = compute_metrics(t, Wheels{}, course, sc, vp);
  EXPECT_FALSE(m.completed);
  EXPECT_NEAR(m.max_heading_err_deg, 40.0, 1e-9);

  // Ends 1.5 m off the centre-line.
  t = good;
  t.back().y += 1.5;
  EXPECT_FALSE(compute_metrics(t, Wheels{}, course, sc, vp).completed);

  // Never reaches the exit line (run cut at 9 s: X = 150 m).
  t.assign(good.begin(), good.begin() + 900);
  m = compute_metrics(t, Wheels{}, course, sc, vp);
  EXPECT_FALSE(m.reached_exit);
  EXPECT_FALSE(m.completed);
}

TEST(Metrics, ConeHitWhenBodyCrossesALaneLine) {
  const VehicleParams vp{};
  Scenario sc = scenario_by_name("dlc_mu0.8_80kmh");
  const DlcCourse course(vp, sc.dlc_entry_x);
  std::vector<TraceRow> t = straight_trace(sc, course);
  // Shift the car left by 0.4 m inside section 1 only: the CG stays inside lane 1
  // (half width 1.06 m) but the body (half width 0.85 m) crosses its left line.
  for (TraceRow& r : t) {
    if (r.x >= 68.0 && r.x <= 87.0) r.y += 0.4;
  }
  const Metrics m = compute_metrics(t, Wheels{}, course, sc, vp);
  EXPECT_NEAR(m.max_lane_excess_m, 0.4 + 0.5 * vp.width - 0.5 * course.lanes()[0].width, 1e-9);
  EXPECT_GT(m.cone_hits, 0);
  EXPECT_TRUE(m.lanes_passed);
}

// The road's traction limit: without slip angles the four pure-slip peaks mu Fz_i times Re (the
// Magic Formula's D); a slip angle on a wheel lowers its share (combined slip); a lifted wheel
// gives none.
TEST(Metrics, RoadTractionLimitIsTheTyresGreatestDrivingForce) {
  const VehicleParams vp{};
  TraceRow r;
  r.fz = {3900.0, 3900.0, 2800.0, 2800.0};
  const double mu = 0.3, full = mu * (3900.0 + 3900.0 + 2800.0 + 2800.0) * vp.r_e;
  EXPECT_NEAR(road_traction_limit(r, mu, vp), full, 1e-6 * full);
  r.alpha = {0.05, 0.05, 0.05, 0.05};
  const double turning = road_traction_limit(r, mu, vp);
  EXPECT_LT(turning, 0.9 * full);
  EXPECT_GT(turning, 0.0);
  r.alpha = {};
  r.fz[0] = 0.0;
  EXPECT_NEAR(road_traction_limit(r, mu, vp), full - mu * 3900.0 * vp.r_e, 1e-6 * full);
}

}  // namespace
}  // namespace tva
