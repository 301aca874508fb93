// test_rng_bank.cpp - tva_rng_bank cycle by cycle against the golden PSO's lanes
// (golden Pso(p, PsoConfig{}).lanes(), whose states are hls/alloc/config.hpp lane_seed_states)
// and hls/rng PsoRngBank: >= 10^6 cycles under a random pattern of next_i / reseed_i; all lane
// words equal at every cycle.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <random>

#include "Vtva_rng_bank.h"
#include "alloc/config.hpp"
#include "alloc/pso.hpp"
#include "alloc/rng.hpp"
#include "model/vehicle_params.hpp"
#include "rng/xoshiro128pp.hpp"
#include "rtl_sim.hpp"

namespace {

using tva::hls::FxConfig;
constexpr int kLanes = FxConfig::dims;
using Lanes = std::array<tva::Xoshiro128pp, kLanes>;

std::uint32_t peek(const tva::Xoshiro128pp& g) {
  tva::Xoshiro128pp c = g;
  return c.next();
}

TEST(RtlRngBank, SeedsAreTheGoldenPsoLanes) {
  const tva::Pso pso(tva::VehicleParams{}, tva::PsoConfig{});
  for (int d = 0; d < kLanes; ++d) {
    EXPECT_EQ(pso.lanes()[static_cast<std::size_t>(d)].state(),
              FxConfig::lane_seed_states[static_cast<std::size_t>(d)])
        << "lane " << d;
  }
}

TEST(RtlRngBank, StreamsMatchGoldenLanesEveryCycle) {
  constexpr long long kCycles = 1'100'000;
  const Lanes start = tva::Pso(tva::VehicleParams{}, tva::PsoConfig{}).lanes();
  Lanes gold = start;
  tva::hls::PsoRngBank hw;  // reset state: the same lanes
  tva::rtl::Sim<Vtva_rng_bank> sim("rng_bank");
  sim->reseed_i = 0;
  sim->next_i = 0;
  sim.reset();
  std::mt19937_64 rng(777);
  long long steps = 0, reseeds = 0, compared = 0;
  for (long long c = 0; c < kCycles; ++c) {
    for (int d = 0; d < kLanes; ++d) {
      const auto got = static_cast<std::uint32_t>(tva::rtl::bits_of(sim->words_o, 32 * d, 32));
      ASSERT_EQ(got, peek(gold[static_cast<std::size_t>(d)]))
          << "first difference at cycle " << sim.cycle() << ", lane " << d;
    }
    ++compared;
    const std::uint64_t r = rng();
    // As the swarm drives it: bursts of 16 particle updates with pauses, plus random patterns.
    const long long phase = c % 28;
    const bool burst = ((c >> 14) & 1) == 0;
    const bool next = burst ? phase < 16 : (r & 3) != 0;
    const bool reseed = ((r >> 8) & 2047) == 0;
    sim->next_i = next ? 1 : 0;
    sim->reseed_i = reseed ? 1 : 0;
    sim.tick();
    if (reseed) {
      gold = start;
      hw.reseed();
      ++reseeds;
    } else if (next) {
      const tva::hls::PsoRngWords w = hw.draw();
      for (int d = 0; d < kLanes; ++d) {
        ASSERT_EQ(w[static_cast<std::size_t>(d)].to_uint(), gold[static_cast<std::size_t>(d)].next())
            << "hls bank and golden disagree, lane " << d;
      }
      ++steps;
    }
  }
  std::printf("[rtl rng bank] %lld cycles x %d lanes compared: %lld steps, %lld reseeds\n",
              compared, kLanes, steps, reseeds);
  EXPECT_GT(reseeds, 100);
}

}  // namespace
