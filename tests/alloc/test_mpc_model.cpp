// MPC prediction model and cost: discretisation, slip limit and speed floor, secant stiffness,
// hand-computed costs, gradient, convexity.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "alloc/mpc_model.hpp"
#include "alloc/torque_space.hpp"
#include "alloc_test_util.hpp"

namespace tva {
namespace {

// The nonlinear slip ODE (15a) with kappa NOT frozen in the coefficient, written out here
// independently of the model: x' = -(Re^2/(J V) + (x + 1)/(M V / 4)) Ck x + Re/(J V) u.
double slip_rate(double x, double u, double ck, double v, const VehicleParams& p) {
  return -(p.r_e * p.r_e / (p.j_wheel * v) + (x + 1.0) / (0.25 * p.mass * v)) * ck * x +
         p.r_e / (p.j_wheel * v) * u;
}

// Same ODE with the coefficient frozen at kappa0 (what the model discretises exactly).
double slip_rate_frozen(double x, double kappa0, double u, double ck, double v,
                        const VehicleParams& p) {
  return -(p.r_e * p.r_e / (p.j_wheel * v) + (kappa0 + 1.0) / (0.25 * p.mass * v)) * ck * x +
         p.r_e / (p.j_wheel * v) * u;
}

template <class F>
double rk4(double x, double h, int steps, F f) {
  for (int k = 0; k < steps; ++k) {
    const double k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2), k4 = f(x + h * k3);
    x += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return x;
}

AllocRequest request_at(double load_factor, double v, double mu, double kappa0,
                        const VehicleParams& p) {
  AllocRequest r;
  for (int i = 0; i < kWheels; ++i) {
    r.fz[i] = p.static_load(i) * load_factor;
    r.kappa[i] = kappa0 * (i % 2 == 0 ? 1.0 : -0.5);
  }
  r.v = v;
  r.mu = mu;
  return r;
}

// ZOH of the frozen model vs RK4 at Ts/1000 of the nonlinear ODE, over the three steps of the
// horizon, on a grid of loads, speeds, torques, friction and initial slip. The only modelling
// difference is the frozen (kappa + 1) factor, which moves a by Ck |x - kappa0| / (M V / 4):
// under 5 % of the tyre term here. Tolerance: 1e-3 in slip (1.25 % of kappa_max) plus 1 % of
// the value; the frozen ODE must match to 1e-9 (ZOH is exact for it).
TEST(MpcModel, ZohMatchesFineStepIntegration) {
  const VehicleParams p;
  const MpcConfig c;
  double worst_nl = 0.0, worst_frozen = 0.0;
  int cases = 0;
  for (double lf : {0.5, 1.0, 1.5}) {
    for (double v : {5.0, 10.0, 20.0, 40.0}) {
      for (double mu : {0.3, 0.8, 1.0}) {
        for (double k0 : {0.0, 0.03, -0.06}) {
          for (double tq : {-500.0, -150.0, 60.0, 500.0}) {
            const AllocRequest r = request_at(lf, v, mu, k0, p);
            const MpcModel m(r, p, c);
            // Torques vary over the horizon.
            Plan u;
            for (int j = 0; j < kHorizon; ++j) u[j].fill(tq * (1.0 - 0.3 * j));
            const SlipTrajectory x = m.predict(u);
            for (int i = 0; i < kWheels; ++i) {
              double xn = r.kappa[i], xf = r.kappa[i];
              for (int j = 0; j < kHorizon; ++j) {
                const double uu = u[j][i];
                const double h = c.ts / 1000.0;
                xn = rk4(xn, h, 1000, [&](double s) { return slip_rate(s, uu, m.ck()[i], m.speed(), p); });
                xf = rk4(xf, h, 1000, [&](double s) {
                  return slip_rate_frozen(s, r.kappa[i], uu, m.ck()[i], m.speed(), p);
                });
                const double zoh = x[j + 1][i];
                EXPECT_NEAR(zoh, xf, 1e-9) << "frozen lf " << lf << " v " << v << " mu " << mu;
                EXPECT_NEAR(zoh, xn, 1e-3 + 0.01 * std::abs(xn))
                    << "lf " << lf << " v " << v << " mu " << mu << " k0 " << k0 << " T " << tq
                    << " wheel " << i << " step " << j + 1;
                worst_nl = std::max(worst_nl, std::abs(zoh - xn) / (1e-3 + 0.01 * std::abs(xn)));
                worst_frozen = std::max(worst_frozen, std::abs(zoh - xf));
                ++cases;
              }
            }
          }
        }
      }
    }
  }
  std::printf("ZOH vs RK4: %d comparisons, worst error / tolerance %.3f (nonlinear), worst |error| "
              "%.2e (frozen)\n",
              cases, worst_nl, worst_frozen);
}

// The paper's explicit Euler x(k+1) = x + Ts f(x) has multiplier 1 - a Ts on the slip state.
// With the paper's stiffness (eq. (10)) the front wheels at 60-80 km/h have a Ts in 2.7-3.7: |1 - a Ts| > 1, Euler diverges while
// the ZOH model decays.
TEST(MpcModel, ExplicitEulerUnstableAtFrontWheelsOnDryRoad) {
  const VehicleParams p;
  const MpcConfig c;
  const TyreParams tyre{};
  for (double kmh = 60.0; kmh <= 80.0; kmh += 5.0) {
    AllocRequest r = request_at(1.0, kmh / 3.6, kRequestMuMax, 0.0, p);
    const MpcModel m(r, p, c);
    for (int i : {FL, FR}) {
      EXPECT_DOUBLE_EQ(m.ck()[i], slip_stiffness_eq10(r.fz[i], tyre));
      const double at = m.a()[i] * c.ts;
      EXPECT_GT(std::abs(1.0 - at), 1.0) << kmh << " km/h: a Ts = " << at;
      EXPECT_GT(at, 2.5);
      EXPECT_LT(at, 4.0);
      // Free response from x = 0.01 over 20 steps: Euler grows, ZOH decays.
      double xe = 0.01, xz = 0.01;
      for (int k = 0; k < 20; ++k) {
        xe = xe + c.ts * (-m.a()[i] * xe);
        xz = m.phi()[i] * xz;
      }
      EXPECT_GT(std::abs(xe), 1.0);
      EXPECT_LT(std::abs(xz), 1e-6);
    }
    if (kmh == 60.0 || kmh == 80.0) {
      std::printf("%.0f km/h, front, eq. (10) stiffness: a Ts = %.2f\n", kmh, m.a()[FL] * c.ts);
    }
  }
}

TEST(MpcModel, SlipLimitAndSpeedFloor) {
  const VehicleParams p;
  const TyreParams tyre{};
  // Paper's eq. (10) at the nominal load is pkx1 Fz0.
  EXPECT_DOUBLE_EQ(slip_stiffness_eq10(tyre.fz0, tyre), tyre.pkx1 * tyre.fz0);
  EXPECT_EQ(slip_stiffness_eq10(0.0, tyre), 0.0);
  const double fz = p.static_load(FL);
  // Friction-aware limit: the slip at which the linear tyre reaches mu Fz, never above kappa_max.
  EXPECT_DOUBLE_EQ(slip_limit(fz, 0.3, p, tyre), 0.3 * fz / slip_stiffness_eq10(fz, tyre));
  EXPECT_LT(slip_limit(fz, 0.3, p, tyre), 0.02);
  EXPECT_DOUBLE_EQ(slip_limit(fz, 2.0, p, tyre), p.kappa_max);
  EXPECT_DOUBLE_EQ(slip_limit(0.0, 0.3, p, tyre), p.kappa_max);  // lifted wheel

  AllocRequest r = request_at(1.0, 0.2, 0.8, 0.0, p);
  const MpcModel m(r, p);
  EXPECT_EQ(m.speed(), kModelMinSpeed);
  EXPECT_TRUE(std::isfinite(m.cost(hold({100, 100, 100, 100}))));
}

// 500 Nm held on mu = 0.3 drives the model's slip beyond the friction-aware limit (the penalty
// acts); on mu = 0.8 it stays below (no penalty): the penalty acts where the tyre saturates.
TEST(MpcModel, SlipPenaltyActsOnLowFrictionOnly) {
  const VehicleParams p;
  for (double mu : {0.3, 0.8}) {
    AllocRequest r = request_at(1.0, 20.0, mu, 0.0, p);
    r.tt = 2000.0;
    const MpcModel m(r, p);
    const Plan u = hold({500, 500, 500, 500});
    const SlipTrajectory x = m.predict(u);
    const CostTerms t = m.cost_terms(u);
    if (mu == 0.3) {
      EXPECT_GT(x[kHorizon][FL], m.kappa_lim()[FL]);
      EXPECT_GT(t.slip, 0.0);
    } else {
      EXPECT_LT(x[kHorizon][FL], m.kappa_lim()[FL]);
      EXPECT_EQ(t.slip, 0.0);
    }
  }
}

TEST(MpcModel, SteadyStateForceIsNearTorqueOverRadius) {
  // Ck x_ss = Ck b u / a = (u / Re) / (1 + 4 J (kappa + 1) / (M Re^2)): within 5 % of u / Re.
  const VehicleParams p;
  const MpcModel m(request_at(1.0, 20.0, 0.8, 0.0, p), p);
  for (int i = 0; i < kWheels; ++i) {
    const double fx = m.ck()[i] * m.b() * 300.0 / m.a()[i];
    EXPECT_NEAR(fx, 300.0 / p.r_e / (1.0 + 4.0 * p.j_wheel / (p.mass * p.r_e * p.r_e)), 1e-9);
    EXPECT_NEAR(fx, 300.0 / p.r_e, 0.05 * 300.0 / p.r_e);
  }
}

TEST(MpcModel, HandComputedCosts) {
  const VehicleParams p;
  const MpcConfig c;
  // No slip, no torque, nothing before: only the yaw-moment error, 3 steps x q x (1 kNm)^2.
  AllocRequest r = request_at(1.0, 20.0, 0.8, 0.0, p);
  r.mz_ref = 1000.0;
  {
    const MpcModel m(r, p, c);
    const CostTerms t = m.cost_terms(hold({0, 0, 0, 0}));
    EXPECT_DOUBLE_EQ(t.tracking, 3 * c.w.q);
    EXPECT_EQ(t.energy + t.rate + t.slip + t.terminal, 0.0);
    EXPECT_DOUBLE_EQ(m.cost(hold({0, 0, 0, 0})), 3 * c.w.q);
  }
  // 250 Nm on every wheel for 3 steps, from 250 Nm: energy 3 x 4 x r0 x 0.25^2 = the
  // unavoidable cost of Tt = 1000 Nm; no rate; no yaw moment (symmetric).
  r.mz_ref = 0.0;
  r.tt = 1000.0;
  r.t_prev = {250, 250, 250, 250};
  {
    const MpcModel m(r, p, c);
    const CostTerms t = m.cost_terms(hold({250, 250, 250, 250}));
    EXPECT_DOUBLE_EQ(t.energy, 3 * 4 * c.w.r0 * 0.0625);
    EXPECT_DOUBLE_EQ(m.unavoidable_cost(), t.energy);
    EXPECT_EQ(t.rate, 0.0);
    EXPECT_NEAR(t.tracking, 0.0, 1e-20);
    // Terminal: P_i x_i(3)^2 from the model's own prediction.
    const SlipTrajectory x = m.predict(hold({250, 250, 250, 250}));
    EXPECT_NEAR(t.terminal,
                c.w.p_front * (x[3][0] * x[3][0] + x[3][1] * x[3][1]) +
                    c.w.p_rear * (x[3][2] * x[3][2] + x[3][3] * x[3][3]),
                1e-12);
    EXPECT_NEAR(t.total(), m.cost(hold({250, 250, 250, 250})), 1e-9);
  }
  // Rate: a 100 Nm step on one wheel costs s0 x 0.1^2 once.
  r.t_prev = {250, 250, 250, 250};
  {
    const MpcModel m(r, p, c);
    const CostTerms t = m.cost_terms(hold({350, 250, 200, 200}));
    EXPECT_NEAR(t.rate, c.w.s0 * (0.01 + 0.0025 + 0.0025), 1e-12);
  }
  // t_prev beyond the limit is clamped before the rate term.
  r.t_prev = {5000, 250, 250, 250};
  {
    const MpcModel m(r, p, c);
    EXPECT_EQ(m.t_prev()[0], p.te_max);
    EXPECT_NEAR(m.cost_terms(hold({500, 250, 250, 250})).rate, 0.0, 1e-15);
  }
  // Slip dead zone: x(k) = 2.5 kl on one wheel (a spinning wheel), zero torque: x decays as
  // phi^j and costs w_slip E_j^2 with E_j = x_j / kl - 1 while above kl (here kl = kappa_max:
  // mu = 2 puts mu Fz / Kx above it).
  {
    AllocRequest s = request_at(1.0, 20.0, kRequestMuMax, 0.0, p);
    s.kappa = {2.5 * p.kappa_max, 0, 0, 0};
    const MpcModel m(s, p, c);
    ASSERT_EQ(m.kappa_lim()[0], p.kappa_max);
    double slip = 0.0, x = 2.5 * p.kappa_max;
    for (int j = 0; j < kHorizon; ++j) {
      x *= m.phi()[0];
      const double e = std::max(0.0, x / p.kappa_max - 1.0);
      slip += e * e;
    }
    EXPECT_NEAR(m.cost_terms(hold({0, 0, 0, 0})).slip, c.w.w_slip * slip, 1e-9);
  }
}

// DECISION "secant stiffness" (mpc_model.hpp): below the linear tyre's friction limit
// (|kappa| Kx <= mu Fz) Ck is eq. (10)'s Kx; past it, mu Fz / |kappa|, continuous at the limit,
// and the slip limit of the penalty stays mu Fz / Kx.
TEST(MpcModel, SecantStiffnessPastTheFrictionLimit) {
  const VehicleParams p;
  const TyreParams t{};
  AllocRequest r = request_at(1.0, 16.7, 0.3, 0.0, p);
  const double kx = slip_stiffness_eq10(r.fz[2], t);
  const double edge = r.mu * r.fz[2] / kx;
  for (double k : {0.0, 0.5 * edge, edge, 1.5 * edge, 0.1, -0.1, kRequestKappaSat, 3.0}) {
    r.kappa = {0.0, 0.0, k, 0.0};
    const MpcModel m(r, p);
    const double ka = std::min(std::abs(k), kRequestKappaSat);
    const double want = ka * kx > r.mu * r.fz[2] ? r.mu * r.fz[2] / ka : kx;
    EXPECT_NEAR(m.ck()[2], want, 1e-9 * kx) << k;
    EXPECT_LE(m.ck()[2], kx);
    EXPECT_NEAR(m.kappa_lim()[2], std::min(p.kappa_max, edge), 1e-15);
    EXPECT_EQ(m.ck()[0], slip_stiffness_eq10(r.fz[0], t));
  }
  // The zero-slip variant keeps Kx.
  MpcConfig zs;
  zs.stiffness = SlipStiffness::kZeroSlip;
  r.kappa = {0.0, 0.0, 0.2, 0.0};
  EXPECT_EQ(MpcModel(r, p, zs).ck()[2], kx);
  // Past the limit the model's slip responds more to torque: the wheel looks as soft as it is.
  EXPECT_GT(MpcModel(r, p).gamma()[2], MpcModel(r, p, zs).gamma()[2]);
}

TEST(MpcModel, YawMomentSigns) {
  const VehicleParams p;
  const MpcModel m(request_at(1.0, 20.0, 0.8, 0.0, p), p);
  EXPECT_GT(m.yaw_moment({0, 0.01, 0, 0.01}), 0.0);   // right wheels pushing: left turn
  EXPECT_LT(m.yaw_moment({0.01, 0, 0.01, 0}), 0.0);
  EXPECT_NEAR(m.yaw_moment({0.01, 0.01, 0.01, 0.01}), 0.0, 1e-9 * m.ck()[0]);
}

Plan random_plan(test::Uniform& u, double lim) {
  Plan x;
  for (auto& s : x)
    for (double& t : s) t = u(-lim, lim);
  return x;
}

TEST(MpcModel, AnalyticGradientMatchesFiniteDifferences) {
  const VehicleParams p;
  const auto reqs = test::stress_requests(300, 11, p);
  test::Uniform u(12);
  double worst = 0.0;
  for (const auto& r : reqs) {
    const MpcModel m(r, p);
    const Plan x = random_plan(u, p.te_max);
    Plan g;
    const double f = m.cost_grad(x, g);
    EXPECT_DOUBLE_EQ(f, m.cost(x));
    for (int j = 0; j < kHorizon; ++j) {
      for (int i = 0; i < kWheels; ++i) {
        const double h = 1e-3;  // [Nm]
        Plan xp = x, xm = x;
        xp[j][i] += h;
        xm[j][i] -= h;
        const double fd = (m.cost(xp) - m.cost(xm)) / (2 * h);
        // Central differences are exact for quadratics; the dead-zone kink (C1) and rounding
        // of f ~ 1e5 leave ~1e-8 absolute.
        const double tol = 1e-6 * std::abs(fd) + 1e-7 * (1.0 + std::abs(f)) / 1e3;
        EXPECT_NEAR(g[j][i], fd, tol) << "j " << j << " i " << i;
        worst = std::max(worst, std::abs(g[j][i] - fd) / tol);
      }
    }
  }
  std::printf("gradient check: worst error / tolerance %.3f\n", worst);
}

TEST(MpcModel, CostIsConvexAlongRandomSegments) {
  const VehicleParams p;
  const auto reqs = test::stress_requests(500, 13, p);
  test::Uniform u(14);
  for (const auto& r : reqs) {
    const MpcModel m(r, p);
    const Plan a = random_plan(u, p.te_max), b = random_plan(u, p.te_max);
    for (double t : {0.25, 0.5, 0.75}) {
      Plan c;
      for (int j = 0; j < kHorizon; ++j)
        for (int i = 0; i < kWheels; ++i) c[j][i] = (1 - t) * a[j][i] + t * b[j][i];
      EXPECT_LE(m.cost(c), (1 - t) * m.cost(a) + t * m.cost(b) + 1e-9 * (1 + m.cost(a) + m.cost(b)));
    }
  }
}

TEST(MpcModel, RejectsOtherHorizons) {
  const VehicleParams p;
  MpcConfig c;
  c.horizon = 5;
  EXPECT_THROW(MpcModel(request_at(1.0, 20.0, 0.8, 0.0, p), p, c), std::invalid_argument);
}

TEST(MpcModel, PlanHelpers) {
  const Plan u{Wheels{1, 2, 3, 4}, Wheels{5, 6, 7, 8}, Wheels{9, 10, 11, 12}};
  const Plan s = shift_plan(u);
  EXPECT_EQ(s[0], u[1]);
  EXPECT_EQ(s[1], u[2]);
  EXPECT_EQ(s[2], u[2]);
  const Plan h = hold(Wheels{1, 2, 3, 4});
  for (const auto& w : h) EXPECT_EQ(w, (Wheels{1, 2, 3, 4}));
}

}  // namespace
}  // namespace tva
