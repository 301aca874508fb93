// PSO: repair, reproducibility, random-number consumption, evaluation count, trace, warm start,
// and bit-exact agreement with an independent implementation of the specification in pso.hpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <utility>
#include <vector>

#include "alloc/basic_allocators.hpp"
#include "alloc/mpc_allocators.hpp"
#include "alloc/pso.hpp"
#include "alloc/torque_space.hpp"
#include "alloc_test_util.hpp"

namespace tva {
namespace {

double sum4(const Wheels& t) { return (t[0] + t[1]) + (t[2] + t[3]); }

TEST(TorqueSpace, BasisRoundTripAndSum) {
  test::Uniform u(21);
  for (int k = 0; k < 10000; ++k) {
    const double tt = u(-2000, 2000);
    const StepCoords c{u(-1000, 1000), u(-1000, 1000), u(-1000, 1000)};
    const Wheels t = coords_to_torques(tt, c);
    EXPECT_NEAR(sum4(t), tt, 1e-12 * 2000);
    const StepCoords back = torques_to_coords(t);
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(back[d], c[d], 1e-12 * 1000);
  }
  // e_yaw follows kWheelSide.
  const Wheels t = coords_to_torques(0.0, {2.0, 0.0, 0.0});
  for (int i = 0; i < kWheels; ++i) EXPECT_DOUBLE_EQ(t[i], kWheelSide[i]);
}

// Random points of the search box (whose torques sum to Tt by construction) are made feasible
// by the clamp and three redistribution passes, for any attainable Tt.
TEST(TorqueSpace, ThreePassesRepairEveryBoxPoint) {
  const VehicleParams p;
  const double te = p.te_max;
  test::Uniform u(22);
  int needed_third = 0;
  for (int k = 0; k < 200000; ++k) {
    const double tt = k % 10 == 0 ? (k % 20 == 0 ? 4 * te : -4 * te) : u(-4 * te, 4 * te);
    const StepCoords c{u(-2 * te, 2 * te), u(-2 * te, 2 * te), u(-2 * te, 2 * te)};
    Wheels t = coords_to_torques(tt, c);
    Wheels t2 = t;
    repair_torques(t, tt, te);
    repair_torques(t2, tt, te, 2);
    for (double x : t) EXPECT_LE(std::abs(x), te);
    ASSERT_NEAR(sum4(t), tt, 1e-9) << k;
    if (std::abs(sum4(t2) - tt) > 1e-9) ++needed_third;
  }
  // Two passes are not always enough (the third is needed on some points).
  EXPECT_GT(needed_third, 0);
}

// Worked by hand. (900, 700, -300, -100), Tt = 1200: clamp -> (500, 500, -300, -100), r = 600;
// pass 1: n = 2 (RL, RR), +300 each -> (500, 500, 0, 200), done.
// (800, 450, 380, -430), Tt = 1200: clamp -> (500, 450, 380, -430), r = 300;
// pass 1: n = 3, +100 -> (500, 500, 480, -330), r = 50; pass 2: n = 2, +25 -> (500, 500, 500, -305),
// r = 5; pass 3: n = 1 -> (500, 500, 500, -300): all three passes are needed.
TEST(TorqueSpace, HandWorkedRepairs) {
  Wheels a{900, 700, -300, -100};
  repair_torques(a, 1200, 500);
  EXPECT_EQ(a, (Wheels{500, 500, 0, 200}));
  const Wheels b0{800, 450, 380, -430};
  Wheels b = b0;
  repair_torques(b, 1200, 500);
  const Wheels want{500, 500, 500, -300};
  for (int i = 0; i < kWheels; ++i) EXPECT_NEAR(b[i], want[i], 1e-12);
  Wheels b2 = b0;
  repair_torques(b2, 1200, 500, 2);
  EXPECT_NEAR(b2[3], -305, 1e-12);
  EXPECT_NEAR(sum4(b2), 1195, 1e-12);
}

TEST(TorqueSpace, ProjectAndRepairAnyPoint) {
  test::Uniform u(23);
  for (int k = 0; k < 20000; ++k) {
    const double tt = u(-2000, 2000);
    Wheels t{u(-3000, 3000), u(-3000, 3000), u(-3000, 3000), u(-3000, 3000)};
    project_and_repair(t, tt, 500);
    for (double x : t) EXPECT_LE(std::abs(x), 500.0);
    EXPECT_NEAR(sum4(t), tt, 1e-9);
  }
}

// The pattern search's 12 moves of a step (torque_space.hpp) are the transfers of delta between
// the 6 wheel pairs, each pair in both directions, once.
TEST(TorqueSpace, PatternMovesAreSinglePairTransfers) {
  const double delta = 48.0;
  std::set<std::pair<int, int>> seen;  // (to, from)
  for (int k = 0; k < kPatternMovesPerStep; ++k) {
    StepCoords c{0.0, 0.0, 0.0};
    for (int e = 0; e < 2; ++e) c[kPatternPairs[k / 4][e]] += kPatternSigns[k % 4][e] * delta;
    const Wheels t = coords_to_torques(100.0, c), t0 = coords_to_torques(100.0, {0.0, 0.0, 0.0});
    int to = -1, from = -1, moved = 0;
    for (int i = 0; i < kWheels; ++i) {
      const double d = t[i] - t0[i];
      if (d == delta) to = i;
      if (d == -delta) from = i;
      moved += d != 0.0;
    }
    EXPECT_EQ(moved, 2) << k;
    ASSERT_GE(to, 0) << k;
    ASSERT_GE(from, 0) << k;
    EXPECT_TRUE(seen.insert({to, from}).second) << "move " << k << " repeats a transfer";
  }
  EXPECT_EQ(seen.size(), 12u);
}

TEST(Pso, RepairPositionKeepsFeasibility) {
  const VehicleParams p;
  test::Uniform u(24);
  for (int k = 0; k < 20000; ++k) {
    const double tt = u(-2000, 2000);
    PsoPosition x;
    for (double& c : x) c = u(-1000, 1000);
    const Plan plan = repair_position(x, tt, p.te_max);
    const Plan again = position_to_plan(x, tt);
    for (int j = 0; j < kHorizon; ++j) {
      EXPECT_NEAR(sum4(plan[j]), tt, 1e-9);
      for (int i = 0; i < kWheels; ++i) {
        EXPECT_LE(std::abs(plan[j][i]), p.te_max);
        EXPECT_NEAR(again[j][i], plan[j][i], 1e-9);  // the stored position is the plan
      }
    }
  }
}

std::vector<Wheels> run(MpcGoldenAllocator& a, const std::vector<AllocRequest>& reqs) {
  std::vector<Wheels> out;
  for (const auto& r : reqs) out.push_back(a.allocate(r).tc);
  return out;
}

TEST(Pso, ReproducibleFromSeedAndReset) {
  const VehicleParams p;
  const auto reqs = test::stress_requests(60, 31, p);
  MpcGoldenAllocator a(p), b(p);
  const auto ra = run(a, reqs), rb = run(b, reqs);
  ASSERT_EQ(ra.size(), rb.size());
  EXPECT_EQ(std::memcmp(ra.data(), rb.data(), ra.size() * sizeof(Wheels)), 0);
  a.reset();
  const auto rc = run(a, reqs);
  EXPECT_EQ(std::memcmp(ra.data(), rc.data(), ra.size() * sizeof(Wheels)), 0);
  // Without reset the streams and the warm start continue: a second pass differs.
  const auto rd = run(b, reqs);
  EXPECT_NE(std::memcmp(ra.data(), rd.data(), ra.size() * sizeof(Wheels)), 0);
}

TEST(Pso, DifferentSeedsDiffer) {
  const VehicleParams p;
  const auto reqs = test::realistic_like(40, 32, p);
  PsoConfig c2;
  c2.seed = PsoConfig{}.seed + 1;
  MpcGoldenAllocator a(p), b(p, MpcConfig{}, c2);
  const auto ra = run(a, reqs), rb = run(b, reqs);
  int differ = 0;
  for (std::size_t k = 0; k < ra.size(); ++k) differ += ra[k] != rb[k];
  EXPECT_GT(differ, 20);
}

TEST(Pso, EvaluationsAndRandomWordsPerSolve) {
  const VehicleParams p;
  const auto reqs = test::stress_requests(3, 33, p);
  struct Size {
    int np, ni, nn;
  };
  for (auto [np, ni, nn] : {Size{16, 40, 24}, Size{5, 3, 2}, Size{1, 0, 0}, Size{2, 7, 0}, Size{1, 0, 3}}) {
    PsoConfig c;
    c.particles = np;
    c.gbest_delay = std::min(c.gbest_delay, np);  // the delay is at most the swarm
    c.iterations = ni;
    c.pattern_iterations = nn;
    Pso pso(p, c);
    // Reference lanes, advanced by hand.
    std::uint64_t sm = c.seed;
    std::array<Xoshiro128pp, kPsoDims> ref;
    for (auto& g : ref) g = Xoshiro128pp::from_splitmix(sm);
    EXPECT_EQ(pso.lanes()[0].state(), ref[0].state());
    std::optional<Plan> prev;
    for (const auto& r : reqs) {
      const MpcModel m(r, p);
      int traces = 0;
      const PsoResult res = pso.solve(m, prev, [&](int it, double, const PsoPosition&, const Plan&) {
        EXPECT_EQ(it, traces);
        ++traces;
      });
      prev = res.plan;
      EXPECT_EQ(res.evaluations, np * (ni + nn + 1));
      EXPECT_EQ(traces, ni + nn + 1);
      for (auto& g : ref)
        for (int k = 0; k < np * (ni + nn + 1); ++k) g.next();
      for (int d = 0; d < kPsoDims; ++d) EXPECT_EQ(pso.lanes()[d].state(), ref[d].state()) << d;
    }
  }
}

TEST(Pso, TraceIsMonotoneAndEndsAtTheResult) {
  const VehicleParams p;
  const auto reqs = test::realistic_like(20, 34, p);
  Pso pso(p, PsoConfig{});
  const ScaAllocator sca(p);
  std::optional<Plan> prev;
  for (const auto& r : reqs) {
    const MpcModel m(r, p);
    std::vector<double> costs;
    Plan last{};
    const PsoResult res = pso.solve(m, prev, [&](int, double f, const PsoPosition& x, const Plan& u) {
      costs.push_back(f);
      last = u;
      // The trace's position and plan describe the same point, at the reported cost.
      const Plan back = position_to_plan(x, m.tt());
      for (int j = 0; j < kHorizon; ++j)
        for (int i = 0; i < kWheels; ++i) EXPECT_NEAR(back[j][i], u[j][i], 1e-9);
      EXPECT_EQ(m.cost(u), f);
    });
    for (std::size_t k = 1; k < costs.size(); ++k) EXPECT_LE(costs[k], costs[k - 1]);
    EXPECT_EQ(costs.back(), res.cost);
    EXPECT_EQ(last, res.plan);
    // The warm starts are in the swarm: the result is no worse than any of them.
    Plan s = hold(sca.solve(m.tt(), r.mz_ref));
    EXPECT_LE(res.cost, m.cost(s) + 1e-9 * m.cost(s));
    Plan tp = hold(m.t_prev());
    for (auto& w : tp) project_and_repair(w, m.tt(), p.te_max);
    EXPECT_LE(res.cost, m.cost(tp) + 1e-9 * m.cost(tp));
    if (prev) {
      Plan sh = shift_plan(*prev);
      for (auto& w : sh) project_and_repair(w, m.tt(), p.te_max);
      EXPECT_LE(res.cost, m.cost(sh) + 1e-9 * m.cost(sh));
    }
    prev = res.plan;
  }
}

TEST(Pso, RejectsBadConfig) {
  const VehicleParams p;
  const std::vector<void (*)(PsoConfig&)> bad{
      [](PsoConfig& c) { c.particles = 0; },
      [](PsoConfig& c) { c.iterations = -1; },
      [](PsoConfig& c) { c.vmax_frac = 0.0; },
      [](PsoConfig& c) { c.pattern_iterations = -1; },
      [](PsoConfig& c) { c.pattern_level_iterations = 0; },
      [](PsoConfig& c) { c.pattern_step = 0.0; },
      [](PsoConfig& c) { c.pattern_step = std::numeric_limits<double>::infinity(); },
      [](PsoConfig& c) { c.gbest_delay = -1; },
      [](PsoConfig& c) { c.gbest_delay = c.particles + 1; },
  };
  for (std::size_t k = 0; k < bad.size(); ++k) {
    PsoConfig c;
    bad[k](c);
    EXPECT_THROW(Pso(p, c), std::invalid_argument) << "case " << k;
  }
  EXPECT_NO_THROW(Pso(p, PsoConfig{}));
}

// The swarm part is the same with and without the pattern search (same lanes, same moves), and
// the pattern search only ever replaces the global best by a better point: its result is never
// worse, and on the requests near the friction limit, where the slip penalty's dead zone makes
// the valley narrow, it is better on most of them.
TEST(Pso, PatternSearchOnlyLowersTheSwarmsBest) {
  const VehicleParams p;
  auto reqs = test::realistic_like(60, 37, p);
  const auto more = test::stress_requests(60, 38, p);
  reqs.insert(reqs.end(), more.begin(), more.end());
  PsoConfig off;
  off.pattern_iterations = 0;
  const PsoConfig on;
  ASSERT_GT(on.pattern_iterations, 0);
  Pso a(p, off), b(p, on);
  int lower = 0;
  for (const auto& r : reqs) {
    const MpcModel m(r, p);
    const PsoResult ra = a.solve(m, std::nullopt), rb = b.solve(m, std::nullopt);
    ASSERT_LE(rb.cost, ra.cost);
    lower += rb.cost < ra.cost;
    for (auto* pso : {&a, &b}) pso->reseed();
  }
  EXPECT_GT(lower, static_cast<int>(reqs.size()) / 2);
}

// ---- Independent implementation of the SPECIFICATION block of pso.hpp ----------------------
// Written from the text only (its own basis, repair and loops); the library must agree bit for
// bit, iteration by iteration.
struct SpecPso {
  VehicleParams p;
  PsoConfig c;
  std::array<Xoshiro128pp, 9> lane;

