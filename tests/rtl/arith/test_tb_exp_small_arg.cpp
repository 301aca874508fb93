// test_tb_exp_small_arg.cpp - tva_fx_exp_small for (ExpArgT, ExpSmallT), exp(pkx3 dfz) of the
// set-up: every ExpArgT pattern (2^20, the whole signed range (-1, 1)), ascending and shuffled,
// streamed one per clock against fxm::exp_small<ExpSmallT> at latency kExpLatency, bit for bit.
#include "Vtb_exp_small_arg.h"
#include "arith_bench.hpp"

namespace {

using namespace tva::rtl::arith;
using C = tva::hls::FxConfig;
using In = C::ExpArgT;
using Out = C::ExpSmallT;

TEST(RtlFxExpSmallArg, ExhaustiveEveryArgument) {
  const auto ref = raw_fn<In, Out>([](const In& x) { return tva::hls::fxm::exp_small<Out>(x); });
  std::vector<Raw> in;
  for (Raw x = 0; x <= mask(In::width); ++x) in.push_back(x);
  std::mt19937_64 rng(23);
  std::vector<Raw> sh = in;
  shuffle(sh, rng);
  in.insert(in.end(), sh.begin(), sh.end());
  const long long n = stream_compare<Vtb_exp_small_arg>("exp_small_arg", in, ref, tva::hls::kExpLatency);
  std::printf("[rtl fx] exp_small<ExpSmallT>(ExpArgT): %lld outputs compared (2 x 2^%d inputs), "
              "latency %d\n",
              n, In::width, tva::hls::kExpLatency);
  EXPECT_EQ(n, static_cast<long long>(in.size()));
}

}  // namespace
