// test_tb_fx_limbs.cpp - tva_fx_square and tva_mul_limbs (exact products on 18x18 multipliers) at
// the evaluator's widths against exact 128-bit integer products: every edge pattern (0, +-1,
// the extremes, every power of two and its neighbours, all-ones limbs) against every other, and
// 300,000 random input sets. A deliberately wrong reference (the square of the low limb only) is
// checked to disagree, so the comparison can fail.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

#include "Vtb_fx_limbs.h"
#include "alloc/pso_mpc.hpp"
#include "rtl_sim.hpp"

namespace {

__extension__ typedef __int128 I128;
__extension__ typedef unsigned __int128 U128;
using tva::rtl::bits_of;
using tva::rtl::set_bits;
using C = tva::hls::FxConfig;

constexpr int kLimbW = C::limb_width;
constexpr int kDuW = C::TorqueT::width + 1;
constexpr int kSW = C::SlipT::width;
constexpr int kXW = C::XTermT::width;
constexpr int kEW = C::ErrT::width;
constexpr int kWW = C::WTrackT::width;
constexpr int kE2W = C::SumErr2T::width;
constexpr int kU2W = C::SumU2T::width;
constexpr int kTW = 2 * C::XTermT::width + 1;
constexpr int kCW = C::AccelT::width;
constexpr int kDxW = C::PosT::width + 1;
constexpr int kNW = C::RecipNT::width;
constexpr int kRW = tva::hls::RepairTypesT<C>::RT::width;

std::uint64_t mask(int w) { return w >= 64 ? ~0ull : ((1ull << w) - 1); }
I128 sval(std::uint64_t x, int w) { return static_cast<I128>(tva::rtl::sext(x, w)); }
// The low w bits of an exact value (two's complement), as a 128-bit pattern.
U128 pattern(I128 v, int w) {
  const U128 m = (w >= 128) ? ~static_cast<U128>(0) : ((static_cast<U128>(1) << w) - 1);
  return static_cast<U128>(v) & m;
}
template <class Port>
U128 read(const Port& p, int w) {
  U128 r = bits_of(p, 0, w < 64 ? w : 64);
  if (w > 64) r |= static_cast<U128>(bits_of(p, 64, w - 64)) << 64;
  return r;
}

// Edge patterns of a w-bit field.
std::vector<std::uint64_t> edges(int w) {
  std::vector<std::uint64_t> e{0, 1, mask(w), mask(w) - 1, mask(w) >> 1, (mask(w) >> 1) + 1};
  for (int k = 0; k < w; ++k) {
    const std::uint64_t p = 1ull << k;
    e.push_back(p);
    e.push_back((p - 1) & mask(w));
    e.push_back((p + 1) & mask(w));
    e.push_back((~p) & mask(w));
    e.push_back((0 - p) & mask(w));
  }
  for (int k = 0; k < w; k += kLimbW) e.push_back((mask(kLimbW) << k) & mask(w));
  return e;
}

struct Inputs {
  std::uint64_t du, d, x, e, w, se2, su2, t, c, dx, n, r;
};

class Bench {
 public:
  long long checked = 0;
  long long mismatches = 0;

