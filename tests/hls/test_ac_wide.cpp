// Randomised tests at wide widths (64, 96, 100, 127, 128 bits): + - *, conversions with every
// (Q, O) pair, shifts, slices, set_slc, bit access, comparisons at different scales, to_int64 and
// to_double, construction from and comparison with doubles, all against the 384-bit reference
// integer of ac_ref.hpp. Fixed seeds: every run checks the same values.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <random>
#include <type_traits>
#include <utility>

#include "ac_ref.hpp"

namespace {

using acref::Big;

#if defined(TVA_USE_AC_TYPES)
constexpr bool kRealAcTypes = true;   // built against the real ac_types headers
#else
constexpr bool kRealAcTypes = false;  // the project's types (hls/types)
#endif

struct Tally {
  long long checked = 0;
  int failures = 0;
};

#define TVA_CHECK_BIG(GOT, WANT, WHAT)                                                          \
  do {                                                                                          \
    ++tally.checked;                                                                            \
    const Big got_ = (GOT), want_ = (WANT);                                                     \
    if (!(got_ == want_)) {                                                                     \
      ++tally.failures;                                                                         \
      ADD_FAILURE() << WHAT << ": got " << got_.hex() << ", want " << want_.hex();              \
      return;                                                                                   \
    }                                                                                           \
  } while (0)

// Random W-bit value with a random number of significant bits (so that magnitudes spread over
// the whole range and conversions see both in-range and overflowing values), sometimes an
// extreme (0, -1, min, max).
Big random_value(std::mt19937_64& rng, int W, bool S) {
  const int pick = static_cast<int>(rng() % 16);
  const Big one(1);
  if (pick == 0) return Big(0);
  if (pick == 1) return S ? Big(-1) : (one << W) - one;
  if (pick == 2) return S ? Big(0) - (one << (W - 1)) : Big(0);
  if (pick == 3) return S ? (one << (W - 1)) - one : (one << W) - one;
  const Big raw = Big::from_pattern(rng(), rng(), 128, false);
  const int len = 1 + static_cast<int>(rng() % static_cast<unsigned>(W));
  return raw.wrap(len, S).wrap(W, S);
}
// Forces the k low bits of v to a rounding-relevant shape: exact, tie, just below / above a tie.
Big shape_low_bits(std::mt19937_64& rng, const Big& v, int k) {
  if (k <= 0) return v;
  const Big one(1);
  const Big cleared = (v >> k) << k;
  switch (rng() % 6) {
    case 0: return cleared;                                        // exact
    case 1: return cleared + (one << (k - 1));                     // tie
    case 2: return k > 1 ? cleared + (one << (k - 1)) - one : v;   // just below a tie
    case 3: return k > 1 ? cleared + (one << (k - 1)) + one : v;   // just above a tie
    default: return v;
  }
}
template <class T>
constexpr int frac_bits() {
  return T::width - T::i_width;
}

// ---- + - * and comparisons ----
template <class A, class B>
void wide_arith(Tally& tally, std::mt19937_64& rng, int n) {
  constexpr int Fa = frac_bits<A>(), Fb = frac_bits<B>(), F = Fa > Fb ? Fa : Fb;
  // result widths by the ac_types rules (ac_int<W,S> counts as I = W)
  constexpr int mult_w = A::width + B::width;
  constexpr int plus_i = std::max(A::i_width + ((B::sign && !A::sign) ? 1 : 0), B::i_width + ((A::sign && !B::sign) ? 1 : 0)) + 1;
  constexpr int plus_w = plus_i + F;
  const std::string names = acref::type_name<A>() + " op " + acref::type_name<B>();
  for (int i = 0; i < n; ++i) {
    const A a = acref::from_big<A>(random_value(rng, A::width, A::sign));
    const B b = acref::from_big<B>(random_value(rng, B::width, B::sign));
    const Big ba = acref::big_of(a), bb = acref::big_of(b);
    if constexpr (mult_w <= 128) {
      TVA_CHECK_BIG(acref::big_of(a * b), ba * bb, names << " *");
    }
    if constexpr (plus_w <= 128) {
      TVA_CHECK_BIG(acref::big_of(a + b), (ba << (F - Fa)) + (bb << (F - Fb)), names << " +");
      TVA_CHECK_BIG(acref::big_of(a - b), (ba << (F - Fa)) - (bb << (F - Fb)), names << " -");
      TVA_CHECK_BIG(acref::big_of(b - a), (bb << (F - Fb)) - (ba << (F - Fa)), names << " - (reversed)");
    }
    const Big x = ba << (F - Fa), y = bb << (F - Fb);
    const int want = (x == y) | ((x < y) << 1) | ((y < x) << 2);
    const int got = (a == b) | ((a < b) << 1) | ((a > b) << 2);
    const int got2 = (!(a != b)) | ((!(a >= b)) << 1) | ((!(a <= b)) << 2);
    TVA_CHECK_BIG(Big(got), Big(want), names << " comparisons == < >");
    TVA_CHECK_BIG(Big(got2), Big(want), names << " comparisons != >= <=");
  }
}

// ---- conversions with every (Q, O) ----
template <class Src, class T>
void wide_conv_one(Tally& tally, std::mt19937_64& rng, int n) {
  constexpr int k = frac_bits<Src>() - frac_bits<T>();
  for (int i = 0; i < n; ++i) {
    const Big v = shape_low_bits(rng, random_value(rng, Src::width, Src::sign), k).wrap(Src::width, Src::sign);
    const Src s = acref::from_big<Src>(v);
    const T t = s;
    TVA_CHECK_BIG(acref::big_of(t), acref::ref_convert(acref::big_of(s), k, T::width, T::sign, T::q_mode, T::o_mode),
                  acref::type_name<T>() << " from " << acref::type_name<Src>() << " " << v.hex());
  }
}
template <class Src, int W, int I, bool S, int Q, int... O>
void wide_conv_o(Tally& t, std::mt19937_64& rng, int n, std::integer_sequence<int, O...>) {
  (wide_conv_one<Src, ac_fixed<W, I, S, static_cast<ac_q_mode>(Q), static_cast<ac_o_mode>(O)>>(t, rng, n), ...);
}
template <class Src, int W, int I, bool S, int... Q>
void wide_conv_all(Tally& t, std::mt19937_64& rng, int n, std::integer_sequence<int, Q...>) {
  (wide_conv_o<Src, W, I, S, Q>(t, rng, n, std::make_integer_sequence<int, 4>{}), ...);
}
template <class Src, int W, int I, bool S>
void wide_conv(Tally& t, std::mt19937_64& rng, int n) {
  wide_conv_all<Src, W, I, S>(t, rng, n, std::make_integer_sequence<int, 8>{});
}

// ---- shifts, slices, set_slc, bit access, to_int64 ----
template <class T>
void wide_bits(Tally& tally, std::mt19937_64& rng, int n) {
  constexpr int W = T::width;
  constexpr bool S = T::sign;
  constexpr int F = frac_bits<T>();
  for (int i = 0; i < n; ++i) {
    const Big v = random_value(rng, W, S);
    const T a = acref::from_big<T>(v);
    const int sh = static_cast<int>(rng() % 281) - 140;
    const Big left = sh >= 0 ? (v << sh).wrap(W, S) : v >> -sh;
    const Big right = sh >= 0 ? v >> sh : (v << -sh).wrap(W, S);
    TVA_CHECK_BIG(acref::big_of(a << sh), left, acref::type_name<T>() << " " << v.hex() << " << " << sh);
    TVA_CHECK_BIG(acref::big_of(a >> sh), right, acref::type_name<T>() << " " << v.hex() << " >> " << sh);
    TVA_CHECK_BIG(acref::big_of(a << ac_int<9, true>(sh)), left, "<< ac_int " << sh);
    const int lsb = static_cast<int>(rng() % W);
    TVA_CHECK_BIG(Big(a.template slc<1>(lsb).to_int64()), (v >> lsb).wrap(1, S), "slc<1>(" << lsb << ") of " << v.hex());
    TVA_CHECK_BIG(Big(a.template slc<7>(lsb).to_int64()), (v >> lsb).wrap(7, S), "slc<7>(" << lsb << ") of " << v.hex());
    TVA_CHECK_BIG(acref::big_of(a.template slc<64>(lsb)), (v >> lsb).wrap(64, S), "slc<64>(" << lsb << ")");
    if constexpr (W >= 100) {
      TVA_CHECK_BIG(acref::big_of(a.template slc<100>(lsb)), (v >> lsb).wrap(100, S), "slc<100>(" << lsb << ")");
    }
    // set_slc of a 13-bit value at a random position inside the word
    const int pos = static_cast<int>(rng() % (W - 12));
    const ac_int<13, true> piece = static_cast<long long>(rng() % 8192) - 4096;
    T b = a;
    b.set_slc(pos, piece);
    Big want = v;
    for (int j = 0; j < 13; ++j) want.set_bit(pos + j, piece[j]);
    TVA_CHECK_BIG(acref::big_of(b), want.wrap(W, S), "set_slc(" << pos << ") into " << v.hex());
    // bit read and write (writing the top bit changes the sign of a signed type)
    const int bi = (i % 8 == 0) ? W - 1 : static_cast<int>(rng() % W);
    TVA_CHECK_BIG(Big(a[bi] ? 1 : 0), Big(v.bit(bi) ? 1 : 0), "bit " << bi << " of " << v.hex());
    b = a;
    b[bi] = !v.bit(bi);
    Big flipped = v;
    flipped.set_bit(bi, !v.bit(bi));
    TVA_CHECK_BIG(acref::big_of(b), flipped.wrap(W, S), "bit write " << bi << " of " << v.hex());
    // integer part: floor(value), low 64 bits. ac_types does not compile to_int64() /
    // to_uint64() / to_int() of a type with more than 64 integer bits: there only the
    // project's types are checked for such a type.
    const Big ip = F >= 0 ? (v >> F) : (v << -F);
    if constexpr (!kRealAcTypes || W - F <= 64) {
      TVA_CHECK_BIG(Big::from_u64(a.to_uint64()), ip.wrap(64, false), "to_uint64 of " << v.hex());
      TVA_CHECK_BIG(Big(a.to_int64()), ip.wrap(64, true), "to_int64 of " << v.hex());
      TVA_CHECK_BIG(Big(a.to_int()), ip.wrap(32, true), "to_int of " << v.hex());
    }
  }
}

// ---- to_double: exact up to 53 significant bits, otherwise the nearest double ----
template <class T>
void wide_to_double(Tally& tally, std::mt19937_64& rng, int n) {
  constexpr int F = frac_bits<T>();
  for (int i = 0; i < n; ++i) {
    const Big v = random_value(rng, T::width, T::sign);
    const T a = acref::from_big<T>(v);
    const double d = a.to_double();
    int ex = 0;
    const double f = std::frexp(d, &ex);  // d = f * 2^ex, 0.5 <= |f| < 1
    const long long m = static_cast<long long>(std::ldexp(f, 53));
    const int e = ex - 53;  // d = m * 2^e exactly
    const Big dm = e + F >= 0 ? Big(m) << (e + F) : Big(m) >> -(e + F);
    const bool exact_possible = (e + F <= 0);  // at most 53 significant bits: must be exact
    if (exact_possible || d == 0.0) {
      TVA_CHECK_BIG(dm, v, "to_double (exact) of " << v.hex());
      continue;
    }
    const Big err = dm < v ? v - dm : dm - v;
    const Big half_ulp = Big(1) << (e + F - 1);
#if defined(TVA_USE_AC_TYPES)
    // ac_types accumulates 32-bit words in double arithmetic: within one ulp.
    TVA_CHECK_BIG(Big(err < (half_ulp << 1) || err == (half_ulp << 1)), Big(1), "to_double within 1 ulp of " << v.hex());
#else
    const bool ok = err < half_ulp || (err == half_ulp && (m % 2 == 0));
    TVA_CHECK_BIG(Big(ok), Big(1), "to_double correctly rounded of " << v.hex() << " got " << d);
#endif
  }
}

// ---- construction from and comparison with doubles ----
template <class T, bool kCompare = true>
void wide_from_double(Tally& tally, std::mt19937_64& rng, int n, int emin, int emax) {
  constexpr int F = frac_bits<T>();
  for (int i = 0; i < n; ++i) {
    const long long m = static_cast<long long>((rng() >> 11) | (1ULL << 52)) * ((rng() & 1) ? -1 : 1);
    const int e = emin + static_cast<int>(rng() % static_cast<unsigned>(emax - emin + 1));
    const double d = std::ldexp(static_cast<double>(m), e);  // exact: m has 53 bits
    const T a = d;
    TVA_CHECK_BIG(acref::big_of(a), acref::ref_convert(Big(m), -(e + F), T::width, T::sign, T::q_mode, T::o_mode),
                  acref::type_name<T>() << " from double " << d);
    if constexpr (kCompare) {  // ac_int has no comparison with double (as in ac_types)
      // exact comparison of a random value with d
      const Big v = random_value(rng, T::width, T::sign);
      const T b = acref::from_big<T>(v);
      const Big x = e + F >= 0 ? v : v << -(e + F);
      const Big y = e + F >= 0 ? Big(m) << (e + F) : Big(m);
      const int want = (x == y) | ((x < y) << 1) | ((y < x) << 2);
      const int got = (b == d) | ((b < d) << 1) | ((b > d) << 2);
      TVA_CHECK_BIG(Big(got), Big(want), acref::type_name<T>() << " " << v.hex() << " compared with " << d);
    }
  }
}

void print(const char* what, const Tally& t) {
  std::printf("[ wide ] %s: %lld results checked, %d mismatches\n", what, t.checked, t.failures);
}

}  // namespace

