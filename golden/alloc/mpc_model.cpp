#include "alloc/mpc_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tva {

Plan hold(const Wheels& u) {
  Plan p;
  p.fill(u);
  return p;
}

Plan shift_plan(const Plan& u) {
  Plan p;
  for (int j = 0; j + 1 < kHorizon; ++j) p[j] = u[j + 1];
  p[kHorizon - 1] = u[kHorizon - 1];
  return p;
}

double slip_stiffness_eq10(double fz, const TyreParams& t) {
  const double dfz = (fz - t.fz0) / t.fz0;
  return std::max(0.0, fz * (t.pkx1 + t.pkx2 * dfz) * std::exp(t.pkx3 * dfz));
}

double slip_limit(double fz, double mu, const VehicleParams& p, const TyreParams& t) {
  const double kx = slip_stiffness_eq10(fz, t);
  return kx > 0.0 ? std::min(p.kappa_max, mu * fz / kx) : p.kappa_max;
}

MpcModel::MpcModel(const AllocRequest& r, const VehicleParams& p, const MpcConfig& c)
    : r_(r), p_(p), c_(c) {
  validate(r, p);
  if (c.horizon != kHorizon) {
    throw std::invalid_argument("MpcConfig.horizon = " + std::to_string(c.horizon) +
                                " is not supported; the model is built for kHorizon = " +
                                std::to_string(kHorizon));
  }
  if (!(c.ts > 0.0) || !std::isfinite(c.ts)) {
    throw std::invalid_argument("MpcConfig.ts must be a positive finite period");
  }
  const ClampedTotal t = clamp_total(r.tt, p);
  tt_ = t.tt;
  status_ = t.status;
  for (int i = 0; i < kWheels; ++i) t_prev_[i] = std::clamp(r.t_prev[i], -p.te_max, p.te_max);

  v_ = std::max(r.v, kModelMinSpeed);
  const TyreParams tyre{};  // pkx1..3 and fz0 are the same for both axles
  b_ = p.r_e / (p.j_wheel * v_);
  const double quarter_mv = 0.25 * p.mass * v_;
  inv_kmax_ = 1.0 / p.kappa_max;
  for (int i = 0; i < kWheels; ++i) {
    const double kx = slip_stiffness_eq10(r.fz[i], tyre);
    kappa_[i] = std::clamp(r.kappa[i], -kRequestKappaSat, kRequestKappaSat);
    ck_[i] = kx;
    if (c.stiffness == SlipStiffness::kSecant && kx > 0.0 &&
        std::abs(kappa_[i]) * kx > r.mu * r.fz[i]) {
      ck_[i] = r.mu * r.fz[i] / std::abs(kappa_[i]);
    }
    klim_[i] = slip_limit(r.fz[i], r.mu, p, tyre);
    a_[i] = (p.r_e * p.r_e / (p.j_wheel * v_) + (kappa_[i] + 1.0) / quarter_mv) * ck_[i];
    const double at = a_[i] * c.ts;
    phi_[i] = std::exp(-at);
    // b (1 - exp(-a Ts)) / a, written with expm1 so that it stays accurate as a Ts -> 0.
    gamma_[i] = std::abs(at) > 1e-12 ? b_ * (-std::expm1(-at)) / a_[i] : b_ * c.ts;
    g_[i] = 0.5 * p.track * kWheelSide[i] * ck_[i] / kTorqueScale;
    p_term_[i] = is_front(i) ? c.w.p_front : c.w.p_rear;
  }
}

SlipTrajectory MpcModel::predict(const Plan& u) const {
  SlipTrajectory x;
  x[0] = kappa_;
  for (int j = 0; j < kHorizon; ++j) {
    for (int i = 0; i < kWheels; ++i) x[j + 1][i] = phi_[i] * x[j][i] + gamma_[i] * u[j][i];
  }
  return x;
}

double MpcModel::yaw_moment(const Wheels& x) const {
  double mz = 0.0;
  for (int i = 0; i < kWheels; ++i) mz += g_[i] * x[i];
  return mz * kTorqueScale;
}

