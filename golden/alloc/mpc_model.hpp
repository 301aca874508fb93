// MPC allocation cost, eqs. (15)-(24), set up once per solve from a request.
//
// Units: torques u and yaw moments Mz in kNm inside the cost (kTorqueScale, mpc_config.hpp), slip
// x dimensionless. The API takes and returns torques in Nm; the gradient is dJ/dT per Nm.
//
// Prediction model (set-up once per solve; the only place with exp() and divisions):
//   V    = max(v, kModelMinSpeed)                                    [m/s]
//   Kx_i = Fz_i (pkx1 + pkx2 dfz) exp(pkx3 dfz), dfz = (Fz_i - Fz0)/Fz0      eq. (10)  [N]
//   k_i  = clamp(kappa_i, -kRequestKappaSat, kRequestKappaSat)  measured slip, saturated [-]
//   Ck_i = mu Fz_i / |k_i| if |k_i| Kx_i > mu Fz_i, else Kx_i   (secant, DECISION below) [N]
//   kl_i = min(kappa_max, mu Fz_i / Kx_i)   slip limit of the penalty (eq. (18))       [-]
//   a_i  = (Re^2 / (J V) + (k_i + 1) / (M V / 4)) Ck_i                       eq. (15a) [1/s]
//   b    = Re / (J V)                                                        [1/(N m s)]
//   Phi_i = exp(-a_i Ts), Gamma_i = b (1 - Phi_i) / a_i  (b Ts when a_i Ts ~ 0)
//   x_i(k+1) = Phi_i x_i(k) + Gamma_i u_i(k),  x_i(k) = k_i
//   Mz(k+j) = (d/2) sum_i side_i Ck_i x_i(k+j)                               eq. (15b)
//
// DECISION (friction-aware slip limit): the paper's linear tyre Fx = Ck kappa with the stiffness of
// eq. (10) (Ck ~ 83 kN at the static front load) needs kappa ~ 0.02 for the largest torque
// (500 Nm / Re = 1.7 kN), so with the fixed kappa_max = 0.08 of Table 1 the slip penalty of eq.
// (18) would never act, not even on ice, where the tyre saturates at kappa ~ 0.015. The penalty's
// threshold is therefore the slip at which the linear tyre reaches the friction limit mu Fz,
// kl = mu Fz / Kx, never above kappa_max: the penalty acts where the real tyre saturates
// (mu = 0.3: kl = 0.014 at the front, 500 Nm drives the model to 0.020), and on dry road it is
// the paper's kappa_max-or-below. Below the friction limit the stiffness is that of eq. (10)
// (past it, the secant of the next DECISION): the measured slip that starts the prediction comes
// from the real tyre, whose slope at small slip is Kx whatever mu is (Magic Formula: B C D = Kx),
// so state, dynamics and yaw moment stay consistent. (Capping the stiffness at mu Fz / kappa_max
// instead would make the model's slip dynamics up to 5x slower than the plant's and its yaw moment
// too small for the measured slip, and the closed loop over-commands torque.)
//
// DECISION (secant stiffness, SlipStiffness::kSecant, mpc_config.hpp). The paper's Fx = Ck kappa
// (before eq. (11)) with Ck from eq. (10) alone is the tyre's slope at zero slip. A wheel past
// its friction limit then looks as stiff to the model as a gripping one: the model predicts that
// its slip falls back to u / (Re Kx) within one period whatever the measured slip, so the slip
// penalty sees no spinning wheel and the MPC keeps loading it (measured on
// dlc_mu0.3_60kmh_grip with mpc_exact: max |kappa| 0.113 with Kx, 0.030 with the secant).
// The paper calls its problem a sequential QP; re-linearising the tyre at the measured slip is
// that step. Past the linear tyre's friction limit (|k| Kx > mu Fz) the stiffness is the secant
// through the measured operating point of a saturating tyre, Fx = mu Fz at kappa = k: Ck =
// mu Fz / |k| < Kx, continuous at the limit. The model's force at the measured slip is then the
// force the road gives, its yaw moment that force's, and its slip dynamics a = (..) Ck as slow
// as a wheel that no longer grips; a torque beyond the road's share spins the model's wheel as
// it spins the real one, and the penalty acts. Below the limit nothing changes. The penalty's
// threshold stays mu Fz / Kx (the linear tyre's friction limit, independent of the measured
// slip). The same formula in fixed point (hls/alloc/pso_mpc.hpp prediction_stiffness()) and RTL.
//
// DECISION (saturated slip): any finite measured slip is a valid request (a spinning wheel is
// a state of the car); the model saturates it to +-kRequestKappaSat (allocator.hpp), the serial
// protocol's range, as the fixed-point request types do.
//
// DECISION (discretisation): exact zero-order hold of the frozen-coefficient ODE (kappa in the
// coefficient frozen at its measured value) instead of the paper's explicit Euler
// x(k+1) = x + Ts f. Euler's multiplier 1 - a Ts is below -1 (unstable, oscillating) for
// a Ts > 2; with the paper's stiffness (eq. (10)) the wheels have a Ts = 2.73 (front) /
// 1.83 (rear) at 80 km/h and 3.64 / 2.44 at 60 km/h, and a grows as 1/V, so Euler fails at low
// speed on every wheel. ZOH is exact for the frozen model and costs nothing at run time (Phi, Gamma are
// computed once per solve).
//
// Cost (u(k-1) = t_prev clamped to +-Te_max; all sums over wheels i and the steps shown):
//   J = sum_{j=1..3} q (Mz_ref - Mz(k+j))^2                         tracking, eq. (17)
//     + sum_{j=0..2} r0 sum_i u_i(k+j)^2                            energy,   eq. (19)
//     + sum_{j=0..2} s0 sum_i (u_i(k+j) - u_i(k+j-1))^2             rate,     eq. (20)
//     + sum_{j=1..3} w_slip sum_i E_i(k+j)^2                        slip,     eq. (18)
//     + sum_i P_i x_i(k+3)^2                                        terminal, eq. (21)
//   E_i = (x - kl_i)/kappa_max above kl_i, (x + kl_i)/kappa_max below -kl_i, 0 between (eq. (18)
//   with the friction-aware threshold kl_i in place of kappa_max; the normalisation stays the
//   paper's kappa_max so that the penalty's curvature does not grow without bound as mu -> 0);
//   P_i = P_front for FL FR, P_rear for RL RR.
// Constraints (eqs. (23)-(24)): |u_i(k+j)| <= Te_max, sum_i u_i(k+j) = clamp(Tt), j = 0..2.
//
// Convexity: every x_i(k+j) and Mz(k+j) is affine in U. The tracking, energy, rate and
// terminal terms are convex quadratics of affine functions; E(x)^2 = max(x/km - 1, 0)^2 +
// min(x/km + 1, 0)^2 is a sum of squares of non-negative convex (resp. non-positive concave)
// piecewise-linear functions of an affine function, hence convex (and C1). With r0 > 0 the
// energy term makes J strictly convex, the feasible set (a box cut by 3 hyperplanes) is convex
// and non-empty: the optimum is unique and any KKT point is it.
#pragma once

