// test_eval.cpp - tva_pso_eval (rtl/swarm) against move_particle / init_position /
// offset_position, repair_position and cost of hls/alloc/pso_mpc.hpp: every output of every
// particle bit for bit, a particle every EvalInterval clocks (half a horizon step per clock),
// each compared exactly EvalLatency - 1 edges after the edge that sampled its last slice
// (out_valid_o and next_valid_o checked on every cycle, so the latency is exact).
//
// Models come from setup_model() of realistic requests and of edge-case requests (Tt at and
// beyond +-4 Te_max, t_prev at and beyond its limits, huge Mz_ref, small mu, minimum speed,
// extreme slips, zeros), and, for the saturation paths of the cost, synthetic models with every
// field read by the cost (G, M, X, MzX, klim, ...) over its full type range, at its extremes and
// just inside them (each saturating conversion of cost() is counted and must have acted).
// Particles: all four modes (move, random, given, pattern); positions, bests and velocities
// over the full type ranges, inside and near the box; lane words random and at their extremes.
// On a mismatch the first differing field is printed with its stage, cycle, inputs and the C++
// intermediate values (moved position, plan after the box clamp and after each repair pass).
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "Vtva_pso_eval.h"
#include "alloc/csim_allocator.hpp"
#include "alloc/pso_mpc.hpp"
#include "alloc/quality.hpp"
#include "rtl_sim.hpp"