TEST(AcWide, ArithmeticAndComparisons) {
  Tally t;
  std::mt19937_64 rng(20150101);
  wide_arith<ac_int<64, true>, ac_int<64, true>>(t, rng, 3000);
  wide_arith<ac_int<64, false>, ac_int<64, true>>(t, rng, 3000);
  wide_arith<ac_fixed<96, 40, false>, ac_fixed<32, -5, true>>(t, rng, 3000);
  wide_arith<ac_fixed<127, 60, true>, ac_fixed<127, 60, true>>(t, rng, 3000);
  wide_arith<ac_fixed<127, 60, false>, ac_fixed<127, 60, false>>(t, rng, 3000);
  wide_arith<ac_fixed<100, 30, true>, ac_fixed<28, 28, false>>(t, rng, 3000);
  wide_arith<ac_fixed<128, 128, false>, ac_fixed<128, 1, true>>(t, rng, 3000);  // comparisons only
  wide_arith<ac_int<128, true>, ac_int<128, false>>(t, rng, 3000);              // comparisons only
  wide_arith<ac_fixed<64, -10, true>, ac_fixed<64, 70, false>>(t, rng, 3000);
  print("+ - * and comparisons", t);
  EXPECT_EQ(t.failures, 0);
  EXPECT_GT(t.checked, 50000);
}

