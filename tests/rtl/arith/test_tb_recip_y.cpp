// test_tb_recip_y.cpp - tva_fx_recip for (YT, InvYT) of the set-up, streamed one input per clock
// against fxm::recip<InvYT> at latency kRecipLatency, bit for bit: edge cases (0, 1 LSB, max,
// powers of two +- 1, the saturation boundary, y = 2^small_y_log2), every pattern below 2^24
// (y < 128: the saturated range, the series switch, every mantissa of the small exponents) and
// 10^6 random patterns.
#include "Vtb_recip_y.h"
#include "arith_bench.hpp"

namespace {

using namespace tva::rtl::arith;
using C = tva::hls::FxConfig;
using In = C::YT;
using Out = C::InvYT;

TEST(RtlFxRecipY, EdgesAndRandom) {
  const auto ref = raw_fn<In, Out>([](const In& x) { return tva::hls::fxm::recip<Out>(x); });
  std::vector<Raw> in;
  add_edges(in, In::width);
  // Saturation: 1/x above Out's maximum for the smallest x; recip is non-increasing.
  const Raw out_max = mask(Out::width);
  const long long sat = first_true(1, static_cast<long long>(mask(In::width)),
                                   [&](Raw x) { return ref(x) != out_max; });
  add_around(in, In::width, sat, 64);
  // The set-up's series switch y = 2^small_y_log2 (1/y is used at and above it).
  add_around(in, In::width, 1LL << (In::width - In::i_width + C::small_y_log2), 64);
  const long long edges = static_cast<long long>(in.size());
  constexpr Raw kLow = 1ull << 24;
  for (Raw x = 0; x < kLow; ++x) in.push_back(x);
  std::mt19937_64 rng(0x5eed0000 + In::width);
  add_random(in, In::width, 1'000'000, rng);
  const long long n = stream_compare<Vtb_recip_y>("recip_y", in, ref, tva::hls::kRecipLatency);
  std::printf("[rtl fx] recip<InvYT>(YT): %lld outputs compared (%lld edge cases, saturation below "
              "raw %lld, every raw < 2^24, 10^6 random), latency %d\n",
              n, edges, sat, tva::hls::kRecipLatency);
  EXPECT_EQ(n, static_cast<long long>(in.size()));
}

}  // namespace
