// API and semantics details of ac_int / ac_fixed that the design relies on: result types, C
// integer operands, wrap-around of ac_int, shifts keeping the type, bit and slice access,
// integer-part conversions (floor), compound assignment and ++ with Q/O, set_val/value, the
// SAT_SYM rules, implicit conversion of narrow ac_int, stream output. A last block checks what
// only this project's implementation promises (constexpr evaluation, NaN/inf, zero default).
#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>

#include "ac_ref.hpp"

namespace {

template <class A, class B>
constexpr bool same = std::is_same_v<A, B>;

// ---- result types, written out by hand ----
static_assert(same<ac_fixed<8, 3, true>::rt<5, 7, false>::mult, ac_fixed<13, 10, true>>, "mult");
// plus: I = max(3 + 0, 7 + 1) + 1 = 9 (the unsigned operand gains a bit), F = max(5, -2) = 5
static_assert(same<ac_fixed<8, 3, true>::rt<5, 7, false>::plus, ac_fixed<14, 9, true>>, "plus");
static_assert(same<ac_fixed<8, 3, true>::rt<5, 7, false>::minus, ac_fixed<14, 9, true>>, "minus");
static_assert(same<ac_fixed<6, 2, false>::rt<6, 2, false>::plus, ac_fixed<7, 3, false>>, "unsigned plus stays unsigned");
static_assert(same<ac_fixed<6, 2, false>::rt<6, 2, false>::minus, ac_fixed<7, 3, true>>, "minus is always signed");
static_assert(same<decltype(ac_fixed<8, 4>() * ac_int<5, false>()), ac_fixed<13, 9, true>>, "fixed * ac_int");
// ac_int<5,false> counts as ac_fixed<5,5,false>: I = max(5 + 1, 4) + 1 = 7 (unsigned mixed with signed)
static_assert(same<decltype(ac_int<5, false>() + ac_fixed<8, 4>()), ac_fixed<11, 7, true>>, "ac_int + fixed");
static_assert(same<decltype(ac_fixed<8, 4>() + 1), ac_fixed<37, 33, true>>, "fixed + int acts as ac_fixed<32,32,true>");
static_assert(same<decltype(ac_int<8, true>() + 1), ac_int<33, true>>, "ac_int + int acts as ac_int<32,true>");
static_assert(same<decltype(ac_int<8, false>() * 1u), ac_int<40, false>>, "ac_int * unsigned");
static_assert(same<decltype(ac_int<8, false>() - ac_int<8, false>()), ac_int<9, true>>, "ac_int minus signed");
static_assert(same<decltype(-ac_int<8, false>()), ac_int<9, true>>, "ac_int unary minus");
static_assert(same<decltype(-ac_fixed<4, 2, false>()), ac_fixed<5, 3, true>>, "fixed unary minus");
static_assert(same<decltype(ac_int<6, true>() << 3), ac_int<6, true>>, "ac_int shift keeps type");
static_assert(same<decltype(ac_fixed<6, 2, true, AC_RND, AC_SAT>() >> 3), ac_fixed<6, 2, true, AC_RND, AC_SAT>>,
              "ac_fixed shift keeps type, modes included");
static_assert(same<decltype(ac_int<8, true>().slc<3>(2)), const ac_int<3, true>> ||
                  same<decltype(ac_int<8, true>().slc<3>(2)), ac_int<3, true>>,
              "slc returns ac_int<W2, S>");
static_assert(same<decltype(ac_fixed<8, 4, false>().slc<3>(2)), const ac_int<3, false>> ||
                  same<decltype(ac_fixed<8, 4, false>().slc<3>(2)), ac_int<3, false>>,
              "ac_fixed slc returns ac_int<W2, S>");
static_assert(ac_fixed<10, -3, false, AC_RND_CONV, AC_SAT_SYM>::width == 10 && ac_fixed<10, -3, false>::i_width == -3 &&
                  !ac_fixed<10, -3, false>::sign && ac_fixed<10, -3, true, AC_RND_CONV, AC_SAT_SYM>::q_mode == AC_RND_CONV &&
                  ac_fixed<10, -3, true, AC_RND_CONV, AC_SAT_SYM>::o_mode == AC_SAT_SYM,
              "static members");
static_assert(ac_int<7, false>::width == 7 && ac_int<7, false>::i_width == 7 && !ac_int<7, false>::sign, "ac_int statics");
static_assert(same<ac_fixed<8, 4>, ac_fixed<8, 4, true, AC_TRN, AC_WRAP>> && same<ac_int<8>, ac_int<8, true>>, "defaults");
static_assert(AC_TRN == 0 && AC_RND == 1 && AC_TRN_ZERO == 2 && AC_RND_ZERO == 3 && AC_RND_INF == 4 && AC_RND_MIN_INF == 5 &&
                  AC_RND_CONV == 6 && AC_RND_CONV_ODD == 7 && AC_WRAP == 0 && AC_SAT == 1 && AC_SAT_ZERO == 2 && AC_SAT_SYM == 3,
              "enumerators in ac_types order");

}  // namespace

