// tva_setup (rtl/setup) against setup_model() of hls/alloc/pso_mpc.hpp: every field of FxModelT
// bit for bit (with the response form gm, mc, xs, mzx), done_o exactly hls::setup_cycles() edges after the start (edge 1 = the request
// register), outputs held until the next start. Requests: realistic ones (quality.hpp), random
// ones over the validated range, raw bit patterns over the whole payload types, wheels on both
// sides of the friction limit of the secant stiffness (prediction_stiffness()), and edge cases
// (loads 0 and max, speeds 0 / below the model minimum / max, mu 0 and max, kappa extremes,
// Tt and t_prev beyond their limits, y on both sides of the series switch, Mz_ref extremes).
// Requests follow one another back to back (start right after done_o) or after idle gaps, and
// start_i is also pulsed while a set-up runs (it must be ignored).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iterator>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "Vtva_setup.h"
#include "alloc/csim_allocator.hpp"
#include "alloc/cycle_model.hpp"
#include "alloc/pso_mpc.hpp"
#include "alloc/quality.hpp"
#include "rtl_sim.hpp"

namespace {

using namespace tva;
using namespace tva::hls;
using Cfg = FxConfig;
using tva::rtl::bits_of;
using tva::rtl::set_bits;
using tva::rtl::sext;


// A field of the model as raw patterns, for the comparison and the message.
struct Field {
  std::string name;
  int width;
  bool is_signed;
  double lsb;
};

template <class T>
Field field(const std::string& name) {
  return Field{name, T::width, T::sign, std::ldexp(1.0, -(T::width - T::i_width))};
}

std::string describe(const FxRequest& r) {
  char buf[1024];
  int n = std::snprintf(buf, sizeof buf, "request: mu %.6f v %.6f mz_ref %.4f tt %.4f", r.mu.to_double(),
                        r.v.to_double(), r.mz_ref.to_double(), r.tt.to_double());
  for (int i = 0; i < kWheels; ++i) {
    n += std::snprintf(buf + n, sizeof buf - n, " | w%d kappa %.6f (0x%llx) fz %.4f t_prev %.4f", i,
                       r.kappa[i].to_double(), static_cast<unsigned long long>(to_raw(r.kappa[i])),
                       r.fz[i].to_double(), r.t_prev[i].to_double());
  }
  return std::string(buf, static_cast<std::size_t>(n));
}

class SetupBench {
 public:
  SetupBench() : sim_("setup") {
    sim_->start_i = 0;
    sim_.reset();
  }

  // Drives the request fields (they are sampled only at an accepted start).
  void drive(const FxRequest& r) {
    for (int i = 0; i < kWheels; ++i) {
      set_bits(sim_->kappa_i, i * Cfg::KappaT::width, Cfg::KappaT::width, to_raw(r.kappa[i]));
      set_bits(sim_->fz_i, i * Cfg::FzT::width, Cfg::FzT::width, to_raw(r.fz[i]));
      set_bits(sim_->tprev_i, i * Cfg::TorqueT::width, Cfg::TorqueT::width, to_raw(r.t_prev[i]));
    }
    set_bits(sim_->mu_i, 0, Cfg::MuT::width, to_raw(r.mu));
    set_bits(sim_->v_i, 0, Cfg::SpeedT::width, to_raw(r.v));
    set_bits(sim_->mzref_i, 0, Cfg::MzRefT::width, to_raw(r.mz_ref));
    set_bits(sim_->tt_i, 0, Cfg::TotalT::width, to_raw(r.tt));
  }

