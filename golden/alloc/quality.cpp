#include "alloc/quality.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "alloc/basic_allocators.hpp"
#include "alloc/exact.hpp"
#include "alloc/mpc_allocators.hpp"
#include "alloc/mpc_model.hpp"
#include "alloc/rng.hpp"

namespace tva {

double median(std::vector<double> v) {
  if (v.empty()) throw std::invalid_argument("median of an empty set");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double percentile_nearest_rank(std::vector<double> v, double pct) {
  if (v.empty()) throw std::invalid_argument("percentile of an empty set");
  std::sort(v.begin(), v.end());
  const double rank = std::ceil(pct / 100.0 * static_cast<double>(v.size()));
  const std::size_t k = static_cast<std::size_t>(std::clamp(rank, 1.0, static_cast<double>(v.size())));
  return v[k - 1];
}

QualityReport evaluate_quality(const std::vector<AllocRequest>& requests, const VehicleParams& p,
                               const MpcConfig& mc, const PsoConfig& pc, const ExactConfig& ec,
                               const std::function<void(std::size_t, std::size_t)>& progress) {
  if (requests.empty()) throw std::invalid_argument("evaluate_quality: no requests");
  MpcGoldenAllocator pso(p, mc, pc);
  pso.reset();
  const ExactSolver exact(p, ec);
  QualityReport q;
  q.instances = requests.size();
  q.particles = pc.particles;
  q.iterations = pc.iterations;
  q.pattern_iterations = pc.pattern_iterations;
  q.gbest_delay = pc.gbest_delay;
  std::vector<double> gaps, ctrl;
  for (std::size_t k = 0; k < requests.size(); ++k) {
    const MpcModel m(requests[k], p, mc);
    pso.allocate(requests[k]);
    const PsoResult& pr = pso.last();
    q.evaluations_per_solve = pr.evaluations;
    const ExactResult er = exact.solve(m, {pr.plan});
    QualityInstance in;
    in.j_pso = m.cost(pr.plan);
    in.j_exact = er.cost;
    in.j_floor = m.unavoidable_cost();
    in.gap_pct = 100.0 * (in.j_pso - in.j_exact) / std::max(in.j_exact, kQualityMinDenominator);
    in.gap_ctrl_pct = 100.0 * (in.j_pso - in.j_exact) /
                      std::max(in.j_exact - in.j_floor, kQualityMinDenominator);
    gaps.push_back(in.gap_pct);
    ctrl.push_back(in.gap_ctrl_pct);
    q.per_instance.push_back(in);
    if (progress) progress(k + 1, requests.size());
  }
  q.gap_median_pct = median(gaps);
  q.gap_p99_pct = percentile_nearest_rank(gaps, 99.0);
  q.gap_ctrl_median_pct = median(ctrl);
  q.gap_ctrl_p99_pct = percentile_nearest_rank(ctrl, 99.0);
  q.gap_max_pct = *std::max_element(gaps.begin(), gaps.end());
  q.gap_ctrl_max_pct = *std::max_element(ctrl.begin(), ctrl.end());
  return q;
}

std::vector<QualityField> quality_fields(const QualityReport& q) {
  return {
      {"instances", static_cast<double>(q.instances), true},
      {"particles", static_cast<double>(q.particles), true},
      {"iterations", static_cast<double>(q.iterations), true},
      {"pattern_iterations", static_cast<double>(q.pattern_iterations), true},
      {"gbest_delay", static_cast<double>(q.gbest_delay), true},
      {"evaluations_per_solve", static_cast<double>(q.evaluations_per_solve), true},
      {"pso_gap_median_pct", q.gap_median_pct, false},
      {"pso_gap_p99_pct", q.gap_p99_pct, false},
      {"pso_gap_max_pct", q.gap_max_pct, false},
      {"pso_gap_controllable_median_pct", q.gap_ctrl_median_pct, false},
      {"pso_gap_controllable_p99_pct", q.gap_ctrl_p99_pct, false},
      {"pso_gap_controllable_max_pct", q.gap_ctrl_max_pct, false},
  };
}

std::string quality_json(const QualityReport& q) {
  std::string out = "{";
  char buf[128];
  bool first = true;
  for (const QualityField& f : quality_fields(q)) {
    if (f.integer) std::snprintf(buf, sizeof buf, "%s\"%s\": %.0f", first ? "" : ", ", f.key, f.value);
    else std::snprintf(buf, sizeof buf, "%s\"%s\": %.9g", first ? "" : ", ", f.key, f.value);
    out += buf;
    first = false;
  }
  return out + "}";
}

std::vector<AllocRequest> realistic_requests(std::size_t n, std::uint64_t seed,
                                             const VehicleParams& p) {
  std::uint64_t sm = seed;
  Xoshiro128pp rng = Xoshiro128pp::from_splitmix(sm);
  // Uniform in [lo, hi) with 32-bit resolution.
  auto uni = [&rng](double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(rng.next()) / 4294967296.0);
  };
  const ScaAllocator sca(p);
  const TyreParams tyre{};
  std::vector<AllocRequest> out;
  out.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    AllocRequest r;
    r.tt = uni(0.0, 1200.0);
    r.mz_ref = uni(-3000.0, 3000.0);
    r.mu = uni(0.0, 1.0) < 0.5 ? 0.3 : 0.8;
    r.v = uni(15.0, 25.0);
    for (int i = 0; i < kWheels; ++i) r.fz[i] = p.static_load(i) * uni(0.85, 1.15);
    const Wheels s = sca.solve(r.tt, r.mz_ref);
    for (int i = 0; i < kWheels; ++i) {
      r.t_prev[i] = std::clamp(s[i] + uni(-50.0, 50.0), -p.te_max, p.te_max);
      // Steady state of x' = -a x + b u with kappa = 0 in a: x = b u / a.
      const double ck = slip_stiffness_eq10(r.fz[i], tyre);
      const double a = (p.r_e * p.r_e / (p.j_wheel * r.v) + 4.0 / (p.mass * r.v)) * ck;
      const double b = p.r_e / (p.j_wheel * r.v);
      r.kappa[i] = b * r.t_prev[i] / a + uni(-0.005, 0.005);
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace tva