  void run(const Inputs& in, bool wrong_reference = false) {
    m_.du_i = static_cast<std::uint32_t>(in.du & mask(kDuW));
    m_.d_i = static_cast<std::uint32_t>(in.d & mask(kSW));
    m_.x_i = static_cast<std::uint32_t>(in.x & mask(kXW));
    m_.e_i = static_cast<std::uint32_t>(in.e & mask(kEW));
    m_.w_i = static_cast<std::uint32_t>(in.w & mask(kWW));
    m_.se2_i = in.se2 & mask(kE2W);
    m_.su2_i = in.su2 & mask(kU2W);
    m_.t_i = in.t & mask(kTW);
    m_.c_i = static_cast<std::uint32_t>(in.c & mask(kCW));
    m_.dx_i = static_cast<std::uint32_t>(in.dx & mask(kDxW));
    m_.n_i = static_cast<std::uint32_t>(in.n & mask(kNW));
    m_.r_i = static_cast<std::uint32_t>(in.r & mask(kRW));
    m_.eval();
    auto sq = [&](std::uint64_t a, int w) {
      I128 v = sval(a, w);
      if (wrong_reference) v = static_cast<I128>(a & mask(kLimbW));
      return pattern(v * v, 2 * w);
    };
    const I128 w = static_cast<I128>(in.w & mask(kWW));
    check(read(m_.du2_o, 2 * kDuW), sq(in.du, kDuW));
    check(read(m_.d2_o, 2 * kSW), sq(in.d, kSW));
    check(read(m_.x2_o, 2 * kXW), sq(in.x, kXW));
    check(read(m_.e2_o, 2 * kEW), sq(in.e, kEW));
    check(read(m_.wse2_o, kWW + kE2W), pattern(w * static_cast<I128>(in.se2 & mask(kE2W)), kWW + kE2W));
    check(read(m_.wsu2_o, kWW + kU2W), pattern(w * static_cast<I128>(in.su2 & mask(kU2W)), kWW + kU2W));
    check(read(m_.wt_o, kWW + kTW), pattern(w * sval(in.t, kTW), kWW + kTW));
    check(read(m_.cdx_o, kCW + kDxW),
          pattern(static_cast<I128>(in.c & mask(kCW)) * sval(in.dx, kDxW), kCW + kDxW));
    check(read(m_.nr_o, kNW + kRW),
          pattern(static_cast<I128>(in.n & mask(kNW)) * sval(in.r, kRW), kNW + kRW));
  }

 private:
  void check(U128 got, U128 want) {
    ++checked;
    if (got != want) ++mismatches;
  }
  Vtb_fx_limbs m_;
};

TEST(RtlFxLimbs, EdgesAndRandomEqualExactProducts) {
  Bench b;
  // edges: each field's edge list crossed with a second field's (the pairs that meet in a product)
  const auto ew = edges(kWW), ee2 = edges(kE2W), eu2 = edges(kU2W), et = edges(kTW);
  const auto ec = edges(kCW), edx = edges(kDxW), en = edges(kNW), er = edges(kRW);
  const auto edu = edges(kDuW), ed = edges(kSW), ex = edges(kXW), ee = edges(kEW);
  for (std::size_t i = 0; i < ew.size(); ++i) {
    for (std::size_t j = 0; j < et.size(); ++j) {
      Inputs in{edu[j % edu.size()], ed[j % ed.size()], ex[j % ex.size()], ee[j % ee.size()], ew[i],
                ee2[j % ee2.size()], eu2[j % eu2.size()], et[j], ec[i % ec.size()],
                edx[j % edx.size()], en[i % en.size()], er[j % er.size()]};
      b.run(in);
    }
  }
  std::mt19937_64 rng(0x11b5);
  for (int k = 0; k < 300'000; ++k) {
    Inputs in{rng(), rng(), rng(), rng(), rng(), rng(), rng(), rng(), rng(), rng(), rng(), rng()};
    b.run(in);
  }
  std::printf("[rtl fx] exact squares and limb products: %lld results compared\n", b.checked);
  EXPECT_GT(b.checked, 2'700'000);
  EXPECT_EQ(b.mismatches, 0);
}

TEST(RtlFxLimbs, WrongReferenceIsCaught) {
  Bench b;
  std::mt19937_64 rng(0x11b6);
  for (int k = 0; k < 1000; ++k) {
    Inputs in{rng(), rng(), rng(), rng(), rng(), rng(), rng(), rng(), rng(), rng(), rng(), rng()};
    b.run(in, true);
  }
  EXPECT_GT(b.mismatches, 3000);  // the four squares of almost every random input differ
}

}  // namespace
