// test_tb_recip_speed.cpp - tva_fx_recip for (SpeedT, InvSpeedT), 1/V of the set-up: every SpeedT
// value (2^18), ascending and shuffled, streamed one per clock, against fxm::recip<InvSpeedT> at
// latency kRecipLatency, bit for bit.
#include "Vtb_recip_speed.h"
#include "arith_bench.hpp"

namespace {

using namespace tva::rtl::arith;
using C = tva::hls::FxConfig;
using In = C::SpeedT;
using Out = C::InvSpeedT;

TEST(RtlFxRecipSpeed, ExhaustiveEverySpeedValue) {
  const auto ref = raw_fn<In, Out>([](const In& x) { return tva::hls::fxm::recip<Out>(x); });
  std::vector<Raw> in;
  for (Raw x = 0; x <= mask(In::width); ++x) in.push_back(x);
  std::mt19937_64 rng(11);
  std::vector<Raw> sh = in;
  shuffle(sh, rng);
  in.insert(in.end(), sh.begin(), sh.end());
  const long long n = stream_compare<Vtb_recip_speed>("recip_speed", in, ref, tva::hls::kRecipLatency);
  std::printf("[rtl fx] recip<InvSpeedT>(SpeedT): %lld outputs compared (2 x 2^%d inputs), latency %d\n",
              n, In::width, tva::hls::kRecipLatency);
  EXPECT_EQ(n, static_cast<long long>(in.size()));
}

}  // namespace