TEST(AcApi, AcIntWrapsOnConstructionAndCompoundAssignment) {
  EXPECT_EQ((ac_int<4, false>(17)).to_int(), 1);
  EXPECT_EQ((ac_int<4, true>(9)).to_int(), -7);
  EXPECT_EQ((ac_int<4, true>(ac_int<12, false>(0xFF8))).to_int(), -8);
  ac_int<4, false> x = 15;
  x += 1;
  EXPECT_EQ(x.to_int(), 0);
  x -= 1;
  EXPECT_EQ(x.to_int(), 15);
  x *= 3;
  EXPECT_EQ(x.to_int(), 13);  // 45 mod 16
  ++x;
  ++x;
  ++x;
  EXPECT_EQ(x.to_int(), 0);
  ac_int<5, true> y = 15;
  y++;
  EXPECT_EQ(y.to_int(), -16);
  y--;
  EXPECT_EQ(y.to_int(), 15);
  ac_int<8, false> m = 0xF0;
  m &= 0x3C;
  EXPECT_EQ(m.to_int(), 0x30);
  m |= 0x03;
  EXPECT_EQ(m.to_int(), 0x33);
  m ^= 0xFF;
  EXPECT_EQ(m.to_int(), 0xCC);
  EXPECT_EQ((~ac_int<4, false>(5)).to_int(), -6);            // ac_int<5,true>
  EXPECT_EQ((ac_int<4, false>(5).bit_complement()).to_int(), 10);  // ac_int<4,false>
  EXPECT_TRUE((!ac_int<3, true>(0)));
  EXPECT_FALSE((!ac_int<3, true>(-4)));
  // 128-bit compound assignment wraps as well
  ac_int<128, false> big = 0;
  big -= 1;
  EXPECT_EQ(big.to_uint64(), ~0ULL);
  EXPECT_EQ(big.slc<64>(64).to_uint64(), ~0ULL);
  big += 2;
  EXPECT_EQ(big.to_uint64(), 1ULL);
  EXPECT_EQ(big.slc<64>(64).to_uint64(), 0ULL);
}

TEST(AcApi, ComparisonsAcrossSignednessAreExact) {
  // C would convert -1 to unsigned here; ac types compare the values.
  EXPECT_TRUE((ac_int<8, false>(200) > ac_int<8, true>(-1)));
  EXPECT_TRUE((ac_int<8, true>(-1) < ac_int<8, false>(0)));
  EXPECT_TRUE((ac_int<64, false>(~0ULL) > ac_int<64, true>(-1)));
  EXPECT_TRUE((ac_int<8, false>(255) == 255));
  EXPECT_TRUE((ac_int<8, true>(-1) == -1));
  EXPECT_TRUE((ac_int<8, true>(-1) != 255u));
  EXPECT_TRUE((ac_fixed<8, 4, false>(15.5) > ac_fixed<8, 8, true>(-100)));
  EXPECT_TRUE((ac_fixed<8, 4, true>(-0.5) < 0));
  EXPECT_TRUE((0 > ac_fixed<8, 4, true>(-0.5)));
  EXPECT_TRUE((ac_fixed<4, 0, false>(0.5) == ac_fixed<2, 1, true>(0.5)));
  EXPECT_TRUE((ac_fixed<4, 10, false>(64) == ac_int<12, true>(64)));
  EXPECT_TRUE((ac_fixed<4, 10, false>(64) < ac_int<12, true>(65)));
  EXPECT_TRUE((ac_fixed<8, 4, true>(1.5) == 1.5));
  EXPECT_TRUE((ac_fixed<8, 4, true>(1.5) < 1.5000001));
  EXPECT_TRUE((0.1 > ac_fixed<8, 4, true>(0.0625)));
  EXPECT_TRUE((0.1 < ac_fixed<8, 4, true>(0.125)));
}