  SpecPso(const VehicleParams& vp, const PsoConfig& pc) : p(vp), c(pc) {
    std::uint64_t sm = c.seed;
    for (auto& g : lane) g = Xoshiro128pp::from_splitmix(sm);
  }

  static Wheels torques(double tt, double a, double b, double cc) {
    return {0.25 * tt + 0.5 * (-a + b - cc), 0.25 * tt + 0.5 * (a + b + cc),
            0.25 * tt + 0.5 * (-a - b + cc), 0.25 * tt + 0.5 * (a - b - cc)};
  }
  static void coords(const Wheels& t, double* out) {
    out[0] = 0.5 * ((t[1] - t[0]) + (t[3] - t[2]));
    out[1] = 0.5 * ((t[0] + t[1]) - (t[2] + t[3]));
    out[2] = 0.5 * ((t[1] - t[0]) + (t[2] - t[3]));
  }
  Plan repair(std::array<double, 9>& x, double tt) const {
    const double te = p.te_max;
    const double recip[5] = {0.0, 1.0, 0.5, 1.0 / 3.0, 0.25};
    Plan u;
    for (int j = 0; j < 3; ++j) {
      Wheels t = torques(tt, x[3 * j], x[3 * j + 1], x[3 * j + 2]);
      for (double& v : t) v = std::min(std::max(v, -te), te);
      for (int pass = 0; pass < 3; ++pass) {
        const double r = tt - ((t[0] + t[1]) + (t[2] + t[3]));
        bool fr[4];
        int n = 0;
        for (int i = 0; i < 4; ++i) {
          fr[i] = (r > 0 && t[i] < te) || (r < 0 && t[i] > -te);
          n += fr[i];
        }
        for (int i = 0; i < 4; ++i)
          if (fr[i]) t[i] = std::min(std::max(t[i] + r * recip[n], -te), te);
      }
      coords(t, &x[3 * j]);
      u[j] = t;
    }
    return u;
  }