TEST(AcWide, ConversionsEveryMode) {
  Tally t;
  std::mt19937_64 rng(42);
  wide_conv<ac_fixed<128, 64, true>, 64, 32, true>(t, rng, 300);
  wide_conv<ac_fixed<128, 100, false>, 96, 70, false>(t, rng, 300);
  wide_conv<ac_fixed<96, -20, true>, 127, 40, true>(t, rng, 300);
  wide_conv<ac_fixed<127, 60, true>, 128, 64, false>(t, rng, 300);
  wide_conv<ac_fixed<128, 0, false>, 128, 130, true>(t, rng, 300);
  wide_conv<ac_fixed<64, 64, true>, 64, 2, true>(t, rng, 300);
  print("conversions, 6 source/target pairs x 32 (Q,O)", t);
  EXPECT_EQ(t.failures, 0);
  EXPECT_GT(t.checked, 50000);
}

TEST(AcWide, ShiftsSlicesBitsAndIntegerPart) {
  Tally t;
  std::mt19937_64 rng(7);
  wide_bits<ac_int<128, true>>(t, rng, 3000);
  wide_bits<ac_int<128, false>>(t, rng, 3000);
  wide_bits<ac_int<127, false>>(t, rng, 3000);
  wide_bits<ac_fixed<96, 10, true>>(t, rng, 3000);
  wide_bits<ac_fixed<100, 140, false>>(t, rng, 3000);
  wide_bits<ac_fixed<64, 64, true>>(t, rng, 3000);
  print("shifts, slc, set_slc, bit access, to_int/to_int64/to_uint64", t);
  EXPECT_EQ(t.failures, 0);
  EXPECT_GT(t.checked, 100000);
}