TEST(AcApi, ShiftsKeepTheTypeAndAcceptNegativeAmounts) {
  EXPECT_EQ((ac_int<4, false>(9) << 1).to_int(), 2);  // bit 3 shifted out
  EXPECT_EQ((ac_int<4, true>(-8) >> 1).to_int(), -4);  // arithmetic for signed
  EXPECT_EQ((ac_int<4, false>(8) >> 1).to_int(), 4);   // logical for unsigned
  EXPECT_EQ((ac_int<8, true>(-128) >> 20).to_int(), -1);
  EXPECT_EQ((ac_int<8, true>(1) << 200).to_int(), 0);
  EXPECT_EQ((ac_int<8, true>(12) << -2).to_int(), 3);  // negative amount shifts the other way
  EXPECT_EQ((ac_int<8, true>(3) >> -2).to_int(), 12);
  EXPECT_EQ((ac_int<8, true>(3) << ac_int<3, false>(2)).to_int(), 12);
  EXPECT_EQ((ac_int<8, true>(3) << ac_int<3, true>(-1)).to_int(), 1);
  ac_fixed<8, 4, true, AC_RND, AC_SAT> f = 3.0;
  EXPECT_EQ((f << 1).to_double(), 6.0);
  EXPECT_EQ((f << 2).to_double(), -4.0);  // 12 does not fit: bits are lost, no saturation
  EXPECT_EQ((f >> 5).to_double(), 0.0625);  // 3 * 2^-5 = 1.5 LSB: truncated, not rounded
  f <<= 1;
  EXPECT_EQ(f.to_double(), 6.0);
  f >>= ac_int<4, false>(2);
  EXPECT_EQ(f.to_double(), 1.5);
  // 1 << ac_int is a C integer shift done as ac_int<32,true>
  static_assert(same<decltype(1 << ac_int<3, false>(2)), ac_int<32, true>>);
  EXPECT_EQ((1 << ac_int<3, false>(2)).to_int(), 4);
}

TEST(AcApi, BitsAndSlices) {
  ac_int<8, true> a = -1;
  EXPECT_EQ(a.slc<4>(2).to_int(), -1);  // ac_int<4,true>
  EXPECT_EQ((ac_int<8, false>(0xB4).slc<4>(2).to_int()), 0xD);
  EXPECT_EQ((ac_int<8, true>(-76).slc<4>(4).to_int()), -5);  // 0xB4 >> 4 = 0xB, as 4-bit signed
  a.set_slc(2, ac_int<3, false>(0));
  EXPECT_EQ(a.to_int(), -29);  // 0b11100011
  a[7] = 0;                    // writing the sign bit
  EXPECT_EQ(a.to_int(), 99);
  a[0] = ac_int<1, false>(0);
  EXPECT_EQ(a.to_int(), 98);
  EXPECT_TRUE(a[1]);
  EXPECT_FALSE(a[0]);
  ac_int<8, false> b = 0;
  b[3] = a[1];
  EXPECT_EQ(b.to_int(), 8);
  EXPECT_TRUE((ac_int<4, false>(15).and_reduce()));
  EXPECT_FALSE((ac_int<4, false>(14).and_reduce()));
  EXPECT_TRUE((ac_int<4, true>(-1).and_reduce()));
  EXPECT_TRUE((ac_int<5, false>(0b10110).xor_reduce()));
  EXPECT_FALSE((ac_int<5, false>(0b10100).xor_reduce()));
  EXPECT_TRUE((ac_int<5, false>(0b00100).or_reduce()));
  ac_fixed<8, 2, true> f = 0;
  f.set_slc(0, ac_int<8, false>(0x80));
  EXPECT_EQ(f.to_double(), -2.0);
  f[7] = 0;
  f[6] = 1;
  EXPECT_EQ(f.to_double(), 1.0);
  EXPECT_EQ(f.slc<2>(5).to_int(), -2);  // bits 6..5 = 10 as signed
  ac_int<3, false> idx = 6;
  EXPECT_TRUE(f[idx]);
  EXPECT_EQ(f.slc<2>(ac_int<3, false>(5)).to_int(), -2);
}

