// test_tb_exp_neg_y.cpp - tva_fx_exp_neg for (YT, PhiWideT), Phi = exp(-y) of the set-up,
// streamed one input per clock against fxm::exp_neg<PhiWideT> at latency kExpLatency, bit for
// bit: edge cases (0, 1 LSB, max, powers of two +- 1, every step of the shift s = -floor(-y log2 e),
// the shift-out boundary to 0, y = 2^small_y_log2), every pattern from 0 to 2^16 past the
// shift-out boundary (the whole range where exp(-y) is not 0) and 10^6 random patterns.
#include <cmath>

#include "Vtb_exp_neg_y.h"
#include "arith_bench.hpp"

namespace {

using namespace tva::rtl::arith;
using C = tva::hls::FxConfig;
using In = C::YT;
using Out = C::PhiWideT;

TEST(RtlFxExpNegY, EdgesAndRandom) {
  const auto ref = raw_fn<In, Out>([](const In& x) { return tva::hls::fxm::exp_neg<Out>(x); });
  constexpr int kF = In::width - In::i_width;
  std::vector<Raw> in;
  add_edges(in, In::width);
  // Shift-out: exp_neg is non-increasing and reaches 0 (s > OutF + 1).
  const long long zero_at = first_true(0, static_cast<long long>(mask(In::width)),
                                       [&](Raw x) { return ref(x) == 0; });
  add_around(in, In::width, zero_at, 256);
  // Every step of the shift s: y log2 e crosses an integer j at y = j ln 2.
  for (int j = 1; j <= Out::width - Out::i_width + 3; ++j)
    add_around(in, In::width, std::llround(std::ldexp(j * std::log(2.0), kF)), 16);
  add_around(in, In::width, 1LL << (kF + C::small_y_log2), 64);
  const long long edges = static_cast<long long>(in.size());
  const long long sweep_end = zero_at + (1LL << 16);
  for (long long x = 0; x <= sweep_end; ++x) in.push_back(static_cast<Raw>(x));
  std::mt19937_64 rng(0xe4e6);
  // Random: half in the range where the output is not 0, half over every pattern.
  std::vector<Raw> r;
  add_random(r, In::width, 500'000, rng);
  for (long long i = 0; i < 500'000; ++i) r.push_back(rng() % static_cast<Raw>(zero_at + 64));
  shuffle(r, rng);
  in.insert(in.end(), r.begin(), r.end());
  const long long n = stream_compare<Vtb_exp_neg_y>("exp_neg_y", in, ref, tva::hls::kExpLatency);
  std::printf("[rtl fx] exp_neg<PhiWideT>(YT): %lld outputs compared (%lld edge cases, 0 from raw "
              "%lld, every raw up to %lld, 10^6 random), latency %d\n",
              n, edges, zero_at, sweep_end, tva::hls::kExpLatency);
  EXPECT_EQ(n, static_cast<long long>(in.size()));
}

}  // namespace
