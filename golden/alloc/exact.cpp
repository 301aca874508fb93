#include "alloc/exact.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <stdexcept>

#include "alloc/rng.hpp"
#include "alloc/torque_space.hpp"

namespace tva {

namespace {

constexpr int kVars = kHorizon * kWheels;

Plan from_vec(const double* z) {
  Plan u;
  for (int j = 0; j < kHorizon; ++j) {
    for (int i = 0; i < kWheels; ++i) u[j][i] = z[j * kWheels + i] * kTorqueScale;
  }
  return u;
}

struct ObjData {
  const MpcModel* m;
  int evals;
  double scale;  // objective multiplier
};

double objective(unsigned n, const double* z, double* grad, void* data) {
  auto* d = static_cast<ObjData*>(data);
  ++d->evals;
  const Plan u = from_vec(z);
  if (grad == nullptr) return d->scale * d->m->cost(u);
  Plan g;
  const double f = d->m->cost_grad(u, g);
  for (unsigned k = 0; k < n; ++k) grad[k] = d->scale * g[k / kWheels][k % kWheels] * kTorqueScale;
  return d->scale * f;
}

struct StepData {
  int step;
  double tt_knm;
};

double sum_constraint(unsigned n, const double* z, double* grad, void* data) {
  const auto* s = static_cast<const StepData*>(data);
  double sum = 0.0;
  for (int i = 0; i < kWheels; ++i) sum += z[s->step * kWheels + i];
  if (grad != nullptr) {
    for (unsigned k = 0; k < n; ++k) grad[k] = (static_cast<int>(k) / kWheels == s->step) ? 1.0 : 0.0;
  }
  return sum - s->tt_knm;
}

// Newton step on the active face. J is piecewise quadratic (quadratic wherever no slip
// prediction crosses its dead-zone edge), so with the wheels at a torque bound held there, one
// step of the equality-constrained Newton system
//   [H_FF  A_F^T] [d]   [-g_F]
//   [A_F   0    ] [l] = [  0 ]          (A: one row of ones per horizon step)
// lands on the optimum of that face exactly (up to roundoff). H is taken column by column from
// central differences of the analytic gradient, which are exact for a quadratic. The step is
// shortened to stay inside the bounds and kept only if J falls. This reaches the optimality
// conditions to roundoff where quasi-Newton SLSQP stalls on the flat directions of the cost
// (front/rear and diagonal splits, curvature ~ r0 + s0 against q for the yaw direction).
// Largest violation of the optimality conditions over the horizon steps: per step, the gradient
// of a wheel that can go down minus that of a wheel that can go up, relative to that step's
// largest gradient (1e-5 of it, plus 1e-9 per Nm: a step whose multiplier is near zero has small
// gradients and is judged on their own scale, not on a larger step's).
double kkt_spread(const MpcModel& m, const Plan& u, double te_max) {
  Plan g;
  m.cost_grad(u, g);
  double worst = 0.0;
  for (int j = 0; j < kHorizon; ++j) {
    double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
    double gmax = 0.0;
    for (int i = 0; i < kWheels; ++i) {
      gmax = std::max(gmax, std::abs(g[j][i]));
      if (u[j][i] < te_max - 1e-9) hi = std::min(hi, g[j][i]);
      if (u[j][i] > -te_max + 1e-9) lo = std::max(lo, g[j][i]);
    }
    if (std::isfinite(lo) && std::isfinite(hi)) worst = std::max(worst, (lo - hi) / (1e-5 * gmax + 1e-9));
  }
  return worst;
}

// At most this many Newton steps: each lands on the optimum of its face; a step that crosses a
// dead-zone edge (steep where a wheel is past its friction limit, mpc_model.hpp's secant
// stiffness) needs the next one on the new face.
constexpr int kNewtonPasses = 8;
constexpr int kNewtonHalvings = 6;  // step lengths alpha, alpha / 2, .., alpha / 32

Plan newton_polish(const MpcModel& m, const Plan& u0, double te_max) {
  constexpr double kBoundTol = 1e-9;  // [Nm]
  constexpr double kStep = 1e-3;      // [Nm] finite-difference step for H
  Plan u = u0;
  double f = m.cost(u);
  for (int pass = 0; pass < kNewtonPasses; ++pass) {
    Plan g;
    m.cost_grad(u, g);
    std::array<int, kVars> free_idx{};
    int nf = 0;
    for (int k = 0; k < kVars; ++k) {
      if (std::abs(u[k / kWheels][k % kWheels]) < te_max - kBoundTol) free_idx[nf++] = k;
    }
    if (nf == 0) break;
    Eigen::MatrixXd h(nf, nf);
    for (int c = 0; c < nf; ++c) {
      Plan up = u, um = u, gp, gm;
      up[free_idx[c] / kWheels][free_idx[c] % kWheels] += kStep;
      um[free_idx[c] / kWheels][free_idx[c] % kWheels] -= kStep;
      m.cost_grad(up, gp);
      m.cost_grad(um, gm);
      for (int r = 0; r < nf; ++r) {
        const int k = free_idx[r];
        h(r, c) = (gp[k / kWheels][k % kWheels] - gm[k / kWheels][k % kWheels]) / (2.0 * kStep);
      }
    }
    const Eigen::MatrixXd hs = 0.5 * (h + h.transpose());
    Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(nf + kHorizon, nf + kHorizon);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nf + kHorizon);
    kkt.topLeftCorner(nf, nf) = hs;
    for (int r = 0; r < nf; ++r) {
      const int j = free_idx[r] / kWheels;
      kkt(r, nf + j) = 1.0;
      kkt(nf + j, r) = 1.0;
      rhs(r) = -g[free_idx[r] / kWheels][free_idx[r] % kWheels];
    }
    // A step with every wheel of a horizon step fixed leaves that step's multiplier row empty.
    for (int j = 0; j < kHorizon; ++j) {
      bool any = false;
      for (int r = 0; r < nf; ++r) any = any || free_idx[r] / kWheels == j;
      if (!any) kkt(nf + j, nf + j) = 1.0;
    }
    const Eigen::VectorXd sol = kkt.fullPivLu().solve(rhs);
    if (!sol.allFinite()) break;
    // Longest step in [0, 1] that stays inside the bounds.
    double alpha = 1.0;
    for (int r = 0; r < nf; ++r) {
      const double t = u[free_idx[r] / kWheels][free_idx[r] % kWheels], d = sol(r);
      if (d > 0.0) alpha = std::min(alpha, (te_max - t) / d);
      if (d < 0.0) alpha = std::min(alpha, (-te_max - t) / d);
    }
    // Near the optimum the change of J falls below the rounding of J itself (J ~ 1e3-1e4, a
    // step of 1e-5 Nm changes it by ~1e-12): judge by J within its rounding, and by the spread
    // of the gradient over the free wheels of each step (zero at the optimum, eq. KKT). A step
    // across a dead-zone edge (the Hessian changes there) is halved until it is accepted.
    const double spread = kkt_spread(m, u, te_max);
    bool taken = false;
    for (int half = 0; half < kNewtonHalvings && !taken; ++half, alpha *= 0.5) {
      Plan cand = u;
      for (int r = 0; r < nf; ++r) cand[free_idx[r] / kWheels][free_idx[r] % kWheels] += alpha * sol(r);
      const double fc = m.cost(cand);
      if (!(fc <= f + 1e-13 * std::abs(f))) continue;
      if (!(kkt_spread(m, cand, te_max) < spread)) continue;
      u = cand;
      f = std::min(f, fc);
      taken = true;
    }
    if (!taken) break;
  }
  return u;
}

}  // namespace