namespace {

using namespace tva;
using namespace tva::hls;
using Cfg = FxConfig;
using PosT = Cfg::PosT;
using VelT = Cfg::VelT;
using TorqueT = Cfg::TorqueT;
using CostT = Cfg::CostT;
using tva::rtl::bits_of;
using tva::rtl::set_bits;

constexpr int kDims = Cfg::dims;
constexpr int kH = kHorizon;
constexpr int kW = kWheels;
constexpr int kStages = Cfg::eval_latency - 1;  // register stages of the evaluator
constexpr int kSlices = Cfg::eval_interval;     // clocks per particle, half a horizon step each
static_assert(kSlices == 2 * kHorizon, "the evaluator takes half a horizon step per clock");
constexpr int kIdxBits = [] {
  int b = 0;
  while ((1 << b) < Cfg::particles) ++b;
  return b;
}();
constexpr int kWordBits = 32;

// Mode codes of in_mode_i (tva_cfg_pkg::EvalMode*, rtl/gen/emit_swarm.cpp).
enum Mode : int { kMove = 0, kInitRandom = 1, kInitGiven = 2, kPattern = 3 };
const char* mode_name(int m) {
  return m == kMove ? "MOVE" : (m == kInitRandom ? "INIT_RANDOM" : (m == kInitGiven ? "INIT_GIVEN" : "PATTERN"));
}

// The same repair with one pass: three of them are repair<Cfg> (checked below); used only to
// show the plan between the RTL's repair stages when a comparison fails.
struct OnePassCfg : FxConfig {
  static constexpr int repair_passes = 1;
};

std::uint64_t mask(int w) { return w >= 64 ? ~0ull : ((1ull << w) - 1); }
template <class T>
T of_raw(std::uint64_t bits) {
  return from_raw<T>(static_cast<long long>(bits & mask(T::width)));
}
template <class T>
std::string show(const T& v) {
  std::ostringstream s;
  s << v.to_double() << " (raw 0x" << std::hex << to_raw(v) << ")";
  return s.str();
}

struct Particle {
  int mode = kMove;
  unsigned idx = 0;
  PosT x[kDims], xb[kDims], xg[kDims];
  VelT v[kDims];
  std::uint32_t w[kDims] = {};
};

// Which saturating conversions of cost() acted for a plan (coverage of the RTL's clamps).
struct SatFlags {
  bool x_acc = false;   // an x += G u into XAccT
  bool mz_acc = false;  // an Mz += M u into MzAccT
  bool x_back = false;  // an x += G u inside XAccT after one that saturated (order matters)
  bool mz_back = false; // the same for Mz
  bool err = false;     // ErrT(Mz_ref - Mz)
  bool slip = false;    // the dead zone into SlipT
  bool xterm = false;   // x(k+H) into XTermT
};

struct Expected {
  std::uint64_t due = 0;  // sim.cycle() after which the outputs show this particle
  Particle in;
  PosT xm[kDims];          // after the move / initial position (stage 2)
  VelT vm[kDims];
  FxPlan plan[Cfg::repair_passes + 1];  // after the box clamp (0) and after each repair pass
  PosT x[kDims];           // written back
  VelT v[kDims];
  FxPlan u;
  CostT cost;
  SatFlags sat;
};

Expected reference(const FxModel& m, const Particle& p) {
  Expected e;
  e.in = p;
  PosT x[kDims];
  VelT v[kDims];
  for (int d = 0; d < kDims; ++d) {
    x[d] = p.x[d];
    v[d] = p.v[d];
  }
  if (p.mode == kMove) {
    move_particle<Cfg>(p.w, p.xb, p.xg, x, v);
  } else if (p.mode == kInitRandom) {
    init_position<Cfg>(p.w, x, v);
  } else if (p.mode == kPattern) {
    offset_position<Cfg>(p.xg, p.v, x, v);
  } else {
    for (int d = 0; d < kDims; ++d) v[d] = 0;
  }
  for (int d = 0; d < kDims; ++d) {
    e.xm[d] = x[d];
    e.vm[d] = v[d];
  }
  for (int j = 0; j < kH; ++j) {
    coords_to_torques<Cfg>(m.tt_c, x[3 * j], x[3 * j + 1], x[3 * j + 2], e.plan[0].t[j]);
    for (int k = 1; k <= Cfg::repair_passes; ++k) {
      for (int i = 0; i < kW; ++i) e.plan[k].t[j][i] = e.plan[k - 1].t[j][i];
      repair<OnePassCfg>(m.tt_c, e.plan[k].t[j]);
    }
  }
  repair_position<Cfg>(m.tt_c, x, e.u);  // the reference itself
  for (int d = 0; d < kDims; ++d) {
    e.x[d] = x[d];
    e.v[d] = v[d];
  }
  e.cost = cost<Cfg>(m, e.u);
  return e;
}

template <class T>
T type_max() {
  T t;
  t.template set_val<AC_VAL_MAX>();
  return t;
}
template <class T>
T type_min() {
  T t;
  t.template set_val<AC_VAL_MIN>();
  return t;
}
template <class T, class V>
bool outside(const V& v) {
  return v > type_max<T>() || v < type_min<T>();
}
// The loops of cost() once more, with the exact value beside every saturating conversion.
SatFlags cost_saturations(const FxModel& m, const FxPlan& u) {
  SatFlags f;
  for (int j = 0; j < kH; ++j) {
    Cfg::MzAccT mz = m.mzx[j];
    bool mz_sat = false;
    for (int i = 0; i < kW; ++i) {
      Cfg::XAccT x = m.xs[j][i];
      bool x_sat = false;
      for (int l = 0; l <= j; ++l) {
        const int lag = j - l;
        const auto xe = x + (lag == 0 ? m.gamma[i] : m.gm[lag - 1][i]) * u.t[l][i];
        const auto me = mz + m.mc[lag][i] * u.t[l][i];
        f.x_back = f.x_back || (x_sat && xe < type_max<Cfg::XAccT>() && xe > type_min<Cfg::XAccT>());
        f.mz_back = f.mz_back || (mz_sat && me < type_max<Cfg::MzAccT>() && me > type_min<Cfg::MzAccT>());
        x_sat = x_sat || outside<Cfg::XAccT>(xe);
        mz_sat = mz_sat || outside<Cfg::MzAccT>(me);
        f.x_acc = f.x_acc || x_sat;
        f.mz_acc = f.mz_acc || mz_sat;
        x = xe;
        mz = me;
      }
      const auto up = x - m.klim[i];
      const auto lo = x + m.klim[i];
      f.slip = f.slip || (up > 0 && outside<Cfg::SlipT>(up)) || (lo < 0 && outside<Cfg::SlipT>(lo));
      if (j == kH - 1) f.xterm = f.xterm || outside<Cfg::XTermT>(x);
    }
    f.err = f.err || outside<Cfg::ErrT>(m.mzr - mz);
  }
  return f;
}

// What the compared particles exercised (from the C++ reference), printed per test.
struct Coverage {
  long modes[4] = {};
  long v_clamped = 0;  // coordinates whose new velocity is +-vmax (MOVE)
  long x_clamped = 0;  // coordinates whose new position is lo or hi (MOVE)
  long x_clamped_pattern = 0;  // the same for PATTERN
  long pass_active[Cfg::repair_passes + 1] = {};  // steps that repair pass k (1..) changed
  long cost_saturated = 0;
  long sat_x_acc = 0, sat_mz_acc = 0, sat_err = 0, sat_slip = 0, sat_xterm = 0;  // plans
  long back_x = 0, back_mz = 0;  // plans where a sum went back inside after saturating

