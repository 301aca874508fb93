// PsoRngBank (hls/rng/xoshiro128pp.hpp) against the golden PSO's nine lane streams
// (golden/alloc/pso.hpp), and r_hi / r_lo against golden rng_hi16 / rng_lo16.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "alloc/mpc_model.hpp"
#include "alloc/pso.hpp"
#include "alloc/rng.hpp"
#include "model/vehicle_params.hpp"
#include "rng/xoshiro128pp.hpp"

namespace tva::hls {
namespace {

using Golden = ::tva::Xoshiro128pp;

static_assert(kPsoRngLanes == kPsoDims, "one generator per PSO coordinate");
static_assert(RngHalf::width == 16 && RngHalf::i_width == 0 && !RngHalf::sign,
              "r1 / r2 are unsigned 0.16 fractions");

// Requests that differ in total torque, yaw moment, speed and friction; all valid.
std::vector<AllocRequest> requests(const VehicleParams& p) {
  std::vector<AllocRequest> out;
  const double tts[] = {400.0, -900.0, 1500.0, 0.0, 2100.0};
  const double mzs[] = {800.0, -2500.0, 0.0, 4000.0, -300.0};
  for (int k = 0; k < 5; ++k) {
    AllocRequest r;
    for (int i = 0; i < kWheels; ++i) {
      r.fz[i] = p.static_load(i) * (0.8 + 0.1 * i);
      r.kappa[i] = 0.01 * (i - 1.5) * (k + 1) / 5.0;
      r.t_prev[i] = 50.0 * (i + 1) - 100.0 * k;
    }
    r.mu = 0.3 + 0.15 * k;
    r.v = 10.0 + 5.0 * k;
    r.tt = tts[k];
    r.mz_ref = mzs[k];
    out.push_back(r);
  }
  return out;
}

void expect_same_states(const PsoRngBank& bank, const std::array<Golden, kPsoDims>& lanes,
                        const char* where) {
  for (int d = 0; d < kPsoDims; ++d) {
    EXPECT_EQ(bank.lane(d).state(), lanes[static_cast<std::size_t>(d)].state())
        << where << ", lane " << d;
  }
}

TEST(PsoRngBank, ResetStateIsTheGoldenPsoSeeding) {
  const VehicleParams p;
  const Pso pso(p, PsoConfig{});
  const PsoRngBank bank;
  expect_same_states(bank, pso.lanes(), "after construction");
  // The reset table, re-derived here step by step: one splitmix64 counter from PsoConfig::seed,
  // two outputs per lane, low half first.
  std::uint64_t sm = PsoConfig{}.seed;
  for (int d = 0; d < kPsoDims; ++d) {
    const std::uint64_t z0 = splitmix64_next(sm), z1 = splitmix64_next(sm);
    const Xoshiro128ppHw::State s{static_cast<std::uint32_t>(z0), static_cast<std::uint32_t>(z0 >> 32),
                                  static_cast<std::uint32_t>(z1), static_cast<std::uint32_t>(z1 >> 32)};
    EXPECT_EQ(kPsoRngResetStates[static_cast<std::size_t>(d)], s) << "lane " << d;
  }
  // Lanes are distinct generators.
  for (int d = 1; d < kPsoDims; ++d) EXPECT_NE(bank.lane(d).state(), bank.lane(0).state());
}

TEST(PsoRngBank, OtherSeedsAndReseedFollowGolden) {
  const VehicleParams p;
  for (std::uint64_t seed : {0ULL, 1ULL, 0xffffffffffffffffULL, 123456789ULL}) {
    PsoConfig c;
    c.seed = seed;
    Pso pso(p, c);
    PsoRngBank bank(c);
    expect_same_states(bank, pso.lanes(), "seeded");
    EXPECT_EQ(PsoRngBank(pso_lane_states(seed)).lane(4).state(), pso.lanes()[4].state());
  }
  // reseed() returns to the reset state after use, as golden Pso::reseed() does.
  Pso pso(p, PsoConfig{});
  PsoRngBank bank;
  const MpcModel m(requests(p)[0], p);
  (void)pso.solve(m, std::nullopt);
  for (int k = 0; k < 100; ++k) (void)bank.draw();
  pso.reseed();
  bank.reseed();
  expect_same_states(bank, pso.lanes(), "after reseed");
}

// Golden PSO solves in sequence (warm-started as in the closed loop) against the bank: per solve
// the bank draws once per evaluation, P (I + 1) times; every word equals the golden lane's word
// and the states agree after every solve.
TEST(PsoRngBank, EqualsTheGoldenPsoLaneStreamsOverSolves) {
  const VehicleParams p;
  const auto reqs = requests(p);
  struct Size {
    int particles, iterations, pattern;
  };
  const PsoConfig def{};
  for (Size s : {Size{def.particles, def.iterations, def.pattern_iterations}, Size{5, 3, 0}, Size{1, 0, 0},
                 Size{3, 2, 5}}) {
    PsoConfig c;
    c.particles = s.particles;
    c.gbest_delay = std::min(c.gbest_delay, s.particles);  // the delay is at most the swarm
    c.iterations = s.iterations;
    c.pattern_iterations = s.pattern;
    Pso pso(p, c);
    PsoRngBank bank(c);
    std::optional<Plan> prev;
    long long words = 0;
    for (std::size_t k = 0; k < reqs.size(); ++k) {
      std::array<Golden, kPsoDims> ref = pso.lanes();  // golden lanes before the solve
      const MpcModel m(reqs[k], p);
      int traces = 0;
      const PsoResult res =
          pso.solve(m, prev, [&](int, double, const PsoPosition&, const Plan&) { ++traces; });
      prev = res.plan;
      ASSERT_EQ(traces, c.iterations + c.pattern_iterations + 1);
      ASSERT_EQ(res.evaluations, c.particles * (c.iterations + c.pattern_iterations + 1));
      for (int e = 0; e < res.evaluations; ++e) {  // one particle update per evaluation
        const PsoRngWords w = bank.draw();
        for (int d = 0; d < kPsoDims; ++d) {
          ASSERT_EQ(w[static_cast<std::size_t>(d)].to_uint(), ref[static_cast<std::size_t>(d)].next())
              << "solve " << k << ", draw " << e << ", lane " << d;
          ++words;
        }
      }
      expect_same_states(bank, pso.lanes(), "after a solve");
    }
    EXPECT_EQ(words, static_cast<long long>(reqs.size()) * kPsoDims * s.particles *
                         (s.iterations + s.pattern + 1));
  }
}

// End to end through the PSO's use of the words: with one particle, no iterations and no
// previous plan, the golden result is the repaired random initial position
// X[d] = lo + R u, u = (w >> 16) / 65536 of the first word of lane d. Rebuilt from the bank's
// words through r_hi it must equal the golden trace exactly.
TEST(PsoRngBank, FirstWordsGiveTheGoldenInitialPosition) {
  const VehicleParams p;
  PsoConfig c;
  c.particles = 1;
  c.gbest_delay = 1;  // the delay is at most the swarm
  c.iterations = 0;
  c.pattern_iterations = 0;
  const double lo = -2.0 * p.te_max, hi = 2.0 * p.te_max, range = hi - lo;  // as golden
  for (const AllocRequest& r : requests(p)) {
    Pso pso(p, c);  // fresh: particle 0 is random (no previous plan)
    PsoRngBank bank(c);
    const MpcModel m(r, p);
    PsoPosition traced{};
    (void)pso.solve(m, std::nullopt,
                    [&](int, double, const PsoPosition& x, const Plan&) { traced = x; });
    const PsoRngWords w = bank.draw();
    PsoPosition x{};
    for (int d = 0; d < kPsoDims; ++d) x[d] = lo + range * r_hi(w[static_cast<std::size_t>(d)]).to_double();
    (void)repair_position(x, m.tt(), p.te_max);
    for (int d = 0; d < kPsoDims; ++d) EXPECT_EQ(x[d], traced[d]) << "coordinate " << d;
  }
}

TEST(RngHalves, EqualGoldenExactlyForEveryHalfWord) {
  // Every 16-bit value in each half, the other half varying.
  for (std::uint32_t h = 0; h < 65536; ++h) {
    const std::uint32_t other = (h * 40503u + 12345u) & 0xffffu;
    const RngWord hi_word = (h << 16) | other;
    const RngWord lo_word = (other << 16) | h;
    ASSERT_EQ(r_hi(hi_word).to_double(), rng_hi16(hi_word.to_uint())) << h;
    ASSERT_EQ(r_lo(lo_word).to_double(), rng_lo16(lo_word.to_uint())) << h;
    // Exact comparison of the fixed-point value with the double, and the raw bits.
    ASSERT_TRUE(r_hi(hi_word) == static_cast<double>(h) / 65536.0) << h;
    ASSERT_EQ(r_lo(lo_word).slc<16>(0).to_uint(), h);
  }
  EXPECT_EQ(r_hi(RngWord(0xffff0000u)).to_double(), 65535.0 / 65536.0);
  EXPECT_EQ(r_lo(RngWord(0xffff0000u)).to_double(), 0.0);
  EXPECT_EQ(r_hi(RngWord(0x80000000u)).to_double(), 0.5);
  EXPECT_EQ(r_lo(RngWord(0x00008000u)).to_double(), 0.5);
}

TEST(RngHalves, EqualGoldenOnThePsoStream) {
  PsoRngBank bank;
  std::array<Golden, kPsoDims> ref = Pso(VehicleParams{}, PsoConfig{}).lanes();
  for (int k = 0; k < 20000; ++k) {
    const PsoRngWords w = bank.draw();
    for (int d = 0; d < kPsoDims; ++d) {
      const std::uint32_t g = ref[static_cast<std::size_t>(d)].next();
      ASSERT_EQ(r_hi(w[static_cast<std::size_t>(d)]).to_double(), rng_hi16(g));
      ASSERT_EQ(r_lo(w[static_cast<std::size_t>(d)]).to_double(), rng_lo16(g));
    }
  }
}

}  // namespace
}  // namespace tva::hls