  // Compares every output field with m; on the first difference reports it and returns false.
  bool compare(const FxModel& m, const FxRequest& r, const char* when) {
    bool ok = true;
    auto check = [&](const Field& f, int wheel, std::uint64_t got, std::uint64_t want) {
      if (!ok || got == want) return;
      ok = false;
      const double g = f.is_signed ? static_cast<double>(sext(got, f.width)) : static_cast<double>(got);
      const double w = f.is_signed ? static_cast<double>(sext(want, f.width)) : static_cast<double>(want);
      ADD_FAILURE() << "first difference " << when << " at cycle " << sim_.cycle() << ": " << f.name
                    << (wheel >= 0 ? " wheel " + std::to_string(wheel) : std::string()) << ": rtl 0x"
                    << std::hex << got << " (" << g * f.lsb << "), C++ 0x" << want << std::dec << " ("
                    << w * f.lsb << ")\n  " << describe(r);
    };
    for (int i = 0; i < kWheels; ++i) {
      check(field<Cfg::PhiT>("phi"), i, bits_of(sim_->phi_o, i * Cfg::PhiT::width, Cfg::PhiT::width), to_raw(m.phi[i]));
      check(field<Cfg::GammaT>("gamma"), i, bits_of(sim_->gamma_o, i * Cfg::GammaT::width, Cfg::GammaT::width),
            to_raw(m.gamma[i]));
      check(field<Cfg::GainT>("gain"), i, bits_of(sim_->gain_o, i * Cfg::GainT::width, Cfg::GainT::width),
            to_raw(m.gain[i]));
      check(field<Cfg::KlimT>("klim"), i, bits_of(sim_->klim_o, i * Cfg::KlimT::width, Cfg::KlimT::width),
            to_raw(m.klim[i]));
      check(field<Cfg::KappaT>("x0"), i, bits_of(sim_->x0_o, i * Cfg::KappaT::width, Cfg::KappaT::width),
            to_raw(m.x0[i]));
      check(field<Cfg::CkT>("ck"), i, bits_of(sim_->ck_o, i * Cfg::CkT::width, Cfg::CkT::width), to_raw(m.ck[i]));
      check(field<Cfg::TorqueT>("t_prev"), i, bits_of(sim_->tprev_o, i * Cfg::TorqueT::width, Cfg::TorqueT::width),
            to_raw(m.t_prev[i]));
      check(field<Cfg::TorqueT>("sca"), i, bits_of(sim_->sca_o, i * Cfg::TorqueT::width, Cfg::TorqueT::width),
            to_raw(m.sca[i]));
    }
    // Response form, step-major: element (k, i) of a [steps][wheels] field at (k * kWheels + i).
    for (int k = 0; k < kHorizon; ++k) {
      char ks[16];
      std::snprintf(ks, sizeof ks, "[%d]", k);
      for (int i = 0; i < kWheels; ++i) {
        const int e = k * kWheels + i;
        if (k < kHorizon - 1) {
          check(field<Cfg::GmT>(std::string("gm") + ks), i, bits_of(sim_->gm_o, e * Cfg::GmT::width, Cfg::GmT::width),
                to_raw(m.gm[k][i]));
        }
        check(field<Cfg::MCoefT>(std::string("mc") + ks), i, bits_of(sim_->mc_o, e * Cfg::MCoefT::width, Cfg::MCoefT::width),
              to_raw(m.mc[k][i]));
        check(field<Cfg::XAccT>(std::string("xs") + ks), i, bits_of(sim_->xs_o, e * Cfg::XAccT::width, Cfg::XAccT::width),
              to_raw(m.xs[k][i]));
      }
      check(field<Cfg::MzAccT>(std::string("mzx") + ks), -1, bits_of(sim_->mzx_o, k * Cfg::MzAccT::width, Cfg::MzAccT::width),
            to_raw(m.mzx[k]));
    }
    check(field<Cfg::TotalT>("tt_c"), -1, bits_of(sim_->ttc_o, 0, Cfg::TotalT::width), to_raw(m.tt_c));
    check(field<Cfg::MzT>("mzr"), -1, bits_of(sim_->mzr_o, 0, Cfg::MzT::width), to_raw(m.mzr));
    check(field<Cfg::InvSpeedT>("inv_v"), -1, bits_of(sim_->inv_v_o, 0, Cfg::InvSpeedT::width), to_raw(m.inv_v));
    check(Field{"status", Cfg::StatusT::width, false, 1.0}, -1, bits_of(sim_->status_o, 0, Cfg::StatusT::width),
          static_cast<std::uint64_t>(m.status.to_uint()));
    return ok;
  }

