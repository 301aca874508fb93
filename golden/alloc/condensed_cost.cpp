#include "alloc/condensed_cost.hpp"

#include <cmath>
#include <stdexcept>

#include "alloc/torque_space.hpp"

namespace tva {

namespace {

// M = [e_yaw e_fr e_diag] (torque_space.hpp): wheel i's torque per unit of coordinate k.
constexpr double kM[kWheels][3] = {
    {-0.5, 0.5, -0.5}, {0.5, 0.5, 0.5}, {-0.5, -0.5, 0.5}, {0.5, -0.5, -0.5}};

int slip_row(int m, int i) { return kWheels * (m - 1) + i; }  // x_i(k+m), m = 1..3

}  // namespace

CondensedCost::CondensedCost(const MpcModel& m) : m_(m) {
  const MpcWeights& w = m.config().w;
  const VehicleParams& p = m.params();
  const double tbar = 0.25 * m.tt() / kTorqueScale;  // common-mode torque per wheel [kNm]

  // Response form of the slip states.
  for (int i = 0; i < kWheels; ++i) {
    const double phi = m.phi()[i];
    const double gam = m.gamma()[i] * kTorqueScale;  // per kNm
    double x = m.kappa0()[i];
    for (int mm = 1; mm <= kHorizon; ++mm) {
      x = phi * x + gam * tbar;
      xbar_(slip_row(mm, i)) = x;
      klim_(slip_row(mm, i)) = m.kappa_lim()[i];
      for (int j = 0; j < mm; ++j) {
        const double coef = std::pow(phi, mm - 1 - j) * gam;
        for (int k = 0; k < 3; ++k) s_(slip_row(mm, i), 3 * j + k) = coef * kM[i][k];
      }
    }
  }

  // Sum of weighted squares w (a' zeta + b)^2 of affine functions.
  auto add = [this](double weight, const Vec& a, double b) {
    h_.noalias() += weight * a * a.transpose();
    f_.noalias() += weight * b * a;
    c0_ += weight * b * b;
  };
  Eigen::Matrix<double, 1, kWheels> g;  // yaw moment per unit slip [kNm]
  for (int i = 0; i < kWheels; ++i) g(i) = 0.5 * p.track * kWheelSide[i] * m.ck()[i] / kTorqueScale;
  const double mzr = m.request().mz_ref / kTorqueScale;
  for (int mm = 1; mm <= kHorizon; ++mm) {  // tracking, eq. (17): mzr - g x(k+m)
    const auto rows = s_.middleRows<kWheels>(slip_row(mm, 0));
    const Vec a = -(g * rows).transpose();
    add(w.q, a, mzr - g.dot(xbar_.segment<kWheels>(slip_row(mm, 0))));
  }
  for (int j = 0; j < kHorizon; ++j) {
    for (int i = 0; i < kWheels; ++i) {
      Vec a = Vec::Zero();
      for (int k = 0; k < 3; ++k) a(3 * j + k) = kM[i][k];
      add(w.r0, a, tbar);  // energy, eq. (19)
      // rate, eq. (20): u_j - u_{j-1}, u_{-1} = t_prev (clamped)
      Vec d = a;
      double b = 0.0;
      if (j == 0) {
        b = tbar - m.t_prev()[i] / kTorqueScale;
      } else {
        for (int k = 0; k < 3; ++k) d(3 * (j - 1) + k) = -kM[i][k];
      }
      add(w.s0, d, b);
    }
  }
  for (int i = 0; i < kWheels; ++i) {  // terminal, eq. (21): P_i x_i(k+3)^2
    const int row = slip_row(kHorizon, i);
    add(is_front(i) ? w.p_front : w.p_rear, s_.row(row).transpose(), xbar_(row));
  }

  const Eigen::LLT<Mat> llt(h_);
  if (llt.info() != Eigen::Success) {
    throw std::runtime_error("CondensedCost: H is not positive definite");
  }
  r_mat_ = llt.matrixU();
  r_vec_ = llt.matrixL().solve(f_);
  c1_ = c0_ - r_vec_.squaredNorm();
}

CondensedCost::Vec CondensedCost::zeta_of(const Coords& z) {
  Vec v;
  for (int k = 0; k < kCondensedDims; ++k) v(k) = z[static_cast<std::size_t>(k)] / kTorqueScale;
  return v;
}

double CondensedCost::quadratic(const Coords& z) const {
  const Vec v = zeta_of(z);
  return v.dot(h_ * v) + 2.0 * f_.dot(v) + c0_;
}

double CondensedCost::quadratic_factored(const Coords& z) const {
  const Vec v = zeta_of(z);
  return (r_mat_.triangularView<Eigen::Upper>() * v + r_vec_).squaredNorm() + c1_;
}

double CondensedCost::slip(const Coords& z) const {
  const SlipVec x = xbar_ + s_ * zeta_of(z);
  const double inv_kmax = 1.0 / m_.params().kappa_max;
  double sum = 0.0;
  for (int n = 0; n < kCondensedSlips; ++n) {
    double e = 0.0;
    if (x(n) > klim_(n)) e = (x(n) - klim_(n)) * inv_kmax;
    if (x(n) < -klim_(n)) e = (x(n) + klim_(n)) * inv_kmax;
    sum += e * e;
  }
  return m_.config().w.w_slip * sum;
}

double CondensedCost::cost(const Coords& z) const { return quadratic(z) + slip(z); }

double CondensedCost::cost_factored(const Coords& z) const {
  return quadratic_factored(z) + slip(z);
}

SlipTrajectory CondensedCost::slips(const Coords& z) const {
  const SlipVec x = xbar_ + s_ * zeta_of(z);
  SlipTrajectory t;
  t[0] = m_.kappa0();
  for (int mm = 1; mm <= kHorizon; ++mm)
    for (int i = 0; i < kWheels; ++i) t[mm][i] = x(slip_row(mm, i));
  return t;
}

Plan CondensedCost::plan_of(const Coords& z) const {
  Plan u;
  for (int j = 0; j < kHorizon; ++j) {
    u[j] = coords_to_torques(m_.tt(), {z[3 * j], z[3 * j + 1], z[3 * j + 2]});
  }
  return u;
}

Coords CondensedCost::coords_of(const Plan& u) {
  Coords z{};
  for (int j = 0; j < kHorizon; ++j) {
    const StepCoords c = torques_to_coords(u[j]);
    for (int k = 0; k < 3; ++k) z[3 * j + k] = c[k];
  }
  return z;
}

}  // namespace tva
