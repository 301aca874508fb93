// arith_bench.hpp - streaming bench for the pipelined fixed-point units of rtl/arith: a new raw
// input every clock, each output compared bit for bit with the C++ function (hls/alloc/
// fx_math.hpp) at the exact latency of hls/alloc/cycle_model.hpp, and the input sets (edge cases
// and random patterns) the benches draw from. Wrapper tops have ports clk_i, rst_ni, x_i, y_o.
#ifndef TVA_TESTS_RTL_ARITH_BENCH_HPP
#define TVA_TESTS_RTL_ARITH_BENCH_HPP

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "alloc/config.hpp"
#include "alloc/cycle_model.hpp"
#include "alloc/fx_math.hpp"
#include "rtl_sim.hpp"

namespace tva::rtl::arith {

using Raw = std::uint64_t;

// y = f(x) on raw patterns: the C++ function the unit implements.
template <class In, class Out, class F>
auto raw_fn(F f) {
  return [f](Raw x) { return hls::to_raw<Out>(f(hls::from_raw<In>(static_cast<long long>(x)))); };
}

// Streams `inputs` into the model (x_i driven before edge k = inputs[k]) and compares y_o after
// edge k with ref(inputs[k - latency + 1]). Fails at the first difference, printing the cycle,
// the input and both outputs. Returns the number of outputs compared.
template <class Model, class Ref>
long long stream_compare(const std::string& name, const std::vector<Raw>& inputs, Ref ref,
                         int latency) {
  std::vector<Raw> want(inputs.size());
  for (std::size_t i = 0; i < inputs.size(); ++i) want[i] = ref(inputs[i]);
  Sim<Model> sim(name);
  sim.reset();
  const std::size_t n = inputs.size();
  long long compared = 0;
  for (std::size_t k = 0; k + 1 < n + static_cast<std::size_t>(latency); ++k) {
    sim->x_i = static_cast<std::remove_reference_t<decltype(sim->x_i)>>(inputs[std::min(k, n - 1)]);
    sim.tick();
    if (k + 1 >= static_cast<std::size_t>(latency)) {
      const std::size_t j = k + 1 - static_cast<std::size_t>(latency);
      const Raw got = static_cast<Raw>(sim->y_o);
      if (got != want[j]) {
        ADD_FAILURE() << name << ": first difference at cycle " << sim.cycle() << " (input #" << j
                      << " = 0x" << std::hex << inputs[j] << "): RTL 0x" << got << ", C++ 0x"
                      << want[j] << std::dec;
        return compared;
      }
      ++compared;
    }
  }
  return compared;
}

// ---- input sets (raw patterns of a W-bit type)
inline Raw mask(int w) { return (w >= 64) ? ~0ull : ((1ull << w) - 1); }

// 0, 1, 2, 3, max, max - 1, 2^k - 1, 2^k, 2^k + 1 for every k, in range.
inline void add_edges(std::vector<Raw>& v, int w) {
  for (Raw x : std::initializer_list<Raw>{0, 1, 2, 3, mask(w), mask(w) - 1}) v.push_back(x & mask(w));
  for (int k = 1; k < w; ++k) {
    const Raw p = 1ull << k;
    v.push_back(p - 1);
    v.push_back(p);
    v.push_back(p + 1);
  }
}
// Every pattern within `radius` of `centre`, in range.
inline void add_around(std::vector<Raw>& v, int w, long long centre, long long radius) {
  for (long long x = centre - radius; x <= centre + radius; ++x)
    if (x >= 0 && static_cast<Raw>(x) <= mask(w)) v.push_back(static_cast<Raw>(x));
}
// Smallest raw x in [lo, hi] with pred(x) true, for a predicate that is monotone (false ... true).
template <class P>
long long first_true(long long lo, long long hi, P pred) {
  while (lo < hi) {
    const long long mid = lo + (hi - lo) / 2;
    if (pred(static_cast<Raw>(mid))) hi = mid;
    else lo = mid + 1;
  }
  return lo;
}
// n random patterns: a third uniform, a third log-uniform (random bit length, random bits), a
// third normalised mantissas at the 6-bit ROM steps +- a few LSB (seed / 2^(k/64) boundaries).
inline void add_random(std::vector<Raw>& v, int w, long long n, std::mt19937_64& rng) {
  for (long long i = 0; i < n; ++i) {
    const Raw r = rng();
    const int kind = static_cast<int>(i % 3);
    if (kind == 0) {
      v.push_back(r & mask(w));
    } else if (kind == 1) {
      const int len = 1 + static_cast<int>((r >> 58) % static_cast<Raw>(w));
      v.push_back((r & mask(len)) | (1ull << (len - 1)));
    } else {
      const int len = 8 + static_cast<int>((r >> 58) % static_cast<Raw>(w - 7));
      // leading one at len - 1, 6 random bits below it, then a pattern near a step boundary
      const Raw top = (1ull << (len - 1)) | (((r >> 40) & 63) << (len - 7));
      const long long off = static_cast<long long>((r >> 32) & 7) - 4;
      const long long x = static_cast<long long>(top) + off;
      v.push_back(static_cast<Raw>(x) & mask(w));
    }
  }
}

inline void shuffle(std::vector<Raw>& v, std::mt19937_64& rng) { std::shuffle(v.begin(), v.end(), rng); }

}  // namespace tva::rtl::arith

#endif  // TVA_TESTS_RTL_ARITH_BENCH_HPP