  // One request: start (edge 1), wait for done_o counting edges, compare. `gap` idle cycles follow
  // (outputs re-checked after them); `poke` pulses start_i with other fields while running.
  // Returns false on the first failure.
  bool run(const FxRequest& r, int gap, bool poke, std::mt19937_64& g) {
    const FxModel m = setup_model<Cfg>(r);
    drive(r);
    sim_->start_i = 1;
    sim_.tick();  // edge 1: the request register
    // The previous model is still on the outputs after the edge that samples the next start.
    if (have_prev_ && !compare(prev_model_, prev_req_, "at the next start edge")) return false;
    sim_->start_i = 0;
    int edges = 1;
    std::uniform_int_distribution<std::uint64_t> bits(0, ~0ull);
    while (!sim_->done_o) {
      if (poke) {
        // Garbage fields and start_i while the set-up runs: must be ignored.
        for (int i = 0; i < kWheels; ++i) {
          set_bits(sim_->kappa_i, i * Cfg::KappaT::width, Cfg::KappaT::width, bits(g));
          set_bits(sim_->fz_i, i * Cfg::FzT::width, Cfg::FzT::width, bits(g));
        }
        set_bits(sim_->v_i, 0, Cfg::SpeedT::width, bits(g));
        set_bits(sim_->tt_i, 0, Cfg::TotalT::width, bits(g));
        sim_->start_i = (bits(g) & 1) != 0;
      }
      sim_.tick();
      ++edges;
      if (edges > 4 * setup_cycles()) {
        ADD_FAILURE() << "done_o never came (" << edges << " edges)\n  " << describe(r);
        return false;
      }
    }
    sim_->start_i = 0;
    if (edges != setup_cycles()) {
      ADD_FAILURE() << "done_o after " << edges << " edges, expected setup_cycles() = " << setup_cycles()
                    << " (cycle " << sim_.cycle() << ")\n  " << describe(r);
      return false;
    }
    if (!compare(m, r, "at done_o")) return false;
    ++compared_;
    if (gap > 0) {
      sim_.tick();
      if (sim_->done_o) {
        ADD_FAILURE() << "done_o longer than one cycle (cycle " << sim_.cycle() << ")";
        return false;
      }
      sim_.ticks(gap - 1);
      if (!compare(m, r, "after idle cycles")) return false;
    }
    prev_model_ = m;
    prev_req_ = r;
    have_prev_ = true;
    return true;
  }

  // Runs a list of requests: back to back, with gaps, with pokes (from the seed).
  int run_all(const std::vector<FxRequest>& reqs, std::uint64_t seed) {
    std::mt19937_64 g(seed);
    std::uniform_int_distribution<int> mode(0, 9);
    for (const FxRequest& r : reqs) {
      const int k = mode(g);
      const int gap = k < 5 ? 0 : k - 4;  // half back to back, others 1..5 idle cycles
      const bool poke = k == 9 || k == 0;
      if (!run(r, gap, poke, g)) break;
    }
    return compared_;
  }

  std::uint64_t cycles() const { return sim_.cycle(); }

