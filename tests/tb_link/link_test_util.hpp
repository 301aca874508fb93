// link_test_util.hpp - test-side instruments for the line tests, written independently of the
// code under test: a pin decoder sampling at mid-bit, a perfect board transmitter, a binomial
// bound and a trace hash.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "link/protocol.hpp"

namespace tva::link::test {

namespace proto = tva::hls::link;

// Expects `count` successes out of n trials of probability p within 5 standard deviations of the
// mean n p (a false alarm of a correct model has probability 6e-7 per check).
inline void expect_binomial(std::uint64_t count, std::uint64_t n, double p,
                            const std::string& what) {
  const double mean = static_cast<double>(n) * p;
  const double sigma = std::sqrt(static_cast<double>(n) * p * (1 - p));
  EXPECT_LE(std::fabs(static_cast<double>(count) - mean), 5 * sigma)
      << what << ": " << count << " of " << n << ", expected " << mean << " +- 5 x " << sigma;
}

struct DecodedChar {
  std::uint64_t start;  // clock of the falling edge
  std::uint8_t byte;
  bool stop_high;
};

// Decodes an 8N1 pin trace (one level per clock, idle high before clock 0): each falling edge on
// an idle line starts a character; bit n is the level at clock start + floor((n + 0.5) * bit).
inline std::vector<DecodedChar> decode_pin(const std::vector<std::uint8_t>& trace, double bit) {
  std::vector<DecodedChar> out;
  bool prev = true;
  std::size_t k = 0;
  auto at = [&](std::uint64_t s, int n) {
    return s + static_cast<std::uint64_t>(std::floor((n + 0.5) * bit));
  };
  while (k < trace.size()) {
    const bool level = trace[k] != 0;
    if (prev && !level) {
      const std::uint64_t s = k;
      const std::uint64_t stop_at = at(s, proto::kBitsPerChar - 1);
      if (stop_at >= trace.size()) break;
      if (trace[at(s, 0)] != 0) {  // start bit gone by mid-bit: not a character
        k = at(s, 0);
        prev = true;
        continue;
      }
      std::uint8_t byte = 0;
      for (int b = 0; b < 8; ++b) byte |= static_cast<std::uint8_t>((trace[at(s, 1 + b)] & 1) << b);
      out.push_back({s, byte, trace[stop_at] != 0});
      k = stop_at + 1;
      prev = trace[stop_at] != 0;
      continue;
    }
    prev = level;
    ++k;
  }
  return out;
}

// A perfect board transmitter: bytes at exactly `cpb` clocks per bit, `lead` idle clocks first,
// gaps[i] idle bit times after character i. `corrupt` may change the level of any clock (character
// index, bit 0..9 or >= 10 in the gap, clock within the bit, level) -> new level.
class PerfectTx {
 public:
  using Corrupt = std::function<bool(std::size_t, int, int, bool)>;
  PerfectTx(int cpb, std::vector<std::uint8_t> bytes, std::vector<int> gaps, int lead,
            Corrupt corrupt = {})
      : cpb_(cpb),
        bytes_(std::move(bytes)),
        gaps_(std::move(gaps)),
        lead_(lead),
        corrupt_(std::move(corrupt)) {}

  bool done() const { return c_ >= bytes_.size(); }
  // Level of the next clock (idle high once every character is out).
  bool next() {
    ++clock_;
    if (lead_ > 0) {
      --lead_;
      return true;
    }
    if (done()) return true;
    if (bit_ == 0 && pos_ == 0) starts.push_back(clock_ - 1);
    bool level = true;
    if (bit_ == 0) {
      level = false;
    } else if (bit_ <= 8) {
      level = ((bytes_[c_] >> (bit_ - 1)) & 1) != 0;
    }
    if (corrupt_) level = corrupt_(c_, bit_, pos_, level);
    if (++pos_ == cpb_) {
      pos_ = 0;
      if (++bit_ == proto::kBitsPerChar + (c_ < gaps_.size() ? gaps_[c_] : 0)) {
        bit_ = 0;
        ++c_;
      }
    }
    return level;
  }
  std::vector<std::uint64_t> starts;  // clock of each start bit

 private:
  int cpb_;
  std::vector<std::uint8_t> bytes_;
  std::vector<int> gaps_;
  int lead_;
  Corrupt corrupt_;
  std::size_t c_ = 0;
  int bit_ = 0, pos_ = 0;
  std::uint64_t clock_ = 0;
};

inline std::vector<std::uint8_t> random_bytes(std::size_t n, std::uint32_t seed) {
  std::mt19937 gen(seed);
  std::vector<std::uint8_t> v(n);
  for (auto& b : v) b = static_cast<std::uint8_t>(gen() & 0xFF);
  return v;
}

// FNV-1a, to compare long traces.
struct Fnv {
  std::uint64_t h = 1469598103934665603ULL;
  void add(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      h ^= (v >> (8 * i)) & 0xFF;
      h *= 1099511628211ULL;
    }
  }
};

}  // namespace tva::link::test