void repair_plan(Plan& u, double tt_c, double te_max) {
  for (auto& step : u) project_and_repair(step, tt_c, te_max);
}

ExactSolver::ExactSolver(const VehicleParams& p, const ExactConfig& c) : p_(p), c_(c), sca_(p) {
  if (c.random_starts < 0 || c.max_evals < 1 || !(c.ftol_rel >= 0.0) || !(c.xtol_rel >= 0.0) ||
      !(c.eq_tol > 0.0)) {
    throw std::invalid_argument("ExactConfig: random_starts >= 0, max_evals >= 1, tolerances >= 0");
  }
}

Plan ExactSolver::local_solve(const MpcModel& m, const Plan& start, int* evaluations) const {
  const double tt = m.tt();
  Plan s = start;
  repair_plan(s, tt, p_.te_max);

  nlopt::opt opt(nlopt::LD_SLSQP, kVars);
  const double ub = p_.te_max / kTorqueScale;
  opt.set_lower_bounds(std::vector<double>(kVars, -ub));
  opt.set_upper_bounds(std::vector<double>(kVars, ub));
  // SLSQP starts with an identity Hessian: with J ~ 1e4-1e5 and gradients of the same order per
  // kNm its first QP step and line search fail (ROUNDOFF_LIMITED, or FTOL_REACHED after one
  // evaluation, seen on starts with saturated wheels). Dividing J by its value at the start makes
  // the objective O(1) and the solver converges from every start.
  ObjData od{&m, 0, 1.0 / std::max(1.0, m.cost(s))};
  opt.set_min_objective(objective, &od);
  std::array<StepData, kHorizon> sd{};
  for (int j = 0; j < kHorizon; ++j) {
    sd[j] = {j, tt / kTorqueScale};
    opt.add_equality_constraint(sum_constraint, &sd[j], c_.eq_tol);
  }
  opt.set_ftol_rel(c_.ftol_rel);
  opt.set_xtol_rel(c_.xtol_rel);
  opt.set_maxeval(c_.max_evals);

  std::vector<double> z(kVars);
  for (int k = 0; k < kVars; ++k) z[k] = s[k / kWheels][k % kWheels] / kTorqueScale;
  double f = 0.0;
  try {
    opt.optimize(z, f);
  } catch (const nlopt::roundoff_limited&) {
    // z holds the last point: SLSQP stopped on rounding, the point is still usable.
  } catch (const std::runtime_error&) {
    // NLopt's generic failure (e.g. "more than iter SQP iterations"): fall back to the start
    // when the point is not finite.
    for (double v : z) {
      if (!std::isfinite(v)) {
        if (evaluations) *evaluations += od.evals;
        return s;
      }
    }
  }
  if (evaluations) *evaluations += od.evals;
  Plan u = from_vec(z.data());
  repair_plan(u, tt, p_.te_max);
  return u;
}