TEST(AcWide, ToDouble) {
  Tally t;
  std::mt19937_64 rng(99);
  wide_to_double<ac_fixed<128, 64, true>>(t, rng, 20000);
  wide_to_double<ac_int<128, false>>(t, rng, 20000);
  wide_to_double<ac_fixed<96, 10, false>>(t, rng, 20000);
  wide_to_double<ac_fixed<64, 0, true>>(t, rng, 20000);
  print("to_double", t);
  EXPECT_EQ(t.failures, 0);
  EXPECT_GT(t.checked, 50000);
}

TEST(AcWide, FromAndVersusDouble) {
  Tally t;
  std::mt19937_64 rng(3);
  wide_from_double<ac_fixed<128, 64, true, AC_RND_CONV, AC_SAT>>(t, rng, 5000, -140, 20);
  wide_from_double<ac_fixed<128, 64, true, AC_TRN, AC_WRAP>>(t, rng, 5000, -140, 120);
  wide_from_double<ac_fixed<96, 40, false, AC_RND, AC_SAT_ZERO>>(t, rng, 5000, -120, 10);
  wide_from_double<ac_fixed<127, 0, true, AC_RND_INF, AC_SAT_SYM>>(t, rng, 5000, -200, -40);
  wide_from_double<ac_fixed<64, 20, true, AC_TRN_ZERO, AC_WRAP>>(t, rng, 5000, -110, 20);
  wide_from_double<ac_int<100, true>, false>(t, rng, 5000, -60, 60);
  print("construction from double and comparison with double", t);
  EXPECT_EQ(t.failures, 0);
  EXPECT_GT(t.checked, 50000);
}
