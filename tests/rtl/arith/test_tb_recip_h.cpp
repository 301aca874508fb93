// test_tb_recip_h.cpp - tva_fx_recip for (HT, InvHT), Fz / Kx of the set-up: every HT value
// (2^24; it covers the saturation boundary, every power of two and every seed ROM step), ascending,
// then edge cases and 10^6 random patterns in random order, streamed one input per clock against
// fxm::recip<InvHT> at latency kRecipLatency, bit for bit.
#include "Vtb_recip_h.h"
#include "arith_bench.hpp"

namespace {

using namespace tva::rtl::arith;
using C = tva::hls::FxConfig;
using In = C::HT;
using Out = C::InvHT;

TEST(RtlFxRecipH, ExhaustiveEveryHValueAndRandom) {
  const auto ref = raw_fn<In, Out>([](const In& x) { return tva::hls::fxm::recip<Out>(x); });
  std::vector<Raw> in;
  for (Raw x = 0; x <= mask(In::width); ++x) in.push_back(x);
  const Raw out_max = mask(Out::width);
  const long long sat = first_true(1, static_cast<long long>(mask(In::width)),
                                   [&](Raw x) { return ref(x) != out_max; });
  std::vector<Raw> r;
  add_edges(r, In::width);
  add_around(r, In::width, sat, 64);
  std::mt19937_64 rng(0x5eed0000 + In::width);
  add_random(r, In::width, 1'000'000, rng);
  shuffle(r, rng);
  in.insert(in.end(), r.begin(), r.end());
  const long long n = stream_compare<Vtb_recip_h>("recip_h", in, ref, tva::hls::kRecipLatency);
  std::printf("[rtl fx] recip<InvHT>(HT): %lld outputs compared (all 2^%d values, then %zu edge "
              "and random; saturation below raw %lld), latency %d\n",
              n, In::width, r.size(), sat, tva::hls::kRecipLatency);
  EXPECT_EQ(n, static_cast<long long>(in.size()));
}

}  // namespace
