// Magic Formula tyre of tyre.hpp and the per-axle scaling make_tyre() of vehicle_params.hpp.
#include "model/tyre.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tva {

namespace {

// Magic Formula kernel y = D sin(C atan(Bx - E (Bx - atan(Bx)))).
double magic(double b, double c, double d, double e, double x) {
  const double bx = b * x;
  return d * std::sin(c * std::atan(bx - e * (bx - std::atan(bx))));
}

}  // namespace

double tyre_kx(const TyreParams& p, double fz) {
  if (!(fz > 0.0)) return 0.0;
  const double dfz = (fz - p.fz0) / p.fz0;
  return fz * (p.pkx1 + p.pkx2 * dfz) * std::exp(p.pkx3 * dfz);
}

double tyre_ky(const TyreParams& p, double fz) {
  if (!(fz > 0.0)) return 0.0;
  return p.pky1 * p.fz0 * std::sin(2.0 * std::atan(fz / (p.pky2 * p.fz0)));
}

double tyre_fx0(const TyreParams& p, double mu, double fz, double kappa) {
  const double d = mu * fz;
  if (!(d > 0.0)) return 0.0;
  const double b = tyre_kx(p, fz) / (p.pcx1 * d);
  return magic(b, p.pcx1, d, p.pex1, kappa);
}

double tyre_fy0(const TyreParams& p, double mu, double fz, double alpha) {
  const double d = mu * fz;
  if (!(d > 0.0)) return 0.0;
  const double b = tyre_ky(p, fz) / (p.pcy1 * d);
  return -magic(b, p.pcy1, d, p.pey1, alpha);
}

double tyre_gx_alpha(const TyreParams& p, double kappa, double alpha) {
  const double bxa = p.rbx1 * std::cos(std::atan(p.rbx2 * kappa));
  return std::cos(p.rcx1 * std::atan(bxa * alpha));
}

double tyre_gy_kappa(const TyreParams& p, double kappa, double alpha) {
  const double byk = p.rby1 * std::cos(std::atan(p.rby2 * alpha));
  return std::cos(p.rcy1 * std::atan(byk * kappa));
}

TyreForce tyre_force(const TyreParams& p, double mu, double fz, double kappa, double alpha) {
  TyreForce f;
  if (!(fz > 0.0) || !(mu > 0.0)) return f;
  f.fx = tyre_fx0(p, mu, fz, kappa) * tyre_gx_alpha(p, kappa, alpha);
  f.fy = tyre_fy0(p, mu, fz, alpha) * tyre_gy_kappa(p, kappa, alpha);
  return f;
}

TyreParams make_tyre(const VehicleParams& v, bool front) {
  TyreParams p;
  // Static load of one wheel of this axle; Ky(Fz_static) must equal the paper's per-tyre
  // cornering stiffness (Table 1), so that the plant's linear region is the paper's eq. (1).
  const double fz = v.static_load(front ? FL : RL);
  const double c = front ? v.c_f : v.c_r;
  const double shape = p.fz0 * std::sin(2.0 * std::atan(fz / (p.pky2 * p.fz0)));
  if (!(fz > 0.0) || !(shape > 0.0) || !(c > 0.0)) {
    throw std::invalid_argument("make_tyre: static wheel load and cornering stiffness must be > 0");
  }
  p.pky1 = c / shape;
  return p;
}

double tyre_peak_slip(const TyreParams& t, double mu, double fz) {
  // Grid, then golden-section refinement on the bracket around the best grid point.
  double best = 0.0, fbest = -1.0;
  for (int k = 1; k <= 1000; ++k) {
    const double x = 1e-3 * k;
    const double f = tyre_fx0(t, mu, fz, x);
    if (f > fbest) {
      fbest = f;
      best = x;
    }
  }
  double a = std::max(0.0, best - 1e-3), b = best + 1e-3;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int k = 0; k < 60; ++k) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (tyre_fx0(t, mu, fz, c) > tyre_fx0(t, mu, fz, d)) {
      b = d;
    } else {
      a = c;
    }
  }
  return 0.5 * (a + b);
}

double tyre_peak_fx(const TyreParams& t, double mu, double fz, double alpha) {
  if (!(fz > 0.0) || !(mu > 0.0)) return 0.0;
  const auto fx = [&](double k) { return tyre_force(t, mu, fz, k, alpha).fx; };
  // Grid, then golden-section refinement on the bracket around the best grid point.
  constexpr int kGrid = 200;
  constexpr double kStep = 1.0 / kGrid;
  double best = kStep, fbest = fx(kStep);
  for (int k = 2; k <= kGrid; ++k) {
    const double f = fx(kStep * k);
    if (f > fbest) {
      fbest = f;
      best = kStep * k;
    }
  }
  double a = std::max(1e-9, best - kStep), b = std::min(1.0, best + kStep);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int k = 0; k < 40; ++k) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (fx(c) > fx(d)) {
      b = d;
    } else {
      a = c;
    }
  }
  return std::max(fbest, fx(0.5 * (a + b)));
}

}  // namespace tva
