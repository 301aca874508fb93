// The MPC cost of mpc_model.hpp condensed onto the PSO's coordinates: a quadratic form set up
// once per solve, plus the slip dead zone on 12 slip states that are affine in the coordinates.
//
// Coordinates: z = (a_0, b_0, c_0, a_1, b_1, c_1, a_2, b_2, c_2) [Nm], the yaw, front/rear and
// diagonal coordinates of each horizon step (torque_space.hpp); step j's torques are
// u_j = (tt_c / 4) 1 + M z_j with M = [e_yaw e_fr e_diag] (4 x 3, orthonormal columns), so every
// plan of the plane sum u_j = tt_c is one z. Inside, z is in kNm (zeta = z / kTorqueScale), the
// cost's unit.
//
// Slip states (12 = 3 steps x 4 wheels), row 4 (m - 1) + i for x_i(k+m), m = 1..3:
//   x = xbar + S zeta,   xbar_{m,i} = Phi_i^m kappa_i + sum_{j<m} Phi_i^(m-1-j) Gamma_i tt_c / 4,
//                        S_{(m,i),(j,k)} = Phi_i^(m-1-j) Gamma_i M_ik (j < m), 0 otherwise
// (Gamma_i per kNm). Every term of eqs. (17) and (19)-(21) is a weighted square of an affine
// function of zeta (tracking: the yaw moment of x; energy and rate: the torques; terminal: x at
// k+3), so their sum is
//   J_q(zeta) = zeta' H zeta + 2 f' zeta + c0,
// H symmetric, H >= r0 I (the energy: M'M = I), so positive definite. Factored (Cholesky,
// H = R'R, R upper triangular): J_q = |R zeta + r|^2 + c1 with r = R^-T f, c1 = c0 - r'r: 45
// products for R zeta (9 x 10 / 2) and 9 squares. The slip term (eq. (18)) is not quadratic: it is
// w_slip sum E(x)^2 over the 12 states, evaluated on x = xbar + S zeta as mpc_model.hpp does.
//
// J(z) = J_q + slip equals MpcModel::cost(plan_of(z)) for every z (to rounding; tested on
// realistic, friction-limit and hostile requests).
#pragma once

#include <Eigen/Dense>
#include <array>

#include "alloc/mpc_model.hpp"

namespace tva {

inline constexpr int kCondensedDims = 3 * kHorizon;            // 9 PSO coordinates
inline constexpr int kCondensedSlips = kWheels * kHorizon;     // 12 slip states

using Coords = std::array<double, kCondensedDims>;  // z [Nm]

class CondensedCost {
 public:
  using Mat = Eigen::Matrix<double, kCondensedDims, kCondensedDims>;
  using Vec = Eigen::Matrix<double, kCondensedDims, 1>;
  using SlipMat = Eigen::Matrix<double, kCondensedSlips, kCondensedDims>;
  using SlipVec = Eigen::Matrix<double, kCondensedSlips, 1>;

  explicit CondensedCost(const MpcModel& m);

  // J(z): the quadratic form plus the slip dead zone.
  double cost(const Coords& z) const;
  // The same with the quadratic part through the Cholesky factor.
  double cost_factored(const Coords& z) const;
  // The quadratic part alone (tracking + energy + rate + terminal), both forms.
  double quadratic(const Coords& z) const;
  double quadratic_factored(const Coords& z) const;
  // The slip term of eq. (18) on the states x = xbar + S zeta.
  double slip(const Coords& z) const;
  // x(k+1) .. x(k+3) from the response form; x[0] is x(k).
  SlipTrajectory slips(const Coords& z) const;

  // Step j's torques from z (torque_space.hpp coords_to_torques) and back.
  Plan plan_of(const Coords& z) const;
  static Coords coords_of(const Plan& u);

  const Mat& H() const { return h_; }
  const Vec& f() const { return f_; }
  double c0() const { return c0_; }
  const Mat& R() const { return r_mat_; }   // upper triangular, R'R = H
  const Vec& r() const { return r_vec_; }
  double c1() const { return c1_; }
  const SlipMat& S() const { return s_; }
  const SlipVec& xbar() const { return xbar_; }

 private:
  static Vec zeta_of(const Coords& z);

  MpcModel m_;  // a copy: the cost stands alone
  Mat h_ = Mat::Zero(), r_mat_ = Mat::Zero();
  Vec f_ = Vec::Zero(), r_vec_ = Vec::Zero();
  double c0_ = 0.0, c1_ = 0.0;
  SlipMat s_ = SlipMat::Zero();
  SlipVec xbar_ = SlipVec::Zero();
  SlipVec klim_ = SlipVec::Zero();
};

}  // namespace tva