ExactResult ExactSolver::solve(const MpcModel& m, const std::vector<Plan>& extra_starts) const {
  const double tt = m.tt();
  std::vector<Plan> starts = extra_starts;
  starts.push_back(hold(sca_.solve(tt, m.request().mz_ref)));
  starts.push_back(hold(m.t_prev()));
  Wheels even{};
  even.fill(tt / kWheels);
  starts.push_back(hold(even));
  std::uint64_t sm = c_.seed;
  Xoshiro128pp rng = Xoshiro128pp::from_splitmix(sm);
  for (int k = 0; k < c_.random_starts; ++k) {
    Plan r;
    for (auto& step : r) {
      for (double& t : step) t = p_.te_max * (2.0 * rng_hi16(rng.next()) - 1.0);
    }
    starts.push_back(r);
  }

  ExactResult best;
  best.cost = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const Plan u = local_solve(m, starts[k], &best.evaluations);
    const double f = m.cost(u);
    ++best.starts;
    if (f < best.cost) {
      best.cost = f;
      best.plan = u;
      best.best_start = static_cast<int>(k);
    }
  }
  // Finish on the active face with Newton steps (see newton_polish).
  Plan polished = newton_polish(m, best.plan, p_.te_max);
  repair_plan(polished, tt, p_.te_max);
  // Kept when J is no higher within its rounding (the polish's own test) and the optimality
  // conditions hold better.
  const double fp = m.cost(polished);
  if (fp < best.cost || (fp <= best.cost + 1e-13 * std::abs(best.cost) &&
                         kkt_spread(m, polished, p_.te_max) < kkt_spread(m, best.plan, p_.te_max))) {
    best.cost = fp;
    best.plan = polished;
  }
  return best;
}

}  // namespace tva
