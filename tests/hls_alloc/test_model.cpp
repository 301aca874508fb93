// Fixed-point model set-up and cost (hls/alloc/pso_mpc.hpp) against the golden MpcModel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "alloc/csim_allocator.hpp"
#include "alloc/basic_allocators.hpp"
#include "alloc/mpc_model.hpp"
#include "alloc/quality.hpp"

namespace {

using namespace tva;
using namespace tva::hls;
using Cfg = FxConfig;

template <class T>
double lsb() {
  return std::ldexp(1.0, -(T::width - T::i_width));
}

// The request the fixed-point design actually sees, back in double: comparing against the golden
// model of THIS request isolates the design's arithmetic from the payload quantisation.
AllocRequest dequantised(const AllocRequest& r) {
  const FxRequest q = quantise_request<Cfg>(r);
  AllocRequest d;
  for (int i = 0; i < kWheels; ++i) {
    d.kappa[i] = q.kappa[i].to_double();
    d.fz[i] = q.fz[i].to_double();
    d.t_prev[i] = q.t_prev[i].to_double();
  }
  d.mu = q.mu.to_double();
  d.v = q.v.to_double();
  d.mz_ref = q.mz_ref.to_double();
  d.tt = q.tt.to_double();
  return d;
}

// Requests over the whole validated range, plus the realistic ones.
std::vector<AllocRequest> setup_requests() {
  const VehicleParams p{};
  std::vector<AllocRequest> out = realistic_requests(2000, 11, p);
  std::mt19937_64 g(12);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const double fz_max = Cfg::fz_max;
  for (int k = 0; k < 3000; ++k) {
    AllocRequest r;
    for (int i = 0; i < kWheels; ++i) {
      r.kappa[i] = (U(g) - 0.5) * (k % 3 == 0 ? 10.0 : 0.2);
      r.fz[i] = k % 7 == 0 && i == 0 ? 0.0 : U(g) * fz_max;
      r.t_prev[i] = (U(g) - 0.5) * 1200.0;
    }
    r.mu = 0.05 + 1.95 * U(g);
    r.v = k % 5 == 0 ? 0.2 + 2.0 * U(g) : 1.0 + 60.0 * U(g);
    r.mz_ref = (U(g) - 0.5) * 8000.0;
    r.tt = (U(g) - 0.5) * 5000.0;
    out.push_back(r);
  }
  return out;
}

TEST(FxModel, SetupMatchesGolden) {
  const VehicleParams p{};
  double worst_phi = 0, worst_gamma_rel = 0, worst_ck_rel = 0, worst_klim = 0, worst_gain = 0;
  for (const AllocRequest& r0 : setup_requests()) {
    const AllocRequest r = dequantised(r0);
    const MpcModel gm(r, p);
    const FxModel m = setup_model<Cfg>(quantise_request<Cfg>(r));
    for (int i = 0; i < kWheels; ++i) {
      worst_phi = std::max(worst_phi, std::abs(m.phi[i].to_double() - gm.phi()[i]) / lsb<Cfg::PhiT>());
      const double gref = gm.gamma()[i];
      worst_gamma_rel = std::max(worst_gamma_rel, std::abs(m.gamma[i].to_double() - gref) / gref);
      if (gm.ck()[i] > 1000.0) {
        worst_ck_rel = std::max(worst_ck_rel, std::abs(m.ck[i].to_double() - gm.ck()[i]) / gm.ck()[i]);
      }
      const double gain_ref = 0.5 * p.track * kWheelSide[i] * gm.ck()[i] / kTorqueScale;
      worst_gain = std::max(worst_gain, std::abs(m.gain[i].to_double() - gain_ref) / lsb<Cfg::GainT>());
      worst_klim = std::max(worst_klim, std::abs(m.klim[i].to_double() - gm.kappa_lim()[i]) / lsb<Cfg::KlimT>());
    }
    EXPECT_EQ(m.status == 0, gm.status() == AllocStatus::kOk);
  }
  std::printf("[fx_model] worst |Phi - golden| = %.2f LSB (PhiT), |Gamma| rel %.2e, |Ck| rel %.2e, "
              "|gain| %.2f LSB (GainT), |klim| %.2f LSB (KlimT)\n",
              worst_phi, worst_gamma_rel, worst_ck_rel, worst_gain, worst_klim);
  // Bounds (against the golden model of the same quantised request, so these are the design's
  // own arithmetic errors): Phi within 1 LSB (exp unit 1 LSB, rounding of the wider result);
  // Gamma within 2e-3 relative: an 18-bit GammaT with LSB 2^-26 holds the smallest Gamma
  // (~5e-6 /Nm at 4x static load) with ~330 LSB; Ck within 2e-5 relative; the yaw-moment gain
  // within 1.5 LSB (0.5 rounding + Ck's error times its range); klim within 2 LSB (rounding +
  // 1 LSB of the reciprocal).
  EXPECT_LE(worst_phi, 1.0);
  EXPECT_LE(worst_gamma_rel, 2e-3);
  EXPECT_LE(worst_ck_rel, 2e-5);
  EXPECT_LE(worst_gain, 1.5);
  EXPECT_LE(worst_klim, 2.0);
}

// The secant stiffness (prediction_stiffness()): past the friction limit (Fz > 0 and
// |kappa| h > mu, decided here in double from the design's own h: the 44-bit product is exact in
// double) Ck must be the double mu Fz / |kappa| of the same quantised inputs within 2 LSB of CkT
// (1/|kappa| to 1 LSB of InvKappaT = at most mu Fz 2^-24 < 2^-8, plus the final rounding), and
// Kx = Fz h rounded once (0.5 LSB) below it. |kappa| 0.02 .. KappaT's max, mu 0.1 .. 1, loads up
// to fz_max; setup_model()'s ck is the same value.
TEST(FxModel, SecantStiffnessMatchesFormula) {
  std::mt19937_64 g(31);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const double kmax = Cfg::KappaT(8.0).to_double();  // KappaT's max (saturated)
  double worst_sec = 0, worst_kx = 0;
  int past = 0, below = 0;
  for (int k = 0; k < 20000; ++k) {
    FxRequest r = quantise_request<Cfg>(realistic_requests(1, 1000 + k % 7, VehicleParams{})[0]);
    r.mu = Cfg::MuT(0.1 + 0.9 * U(g));
    for (int i = 0; i < kWheels; ++i) {
      // log-uniform |kappa| in [0.02, max], both signs
      const double mag = 0.02 * std::exp(U(g) * std::log(kmax / 0.02));
      r.kappa[i] = Cfg::KappaT(U(g) < 0.5 ? -mag : mag);
      r.fz[i] = Cfg::FzT(k % 11 == 0 ? 0.0 : U(g) * Cfg::fz_max);
    }
    if (k == 0) r.kappa[0] = from_raw<Cfg::KappaT>(-(1LL << (Cfg::KappaT::width - 1)));  // -8
    const FxModel m = setup_model<Cfg>(r);
    for (int i = 0; i < kWheels; ++i) {
      const Cfg::HT h = tyre_h<Cfg>(r.fz[i]);
      const Cfg::CkT ck = prediction_stiffness<Cfg>(r.kappa[i], r.fz[i], r.mu, h);
      ASSERT_EQ(to_raw(ck), to_raw(m.ck[i]));
      const double ak = std::abs(r.kappa[i].to_double());
      const double fz = r.fz[i].to_double(), mu = r.mu.to_double();
      if (fz > 0.0 && ak * h.to_double() > mu) {
        ++past;
        worst_sec = std::max(worst_sec, std::abs(ck.to_double() - mu * fz / ak) / lsb<Cfg::CkT>());
      } else {
        ++below;
        worst_kx = std::max(worst_kx, std::abs(ck.to_double() - fz * h.to_double()) / lsb<Cfg::CkT>());
      }
    }
  }
  std::printf("[fx_model] secant Ck: %d wheels past the friction limit, worst %.3f LSB (CkT); Kx: %d wheels, "
              "worst %.3f LSB\n", past, worst_sec, below, worst_kx);
  EXPECT_GT(past, 10000);
  EXPECT_GT(below, 1000);
  EXPECT_LE(worst_sec, 2.0);
  EXPECT_LE(worst_kx, 0.5);
}

TEST(FxModel, CostMatchesGoldenOnRandomPlans) {
  const VehicleParams p{};
  std::mt19937_64 g(21);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const auto reqs = realistic_requests(1000, 22, p);
  double worst_rel = 0.0, sum_rel = 0.0;
  int n = 0;
  for (const AllocRequest& r0 : reqs) {
    const AllocRequest r = dequantised(r0);
    const MpcModel gm(r, p);
    const FxModel m = setup_model<Cfg>(quantise_request<Cfg>(r));
    for (int k = 0; k < 8; ++k) {
      // A feasible plan near the SCA allocation, made feasible by the fixed-point repair.
      FxPlan u;
      Cfg::PosT x[Cfg::dims];
      for (int d = 0; d < Cfg::dims; ++d) x[d] = Cfg::PosT(U(g) * (k < 4 ? 100.0 : 800.0));
      repair_position<Cfg>(m.tt_c, x, u);
      Plan gu;
      for (int j = 0; j < kHorizon; ++j)
        for (int i = 0; i < kWheels; ++i) gu[j][i] = u.t[j][i].to_double();
      const double jg = gm.cost(gu);
      const double jf = cost<Cfg>(m, u).to_double();
      const double rel = std::abs(jf - jg) / std::max(jg, 1.0);
      worst_rel = std::max(worst_rel, rel);
      sum_rel += rel;
      ++n;
    }
  }
  std::printf("[fx_model] cost vs golden on %d random plans: worst rel %.2e, mean rel %.2e\n", n,
              worst_rel, sum_rel / n);
  // The model coefficients are good to ~1e-4 relative (Gamma ~2e-4 at realistic loads, 18-bit
  // gains and M = g G); x(k+j) and Mz(k+j) are exact from them (response form); the tracking term
  // q (Mz_ref - Mz)^2 of a far-off random plan amplifies the yaw-moment error by
  // Mz / (Mz_ref - Mz). Measured: worst 1.15e-3, mean 1.37e-4 (slip_frac 18; 2.1e-3 / 1.6e-4 at
  // 16, where the dead zone of the few plans that reach it is coarser).
  EXPECT_LE(worst_rel, 2e-3);
  EXPECT_LE(sum_rel / n, 2e-4);
}

TEST(FxModel, RepairSumsExactlyAndStaysInBox) {
  std::mt19937_64 g(31);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const double te = VehicleParams{}.te_max;
  for (int k = 0; k < 200000; ++k) {
    const Cfg::TotalT tt(U(g) * 4.0 * te);
    Cfg::PosT x[Cfg::dims];
    for (int d = 0; d < Cfg::dims; ++d) x[d] = Cfg::PosT(U(g) * 2.0 * te);
    FxPlan u;
    repair_position<Cfg>(tt, x, u);
    for (int j = 0; j < kHorizon; ++j) {
      ac_fixed<24, 14, true> s = 0;
      for (int i = 0; i < kWheels; ++i) {
        ASSERT_LE(std::abs(u.t[j][i].to_double()), te);
        s += u.t[j][i];
      }
      ASSERT_EQ(s, tt) << "step " << j << " case " << k;
    }
  }
}

TEST(FxModel, ScaWarmStartMatchesGolden) {
  const VehicleParams p{};
  const ScaAllocator sca(p);
  std::mt19937_64 g(41);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 20000; ++k) {
    AllocRequest r = realistic_requests(1, 42 + k % 3, p)[0];
    r.tt = U(g) * 2100.0;
    r.mz_ref = U(g) * 12000.0;
    const FxModel m = setup_model<Cfg>(quantise_request<Cfg>(r));
    const Cfg::TorqueT* t = m.sca;  // set-up output: sca_allocation(tt_c, mz_ref)
    const Wheels ref = sca.solve(clamp_total(r.tt, p).tt, r.mz_ref);
    for (int i = 0; i < kWheels; ++i) worst = std::max(worst, std::abs(t[i].to_double() - ref[i]));
  }
  std::printf("[fx_model] SCA warm start: worst |T - golden| = %.4f Nm\n", worst);
  EXPECT_LE(worst, 0.02);  // Mz_ref quantum 1/16 Nm x Re/(2d) plus two roundings
}

}  // namespace