#include <array>

#include "alloc/allocator.hpp"
#include "alloc/mpc_config.hpp"
#include "model/vehicle_params.hpp"

namespace tva {

// u(k), u(k+1), u(k+2): the decision vector of eq. (16) [Nm].
using Plan = std::array<Wheels, kHorizon>;
// x(k), x(k+1), ..., x(k+3): predicted slip [-].
using SlipTrajectory = std::array<Wheels, kHorizon + 1>;

Plan hold(const Wheels& u);                    // u for every step
Plan shift_plan(const Plan& u);                // (u(k+1), u(k+2), u(k+2))

// Paper's eq. (10): slip stiffness Kx(Fz) [N per unit slip] with TyreParams pkx1..3, fz0.
double slip_stiffness_eq10(double fz, const TyreParams& t);
// Slip limit of the penalty: min(kappa_max, mu Fz / Kx(Fz)) (see DECISION above); kappa_max for a
// lifted wheel (Fz = 0).
double slip_limit(double fz, double mu, const VehicleParams& p, const TyreParams& t);

struct CostTerms {
  double tracking = 0.0, energy = 0.0, rate = 0.0, slip = 0.0, terminal = 0.0;
  double total() const { return tracking + energy + rate + slip + terminal; }
};

class MpcModel {
 public:
  // Validates the request (BadRequest) and the configuration (std::invalid_argument).
  MpcModel(const AllocRequest& r, const VehicleParams& p, const MpcConfig& c = {});

  double cost(const Plan& u) const;
  // Cost and its gradient dJ/dT [1/Nm] (J is C1: the squared dead zone has a continuous slope).
  double cost_grad(const Plan& u, Plan& grad) const;
  CostTerms cost_terms(const Plan& u) const;
  SlipTrajectory predict(const Plan& u) const;
  // Predicted yaw moment of a slip vector [Nm].
  double yaw_moment(const Wheels& x) const;
  // Part of J that no feasible plan avoids: the common-mode energy, since sum_i u_i^2 >=
  // (sum_i u_i)^2 / 4 = tt_c^2 / 4 at every step: 3 r0 (tt_c / kTorqueScale)^2 / 4.
  double unavoidable_cost() const;

  const AllocRequest& request() const { return r_; }
  const VehicleParams& params() const { return p_; }
  const MpcConfig& config() const { return c_; }
  double tt() const { return tt_; }                 // clamped total [Nm]
  AllocStatus status() const { return status_; }
  const Wheels& t_prev() const { return t_prev_; }  // clamped [Nm]
  double speed() const { return v_; }               // model speed [m/s]
  const Wheels& ck() const { return ck_; }          // [N]
  const Wheels& kappa_lim() const { return klim_; } // slip limit of the penalty [-]
  const Wheels& a() const { return a_; }            // [1/s]
  double b() const { return b_; }                   // [1/(N m s)]
  const Wheels& phi() const { return phi_; }        // [-]
  const Wheels& gamma() const { return gamma_; }    // [1/(N m)]
  const Wheels& kappa0() const { return kappa_; }   // x(k): the measured slip, saturated [-]

 private:
  template <bool kGrad>
  double eval(const Plan& u, Plan* grad, CostTerms* terms) const;

  AllocRequest r_;
  VehicleParams p_;
  MpcConfig c_;
  double tt_ = 0.0;
  AllocStatus status_ = AllocStatus::kOk;
  Wheels t_prev_{};
  double v_ = 0.0;
  Wheels ck_{}, a_{}, phi_{}, gamma_{};
  double b_ = 0.0;
  Wheels g_{};        // (d/2) side_i Ck_i / kTorqueScale: kNm of Mz per unit slip
  Wheels p_term_{};   // terminal weight per wheel
  Wheels klim_{};
  Wheels kappa_{};    // measured slip, saturated to +-kRequestKappaSat (x(k) of the prediction)
  double inv_kmax_ = 0.0;
};

}  // namespace tva
