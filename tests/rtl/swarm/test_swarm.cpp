// test_swarm.cpp - tva_swarm (rtl/swarm) against PsoMpcT::swarm() of hls/alloc/pso_mpc.hpp: the
// answer tc bit for bit, every iteration's (gbest, cost) in order and at its edge, the edge count
// from start to done (hls/alloc/cycle_model.hpp) and the number of draws, over sequences of solves
// that carry the warm start from one solve to the next.
//
// The nine random lanes are C++ Xoshiro128pp objects seeded with FxConfig::lane_seed_states:
// rand_words_i shows each lane's next output word; a lane advances at an edge where rand_next_o
// was 1. The reference PsoMpc draws from its own lanes; both must end every solve in the same
// state. Models come from setup_model(quantise_request()) of golden realistic_requests and of
// edge-case requests (zeros, range limits, saturating totals and previous torques).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "Vtva_swarm.h"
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

constexpr int kP = Cfg::particles;
constexpr int kI = Cfg::iterations;
constexpr int kD = Cfg::dims;
constexpr int kL = Cfg::eval_latency;
// Edges from the one that samples start_i (edge 1) to the one after which done_o is 1.
constexpr int kSolveEdges = swarm_cycles<Cfg>() + kFinalCycles;
static_assert(kSolveEdges == solve_cycles<Cfg>() - setup_cycles());
// iter_valid_o of iteration it is 1 after edge (it + 1) T P + L (tva_swarm.sv schedule: the last
// evaluation e = (it + 1) P - 1 of the iteration is written at slot T e + T + L - 2, slots start
// at edge 2; the feed does not wait for it).
constexpr int iter_edge(int it) { return (it + 1) * Cfg::eval_interval * kP + kL; }
static_assert(iter_edge(Cfg::iterations) == kSolveEdges - 2, "the last write, then the ub read and the output");
constexpr int kDrawsPerSolve = kP * (kI + 1);


class SwarmBench {
 public:
  SwarmBench() : sim_("swarm") {
    reseed();
    sim_->clear_i = 0;
    sim_->start_i = 0;
    sim_.reset();
  }

  // Forgets the previous plan in both (clear_i; the reference has only reset(), which also
  // reseeds its lanes, so the bench lanes are reseeded with it).
  void clear() {
    sim_->clear_i = 1;
    tick();
    sim_->clear_i = 0;
    core_.reset();
    reseed();
  }
  // Asynchronous reset of the RTL (in any state), and reset() of the reference.
  void reset() {
    sim_.reset();
    core_.reset();
    reseed();
  }
  void idle(int n) {
    for (int k = 0; k < n; ++k) {
      tick();
      if (sim_->rand_next_o || sim_->done_o || sim_->iter_valid_o) {
        ADD_FAILURE() << "activity while idle at cycle " << sim_.cycle();
        return;
      }
    }
  }
  // Starts a solve and abandons it after `edges` edges (for the reset test).
  void start_only(const FxModel& m, int edges) {
    drive_model(m);
    sim_->start_i = 1;
    tick();
    sim_->start_i = 0;
    for (int k = 1; k < edges; ++k) tick();
  }