  void add(const Expected& e) {
    ++modes[e.in.mode];
    const VelT vmax = from_raw<VelT>(Cfg::vmax_raw);
    const VelT nvmax = -vmax;
    const PosT lo = from_raw<PosT>(Cfg::pos_lo_raw), hi = from_raw<PosT>(Cfg::pos_hi_raw);
    if (e.in.mode == kMove) {
      for (int d = 0; d < kDims; ++d) {
        if (e.vm[d] == vmax || e.vm[d] == nvmax) ++v_clamped;
        if (e.xm[d] == lo || e.xm[d] == hi) ++x_clamped;
      }
    }
    if (e.in.mode == kPattern) {
      for (int d = 0; d < kDims; ++d) x_clamped_pattern += e.in.v[d] != VelT(0) && (e.xm[d] == lo || e.xm[d] == hi);
    }
    for (int k = 1; k <= Cfg::repair_passes; ++k) {
      for (int j = 0; j < kH; ++j) {
        bool changed = false;
        for (int i = 0; i < kW; ++i) changed = changed || e.plan[k].t[j][i] != e.plan[k - 1].t[j][i];
        if (changed) ++pass_active[k];
      }
    }
    if (e.cost == type_max<CostT>()) ++cost_saturated;
    sat_x_acc += e.sat.x_acc;
    sat_mz_acc += e.sat.mz_acc;
    sat_err += e.sat.err;
    sat_slip += e.sat.slip;
    sat_xterm += e.sat.xterm;
    back_x += e.sat.x_back;
    back_mz += e.sat.mz_back;
  }
  void print(const char* what) const {
    std::printf("%s: modes move/random/given/pattern %ld/%ld/%ld/%ld; coordinates with |v'| = vmax %ld, x' at the "
                "box %ld (pattern %ld); steps changed by repair pass 1/2/3 %ld/%ld/%ld; cost saturated %ld\n",
                what, modes[0], modes[1], modes[2], modes[3], v_clamped, x_clamped, x_clamped_pattern,
                pass_active[1], pass_active[2],
                pass_active[Cfg::repair_passes], cost_saturated);
    std::printf("%s: plans with a saturating x += G u %ld (back inside later %ld), Mz += M u %ld (%ld), "
                "ErrT %ld, SlipT %ld, XTermT %ld\n",
                what, sat_x_acc, back_x, sat_mz_acc, back_mz, sat_err, sat_slip, sat_xterm);
  }
};

// ------------------------------------------------------------------ the bench
class EvalBench {
 public:
  EvalBench() : sim_("eval") { sim_.reset(); }

  tva::rtl::Sim<Vtva_pso_eval>& sim() { return sim_; }

  void set_model(const FxModel& m) {
    model_ = m;
    auto& t = sim_.model();
    for (int i = 0; i < kW; ++i) {
      set_bits(t.gamma_i, i * Cfg::GammaT::width, Cfg::GammaT::width, to_raw(m.gamma[i]));
      set_bits(t.klim_i, i * Cfg::KlimT::width, Cfg::KlimT::width, to_raw(m.klim[i]));
      set_bits(t.tprev_i, i * TorqueT::width, TorqueT::width, to_raw(m.t_prev[i]));
      for (int k = 0; k < kH - 1; ++k)
        set_bits(t.gm_i, (k * kW + i) * Cfg::GmT::width, Cfg::GmT::width, to_raw(m.gm[k][i]));
      for (int j = 0; j < kH; ++j) {
        set_bits(t.mc_i, (j * kW + i) * Cfg::MCoefT::width, Cfg::MCoefT::width, to_raw(m.mc[j][i]));
        set_bits(t.xs_i, (j * kW + i) * Cfg::XAccT::width, Cfg::XAccT::width, to_raw(m.xs[j][i]));
      }
    }
    for (int j = 0; j < kH; ++j)
      set_bits(t.mzx_i, j * Cfg::MzAccT::width, Cfg::MzAccT::width, to_raw(m.mzx[j]));
    set_bits(t.ttc_i, 0, Cfg::TotalT::width, to_raw(m.tt_c));
    set_bits(t.mzr_i, 0, Cfg::MzT::width, to_raw(m.mzr));
  }