 private:
  tva::rtl::Sim<Vtva_setup> sim_;
  FxModel prev_model_{};
  FxRequest prev_req_{};
  bool have_prev_ = false;
  int compared_ = 0;
};

FxRequest quantised(const AllocRequest& r) { return quantise_request<Cfg>(r); }

// Random requests over the validated range (as tests/hls_alloc/test_model.cpp), a few beyond it.
std::vector<FxRequest> random_requests(int n, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::vector<FxRequest> out;
  for (int k = 0; k < n; ++k) {
    AllocRequest r;
    for (int i = 0; i < kWheels; ++i) {
      r.kappa[i] = (U(g) - 0.5) * (k % 3 == 0 ? 10.0 : 0.2);
      r.fz[i] = k % 7 == 0 && i == k % 4 ? 0.0 : U(g) * Cfg::fz_max;
      r.t_prev[i] = (U(g) - 0.5) * 1200.0;
    }
    r.mu = 0.05 + 1.95 * U(g);
    r.v = k % 5 == 0 ? 2.0 * U(g) : 1.0 + 60.0 * U(g);
    r.mz_ref = (U(g) - 0.5) * 8000.0;
    r.tt = (U(g) - 0.5) * 5000.0;
    out.push_back(quantised(r));
  }
  return out;
}

// Raw bit patterns over every field's whole type.
std::vector<FxRequest> raw_requests(int n, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::vector<FxRequest> out;
  for (int k = 0; k < n; ++k) {
    FxRequest r;
    for (int i = 0; i < kWheels; ++i) {
      r.kappa[i] = from_raw<Cfg::KappaT>(static_cast<long long>(g()));
      r.fz[i] = from_raw<Cfg::FzT>(static_cast<long long>(g()));
      r.t_prev[i] = from_raw<Cfg::TorqueT>(static_cast<long long>(g()));
    }
    r.mu = from_raw<Cfg::MuT>(static_cast<long long>(g()));
    r.v = from_raw<Cfg::SpeedT>(static_cast<long long>(g()));
    r.mz_ref = from_raw<Cfg::MzRefT>(static_cast<long long>(g()));
    r.tt = from_raw<Cfg::TotalT>(static_cast<long long>(g()));
    out.push_back(r);
  }
  return out;
}

template <class T>
T max_val() {
  T t;
  t.template set_val<AC_VAL_MAX>();
  return t;
}
template <class T>
T min_val() {
  T t;
  t.template set_val<AC_VAL_MIN>();
  return t;
}
template <class T>
T lsb_val() {
  return from_raw<T>(1);
}

// Edge cases, each applied to a few realistic base requests.
std::vector<FxRequest> edge_requests() {
  const VehicleParams p{};
  const std::vector<AllocRequest> base = realistic_requests(6, 77, p);
  std::vector<FxRequest> out;
  const auto te = from_raw<Cfg::TorqueT>(Cfg::te_max_raw);
  const auto tt_max = from_raw<Cfg::TotalT>(Cfg::tt_max_raw);
  const auto v_min = from_raw<Cfg::SpeedT>(Cfg::v_min_raw);
  for (const AllocRequest& b : base) {
    const FxRequest q = quantised(b);
    auto add = [&](auto&& edit) {
      FxRequest r = q;
      edit(r);
      out.push_back(r);
    };
    // loads
    add([](FxRequest& r) { for (auto& f : r.fz) f = 0; });
    add([](FxRequest& r) { r.fz[1] = 0; r.fz[2] = 0; });
    add([](FxRequest& r) { for (auto& f : r.fz) f = max_val<Cfg::FzT>(); });
    add([](FxRequest& r) { for (auto& f : r.fz) f = lsb_val<Cfg::FzT>(); });
    add([](FxRequest& r) { for (auto& f : r.fz) f = Cfg::FzT(Cfg::fz_max); });
    // speeds
    add([](FxRequest& r) { r.v = 0; });
    add([](FxRequest& r) { r.v = lsb_val<Cfg::SpeedT>(); });
    add([&](FxRequest& r) { r.v = from_raw<Cfg::SpeedT>(Cfg::v_min_raw - 1); });
    add([&](FxRequest& r) { r.v = v_min; });
    add([&](FxRequest& r) { r.v = from_raw<Cfg::SpeedT>(Cfg::v_min_raw + 1); });
    add([](FxRequest& r) { r.v = Cfg::SpeedT(0.5); });
    add([](FxRequest& r) { r.v = max_val<Cfg::SpeedT>(); });
    // friction
    add([](FxRequest& r) { r.mu = 0; });
    add([](FxRequest& r) { r.mu = max_val<Cfg::MuT>(); });
    add([](FxRequest& r) { r.mu = Cfg::MuT(2.0); });
    // slip
    add([](FxRequest& r) { for (auto& k : r.kappa) k = max_val<Cfg::KappaT>(); });
    add([](FxRequest& r) { for (auto& k : r.kappa) k = min_val<Cfg::KappaT>(); });
    add([](FxRequest& r) { r.kappa[0] = Cfg::KappaT(5.0); r.kappa[1] = Cfg::KappaT(-5.0);
                           r.kappa[2] = Cfg::KappaT(-1.0); r.kappa[3] = 0; });
    add([](FxRequest& r) { for (auto& k : r.kappa) k = Cfg::KappaT(-1.0); });
    // total torque around +-4 Te_max (status 1 beyond)
    for (int d = -1; d <= 1; ++d) {
      add([&](FxRequest& r) { r.tt = from_raw<Cfg::TotalT>(Cfg::tt_max_raw + d); });
      add([&](FxRequest& r) { r.tt = from_raw<Cfg::TotalT>(-Cfg::tt_max_raw + d); });
    }
    add([](FxRequest& r) { r.tt = max_val<Cfg::TotalT>(); });
    add([](FxRequest& r) { r.tt = min_val<Cfg::TotalT>(); });
    add([](FxRequest& r) { r.tt = 0; });
    add([&](FxRequest& r) { r.tt = tt_max; });
    // t_prev beyond +-Te_max
    for (int d = -1; d <= 1; ++d) {
      add([&](FxRequest& r) { for (auto& t : r.t_prev) t = from_raw<Cfg::TorqueT>(Cfg::te_max_raw + d); });
      add([&](FxRequest& r) { for (auto& t : r.t_prev) t = from_raw<Cfg::TorqueT>(-Cfg::te_max_raw + d); });
    }
    add([](FxRequest& r) { r.t_prev[0] = max_val<Cfg::TorqueT>(); r.t_prev[1] = min_val<Cfg::TorqueT>();
                           r.t_prev[2] = 0; });
    add([&](FxRequest& r) { for (auto& t : r.t_prev) t = te; });
    // yaw moment extremes, alone and with Tt near its limits (room 0 for the SCA)
    add([](FxRequest& r) { r.mz_ref = max_val<Cfg::MzRefT>(); });
    add([](FxRequest& r) { r.mz_ref = min_val<Cfg::MzRefT>(); });
    add([](FxRequest& r) { r.mz_ref = 0; });
    add([](FxRequest& r) { r.mz_ref = lsb_val<Cfg::MzRefT>(); });
    add([](FxRequest& r) { r.mz_ref = -lsb_val<Cfg::MzRefT>(); });
    add([&](FxRequest& r) { r.mz_ref = max_val<Cfg::MzRefT>(); r.tt = tt_max; });
    add([&](FxRequest& r) { r.mz_ref = min_val<Cfg::MzRefT>(); r.tt = min_val<Cfg::TotalT>(); });
    add([](FxRequest& r) { r.mz_ref = Cfg::MzRefT(1000.0); r.tt = Cfg::TotalT(1990.0); });
    add([](FxRequest& r) { r.mz_ref = Cfg::MzRefT(-1000.0); r.tt = Cfg::TotalT(-1990.0); });
    // largest |X_j| and |MzX_j|: extreme slips whose g_i X_{j,i} all have one sign (gain sign =
    // wheel side), maximal loads, Phi near 1 (fast) and near 0 (slow)
    for (int sgn = -1; sgn <= 1; sgn += 2) {
      for (const double v : {0.0, 255.0}) {
        add([&](FxRequest& r) {
          for (int i = 0; i < kWheels; ++i) {
            r.kappa[i] = (kWheelSide[i] * sgn > 0.0) ? max_val<Cfg::KappaT>() : min_val<Cfg::KappaT>();
            r.fz[i] = max_val<Cfg::FzT>();
          }
          r.v = Cfg::SpeedT(v);
        });
      }
    }
    // everything at once
    add([](FxRequest& r) {
      for (auto& f : r.fz) f = max_val<Cfg::FzT>();
      for (auto& k : r.kappa) k = max_val<Cfg::KappaT>();
      r.v = 0;
      r.mu = max_val<Cfg::MuT>();
    });
    add([](FxRequest& r) {
      for (auto& f : r.fz) f = lsb_val<Cfg::FzT>();
      for (auto& k : r.kappa) k = min_val<Cfg::KappaT>();
      r.v = max_val<Cfg::SpeedT>();
      r.mu = 0;
    });
  }
  return out;
}

// y = a Ts of setup_model() for one wheel (the same expressions), to place requests on both
// sides of the series switch y = 2^small_y_log2.
Cfg::YT y_of(const FxRequest& r, int i) {
  using C = Cfg;
  const auto v_min = from_raw<C::SpeedT>(C::v_min_raw);
  const C::SpeedT v = r.v < v_min ? v_min : r.v;
  const C::InvSpeedT inv_v = fxm::recip<C::InvSpeedT>(v);
  const ac_fixed<2, 2, false> one = 1;
  const C::CkT ck = prediction_stiffness<C>(r.kappa[i], r.fz[i], r.mu, tyre_h<C>(r.fz[i]));
  const C::ATsCoefT coef = from_raw<C::ATsC1T>(C::ats_c1_raw) + from_raw<C::ATsC2T>(C::ats_c2_raw) * (r.kappa[i] + one);
  return C::YT(coef * ck * inv_v);
}

// Whether wheel i of r is past the linear tyre's friction limit (the secant branch of
// prediction_stiffness(): Fz > 0 and |kappa| h > mu; the double product is exact, 44 bits).
bool past_limit(const FxRequest& r, int i) {
  const double h = tyre_h<Cfg>(r.fz[i]).to_double();
  return r.fz[i] != 0 && std::abs(r.kappa[i].to_double()) * h > r.mu.to_double();
}

// Requests for the secant stiffness: |kappa| from 0.02 to KappaT's max (both signs, and the
// minimum -8), mu 0.1 .. 1, several loads; and wheels on both sides of the friction limit
// |kappa| h = mu (the kappa raw where the exact test switches, found by bisection, and its
// neighbours).
std::vector<FxRequest> secant_requests() {
  std::vector<FxRequest> out;
  const FxRequest base = quantised(realistic_requests(1, 9, VehicleParams{})[0]);
  const double loads[] = {300.0, 1500.0, 4000.0, 8000.0, Cfg::fz_max};
  const double mus[] = {0.1, 0.3, 0.55, 0.8, 1.0};
  const double slips[] = {0.02, 0.035, 0.06, 0.1, 0.2, 0.5, 1.0, 3.0, 7.9};
  for (double mu : mus) {
    for (double fz : loads) {
      FxRequest r = base;
      r.mu = Cfg::MuT(mu);
      for (auto& f : r.fz) f = Cfg::FzT(fz);
      for (std::size_t k = 0; k + 1 < std::size(slips); k += 2) {
        r.kappa[0] = Cfg::KappaT(slips[k]);
        r.kappa[1] = Cfg::KappaT(-slips[k]);
        r.kappa[2] = Cfg::KappaT(slips[k + 1]);
        r.kappa[3] = Cfg::KappaT(-slips[k + 1]);
        out.push_back(r);
      }
      r.kappa[0] = max_val<Cfg::KappaT>();
      r.kappa[1] = min_val<Cfg::KappaT>();
      r.kappa[2] = Cfg::KappaT(slips[std::size(slips) - 1]);
      r.kappa[3] = -lsb_val<Cfg::KappaT>();
      out.push_back(r);
      // The switch: the largest kappa raw > 0 still at or below the limit (kh grows with kappa).
      long long lo = 0, hi = (1LL << (Cfg::KappaT::width - 1)) - 1;
      r.kappa[0] = from_raw<Cfg::KappaT>(hi);
      if (!past_limit(r, 0)) continue;
      while (hi - lo > 1) {
        const long long mid = (lo + hi) / 2;
        r.kappa[0] = from_raw<Cfg::KappaT>(mid);
        (past_limit(r, 0) ? hi : lo) = mid;
      }
      r.kappa[0] = from_raw<Cfg::KappaT>(lo);
      r.kappa[1] = from_raw<Cfg::KappaT>(hi);
      r.kappa[2] = from_raw<Cfg::KappaT>(-lo);
      r.kappa[3] = from_raw<Cfg::KappaT>(-hi);
      out.push_back(r);
      r.kappa[0] = from_raw<Cfg::KappaT>(lo - 1);
      r.kappa[1] = from_raw<Cfg::KappaT>(hi + 1);
      r.kappa[2] = from_raw<Cfg::KappaT>(-(lo - 1));
      r.kappa[3] = from_raw<Cfg::KappaT>(-(hi + 1));
      out.push_back(r);
    }
  }
  return out;
}

// Requests whose wheels sit just below, at and just above y = 2^small_y_log2: the load is scanned
// by its quantum at a few speeds and slips until y crosses the switch.
std::vector<FxRequest> series_switch_requests() {
  const auto y_small = from_raw<Cfg::YT>(1LL << (Cfg::YT::width - Cfg::YT::i_width + Cfg::small_y_log2));
  std::vector<FxRequest> out;
  const FxRequest base = quantised(realistic_requests(1, 5, VehicleParams{})[0]);
  const double speeds[] = {1.0, 5.0, 20.0, 60.0, 255.0};
  const double slips[] = {-1.0, -0.3, 0.0, 0.05, 2.0, 5.0};
  for (double v : speeds) {
    for (double kappa : slips) {
      FxRequest r = base;
      r.v = Cfg::SpeedT(v);
      for (auto& k : r.kappa) k = Cfg::KappaT(kappa);
      // Find the last load raw with y < y_small (y grows with the load).
      long long lo = 0, hi = (1LL << Cfg::FzT::width) - 1;
      r.fz[0] = from_raw<Cfg::FzT>(hi);
      if (y_of(r, 0) < y_small) continue;  // never reaches the switch at this speed
      while (hi - lo > 1) {
        const long long mid = (lo + hi) / 2;
        r.fz[0] = from_raw<Cfg::FzT>(mid);
        (y_of(r, 0) < y_small ? lo : hi) = mid;
      }
      // Wheels at lo - 1, lo, hi, hi + 1 (below, just below, at or just above, above).
      for (int i = 0; i < kWheels; ++i) r.fz[i] = from_raw<Cfg::FzT>(lo - 1 + i);
      out.push_back(r);
      for (int i = 0; i < kWheels; ++i) r.fz[i] = from_raw<Cfg::FzT>(i % 2 == 0 ? lo : hi);
      out.push_back(r);
    }
  }
  return out;
}

TEST(RtlSetup, RealisticRequests) {
  std::vector<FxRequest> reqs;
  for (const AllocRequest& r : realistic_requests(12000, 101, VehicleParams{})) reqs.push_back(quantised(r));
  SetupBench b;
  const int n = b.run_all(reqs, 1);
  std::printf("[rtl_setup] realistic: %d requests, %llu cycles, every field bit for bit\n", n,
              static_cast<unsigned long long>(b.cycles()));
  EXPECT_EQ(n, static_cast<int>(reqs.size()));
}

TEST(RtlSetup, RandomRequests) {
  const std::vector<FxRequest> reqs = random_requests(6000, 202);
  SetupBench b;
  const int n = b.run_all(reqs, 2);
  std::printf("[rtl_setup] random in range: %d requests, %llu cycles\n", n,
              static_cast<unsigned long long>(b.cycles()));
  EXPECT_EQ(n, static_cast<int>(reqs.size()));
}

TEST(RtlSetup, RawPatterns) {
  const std::vector<FxRequest> reqs = raw_requests(4000, 303);
  SetupBench b;
  const int n = b.run_all(reqs, 3);
  std::printf("[rtl_setup] raw bit patterns: %d requests, %llu cycles\n", n,
              static_cast<unsigned long long>(b.cycles()));
  EXPECT_EQ(n, static_cast<int>(reqs.size()));
}

TEST(RtlSetup, EdgeCases) {
  const std::vector<FxRequest> reqs = edge_requests();
  SetupBench b;
  const int n = b.run_all(reqs, 4);
  std::printf("[rtl_setup] edge cases: %d requests, %llu cycles\n", n, static_cast<unsigned long long>(b.cycles()));
  EXPECT_EQ(n, static_cast<int>(reqs.size()));
}

TEST(RtlSetup, SecantStiffness) {
  const std::vector<FxRequest> reqs = secant_requests();
  int past = 0, below = 0;
  for (const FxRequest& r : reqs)
    for (int i = 0; i < kWheels; ++i) (past_limit(r, i) ? past : below) += 1;
  EXPECT_GT(past, 200);
  EXPECT_GT(below, 100);
  SetupBench b;
  const int n = b.run_all(reqs, 6);
  std::printf("[rtl_setup] secant stiffness: %d requests (%d wheels past the friction limit, %d below)\n", n,
              past, below);
  EXPECT_EQ(n, static_cast<int>(reqs.size()));
}

TEST(RtlSetup, SeriesSwitch) {
  const std::vector<FxRequest> reqs = series_switch_requests();
  ASSERT_GE(reqs.size(), 20u) << "too few speeds reach the series switch";
  // Both branches are taken by wheels of these requests.
  const auto y_small = from_raw<Cfg::YT>(1LL << (Cfg::YT::width - Cfg::YT::i_width + Cfg::small_y_log2));
  int below = 0, above = 0;
  for (const FxRequest& r : reqs)
    for (int i = 0; i < kWheels; ++i) (y_of(r, i) < y_small ? below : above) += 1;
  EXPECT_GT(below, 0);
  EXPECT_GT(above, 0);
  SetupBench b;
  const int n = b.run_all(reqs, 5);
  std::printf("[rtl_setup] series switch: %d requests (%d wheels below, %d at or above y = 2^%d)\n", n, below,
              above, Cfg::small_y_log2);
  EXPECT_EQ(n, static_cast<int>(reqs.size()));
}

}  // namespace