  // One solve on `m` in both; the first difference fails with its iteration and cycle. With
  // `spurious_starts`, start_i is also 1 before edges 2, 700 and kSolveEdges (busy: ignored).
  ::testing::AssertionResult solve(const FxModel& m, const std::string& tag, bool spurious_starts = false) {
    const FxResponse ref = core_.swarm(m);
    drive_model(m);
    if (sim_->busy_o) return fail(tag, "busy_o before start");
    const long draws0 = draws_;
    sim_->start_i = 1;
    tick();
    sim_->start_i = 0;
    const std::uint64_t c0 = sim_.cycle();  // edge 1
    int n_iter = 0;
    for (int edge = 1;; ++edge) {
      if (edge > 1) {
        sim_->start_i = spurious_starts && (edge == 2 || edge == 700 || edge == kSolveEdges);
        tick();
        sim_->start_i = 0;
      }
      const std::uint64_t cyc = sim_.cycle();
      if (edge != static_cast<int>(cyc - c0 + 1)) return fail(tag, "edge bookkeeping");
      if (sim_->iter_valid_o) {
        const int it = n_iter++;
        std::ostringstream at;
        at << "iteration " << it << " cycle " << cyc << " (edge " << edge << ")";
        if (it > kI) return fail(tag, "iter_valid_o beyond iteration I at " + at.str());
        if (edge != iter_edge(it))
          return fail(tag, "iter_valid_o at " + at.str() + ", expected at edge " + std::to_string(iter_edge(it)));
        const int g = static_cast<int>(sim_->iter_gbest_o);
        if (g != core_.trace_gbest(it))
          return fail(tag, "gbest " + std::to_string(g) + " != C++ " + std::to_string(core_.trace_gbest(it)) +
                               " at " + at.str());
        const std::uint64_t c = bits_of(sim_->iter_cost_o, 0, Cfg::CostT::width);
        const std::uint64_t cr = to_raw(core_.trace_gbest_cost(it));
        if (c != cr)
          return fail(tag, "gbest cost raw " + std::to_string(c) + " != C++ " + std::to_string(cr) + " at " + at.str());
      }
      if (sim_->done_o) {
        if (edge != kSolveEdges)
          return fail(tag, "done_o after edge " + std::to_string(edge) + ", expected " + std::to_string(kSolveEdges));
        break;
      }
      if (!sim_->busy_o) return fail(tag, "busy_o low at edge " + std::to_string(edge));
      if (edge > kSolveEdges) return fail(tag, "no done_o after " + std::to_string(edge) + " edges");
    }
    if (n_iter != kI + 1) return fail(tag, "iter_valid_o pulses " + std::to_string(n_iter));
    if (draws_ - draws0 != kDrawsPerSolve) return fail(tag, "draws " + std::to_string(draws_ - draws0));
    for (int i = 0; i < kWheels; ++i) {
      const std::uint64_t t = bits_of(sim_->tc_o, i * Cfg::TorqueT::width, Cfg::TorqueT::width);
      const std::uint64_t tr = to_raw(ref.tc[i]);
      if (t != tr)
        return fail(tag, "tc[" + std::to_string(i) + "] raw " + std::to_string(t) + " != C++ " + std::to_string(tr) +
                             " at cycle " + std::to_string(sim_.cycle()));
    }
    for (int d = 0; d < kD; ++d)
      if (lanes_[d].state() != core_.lane(d).state()) return fail(tag, "lane " + std::to_string(d) + " state");
    // tc_o holds, done_o is a pulse, busy_o is low.
    tick();
    if (sim_->done_o || sim_->busy_o) return fail(tag, "done_o / busy_o one edge after done");
    for (int i = 0; i < kWheels; ++i)
      if (bits_of(sim_->tc_o, i * Cfg::TorqueT::width, Cfg::TorqueT::width) != to_raw(ref.tc[i]))
        return fail(tag, "tc_o did not hold");
    ++solves_;
    return ::testing::AssertionSuccess();
  }

  int solves() const { return solves_; }
  std::uint64_t cycles() const { return sim_.cycle(); }

 private:
  ::testing::AssertionResult fail(const std::string& tag, const std::string& what) {
    return ::testing::AssertionFailure() << tag << ": " << what;
  }
  void reseed() {
    for (int d = 0; d < kD; ++d) lanes_[d] = Xoshiro128pp(Cfg::lane_seed_states[d]);
  }
  // rand_words_i = each lane's next word; the lanes advance if rand_next_o is 1 at this edge.
  void tick() {
    for (int d = 0; d < kD; ++d) {
      Xoshiro128pp peek = lanes_[d];
      set_bits(sim_->rand_words_i, 32 * d, 32, peek.next());
    }
    const bool next = sim_->rand_next_o;
    sim_.tick();
    if (next) {
      for (int d = 0; d < kD; ++d) lanes_[d].next();
      ++draws_;
    }
  }
  void drive_model(const FxModel& m) {
    for (int i = 0; i < kWheels; ++i) {
      set_bits(sim_->gamma_i, i * Cfg::GammaT::width, Cfg::GammaT::width, to_raw(m.gamma[i]));
      set_bits(sim_->klim_i, i * Cfg::KlimT::width, Cfg::KlimT::width, to_raw(m.klim[i]));
      set_bits(sim_->tprev_i, i * Cfg::TorqueT::width, Cfg::TorqueT::width, to_raw(m.t_prev[i]));
      set_bits(sim_->sca_i, i * Cfg::TorqueT::width, Cfg::TorqueT::width, to_raw(m.sca[i]));
      for (int k = 0; k < kHorizon - 1; ++k)
        set_bits(sim_->gm_i, (k * kWheels + i) * Cfg::GmT::width, Cfg::GmT::width, to_raw(m.gm[k][i]));
      for (int j = 0; j < kHorizon; ++j) {
        set_bits(sim_->mc_i, (j * kWheels + i) * Cfg::MCoefT::width, Cfg::MCoefT::width, to_raw(m.mc[j][i]));
        set_bits(sim_->xs_i, (j * kWheels + i) * Cfg::XAccT::width, Cfg::XAccT::width, to_raw(m.xs[j][i]));
      }
    }
    for (int j = 0; j < kHorizon; ++j)
      set_bits(sim_->mzx_i, j * Cfg::MzAccT::width, Cfg::MzAccT::width, to_raw(m.mzx[j]));
    set_bits(sim_->ttc_i, 0, Cfg::TotalT::width, to_raw(m.tt_c));
    set_bits(sim_->mzr_i, 0, Cfg::MzT::width, to_raw(m.mzr));
  }