  // Drives one particle for the next kSlices edges (its slices 0 .. 2H-1), or a bubble of one
  // edge when p is null; ticks and checks after every edge.
  bool step(const Particle* p) {
    auto& t = sim_.model();
    t.in_valid_i = p ? 1 : 0;
    t.in_slice_i = 0;
    if (p) {
      t.in_mode_i = static_cast<std::uint8_t>(p->mode);
      t.in_idx_i = static_cast<std::uint8_t>(p->idx);
      for (int d = 0; d < kDims; ++d) {
        set_bits(t.x_i, d * PosT::width, PosT::width, to_raw(p->x[d]));
        set_bits(t.xb_i, d * PosT::width, PosT::width, to_raw(p->xb[d]));
        set_bits(t.xg_i, d * PosT::width, PosT::width, to_raw(p->xg[d]));
        set_bits(t.v_i, d * VelT::width, VelT::width, to_raw(p->v[d]));
        set_bits(t.words_i, d * kWordBits, kWordBits, p->w[d]);
      }
      Expected e = reference(model_, *p);
      e.sat = cost_saturations(model_, e.u);
      e.due = sim_.cycle() + (kSlices - 1) + kStages;
      queue_.push_back(e);
      ++particles_;
      for (int j = 0; j < kSlices; ++j) {
        t.in_slice_i = static_cast<std::uint8_t>(j);
        sim_.tick();
        if (!check()) return false;
      }
      return true;
    }
    sim_.tick();
    return check();
  }

  // Waits until every particle in flight has left (bubbles in).
  bool drain() {
    while (!queue_.empty()) {
      if (!step(nullptr)) return false;
    }
    return true;
  }
  // Asserts reset for two edges: particles in flight are dropped.
  void reset() {
    sim_.model().in_valid_i = 0;
    sim_.reset();
    queue_.clear();
  }

  long particles() const { return particles_; }
  long compared() const { return compared_; }
  long cycles_checked() const { return cycles_; }
  const Coverage& coverage() const { return coverage_; }

 private:
  bool check() {
    ++cycles_;
    auto& t = sim_.model();
    const bool due = !queue_.empty() && queue_.front().due == sim_.cycle();
    if (!queue_.empty() && queue_.front().due < sim_.cycle()) {
      ADD_FAILURE() << "bench: a particle was not checked";
      return false;
    }
    if (static_cast<bool>(t.out_valid_o) != due) {
      ADD_FAILURE() << "cycle " << sim_.cycle() << ": out_valid_o = " << int(t.out_valid_o)
                    << ", expected " << due << " (latency " << kStages << " edges)";
      return false;
    }
    // next_valid_o announces the particle due at the next edge, with its index
    const Expected* next = nullptr;
    for (const Expected& q : queue_) {
      if (q.due == sim_.cycle() + 1) next = &q;
    }
    if (static_cast<bool>(t.next_valid_o) != (next != nullptr) ||
        (next && t.next_idx_o != next->in.idx)) {
      ADD_FAILURE() << "cycle " << sim_.cycle() << ": next_valid_o = " << int(t.next_valid_o)
                    << " next_idx_o = " << int(t.next_idx_o) << ", expected " << (next != nullptr)
                    << (next ? " idx " + std::to_string(next->in.idx) : std::string());
      return false;
    }
    if (!due) return true;
    const Expected e = queue_.front();
    queue_.pop_front();
    ++compared_;
    coverage_.add(e);
    std::ostringstream diff;
    if (t.out_idx_o != e.in.idx) {
      diff << "out_idx_o = " << int(t.out_idx_o) << ", expected " << e.in.idx << " (tag pipeline)\n";
    }
    for (int d = 0; d < kDims && diff.str().empty(); ++d) {
      const auto got = of_raw<VelT>(bits_of(t.v_o, d * VelT::width, VelT::width));
      if (got != e.v[d])
        diff << "v_o[" << d << "] = " << show(got) << ", expected " << show(e.v[d])
             << " (stages 1-2, tva_eval_move)\n";
    }
    for (int j = 0; j < kH && diff.str().empty(); ++j) {
      for (int i = 0; i < kW && diff.str().empty(); ++i) {
        const int k = j * kW + i;
        const auto got = of_raw<TorqueT>(bits_of(t.u_o, k * TorqueT::width, TorqueT::width));
        if (got != e.u.t[j][i])
          diff << "u_o(j=" << j << ", i=" << i << ") = " << show(got) << ", expected "
               << show(e.u.t[j][i]) << " (stages 1-2 move, 3 coords -> torques, 4-"
               << 3 + Cfg::repair_passes << " repair; see the intermediates below)\n";
      }
    }
    for (int d = 0; d < kDims && diff.str().empty(); ++d) {
      const auto got = of_raw<PosT>(bits_of(t.x_o, d * PosT::width, PosT::width));
      if (got != e.x[d])
        diff << "x_o[" << d << "] = " << show(got) << ", expected " << show(e.x[d])
             << " (write-back, tva_eval_t2c after the last repair pass)\n";
    }
    if (diff.str().empty()) {
      const auto got = of_raw<CostT>(bits_of(t.cost_o, 0, CostT::width));
      if (got != e.cost)
        diff << "cost_o = " << show(got) << ", expected " << show(e.cost)
             << " (stages " << 5 + Cfg::repair_passes << "-" << kStages << ", tva_eval_cost)\n";
    }
    if (diff.str().empty()) return true;
    ADD_FAILURE() << "cycle " << sim_.cycle() << " (particle sampled at edge "
                  << sim_.cycle() - kStages + 1 << "): " << diff.str() << describe(e);
    return false;
  }

