#include "alloc/pso.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "alloc/torque_space.hpp"

namespace tva {

Plan position_to_plan(const PsoPosition& x, double tt_c) {
  Plan u;
  for (int j = 0; j < kHorizon; ++j) u[j] = coords_to_torques(tt_c, {x[3 * j], x[3 * j + 1], x[3 * j + 2]});
  return u;
}

PsoPosition plan_to_position(const Plan& u) {
  PsoPosition x;
  for (int j = 0; j < kHorizon; ++j) {
    const StepCoords c = torques_to_coords(u[j]);
    for (int k = 0; k < 3; ++k) x[3 * j + k] = c[k];
  }
  return x;
}

Plan repair_position(PsoPosition& x, double tt_c, double te_max) {
  Plan u = position_to_plan(x, tt_c);
  for (int j = 0; j < kHorizon; ++j) {
    repair_torques(u[j], tt_c, te_max);
    const StepCoords c = torques_to_coords(u[j]);
    for (int k = 0; k < 3; ++k) x[3 * j + k] = c[k];
  }
  return u;
}

Pso::Pso(const VehicleParams& p, const PsoConfig& c) : p_(p), c_(c), sca_(p) {
  if (c.particles < 1) {
    throw std::invalid_argument("PsoConfig.particles = " + std::to_string(c.particles) +
                                " must be >= 1");
  }
  if (c.iterations < 0) {
    throw std::invalid_argument("PsoConfig.iterations = " + std::to_string(c.iterations) +
                                " must be >= 0");
  }
  if (c.pattern_iterations < 0 || c.pattern_level_iterations < 1 || !(c.pattern_step > 0.0) ||
      !std::isfinite(c.pattern_step)) {
    throw std::invalid_argument(
        "PsoConfig: pattern_iterations must be >= 0, pattern_level_iterations >= 1 and "
        "pattern_step positive and finite");
  }
  if (c.gbest_delay < 0 || c.gbest_delay > c.particles) {
    throw std::invalid_argument("PsoConfig.gbest_delay = " + std::to_string(c.gbest_delay) +
                                " must be in 0 .. particles (" + std::to_string(c.particles) +
                                "): a particle's next move needs its own last result");
  }
  if (!std::isfinite(c.inertia) || !std::isfinite(c.c1) || !std::isfinite(c.c2) ||
      !(c.vmax_frac > 0.0) || !std::isfinite(c.vmax_frac)) {
    throw std::invalid_argument(
        "PsoConfig: inertia, c1, c2 must be finite and vmax_frac positive and finite");
  }
  reseed();
}

void Pso::reseed() {
  std::uint64_t sm = c_.seed;
  for (auto& lane : lanes_) lane = Xoshiro128pp::from_splitmix(sm);
}

PsoResult Pso::solve(const MpcModel& m, const std::optional<Plan>& previous,
                     const PsoTrace& trace) {
  const int np = c_.particles;
  const double te = p_.te_max;
  const double lo = -2.0 * te, hi = 2.0 * te, range = hi - lo;
  const double vmax = c_.vmax_frac * range;
  const double tt = m.tt();

  struct Particle {
    PsoPosition x{}, v{}, xb{};
    Plan u{}, ub{};
    double f = 0.0, fb = 0.0;
  };
  std::vector<Particle> sw(static_cast<std::size_t>(np));

  // Iteration 0.
  for (auto& q : sw) {
    for (int d = 0; d < kPsoDims; ++d) q.x[d] = lo + range * rng_hi16(lanes_[d].next());
  }
  const std::array<std::optional<Plan>, kPsoWarmParticles> warm{
      previous ? std::optional<Plan>(shift_plan(*previous)) : std::nullopt,
      std::optional<Plan>(hold(m.t_prev())),
      std::optional<Plan>(hold(sca_.solve(tt, m.request().mz_ref)))};
  for (int k = 0; k < kPsoWarmParticles && k < np; ++k) {
    if (warm[k]) sw[k].x = plan_to_position(*warm[k]);
  }
  // Evaluations e = it P + p in order; each commits at once (pbest, then the running gbest). The
  // move of evaluation e reads the gbest position `seen`: with G >= 1 the running gbest after
  // the commit of e - G (ring[e mod G], written by that commit and overwritten only by e's);
  // with G = 0 the running gbest at the end of the previous iteration.
  const int gd = c_.gbest_delay;
  std::vector<PsoPosition> ring(static_cast<std::size_t>(std::max(gd, 1)));
  PsoPosition gx{}, gx_sync{};
  Plan gu{};
  double fg = std::numeric_limits<double>::infinity();
  int evals = 0;
  auto commit = [&](Particle& q, bool first) {
    if (first || q.f < q.fb) {
      q.fb = q.f;
      q.xb = q.x;
      q.ub = q.u;
      if (evals == 0 || q.fb < fg) {  // the first evaluation, then strictly smaller
        fg = q.fb;
        gx = q.xb;
        gu = q.ub;
      }
    }
    if (gd > 0) ring[static_cast<std::size_t>(evals % gd)] = gx;
    ++evals;
  };
  auto seen = [&]() -> const PsoPosition& {
    return gd > 0 ? ring[static_cast<std::size_t>(evals % gd)] : gx_sync;
  };
  for (auto& q : sw) {
    q.u = repair_position(q.x, tt, te);
    q.f = m.cost(q.u);
    commit(q, true);
  }
  gx_sync = gx;
  if (trace) trace(0, fg, gx, gu);

  for (int it = 1; it <= c_.iterations; ++it) {
    for (auto& q : sw) {
      const PsoPosition& xg = seen();
      for (int d = 0; d < kPsoDims; ++d) {
        const std::uint32_t w = lanes_[d].next();
        const double r1 = rng_hi16(w), r2 = rng_lo16(w);
        double v = c_.inertia * q.v[d] + c_.c1 * r1 * (q.xb[d] - q.x[d]) +
                   c_.c2 * r2 * (xg[d] - q.x[d]);
        v = std::clamp(v, -vmax, vmax);
        q.v[d] = v;
        q.x[d] = std::clamp(q.x[d] + v, lo, hi);
      }
      q.u = repair_position(q.x, tt, te);
      q.f = m.cost(q.u);
      commit(q, false);
    }
    gx_sync = gx;
    if (trace) trace(it, fg, gx, gu);
  }

  // Pattern search around the global best.
  int cand = 0;
  for (int n = 0; n < c_.pattern_iterations; ++n) {
    const double delta = std::ldexp(c_.pattern_step, -(n / c_.pattern_level_iterations));
    for (auto& q : sw) {
      for (auto& lane : lanes_) (void)lane.next();
      const int j = cand / kPatternMovesPerStep, k = cand % kPatternMovesPerStep;
      cand = (cand + 1) % kPatternMoves;
      q.x = seen();
      q.v.fill(0.0);
      for (int e = 0; e < 2; ++e) {
        const int d = 3 * j + kPatternPairs[k / 4][e];
        q.v[d] = kPatternSigns[k % 4][e] * delta;
        q.x[d] = std::clamp(q.x[d] + q.v[d], lo, hi);
      }
      q.u = repair_position(q.x, tt, te);
      q.f = m.cost(q.u);
      commit(q, false);
    }
    gx_sync = gx;
    if (trace) trace(c_.iterations + 1 + n, fg, gx, gu);
  }
  return {gu, gx, fg, evals};
}

}  // namespace tva
