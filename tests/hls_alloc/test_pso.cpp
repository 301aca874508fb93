// The fixed-point PSO-MPC allocator (hls/alloc) end to end, through the mpc_csim adapter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "alloc/csim_allocator.hpp"
#include "alloc/csim_quality.hpp"
#include "alloc/mpc_allocators.hpp"
#include "alloc/quality.hpp"
#include "closed_loop.hpp"
#include "report.hpp"
#include "scenario.hpp"

namespace {

using namespace tva;
using namespace tva::hls;
using Cfg = FxConfig;

const double kTorqueLsb = std::ldexp(1.0, -Cfg::torque_frac_bits);

Plan to_plan(const FxPlan& u) {
  Plan p;
  for (int j = 0; j < kHorizon; ++j)
    for (int i = 0; i < kWheels; ++i) p[j][i] = u.t[j][i].to_double();
  return p;
}

// |Tc| <= Te_max and |sum Tc - clamp(Tt)| <= one torque LSB; status as clamp_total's.
void expect_contract(const AllocRequest& r, const AllocResponse& a, const VehicleParams& p, std::size_t k) {
  double s = 0.0;
  for (double t : a.tc) {
    ASSERT_LE(std::abs(t), p.te_max) << "request " << k;
    s += t;
  }
  const ClampedTotal c = clamp_total(r.tt, p);
  ASSERT_LE(std::abs(s - c.tt), kTorqueLsb) << "request " << k << " tt " << r.tt;
  if (std::abs(std::abs(r.tt) - max_total_torque(p)) > kTorqueLsb) {
    ASSERT_EQ(a.status, c.status) << "request " << k;
  }
}

// One sequence as in the closed loop (each allocator reset at its start, warm starts carried
// from request to request). Appends the gaps 100 (J_fx - J_golden) / J_golden, J_fx being the
// fixed-point plan's cost evaluated in double by the golden MpcModel.
void run_sequence(const std::vector<AllocRequest>& reqs, std::vector<double>& gaps) {
  const VehicleParams p{};
  MpcGoldenAllocator gold(p);
  CsimAllocator fx;
  for (std::size_t k = 0; k < reqs.size(); ++k) {
    const AllocRequest& r = reqs[k];
    gold.allocate(r);
    const AllocResponse a = fx.allocate(r);
    expect_contract(r, a, p, k);
    const MpcModel m(r, p);
    const Plan u = to_plan(fx.core().last_plan());
    for (int i = 0; i < kWheels; ++i) ASSERT_EQ(u[0][i], a.tc[i]);
    const double jf = m.cost(u), jg = gold.last().cost;
    gaps.push_back(100.0 * (jf - jg) / std::max(jg, kQualityMinDenominator));
  }
}

// The requests of a closed-loop run of `scenario` with mpc_golden, in order.
std::vector<AllocRequest> closed_loop_requests(const char* scenario) {
  return run_one(scenario_by_name(scenario), "mpc_golden", PsoConfig{}, ControlParams{}, true).requests;
}

TEST(FxPso, CostGapToGoldenPso) {
  const VehicleParams p{};
  std::vector<double> gaps;
  std::size_t n_loop = 0;
  for (const char* sc : {"dlc_mu0.8_80kmh", "dlc_mu0.3_60kmh"}) {
    const auto reqs = closed_loop_requests(sc);
    ASSERT_GE(reqs.size(), 1400u) << sc;
    n_loop += reqs.size();
    std::vector<double> g;
    run_sequence(reqs, g);
    std::vector<double> s = g;
    std::printf("[fx_pso] %-16s %5zu requests: gap median %.4f %%  p99 %.4f %%  max %.4f %%\n", sc,
                s.size(), median(s), percentile_nearest_rank(s, 99.0), *std::max_element(s.begin(), s.end()));
    gaps.insert(gaps.end(), g.begin(), g.end());
  }
  const std::size_t n_real = 10000 - std::min<std::size_t>(n_loop, 10000);
  {
    std::vector<double> g;
    run_sequence(realistic_requests(std::max<std::size_t>(n_real, 7000), 7, p), g);
    std::printf("[fx_pso] realistic        %5zu requests: gap median %.4f %%  p99 %.4f %%  max %.4f %%\n",
                g.size(), median(g), percentile_nearest_rank(g, 99.0), *std::max_element(g.begin(), g.end()));
    gaps.insert(gaps.end(), g.begin(), g.end());
  }
  ASSERT_GE(gaps.size(), 10000u);
  const double med = median(gaps), p99 = percentile_nearest_rank(gaps, 99.0);
  std::printf("[fx_pso] all              %5zu requests: gap median %.4f %%  p99 %.4f %%  min %.4f %%  max %.4f %%\n",
              gaps.size(), med, p99, *std::min_element(gaps.begin(), gaps.end()),
              *std::max_element(gaps.begin(), gaps.end()));
  EXPECT_LE(med, kFxTargetMedianPct);
  EXPECT_LE(p99, kFxTargetP99Pct);
}

TEST(FxPso, Deterministic) {
  const VehicleParams p{};
  const auto reqs = realistic_requests(60, 71, p);
  CsimAllocator a, b;
  std::vector<AllocResponse> first;
  for (const auto& r : reqs) {
    const AllocResponse x = a.allocate(r), y = b.allocate(r);
    for (int i = 0; i < kWheels; ++i) ASSERT_EQ(x.tc[i], y.tc[i]);
    ASSERT_EQ(a.core().last_cost(), b.core().last_cost());
    first.push_back(x);
  }
  // reset() gives the same sequence again; the warm start makes the second solve differ from a
  // cold one.
  a.reset();
  for (std::size_t k = 0; k < reqs.size(); ++k) {
    const AllocResponse x = a.allocate(reqs[k]);
    for (int i = 0; i < kWheels; ++i) ASSERT_EQ(x.tc[i], first[k].tc[i]) << k;
  }
  CsimAllocator cold;
  bool any_diff = false;
  for (int k = 0; k < 5; ++k) {
    cold.reset();
    const AllocResponse x = cold.allocate(reqs[static_cast<std::size_t>(k) + 1]);
    for (int i = 0; i < kWheels; ++i) any_diff |= x.tc[i] != first[static_cast<std::size_t>(k) + 1].tc[i];
  }
  EXPECT_TRUE(any_diff);
}

TEST(FxPso, ContractOnHostileRequests) {
  const VehicleParams p{};
  std::mt19937_64 g(81);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  CsimAllocator fx;
  for (std::size_t k = 0; k < 300; ++k) {
    AllocRequest r;
    for (int i = 0; i < kWheels; ++i) {
      r.kappa[i] = (U(g) - 0.5) * (k % 2 ? 10.0 : 0.1);
      r.fz[i] = k % 5 == 0 ? 0.0 : U(g) * Cfg::fz_max;
      r.t_prev[i] = (U(g) - 0.5) * 3000.0;
    }
    r.mu = 0.01 + 1.99 * U(g);
    r.v = k % 3 == 0 ? 0.01 + U(g) : 1.0 + 100.0 * U(g);
    r.mz_ref = (U(g) - 0.5) * 1e5;
    r.tt = (U(g) - 0.5) * (k % 4 == 0 ? 1e6 : 4100.0);
    expect_contract(r, fx.allocate(r), p, k);
  }
}

TEST(FxPso, TotalClampedStatus) {
  const VehicleParams p{};
  CsimAllocator fx;
  AllocRequest r = realistic_requests(1, 91, p)[0];
  r.tt = 3000.0;
  AllocResponse a = fx.allocate(r);
  EXPECT_EQ(a.status, AllocStatus::kTotalClamped);
  for (double t : a.tc) EXPECT_EQ(t, p.te_max);
  r.tt = -1e9;
  a = fx.allocate(r);
  EXPECT_EQ(a.status, AllocStatus::kTotalClamped);
  for (double t : a.tc) EXPECT_EQ(t, -p.te_max);
  r.tt = 100.0;
  EXPECT_EQ(fx.allocate(r).status, AllocStatus::kOk);
}

TEST(FxPso, AdapterRejectsBadRequests) {
  const VehicleParams p{};
  CsimAllocator fx;
  EXPECT_EQ(fx.name(), "mpc_csim");
  const AllocRequest good = realistic_requests(1, 95, p)[0];
  EXPECT_NO_THROW(fx.allocate(good));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<AllocRequest> bad(8, good);
  bad[0].kappa[2] = nan;
  bad[1].v = 0.0;
  bad[2].v = -3.0;
  bad[3].fz[1] = -1.0;
  bad[4].fz[0] = 1e6;
  bad[5].mu = 0.0;
  bad[6].mu = 2.5;
  bad[7].tt = inf;
  for (std::size_t k = 0; k < bad.size(); ++k) EXPECT_THROW(fx.allocate(bad[k]), BadRequest) << k;
  // A spinning wheel is valid input: saturated to the protocol's slip range, not refused.
  AllocRequest spin = good, at_sat = good;
  spin.kappa = {6.0, -40.0, kRequestKappaSat, 0.3};
  at_sat.kappa = {kRequestKappaSat, -kRequestKappaSat, kRequestKappaSat, kRequestKappaSat};
  const FxRequest qs = quantise_request<FxConfig>(spin), qa = quantise_request<FxConfig>(at_sat);
  for (int i = 0; i < kWheels; ++i) EXPECT_EQ(to_raw(qs.kappa[i]), to_raw(qa.kappa[i])) << i;
  EXPECT_EQ(to_raw(qs.kappa[0]), static_cast<std::uint64_t>(FxConfig::kappa_sat_raw));
  CsimAllocator a, b;
  const AllocResponse ra = a.allocate(spin), rb = b.allocate(at_sat);
  EXPECT_EQ(ra.tc, rb.tc);
}

}  // namespace