  std::string describe(const Expected& e) const {
    std::ostringstream s;
    const FxModel& m = model_;
    s << "model: tt_c " << show(m.tt_c) << ", mzr " << show(m.mzr) << "\n";
    for (int j = 0; j < kH; ++j) s << "  MzX_" << j + 1 << " " << show(m.mzx[j]) << "\n";
    for (int i = 0; i < kW; ++i) {
      s << "  wheel " << i << ": gamma " << show(m.gamma[i]);
      for (int k = 0; k < kH - 1; ++k) s << ", G_" << k + 1 << " " << show(m.gm[k][i]);
      for (int j = 0; j < kH; ++j) s << ", M_" << j << " " << show(m.mc[j][i]);
      for (int j = 0; j < kH; ++j) s << ", X_" << j + 1 << " " << show(m.xs[j][i]);
      s << ", klim " << show(m.klim[i]) << ", t_prev " << show(m.t_prev[i]) << "\n";
    }
    s << "particle: mode " << mode_name(e.in.mode) << ", idx " << e.in.idx << "\n";
    for (int d = 0; d < kDims; ++d) {
      char w[16];
      std::snprintf(w, sizeof w, "%08x", e.in.w[d]);
      s << "  d " << d << ": x " << show(e.in.x[d]) << ", xb " << show(e.in.xb[d]) << ", xg "
        << show(e.in.xg[d]) << ", v " << show(e.in.v[d]) << ", word " << w << " -> x' "
        << show(e.xm[d]) << ", v' " << show(e.vm[d]) << "\n";
    }
    for (int k = 0; k <= Cfg::repair_passes; ++k) {
      s << (k == 0 ? "plan after the box clamp:" : "plan after repair pass ") << (k == 0 ? "" : std::to_string(k) + ":");
      for (int j = 0; j < kH; ++j)
        for (int i = 0; i < kW; ++i) s << " " << e.plan[k].t[j][i].to_double();
      s << "\n";
    }
    return s.str();
  }