  std::vector<double> solve(const MpcModel& m, const std::optional<Plan>& prev, Plan& best) {
    const int P = c.particles;
    const double te = p.te_max, lo = -2 * te, hi = 2 * te, R = 4 * te, vmax = c.vmax_frac * R;
    const double tt = m.tt();
    std::vector<std::array<double, 9>> X(P), V(P), Xb(P);
    std::vector<Plan> U(P), Ub(P);
    std::vector<double> f(P), fb(P);
    for (int q = 0; q < P; ++q)
      for (int d = 0; d < 9; ++d) X[q][d] = lo + R * ((lane[d].next() >> 16) / 65536.0);
    const ScaAllocator sca(p);
    std::optional<Plan> warm[3];
    if (prev) warm[0] = Plan{(*prev)[1], (*prev)[2], (*prev)[2]};
    warm[1] = Plan{m.t_prev(), m.t_prev(), m.t_prev()};
    const Wheels s = sca.solve(tt, m.request().mz_ref);
    warm[2] = Plan{s, s, s};
    for (int q = 0; q < 3 && q < P; ++q)
      if (warm[q])
        for (int j = 0; j < 3; ++j) coords((*warm[q])[j], &X[q][3 * j]);
    // Every evaluation, in order: pbest (iteration 0: always), then the running gbest (the
    // first, then strictly smaller); hist[e] = the gbest position after evaluation e.
    int g = 0;
    double fg = std::numeric_limits<double>::infinity();
    std::vector<std::array<double, 9>> hist;
    std::array<double, 9> G{};   // the running gbest position
    std::array<double, 9> Gs{};  // ... at the end of the previous iteration (gbest_delay 0)
    auto commit = [&](int q, bool first) {
      if (first || f[q] < fb[q]) fb[q] = f[q], Xb[q] = X[q], Ub[q] = U[q];
      if (hist.empty() || fb[q] < fg) fg = fb[q], g = q, G = Xb[q];
      hist.push_back(G);
    };
    auto seen = [&]() { return c.gbest_delay == 0 ? Gs : hist[hist.size() - static_cast<std::size_t>(c.gbest_delay)]; };
    for (int q = 0; q < P; ++q) {
      U[q] = repair(X[q], tt);
      V[q].fill(0.0);
      f[q] = m.cost(U[q]);
      commit(q, true);
    }
    std::vector<double> trace{fg};
    Gs = G;
    for (int it = 1; it <= c.iterations; ++it) {
      for (int q = 0; q < P; ++q) {
        const std::array<double, 9> xg = seen();
        for (int d = 0; d < 9; ++d) {
          const std::uint32_t w = lane[d].next();
          const double r1 = (w >> 16) / 65536.0, r2 = (w & 0xffff) / 65536.0;
          double v = c.inertia * V[q][d] + c.c1 * r1 * (Xb[q][d] - X[q][d]) + c.c2 * r2 * (xg[d] - X[q][d]);
          v = std::min(std::max(v, -vmax), vmax);
          V[q][d] = v;
          X[q][d] = std::min(std::max(X[q][d] + v, lo), hi);
        }
        U[q] = repair(X[q], tt);
        f[q] = m.cost(U[q]);
        commit(q, false);
      }
      trace.push_back(fg);
      Gs = G;
    }
    // Pattern search: moves of one step, +-delta on two of its three coordinates.
    const int pair[3][2] = {{0, 1}, {0, 2}, {1, 2}};
    const double sign[4][2] = {{1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
    int cand = 0;
    for (int n = 0; n < c.pattern_iterations; ++n) {
      double delta = c.pattern_step;
      for (int l = 0; l < n / c.pattern_level_iterations; ++l) delta /= 2;
      for (int q = 0; q < P; ++q) {
        for (auto& g9 : lane) g9.next();
        const int j = cand / 12, k = cand % 12;
        X[q] = seen();
        for (int e = 0; e < 2; ++e) {
          double& xd = X[q][3 * j + pair[k / 4][e]];
          xd = std::min(std::max(xd + sign[k % 4][e] * delta, lo), hi);
        }
        U[q] = repair(X[q], tt);
        f[q] = m.cost(U[q]);
        cand = cand == 35 ? 0 : cand + 1;
        commit(q, false);
      }
      trace.push_back(fg);
      Gs = G;
    }
    best = Ub[g];
    return trace;
  }
};

TEST(Pso, MatchesTheSpecificationBitForBit) {
  const VehicleParams p;
  auto reqs = test::realistic_like(15, 35, p);
  const auto more = test::stress_requests(15, 36, p);
  reqs.insert(reqs.end(), more.begin(), more.end());
  struct Size {
    int particles, iterations, pattern, level, delay;
  };
  for (Size z : {Size{16, 40, 24, 3, 0}, Size{16, 64, 0, 3, 4}, Size{7, 5, 9, 2, 7}, Size{2, 3, 40, 1, 1},
                 Size{8, 22, 20, 3, 4}, Size{8, 22, 20, 3, 0}}) {
    PsoConfig c;
    c.gbest_delay = z.delay;
    c.particles = z.particles;
    c.iterations = z.iterations;
    c.pattern_iterations = z.pattern;
    c.pattern_level_iterations = z.level;
    Pso pso(p, c);
    SpecPso spec(p, c);
    std::optional<Plan> prev;
    for (const auto& r : reqs) {
      const MpcModel m(r, p);
      std::vector<double> got;
      const PsoResult res =
          pso.solve(m, prev, [&](int, double f, const PsoPosition&, const Plan&) { got.push_back(f); });
      Plan best;
      const std::vector<double> want = spec.solve(m, prev, best);
      ASSERT_EQ(got.size(), want.size());
      for (std::size_t k = 0; k < got.size(); ++k) {
        ASSERT_EQ(std::memcmp(&got[k], &want[k], sizeof(double)), 0)
            << "iteration " << k << ": " << got[k] << " vs " << want[k];
      }
      ASSERT_EQ(std::memcmp(&res.plan, &best, sizeof(Plan)), 0);
      prev = res.plan;
    }
  }
}

// The delayed gbest is a different algorithm from the synchronous one (the same lanes, the same
// initial swarm): their results differ on some requests, and neither is worse on most.
TEST(Pso, DelayedGbestChangesTheSearch) {
  const VehicleParams p;
  const auto reqs = test::realistic_like(40, 37, p);
  PsoConfig sync, delayed;
  sync.gbest_delay = 0;
  delayed.gbest_delay = 4;
  Pso a(p, sync), b(p, delayed);
  int differ = 0;
  for (const auto& r : reqs) {
    const MpcModel m(r, p);
    const PsoResult ra = a.solve(m, std::nullopt), rb = b.solve(m, std::nullopt);
    differ += ra.cost != rb.cost;
    EXPECT_EQ(ra.evaluations, rb.evaluations);
  }
  EXPECT_GT(differ, 0);
}

}  // namespace
}  // namespace tva