  tva::rtl::Sim<Vtva_swarm> sim_;
  PsoMpc core_;
  Xoshiro128pp lanes_[kD];
  long draws_ = 0;
  int solves_ = 0;
};

FxModel model_of(const AllocRequest& r) { return setup_model<Cfg>(quantise_request<Cfg>(r)); }

// Edge-case requests: every field drawn from its extremes, zero and a typical value (fixed seed):
// totals beyond +-4 Te_max (clamped, status 1), previous torques beyond +-Te_max (clamped), the
// largest yaw-moment requests, |kappa| at the validated limit, unloaded and overloaded wheels,
// friction and speed at their limits (speed below the model's minimum).
std::vector<AllocRequest> edge_requests(std::size_t n, unsigned seed) {
  const VehicleParams p{};
  std::mt19937 gen(seed);
  auto pick = [&gen](std::initializer_list<double> v) {
    std::uniform_int_distribution<std::size_t> u(0, v.size() - 1);
    return *(v.begin() + u(gen));
  };
  const double te = p.te_max, fz_max = Cfg::fz_max;
  std::vector<AllocRequest> out;
  // All zero but the loads.
  {
    AllocRequest r{};
    for (int i = 0; i < kWheels; ++i) r.fz[i] = p.static_load(i);
    r.mu = 0.8;
    r.v = 20.0;
    out.push_back(r);
  }
  while (out.size() < n) {
    AllocRequest r{};
    r.tt = pick({-8.0 * te, -4.0 * te, 0.0, 1.0, 600.0, 4.0 * te, 8.0 * te});
    r.mz_ref = pick({-32000.0, -3000.0, 0.0, 2500.0, 32000.0});
    r.mu = pick({0.01, 0.3, 0.8, kRequestMuMax});
    r.v = pick({0.0, 0.5, 20.0, 60.0});
    for (int i = 0; i < kWheels; ++i) {
      r.fz[i] = pick({0.0, 0.5 * p.static_load(i), p.static_load(i), fz_max});
      r.kappa[i] = pick({-kRequestKappaSat, -0.1, 0.0, 0.02, kRequestKappaSat});
      r.t_prev[i] = pick({-1.2 * te, -te, 0.0, 100.0, te, 1.2 * te});
    }
    out.push_back(r);
  }
  return out;
}

std::mt19937 gap_gen(7);
int gap() { return std::uniform_int_distribution<int>(0, 3)(gap_gen); }

// A realistic sequence (golden realistic_requests), warm starts carried, random idle gaps.
TEST(RtlSwarm, RealisticSequence) {
  const VehicleParams p{};
  const auto reqs = realistic_requests(220, 0x5eed0001u, p);
  SwarmBench b;
  for (std::size_t k = 0; k < reqs.size(); ++k) {
    ASSERT_TRUE(b.solve(model_of(reqs[k]), "realistic solve " + std::to_string(k)));
    b.idle(gap());
  }
  std::printf("[swarm] %d solves bit for bit, %llu cycles\n", b.solves(),
              static_cast<unsigned long long>(b.cycles()));
}

// clear_i between solves: the next solve has no warm start of particle 0 (and the lanes restart).
// Every fourth solve also sees start_i while busy (ignored).
TEST(RtlSwarm, ClearInTheMiddle) {
  const VehicleParams p{};
  const auto reqs = realistic_requests(50, 0x5eed0002u, p);
  SwarmBench b;
  for (std::size_t k = 0; k < reqs.size(); ++k) {
    if (k == 25) b.clear();
    ASSERT_TRUE(b.solve(model_of(reqs[k]), "clear sequence solve " + std::to_string(k), k % 4 == 1));
    b.idle(gap());
  }
  std::printf("[swarm] %d solves bit for bit (clear_i before solve 25)\n", b.solves());
}

// Edge-case models in one sequence (their warm starts carried too), no idle gaps.
TEST(RtlSwarm, EdgeCases) {
  const auto reqs = edge_requests(36, 11);
  SwarmBench b;
  for (std::size_t k = 0; k < reqs.size(); ++k)
    ASSERT_TRUE(b.solve(model_of(reqs[k]), "edge solve " + std::to_string(k)));
  std::printf("[swarm] %d edge-case solves bit for bit\n", b.solves());
}

// A reset in the middle of a solve abandons it; the next solves start from scratch.
TEST(RtlSwarm, ResetDuringSolve) {
  const VehicleParams p{};
  const auto reqs = realistic_requests(8, 0x5eed0003u, p);
  SwarmBench b;
  ASSERT_TRUE(b.solve(model_of(reqs[0]), "solve before reset"));
  b.start_only(model_of(reqs[1]), 700);
  b.reset();
  for (std::size_t k = 2; k < reqs.size(); ++k)
    ASSERT_TRUE(b.solve(model_of(reqs[k]), "solve after reset " + std::to_string(k)));
}

}  // namespace