  tva::rtl::Sim<Vtva_pso_eval> sim_;
  FxModel model_{};
  std::deque<Expected> queue_;
  Coverage coverage_;
  long particles_ = 0, compared_ = 0, cycles_ = 0;
};

// ------------------------------------------------------------------ stimuli
template <class T>
T uniform_raw(std::mt19937_64& g) {
  return of_raw<T>(g());
}
// Raw pattern value lo + k (k may be negative), saturated to the type by construction of the
// callers (they stay inside it).
template <class T>
T raw_plus(long long r, long long k) {
  return from_raw<T>(r + k);
}

PosT random_pos(std::mt19937_64& g) {
  const long long lo = Cfg::pos_lo_raw, hi = Cfg::pos_hi_raw;
  std::uniform_int_distribution<int> cat(0, 99);
  const int c = cat(g);
  if (c < 50) return from_raw<PosT>(std::uniform_int_distribution<long long>(lo, hi)(g));
  if (c < 65) return uniform_raw<PosT>(g);
  if (c < 80) {
    const long long k = std::uniform_int_distribution<long long>(-64, 64)(g);
    return raw_plus<PosT>(g() & 1 ? hi : lo, k);
  }
  if (c < 90) {
    switch (g() % 5) {
      case 0: return from_raw<PosT>(lo);
      case 1: return from_raw<PosT>(hi);
      case 2: return PosT(0);
      case 3: return type_min<PosT>();
      default: return type_max<PosT>();
    }
  }
  return from_raw<PosT>(std::uniform_int_distribution<long long>(-512, 512)(g));
}

VelT random_vel(std::mt19937_64& g) {
  const long long vm = Cfg::vmax_raw;
  std::uniform_int_distribution<int> cat(0, 99);
  const int c = cat(g);
  if (c < 50) return from_raw<VelT>(std::uniform_int_distribution<long long>(-vm, vm)(g));
  if (c < 65) return uniform_raw<VelT>(g);
  if (c < 80) {
    const long long k = std::uniform_int_distribution<long long>(-64, 64)(g);
    return raw_plus<VelT>(g() & 1 ? vm : -vm, k);
  }
  if (c < 90) {
    switch (g() % 5) {
      case 0: return from_raw<VelT>(vm);
      case 1: return from_raw<VelT>(-vm);
      case 2: return VelT(0);
      case 3: return type_min<VelT>();
      default: return type_max<VelT>();
    }
  }
  return from_raw<VelT>(std::uniform_int_distribution<long long>(-512, 512)(g));
}

std::uint32_t random_word(std::mt19937_64& g) {
  static constexpr std::array<std::uint32_t, 8> kEdges{0u,          0xffffffffu, 0xffff0000u, 0x0000ffffu,
                                                       0x80008000u, 0x7fff7fffu, 0x00010001u, 0xfffefffeu};
  if (g() % 100 < 85) return static_cast<std::uint32_t>(g());
  return kEdges[g() % kEdges.size()];
}

// A warm-start-like position: torques_to_coords of a plan (random in the box, t_prev or SCA held).
void warm_coords(const FxModel& m, std::mt19937_64& g, PosT x[kDims]) {
  const int kind = static_cast<int>(g() % 3);
  const long long te = Cfg::te_max_raw;
  for (int j = 0; j < kH; ++j) {
    TorqueT t[kW];
    for (int i = 0; i < kW; ++i) {
      if (kind == 0) t[i] = from_raw<TorqueT>(std::uniform_int_distribution<long long>(-te, te)(g));
      else if (kind == 1) t[i] = m.t_prev[i];
      else t[i] = m.sca[i];
    }
    torques_to_coords<Cfg>(t, x[3 * j], x[3 * j + 1], x[3 * j + 2]);
  }
}

// raw + k saturated to the type T (a neighbour of a value).
template <class T>
T near(const T& v, long long k) {
  const long long r = static_cast<long long>(v.template slc<T::width>(0).to_int64()) + k;
  const long long top = (1LL << (T::width - 1)) - 1;
  return from_raw<T>(r > top ? top : (r < -top - 1 ? -top - 1 : r));
}

Particle random_particle(const FxModel& m, std::mt19937_64& g, unsigned idx) {
  Particle p;
  const int c = static_cast<int>(g() % 100);
  p.mode = c < 60 ? kMove : (c < 75 ? kInitRandom : (c < 88 ? kInitGiven : kPattern));
  p.idx = idx & ((1u << kIdxBits) - 1);
  // Half of the particles as in a converging swarm: bests near the position, small velocity
  // (the velocity is then rarely clamped and its rounding is exercised).
  const bool converging = g() % 2 == 0;
  static constexpr std::array<long long, 4> kSpread{8, 128, 2048, 20000};
  const long long spread = kSpread[g() % kSpread.size()];
  std::uniform_int_distribution<long long> off(-spread, spread);
  for (int d = 0; d < kDims; ++d) {
    p.x[d] = random_pos(g);
    p.w[d] = random_word(g);
    if (converging) {
      p.xb[d] = near(p.x[d], off(g));
      p.xg[d] = near(p.x[d], off(g));
      p.v[d] = near(VelT(0), off(g));
    } else {
      p.xb[d] = random_pos(g);
      p.xg[d] = random_pos(g);
      p.v[d] = random_vel(g);
    }
  }
  if (p.mode == kInitGiven && g() % 2) warm_coords(m, g, p.x);
  if (p.mode == kPattern && g() % 2) {
    // a candidate of the solve's own pattern search (any move, any level), the global best on
    // a point the swarm reaches or at the box's edge
    pattern_offsets<Cfg>(static_cast<int>(g() % Cfg::pattern_moves), static_cast<int>(g() % Cfg::pattern_levels), p.v);
    if (g() % 4 == 0)
      for (int d = 0; d < kDims; ++d) p.xg[d] = from_raw<PosT>(g() % 2 ? Cfg::pos_hi_raw : Cfg::pos_lo_raw);
  }
  return p;
}

// Requests at the edges of the validated range and beyond it (the quantiser saturates).
std::vector<AllocRequest> edge_requests(std::size_t n, std::uint64_t seed) {
  const VehicleParams vp{};
  std::vector<AllocRequest> base = realistic_requests(n, seed, vp);
  std::mt19937_64 g(seed + 1);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const double te = vp.te_max;
  const double fz_max = Cfg::fz_max;
  for (std::size_t k = 0; k < base.size(); ++k) {
    AllocRequest& r = base[k];
    const double sgn = (g() & 1) ? 1.0 : -1.0;
    const int cat = static_cast<int>(k % 8);
    if (cat == 0 || cat == 6) r.tt = sgn * 4.0 * te + (k % 16 < 8 ? 0.0 : sgn * 600.0 * U(g));
    if (cat == 1 || cat == 6)
      for (int i = 0; i < kW; ++i) r.t_prev[i] = ((g() & 1) ? 1.0 : -1.0) * (g() % 2 ? te : te + 200.0 * U(g));
    if (cat == 2 || cat == 6) r.mz_ref = sgn * (20000.0 + 30000.0 * U(g));
    if (cat == 3 || cat == 6) r.mu = 0.01 + 0.09 * U(g);
    if (cat == 4 || cat == 6) r.v = (g() % 2) ? 0.0 : 0.5 * U(g);
    if (cat == 5) {
      for (int i = 0; i < kW; ++i) r.kappa[i] = ((g() & 1) ? 1.0 : -1.0) * (4.0 + U(g));
      r.fz[g() % kW] = 0.0;
      r.fz[g() % kW] = fz_max;
    }
    if (cat == 7) {
      r.tt = 0.0;
      r.mz_ref = 0.0;
      for (int i = 0; i < kW; ++i) {
        r.t_prev[i] = 0.0;
        r.kappa[i] = 0.0;
      }
    }
  }
  return base;
}

// max - k or min + k with k below 2^(F + 1) LSBs (two units: the size of one product G u or M u).
template <class T>
T inside_extreme(bool top, std::uint64_t r) {
  static_assert(T::width < 63 && T::width - T::i_width + 1 < 63);
  const long long k = static_cast<long long>(r % (1ULL << (T::width - T::i_width + 1)));
  const long long hi = T::sign ? (1LL << (T::width - 1)) - 1 : (1LL << T::width) - 1;
  const long long lo = T::sign ? -(1LL << (T::width - 1)) : 0;
  const long long v = top ? hi - k : lo + k;
  return from_raw<T>(v < lo ? lo : (v > hi ? hi : v));
}

// A model with its fields over their full type ranges, at an extreme or just inside one: the
// cost's saturation paths (the XAccT and MzAccT sums, Mz error, dead zone, x(k+H), CostT) that a
// set-up model never reaches.
FxModel synthetic_model(std::mt19937_64& g) {
  FxModel m = setup_model<Cfg>(quantise_request<Cfg>(realistic_requests(1, g(), VehicleParams{})[0]));
  // Half of the fields keep their set-up value, so that saturated and unsaturated sums meet.
  auto pick = [&](auto& field) {
    using T = std::remove_reference_t<decltype(field)>;
    if (g() % 2) return;
    switch (g() % 6) {
      case 0: field = type_max<T>(); break;
      case 1: field = type_min<T>(); break;
      // a few LSB of the products' range inside an extreme (clamp, then back inside)
      case 2: field = inside_extreme<T>(true, g()); break;
      case 3: field = inside_extreme<T>(false, g()); break;
      default: field = uniform_raw<T>(g); break;
    }
  };
  for (int i = 0; i < kW; ++i) {
    pick(m.gamma[i]);
    for (int k = 0; k < kH - 1; ++k) pick(m.gm[k][i]);
    for (int j = 0; j < kH; ++j) {
      pick(m.mc[j][i]);
      pick(m.xs[j][i]);
    }
    pick(m.klim[i]);
    pick(m.t_prev[i]);
  }
  for (int j = 0; j < kH; ++j) pick(m.mzx[j]);
  pick(m.tt_c);
  pick(m.mzr);
  return m;
}

// Streams `per_model` particles per model, one per clock, then drains before the next model.
void run_models(EvalBench& b, const std::vector<FxModel>& models, int per_model, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  unsigned idx = 0;
  for (const FxModel& m : models) {
    b.set_model(m);
    for (int k = 0; k < per_model; ++k) {
      const Particle p = random_particle(m, g, idx++);
      ASSERT_TRUE(b.step(&p));
    }
    ASSERT_TRUE(b.drain());
  }
}

std::vector<FxModel> models_of(const std::vector<AllocRequest>& reqs) {
  std::vector<FxModel> out;
  for (const AllocRequest& r : reqs) out.push_back(setup_model<Cfg>(quantise_request<Cfg>(r)));
  return out;
}

// ------------------------------------------------------------------ tests
TEST(RtlEval, ThreeSinglePassesAreTheRepair) {
  // The failure report's per-pass plans come from repair<OnePassCfg>; they must be the passes.
  std::mt19937_64 g(3);
  const long long te = Cfg::te_max_raw;
  for (int k = 0; k < 20000; ++k) {
    const Cfg::TotalT tt = from_raw<Cfg::TotalT>(std::uniform_int_distribution<long long>(-Cfg::tt_max_raw, Cfg::tt_max_raw)(g));
    TorqueT a[kW], b[kW];
    for (int i = 0; i < kW; ++i) a[i] = b[i] = from_raw<TorqueT>(std::uniform_int_distribution<long long>(-te, te)(g));
    repair<Cfg>(tt, a);
    for (int p = 0; p < Cfg::repair_passes; ++p) repair<OnePassCfg>(tt, b);
    for (int i = 0; i < kW; ++i) ASSERT_EQ(a[i], b[i]);
  }
}

TEST(RtlEval, RealisticModelsEveryClock) {
  EvalBench b;
  const auto models = models_of(realistic_requests(400, 2024, VehicleParams{}));
  run_models(b, models, 400, 1);
  std::printf("realistic: %zu models, %ld particles compared, %ld cycles checked\n", models.size(),
              b.compared(), b.cycles_checked());
  EXPECT_EQ(b.compared(), 400L * 400L);
  b.coverage().print("realistic");
  EXPECT_GT(b.coverage().pass_active[Cfg::repair_passes], 0);
}

TEST(RtlEval, EdgeCaseModelsEveryClock) {
  EvalBench b;
  const auto models = models_of(edge_requests(160, 77));
  run_models(b, models, 300, 2);
  std::printf("edge cases: %zu models, %ld particles compared, %ld cycles checked\n", models.size(),
              b.compared(), b.cycles_checked());
  EXPECT_EQ(b.compared(), 160L * 300L);
  b.coverage().print("edge cases");
  EXPECT_GT(b.coverage().pass_active[Cfg::repair_passes], 0);
  EXPECT_GT(b.coverage().modes[kPattern], 0);
  EXPECT_GT(b.coverage().x_clamped_pattern, 0);  // a pattern offset pushed against the box
}

TEST(RtlEval, SyntheticFullRangeModels) {
  EvalBench b;
  std::mt19937_64 g(5);
  std::vector<FxModel> models;
  for (int k = 0; k < 60; ++k) models.push_back(synthetic_model(g));
  run_models(b, models, 300, 3);
  std::printf("synthetic: %zu models, %ld particles compared, %ld cycles checked\n", models.size(),
              b.compared(), b.cycles_checked());
  EXPECT_EQ(b.compared(), 60L * 300L);
  b.coverage().print("synthetic");
  // CostT cannot saturate any more: with ErrT, SlipT and XTermT clamped, the largest cost (about
  // 5e11, mostly the slip term) is below 2^CostI = 1.8e13; cost_saturated is printed, not asserted.
  EXPECT_GT(b.coverage().sat_x_acc, 0);
  EXPECT_GT(b.coverage().sat_mz_acc, 0);
  EXPECT_GT(b.coverage().back_x, 0);
  EXPECT_GT(b.coverage().back_mz, 0);
  EXPECT_GT(b.coverage().sat_err, 0);
  EXPECT_GT(b.coverage().sat_slip, 0);
  EXPECT_GT(b.coverage().sat_xterm, 0);
}

TEST(RtlEval, BubblesResetAndExactLatency) {
  EvalBench b;
  std::mt19937_64 g(9);
  const auto models = models_of(realistic_requests(20, 31, VehicleParams{}));
  unsigned idx = 0;
  for (std::size_t n = 0; n < models.size(); ++n) {
    b.set_model(models[n]);
    // one particle alone: out_valid_o rises exactly EvalLatency - 1 edges after its edge
    {
      const Particle p = random_particle(models[n], g, idx++);
      ASSERT_TRUE(b.step(&p));
      ASSERT_TRUE(b.drain());
    }
    for (int k = 0; k < 400; ++k) {
      const bool bubble = g() % 5 == 0;
      const Particle p = random_particle(models[n], g, static_cast<unsigned>(g()));
      ASSERT_TRUE(b.step(bubble ? nullptr : &p));
      if (n % 4 == 3 && k == 200) b.reset();  // drops the particles in flight
    }
    ASSERT_TRUE(b.drain());
  }
  std::printf("bubbles and reset: %ld particles compared, %ld cycles checked\n", b.compared(),
              b.cycles_checked());
}

}  // namespace