TEST(AcApi, IntegerPartIsFloorAndConversionsToC) {
  EXPECT_EQ((ac_fixed<8, 4, true>(-1.5)).to_int(), -2);
  EXPECT_EQ((ac_fixed<8, 4, true>(1.9375)).to_int(), 1);
  EXPECT_EQ((ac_fixed<8, 4, true>(-0.0625)).to_int(), -1);
  EXPECT_EQ((ac_fixed<8, -2, true>(-0.0078125)).to_int(), -1);
  EXPECT_EQ((ac_fixed<8, -2, false>(0.1)).to_int(), 0);
  EXPECT_EQ((ac_fixed<8, 12, true>(-2048)).to_int(), -2048);
  EXPECT_EQ((ac_fixed<8, 12, true>(-2048)).to_int64(), -2048);
  EXPECT_EQ((ac_fixed<40, 40, false>(0xFFFFFFFFFFULL)).to_int(), -1);       // low 32 bits
  EXPECT_EQ((ac_fixed<40, 40, false>(0xFFFFFFFFFFULL)).to_int64(), 0xFFFFFFFFFFLL);
  EXPECT_EQ((ac_fixed<40, 40, false>(0xFFFFFFFFFFULL)).to_uint(), 0xFFFFFFFFu);
  EXPECT_EQ((ac_fixed<8, 4, true>(-1.5)).to_ac_int().to_int(), -2);
  static_assert(same<decltype(ac_fixed<8, 4, true>().to_ac_int()), ac_int<4, true>>);
  static_assert(same<decltype(ac_fixed<8, -3, false>().to_ac_int()), ac_int<1, false>>);
  EXPECT_EQ((ac_int<40, true>(-3)).to_int64(), -3);
  EXPECT_EQ((ac_int<40, false>(-3)).to_int64(), (1LL << 40) - 3);
  EXPECT_EQ((ac_int<40, true>(-3)).to_double(), -3.0);
  EXPECT_EQ((ac_fixed<20, 4, true>(-3.25)).to_double(), -3.25);
  // ac_int of up to 64 bits converts implicitly (array index, plain integer expressions)
  const int table[4] = {10, 20, 30, 40};
  const ac_int<2, false> i = 3;
  EXPECT_EQ(table[i], 40);
  const long long ll = ac_int<64, true>(-5);
  EXPECT_EQ(ll, -5);
  const unsigned long long ull = ac_int<8, false>(200);
  EXPECT_EQ(ull, 200ULL);
#if defined(TVA_USE_AC_TYPES)
  // ac_types: ac_int * double is ambiguous (its integer operator* overloads and the implicit
  // conversion to double compete); the value goes through to_double() explicitly.
  EXPECT_EQ((ac_int<8, false>(200).to_double() * 0.5), 100.0);
#else
  // The project's types: through the implicit conversion to double.
  EXPECT_EQ((ac_int<8, false>(200) * 0.5), 100.0);
#endif
}

TEST(AcApi, ConstructionFromCIntegersUsesQAndO) {
  EXPECT_EQ((ac_fixed<4, 4, true, AC_TRN, AC_SAT>(100)).to_int(), 7);
  EXPECT_EQ((ac_fixed<4, 4, true, AC_TRN, AC_SAT>(-100)).to_int(), -8);
  EXPECT_EQ((ac_fixed<4, 4, true, AC_TRN, AC_WRAP>(100)).to_int(), 4);
  EXPECT_EQ((ac_fixed<4, 4, false, AC_TRN, AC_SAT>(-1)).to_int(), 0);
  EXPECT_EQ((ac_fixed<4, 6, true, AC_RND, AC_WRAP>(6)).to_int(), 8);     // LSB 4: 6 -> 1.5 LSB -> 2
  EXPECT_EQ((ac_fixed<4, 6, true, AC_RND_CONV, AC_WRAP>(10)).to_int(), 8);  // 2.5 LSB -> 2
  EXPECT_EQ((ac_fixed<4, 6, true, AC_TRN, AC_WRAP>(-1)).to_int(), -4);   // floor
  EXPECT_EQ((ac_fixed<8, 8, false>(true)).to_int(), 1);
#if defined(TVA_USE_AC_TYPES)
  // ac_types: to_int64() / to_uint64() of an ac_fixed with more than 64 integer bits do not
  // compile; the integer part's low 64 bits are read as a slice (bits 2 .. 65 here).
  EXPECT_EQ((ac_fixed<70, 68, true>(LLONG_MIN)).slc<64>(2).to_int64(), LLONG_MIN);
  EXPECT_EQ((ac_fixed<70, 68, false>(ULLONG_MAX)).slc<64>(2).to_uint64(), ULLONG_MAX);
#else
  EXPECT_EQ((ac_fixed<70, 68, true>(LLONG_MIN)).to_int64(), LLONG_MIN);
  EXPECT_EQ((ac_fixed<70, 68, false>(ULLONG_MAX)).to_uint64(), ULLONG_MAX);
#endif
  EXPECT_EQ((ac_fixed<8, 4, true, AC_TRN, AC_SAT>(ac_int<10, false>(9))).to_double(), 7.9375);
}