double MpcModel::unavoidable_cost() const {
  const double q = tt_ / kTorqueScale;
  return kHorizon * c_.w.r0 * q * q / kWheels;
}

template <bool kGrad>
double MpcModel::eval(const Plan& u, Plan* grad, CostTerms* terms) const {
  const MpcWeights& w = c_.w;
  const double mzr = r_.mz_ref / kTorqueScale;
  double tracking = 0.0, energy = 0.0, rate = 0.0, slip = 0.0, terminal = 0.0;
  Wheels x = kappa_;
  Wheels prev{};
  for (int i = 0; i < kWheels; ++i) prev[i] = t_prev_[i] / kTorqueScale;
  // dJ/dx_i(k+j), j = 1..3, for the backward (adjoint) pass of the gradient.
  std::array<Wheels, kHorizon> lam{};
  for (int j = 0; j < kHorizon; ++j) {
    double mz = 0.0;
    for (int i = 0; i < kWheels; ++i) {
      const double uk = u[j][i] / kTorqueScale;
      energy += uk * uk;
      const double du = uk - prev[i];
      rate += du * du;
      prev[i] = uk;
      x[i] = phi_[i] * x[i] + gamma_[i] * u[j][i];
      mz += g_[i] * x[i];
      double e = 0.0;
      if (x[i] > klim_[i]) e = (x[i] - klim_[i]) * inv_kmax_;
      if (x[i] < -klim_[i]) e = (x[i] + klim_[i]) * inv_kmax_;
      slip += e * e;
      if constexpr (kGrad) lam[j][i] = 2.0 * w.w_slip * e * inv_kmax_;
    }
    const double err = mzr - mz;
    tracking += err * err;
    if constexpr (kGrad) {
      for (int i = 0; i < kWheels; ++i) lam[j][i] += -2.0 * w.q * err * g_[i];
    }
  }
  for (int i = 0; i < kWheels; ++i) {
    terminal += p_term_[i] * x[i] * x[i];
    if constexpr (kGrad) lam[kHorizon - 1][i] += 2.0 * p_term_[i] * x[i];
  }
  tracking *= w.q;
  energy *= w.r0;
  rate *= w.s0;
  slip *= w.w_slip;
  if constexpr (kGrad) {
    // x(k+j+1) = Phi x(k+j) + Gamma u(k+j): dJ/du(k+j) = Gamma mu(j+1) with
    // mu(j) = lam(j) + Phi mu(j+1); plus the direct energy and rate terms.
    Wheels mu{};
    for (int j = kHorizon - 1; j >= 0; --j) {
      for (int i = 0; i < kWheels; ++i) {
        mu[i] = lam[j][i] + (j == kHorizon - 1 ? 0.0 : phi_[i] * mu[i]);
        const double uk = u[j][i] / kTorqueScale;
        const double up = (j == 0 ? t_prev_[i] : u[j - 1][i]) / kTorqueScale;
        const double un = j + 1 < kHorizon ? u[j + 1][i] / kTorqueScale : 0.0;
        // d/du_kNm of energy and rate, converted to per Nm below.
        double d_knm = 2.0 * w.r0 * uk + 2.0 * w.s0 * (uk - up);
        if (j + 1 < kHorizon) d_knm -= 2.0 * w.s0 * (un - uk);
        (*grad)[j][i] = gamma_[i] * mu[i] + d_knm / kTorqueScale;
      }
    }
  }
  if (terms != nullptr) *terms = {tracking, energy, rate, slip, terminal};
  return tracking + energy + rate + slip + terminal;
}

double MpcModel::cost(const Plan& u) const { return eval<false>(u, nullptr, nullptr); }

double MpcModel::cost_grad(const Plan& u, Plan& grad) const { return eval<true>(u, &grad, nullptr); }

CostTerms MpcModel::cost_terms(const Plan& u) const {
  CostTerms t;
  eval<false>(u, nullptr, &t);
  return t;
}

}  // namespace tva
