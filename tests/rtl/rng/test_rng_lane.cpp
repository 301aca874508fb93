// test_rng_lane.cpp - tva_xoshiro128pp_lane (default seed: PSO lane 0) cycle by cycle against
// hls/rng Xoshiro128ppHw, whose next() is one clock (word of the current state, then the
// update), and golden Xoshiro128pp in lockstep: >= 10^6 cycles under a random pattern of next_i,
// reseed_i and asynchronous resets; word_o equal at every cycle.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <random>

#include "Vtva_xoshiro128pp_lane.h"
#include "alloc/config.hpp"
#include "alloc/rng.hpp"
#include "rng/xoshiro128pp.hpp"
#include "rtl_sim.hpp"

namespace {

using tva::hls::FxConfig;
using tva::hls::Xoshiro128ppHw;

// Word of the current state without advancing (a copy steps instead).
std::uint32_t peek(const Xoshiro128ppHw& g) {
  Xoshiro128ppHw c = g;
  return c.next().to_uint();
}

TEST(RtlRngLane, StreamMatchesHlsModelEveryCycle) {
  constexpr long long kCycles = 1'200'000;
  const Xoshiro128ppHw::State seed = FxConfig::lane_seed_states[0];
  tva::rtl::Sim<Vtva_xoshiro128pp_lane> sim("rng_lane");
  sim->reseed_i = 0;
  sim->next_i = 0;
  sim.reset();
  Xoshiro128ppHw hw(seed);
  tva::Xoshiro128pp gold(seed);
  std::mt19937_64 rng(20240611);
  long long steps = 0, reseeds = 0, resets = 0, compared = 0;
  for (long long c = 0; c < kCycles; ++c) {
    const std::uint32_t want = peek(hw);
    ASSERT_EQ(sim->word_o, want) << "first difference at cycle " << sim.cycle() << " (bench step "
                                 << c << ")";
    ++compared;
    const std::uint64_t r = rng();
    // Patterns: mostly random next_i (p = 5/8), long runs of next_i = 1, rare reseeds and resets.
    const bool run = ((c >> 12) & 3) == 0;
    const bool next = run || (r & 7) < 5;
    const bool reseed = ((r >> 8) & 4095) == 0;
    if (((r >> 24) & 65535) == 0) {
      // Asynchronous reset in the middle of a cycle: the state loads the seed at once.
      sim->rst_ni = 0;
      sim->eval();
      hw.seed(seed);
      gold = tva::Xoshiro128pp(seed);
      ASSERT_EQ(sim->word_o, peek(hw)) << "during reset at cycle " << sim.cycle();
      sim->next_i = 1;  // ignored while in reset
      sim.tick();
      ASSERT_EQ(sim->word_o, peek(hw)) << "reset held over an edge, cycle " << sim.cycle();
      sim->rst_ni = 1;
      sim->eval();
      ++resets;
      continue;
    }
    sim->next_i = next ? 1 : 0;
    sim->reseed_i = reseed ? 1 : 0;
    sim.tick();
    if (reseed) {
      hw.seed(seed);
      gold = tva::Xoshiro128pp(seed);
      ++reseeds;
    } else if (next) {
      const std::uint32_t w = hw.next().to_uint();
      ASSERT_EQ(w, gold.next()) << "hls model and golden disagree";
      ++steps;
    }
  }
  std::printf("[rtl rng lane] %lld cycles compared: %lld steps, %lld reseeds, %lld resets\n",
              compared, steps, reseeds, resets);
  EXPECT_GT(reseeds, 100);
  EXPECT_GT(resets, 5);
}

}  // namespace