TEST(AcApi, CompoundAssignmentAndIncrementConvertWithQO) {
  ac_fixed<4, 4, true, AC_TRN, AC_SAT> s = 6;
  s += 1;
  EXPECT_EQ(s.to_int(), 7);
  s += 1;
  EXPECT_EQ(s.to_int(), 7);  // saturates
  ++s;
  EXPECT_EQ(s.to_int(), 7);
  s = -8;
  --s;
  EXPECT_EQ(s.to_int(), -8);
  s -= ac_int<8, true>(-20);
  EXPECT_EQ(s.to_int(), 7);
  s *= 3;
  EXPECT_EQ(s.to_int(), 7);
  ac_fixed<4, 4, true> w = 7;  // TRN, WRAP
  ++w;
  EXPECT_EQ(w.to_int(), -8);
  ac_fixed<6, 2, true, AC_RND, AC_WRAP> r = 1.0;
  r *= ac_fixed<6, 1, true>(0.15625);  // 0.15625: product exact, then RND to 1/16
  EXPECT_EQ(r.to_double(), 0.1875);
  r += ac_fixed<8, 0, false>(0.03125);  // 0.21875 = 3.5 LSB: RND goes up
  EXPECT_EQ(r.to_double(), 0.25);
  ac_fixed<8, 4, true, AC_RND_CONV, AC_SAT_SYM> c = 0.0;
  c -= 100;
  EXPECT_EQ(c.to_double(), -7.9375);
}

TEST(AcApi, SpecialValuesAndSatSymCorners) {
  ac_fixed<8, 4, true> v;
  EXPECT_EQ(v.set_val<AC_VAL_MAX>().to_double(), 7.9375);
  EXPECT_EQ(v.set_val<AC_VAL_MIN>().to_double(), -8.0);
  EXPECT_EQ(v.set_val<AC_VAL_QUANTUM>().to_double(), 0.0625);
  EXPECT_EQ(v.set_val<AC_VAL_0>().to_double(), 0.0);
  ac_fixed<8, 4, true, AC_TRN, AC_SAT_SYM> s;
  EXPECT_EQ(s.set_val<AC_VAL_MIN>().to_double(), -7.9375);
  EXPECT_EQ((value<AC_VAL_MIN>(ac_fixed<8, 4, true, AC_TRN, AC_SAT_SYM>())).to_double(), -7.9375);
  EXPECT_EQ((value<AC_VAL_MAX>(ac_fixed<6, 2, false>())).to_double(), 3.9375);
  EXPECT_EQ((value<AC_VAL_MIN>(ac_int<6, true>())).to_int(), -32);
  EXPECT_EQ((value<AC_VAL_MAX>(ac_int<6, false>())).to_int(), 63);
  ac_int<6, true> m;
  EXPECT_EQ(m.set_val<AC_VAL_MAX>().to_int(), 31);

  // SAT_SYM keeps the range symmetric: converting the most negative value gives -max ...
  ac_fixed<4, 2, true> wrap_min = 0;
  wrap_min.set_slc(0, ac_int<4, false>(8));  // -2.0, the minimum
  const ac_fixed<4, 2, true, AC_TRN, AC_SAT_SYM> from_wrap = wrap_min;
  EXPECT_EQ(from_wrap.to_double(), -1.75);
  const ac_fixed<6, 2, true, AC_TRN, AC_SAT_SYM> finer = ac_fixed<6, 2, true>(-2.0);
  const ac_fixed<4, 2, true, AC_TRN, AC_SAT_SYM> from_finer = finer;
  EXPECT_EQ(from_finer.to_double(), -1.75);
  // ... except when the source is itself SAT_SYM with no more fractional bits and the target has as
  // many integer bits: ac_types does not evaluate overflow there, so a minimum written into the
  // source bit by bit is passed on unchanged.
  ac_fixed<4, 2, true, AC_TRN, AC_SAT_SYM> sym_min = 0;
  sym_min.set_slc(0, ac_int<4, false>(8));
  EXPECT_EQ(sym_min.to_double(), -2.0);
  const ac_fixed<4, 2, true, AC_RND, AC_SAT_SYM> passed_on = sym_min;
  EXPECT_EQ(passed_on.to_double(), -2.0);
  const ac_fixed<5, 2, true, AC_TRN, AC_SAT_SYM> wider_frac = sym_min;
  EXPECT_EQ(wider_frac.to_double(), -2.0);
  const ac_fixed<4, 3, true, AC_TRN, AC_SAT_SYM> more_int = sym_min;
  EXPECT_EQ(more_int.to_double(), -2.0);  // in range of the target anyway
  // 1-bit signed SAT_SYM has no symmetric range: it saturates like SAT (to -1 and 0).
  EXPECT_EQ((ac_fixed<1, 1, true, AC_TRN, AC_SAT_SYM>(-5)).to_int(), -1);
  EXPECT_EQ((ac_fixed<1, 1, true, AC_TRN, AC_SAT_SYM>(5)).to_int(), 0);
  EXPECT_EQ((ac_fixed<1, 1, true, AC_TRN, AC_SAT_SYM>(-1)).to_int(), -1);
}

