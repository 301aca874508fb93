// Request generators shared by the allocator tests.
#pragma once

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "alloc/allocator.hpp"
#include "alloc/mpc_model.hpp"
#include "alloc/quality.hpp"
#include "alloc/rng.hpp"

namespace tva::test {

// Uniform doubles from xoshiro128++ (portable, unlike std:: distributions).
class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) {
    std::uint64_t sm = seed;
    rng_ = Xoshiro128pp::from_splitmix(sm);
  }
  double operator()(double lo, double hi) {
    const double u = static_cast<double>(rng_.next()) / 4294967296.0;
    return lo + (hi - lo) * u;
  }
  bool chance(double p) { return (*this)(0.0, 1.0) < p; }

 private:
  Xoshiro128pp rng_;
};

inline double heaviest_static_load(const VehicleParams& p) {
  double h = 0.0;
  for (int i = 0; i < kWheels; ++i) h = std::max(h, p.static_load(i));
  return h;
}

// Valid but hostile requests: totals up to +-3000 Nm (beyond 4 Te_max), yaw moments up to
// +-10 kNm, slip up to +-5, loads from 0 to 4x static, mu in (0, 2], speeds down to 0.05 m/s,
// previous torques beyond the limits.
inline AllocRequest stress_request(Uniform& u, const VehicleParams& p) {
  AllocRequest r;
  const double fz_max = kRequestMaxLoadFactor * heaviest_static_load(p);
  for (int i = 0; i < kWheels; ++i) {
    const double pick = u(0.0, 1.0);
    r.kappa[i] = pick < 0.6 ? u(-0.1, 0.1) : pick < 0.9 ? u(-1.0, 1.0) : u(-5.0, 5.0);
    const double pl = u(0.0, 1.0);
    r.fz[i] = pl < 0.05 ? 0.0 : pl < 0.1 ? fz_max : pl < 0.7 ? p.static_load(i) * u(0.5, 1.5)
                                                             : u(0.0, fz_max);
    r.t_prev[i] = u(0.0, 1.0) < 0.2 ? u(-1500.0, 1500.0) : u(-p.te_max, p.te_max);
  }
  const double pm = u(0.0, 1.0);
  r.mu = pm < 0.05 ? kRequestMuMax : pm < 0.1 ? 1e-3 : u(0.05, kRequestMuMax);
  const double pv = u(0.0, 1.0);
  r.v = pv < 0.1 ? u(0.05, 1.0) : u(1.0, 60.0);
  r.mz_ref = u(0.0, 1.0) < 0.1 ? 0.0 : u(-10000.0, 10000.0);
  const double pt = u(0.0, 1.0);
  r.tt = pt < 0.05 ? 4.0 * p.te_max : pt < 0.1 ? -4.0 * p.te_max : u(-3000.0, 3000.0);
  return r;
}

inline std::vector<AllocRequest> stress_requests(std::size_t n, std::uint64_t seed,
                                                 const VehicleParams& p) {
  Uniform u(seed);
  std::vector<AllocRequest> out;
  out.reserve(n);
  for (std::size_t k = 0; k < n; ++k) out.push_back(stress_request(u, p));
  return out;
}

// A plain request: straight driving at 20 m/s, static loads, mu 0.8.
inline AllocRequest nominal_request(const VehicleParams& p) {
  AllocRequest r;
  for (int i = 0; i < kWheels; ++i) r.fz[i] = p.static_load(i);
  r.mu = 0.8;
  r.v = 20.0;
  r.tt = 400.0;
  r.mz_ref = 800.0;
  r.t_prev = {100.0, 100.0, 100.0, 100.0};
  return r;
}

// The realistic instances of golden/alloc/quality.hpp (Tt 0-1200 Nm, Mz_ref +-3 kNm, mu 0.3 or
// 0.8, v 15-25 m/s, loads near static, t_prev near SCA, small slip).
inline std::vector<AllocRequest> realistic_like(std::size_t n, std::uint64_t seed,
                                                const VehicleParams& p) {
  return realistic_requests(n, seed, p);
}

// Requests at the friction limit: measured slips around the penalty's threshold, low mu, a
// large total, so that the dead zone acts on many of the 12 states.
inline std::vector<AllocRequest> friction_limit_requests(std::size_t n, std::uint64_t seed,
                                                  const VehicleParams& p) {
  const TyreParams tyre{};
  Uniform u(seed);
  std::vector<AllocRequest> out = realistic_requests(n, seed, p);
  for (AllocRequest& r : out) {
    r.mu = u(0.15, 0.5);
    r.tt = (u.chance(0.8) ? 1.0 : -1.0) * u(400.0, 1800.0);
    for (int i = 0; i < kWheels; ++i) {
      const double lim = slip_limit(r.fz[i], r.mu, p, tyre);
      r.kappa[i] = (u.chance(0.85) ? 1.0 : -1.0) * lim * u(0.8, 1.25);
    }
  }
  return out;
}

// Edge cases that stay valid: loads at 0 and the maximum, speeds at and below the model minimum,
// friction at its extremes, slips at +-the validated maximum, totals beyond +-4 Te_max, previous
// torques at and beyond the limits, huge yaw-moment requests.
inline std::vector<AllocRequest> edge_requests(std::size_t n, std::uint64_t seed) {
  const VehicleParams p{};
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const auto base = realistic_requests(n, seed + 1, p);
  std::vector<AllocRequest> out;
  for (std::size_t k = 0; k < n; ++k) {
    AllocRequest r = base[k];
    switch (k % 8) {
      case 0: for (double& f : r.fz) f = U(g) < 0.5 ? 0.0 : kRequestMaxLoadFactor * p.heaviest_static_load(); break;
      case 1: r.v = U(g) < 0.5 ? 0.05 : 0.5 + 2.0 * U(g); break;
      case 2: r.mu = U(g) < 0.5 ? 0.01 : 2.0; break;
      case 3: for (double& s : r.kappa) s = (U(g) < 0.5 ? -1.0 : 1.0) * 2.0 * kRequestKappaSat * U(g); break;
      case 4: r.tt = (U(g) < 0.5 ? -1.0 : 1.0) * (4.0 * p.te_max + 1000.0 * U(g)); break;
      case 5: for (double& t : r.t_prev) t = (U(g) < 0.5 ? -1.0 : 1.0) * (p.te_max + 500.0 * U(g)); break;
      case 6: r.mz_ref = (U(g) < 0.5 ? -1.0 : 1.0) * 30000.0 * U(g); break;
      default: r.tt = 0.0; r.mz_ref = 0.0; for (double& t : r.t_prev) t = 0.0; break;
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace tva::test