TEST(AcApi, StreamOutputOfAcIntIsExactDecimal) {
  std::ostringstream os;
  ac_int<128, false> big = 0;
  big -= 1;
  os << ac_int<8, true>(-128) << ' ' << ac_int<64, false>(~0ULL) << ' ' << big;
  EXPECT_EQ(os.str(), "-128 18446744073709551615 340282366920938463463374607431768211455");
}

#if !defined(TVA_USE_AC_TYPES)
// ---- promises of this implementation only ----
namespace {
constexpr ac_fixed<16, 8, true, AC_RND, AC_SAT> kHalf = 0.5;
constexpr auto kProd = kHalf * ac_fixed<8, 4, true>(-3.25);
static_assert(kProd.to_int() == -2, "constexpr multiply and floor");
static_assert(ac_fixed<8, 4, true, AC_RND_CONV>(2.5 / 16).slc<8>(0).to_int() == 2, "constexpr conversion from double");
static_assert(ac_int<8, false>(300) == 44 && ac_int<8, true>(-1) < ac_int<8, false>(0), "constexpr ac_int");
static_assert((ac_int<128, true>(1) << 127) < ac_int<128, true>(0), "constexpr 128-bit shift");
constexpr ac_int<12, false> increment(ac_int<12, false> x) { return ++x; }
static_assert(increment(4095) == 0, "constexpr increment wraps");
}  // namespace

TEST(AcApiOwn, DefaultConstructionIsZero) {
  const ac_fixed<40, 7, true> f;
  const ac_int<100, false> i;
  EXPECT_EQ(f.to_double(), 0.0);
  EXPECT_EQ(i.to_uint64(), 0ULL);
}

TEST(AcApiOwn, NanAndInfinity) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ((ac_fixed<8, 4, true, AC_RND, AC_SAT>(nan)).to_double(), 0.0);
  EXPECT_EQ((ac_fixed<8, 4, true, AC_RND, AC_SAT>(inf)).to_double(), 7.9375);
  EXPECT_EQ((ac_fixed<8, 4, true, AC_RND, AC_SAT>(-inf)).to_double(), -8.0);
  EXPECT_EQ((ac_fixed<8, 4, true, AC_RND, AC_SAT_SYM>(-inf)).to_double(), -7.9375);
  EXPECT_EQ((ac_fixed<8, 4, true, AC_RND, AC_WRAP>(inf)).to_double(), 0.0);
  EXPECT_EQ((ac_int<8, true>(nan)).to_int(), 0);
  const ac_fixed<8, 4, true> x = 1.0;
  EXPECT_FALSE(x == nan);
  EXPECT_TRUE(x != nan);
  EXPECT_FALSE(x < nan || x > nan || x <= nan || x >= nan);
  EXPECT_TRUE(x < inf && x > -inf);
}

TEST(AcApiOwn, StreamOutputOfAcFixedIsTheDouble) {
  std::ostringstream os;
  os << ac_fixed<20, 4, true>(-3.25) << ' ' << ac_fixed<8, 0, false>(0.1);
  EXPECT_EQ(os.str(), "-3.25 0.09765625");
}
#endif
