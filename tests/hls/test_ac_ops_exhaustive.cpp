// Exhaustive operator tests for small widths: every operand pair of a grid of ac_fixed / ac_int
// types (widths 1..8, I < 0, I > W, both signednesses) through + - * / (and & | ^ for ac_int), the
// six comparisons, unary minus, shifts and compound assignment, against exact integer arithmetic.
// The result type of every operator is checked at compile time against the ac_types rules
// written out again here.
#include <gtest/gtest.h>

#include <climits>
#include <cstdio>
#include <type_traits>

#include "ac_ref.hpp"

namespace {

using acref::i128;

constexpr int imax(int a, int b) { return a > b ? a : b; }

struct Tally {
  long long checked = 0;
  int failures = 0;
};

#define TVA_CHECK_EQ(GOT, WANT, WHAT)                                                                      \
  do {                                                                                                     \
    ++tally.checked;                                                                                       \
    if (i128(GOT) != i128(WANT)) {                                                                         \
      ++tally.failures;                                                                                    \
      ADD_FAILURE() << WHAT << ": got " << acref::i128_str(i128(GOT)) << ", want " << acref::i128_str(i128(WANT)); \
      return;                                                                                              \
    }                                                                                                      \
  } while (0)

template <class T>
constexpr int frac_bits() {
  return T::width - T::i_width;
}
template <class T>
long long signed_value(long long p) {
  return (T::sign && p >= (1LL << (T::width - 1))) ? p - (1LL << T::width) : p;
}

// ---- ac_fixed x ac_fixed ----
template <class A, class B>
void fixed_pair(Tally& tally) {
  constexpr int Wa = A::width, Ia = A::i_width, Wb = B::width, Ib = B::i_width;
  constexpr bool Sa = A::sign, Sb = B::sign;
  constexpr int Fa = Wa - Ia, Fb = Wb - Ib, F = imax(Fa, Fb);
  using M = decltype(A() * B());
  using P = decltype(A() + B());
  using D = decltype(A() - B());
  static_assert(M::width == Wa + Wb && M::i_width == Ia + Ib && M::sign == (Sa || Sb), "mult type");
  constexpr int Ip = imax(Ia + ((Sb && !Sa) ? 1 : 0), Ib + ((Sa && !Sb) ? 1 : 0)) + 1;
  static_assert(P::i_width == Ip && P::width == Ip + F && P::sign == (Sa || Sb), "plus type");
  static_assert(D::i_width == Ip && D::width == Ip + F && D::sign, "minus type (always signed)");
  static_assert(std::is_same_v<M, typename A::template rt<Wb, Ib, Sb>::mult>, "rt::mult");
  static_assert(std::is_same_v<P, typename A::template rt<Wb, Ib, Sb>::plus>, "rt::plus");
  static_assert(std::is_same_v<D, typename A::template rt<Wb, Ib, Sb>::minus>, "rt::minus");
  // Division (ac_fixed.h rt::div): the numerator gains max(Fb, 0) fractional bits and the quotient
  // of the patterns is truncated toward zero.
  using Q = decltype(A() / B());
  constexpr int Ext = imax(Fb, 0);
  static_assert(Q::width == Wa + Ext + (Sb ? 1 : 0) && Q::i_width == Ia + Fb + (Sb ? 1 : 0) && Q::sign == (Sa || Sb),
                "div type");
  static_assert(std::is_same_v<Q, typename A::template rt<Wb, Ib, Sb>::div>, "rt::div");

  const std::string names = acref::type_name<A>() + " op " + acref::type_name<B>();
  for (long long pa = 0; pa < (1LL << Wa); ++pa) {
    const long long na = signed_value<A>(pa);
    const A a = acref::from_raw<A>(pa);
    for (long long pb = 0; pb < (1LL << Wb); ++pb) {
      const long long nb = signed_value<B>(pb);
      const B b = acref::from_raw<B>(pb);
      const i128 sa = i128(na) << (F - Fa), sb = i128(nb) << (F - Fb);
      TVA_CHECK_EQ(acref::raw(a * b), i128(na) * nb, names << " * at " << na << "," << nb);
      TVA_CHECK_EQ(acref::raw(a + b), sa + sb, names << " + at " << na << "," << nb);
      TVA_CHECK_EQ(acref::raw(a - b), sa - sb, names << " - at " << na << "," << nb);
      if (nb != 0) {
        // C++ division truncates toward zero, as ac_types' does.
        const i128 q = (i128(na) << Ext) / nb;
        TVA_CHECK_EQ(acref::raw(a / b), q, names << " / at " << na << "," << nb);
        A x = a;
        x /= b;  // the quotient (Fa + Ext - Fb fractional bits) into A's: floor, then wrap
        TVA_CHECK_EQ(acref::raw(x), acref::ref_overflow<i128>(q >> (Ext - Fb), Wa, Sa, AC_WRAP),
                     names << " /= at " << na << "," << nb);
      }
      const int c = acref::ref_cmp(na, Fa, nb, Fb);
      const int got = (a == b) | ((a != b) << 1) | ((a < b) << 2) | ((a <= b) << 3) | ((a > b) << 4) | ((a >= b) << 5);
      const int want = (c == 0) | ((c != 0) << 1) | ((c < 0) << 2) | ((c <= 0) << 3) | ((c > 0) << 4) | ((c >= 0) << 5);
      TVA_CHECK_EQ(got, want, names << " comparisons (bit mask == != < <= > >=) at " << na << "," << nb);
    }
  }
}

// ---- ac_int x ac_int, including & | ^ ----
template <class A, class B>
void int_pair(Tally& tally) {
  constexpr int Wa = A::width, Wb = B::width;
  constexpr bool Sa = A::sign, Sb = B::sign;
  using M = decltype(A() * B());
  using P = decltype(A() + B());
  using D = decltype(A() - B());
  using L = decltype(A() & B());
  constexpr int wl = imax(Wa + ((Sb && !Sa) ? 1 : 0), Wb + ((Sa && !Sb) ? 1 : 0));
  static_assert(M::width == Wa + Wb && M::sign == (Sa || Sb), "ac_int mult type");
  static_assert(P::width == wl + 1 && P::sign == (Sa || Sb), "ac_int plus type");
  static_assert(D::width == wl + 1 && D::sign, "ac_int minus type");
  static_assert(L::width == wl && L::sign == (Sa || Sb), "ac_int logic type");
  static_assert(std::is_same_v<L, decltype(A() | B())> && std::is_same_v<L, decltype(A() ^ B())>, "logic types");
  using Q = decltype(A() / B());
  static_assert(Q::width == Wa + (Sb ? 1 : 0) && Q::sign == (Sa || Sb), "ac_int div type");

  for (long long pa = 0; pa < (1LL << Wa); ++pa) {
    const long long na = signed_value<A>(pa);
    const A a = na;
    for (long long pb = 0; pb < (1LL << Wb); ++pb) {
      const long long nb = signed_value<B>(pb);
      const B b = nb;
      TVA_CHECK_EQ((a * b).to_int64(), i128(na) * nb, "ac_int * " << na << "," << nb);
      TVA_CHECK_EQ((a + b).to_int64(), i128(na) + nb, "ac_int + " << na << "," << nb);
      TVA_CHECK_EQ((a - b).to_int64(), i128(na) - nb, "ac_int - " << na << "," << nb);
      TVA_CHECK_EQ((a & b).to_int64(), na & nb, "ac_int & " << na << "," << nb);
      TVA_CHECK_EQ((a | b).to_int64(), na | nb, "ac_int | " << na << "," << nb);
      TVA_CHECK_EQ((a ^ b).to_int64(), na ^ nb, "ac_int ^ " << na << "," << nb);
      if (nb != 0) {
        TVA_CHECK_EQ((a / b).to_int64(), na / nb, "ac_int / " << na << "," << nb);
        A y = a;
        y /= b;
        TVA_CHECK_EQ(y.to_int64(), acref::ref_overflow<i128>(na / nb, Wa, Sa, AC_WRAP), "ac_int /= " << na << "," << nb);
      }
      const int got = (a == b) | ((a != b) << 1) | ((a < b) << 2) | ((a <= b) << 3) | ((a > b) << 4) | ((a >= b) << 5);
      const int want = (na == nb) | ((na != nb) << 1) | ((na < nb) << 2) | ((na <= nb) << 3) | ((na > nb) << 4) | ((na >= nb) << 5);
      TVA_CHECK_EQ(got, want, "ac_int comparisons at " << na << "," << nb);
      // compound assignment wraps into the left type
      A x = a;
      x += b;
      TVA_CHECK_EQ(x.to_int64(), acref::ref_overflow<i128>(i128(na) + nb, Wa, Sa, AC_WRAP), "ac_int += " << na << "," << nb);
      x = a;
      x -= b;
      TVA_CHECK_EQ(x.to_int64(), acref::ref_overflow<i128>(i128(na) - nb, Wa, Sa, AC_WRAP), "ac_int -= " << na << "," << nb);
      x = a;
      x *= b;
      TVA_CHECK_EQ(x.to_int64(), acref::ref_overflow<i128>(i128(na) * nb, Wa, Sa, AC_WRAP), "ac_int *= " << na << "," << nb);
    }
  }
}

// ---- ac_fixed with ac_int (acts as ac_fixed<W,W,S>) and with C int (ac_fixed<32,32,true>) ----
template <class A, class B>
void mixed_pair(Tally& tally) {
  using BF = ac_fixed<B::width, B::width, B::sign>;
  static_assert(std::is_same_v<decltype(A() * B()), decltype(A() * BF())>, "fixed * ac_int type");
  static_assert(std::is_same_v<decltype(B() * A()), decltype(BF() * A())>, "ac_int * fixed type");
  static_assert(std::is_same_v<decltype(A() + B()), decltype(A() + BF())>, "fixed + ac_int type");
  static_assert(std::is_same_v<decltype(B() - A()), decltype(BF() - A())>, "ac_int - fixed type");
  static_assert(std::is_same_v<decltype(A() / B()), decltype(A() / BF())>, "fixed / ac_int type");
  static_assert(std::is_same_v<decltype(B() / A()), decltype(BF() / A())>, "ac_int / fixed type");
  constexpr int Fa = frac_bits<A>();
  for (long long pa = 0; pa < (1LL << A::width); ++pa) {
    const long long na = signed_value<A>(pa);
    const A a = acref::from_raw<A>(pa);
    for (long long pb = 0; pb < (1LL << B::width); ++pb) {
      const long long nb = signed_value<B>(pb);
      const B b = nb;
      const i128 sb = i128(nb) << Fa;  // b in A's LSBs (F of the result = max(Fa, 0) = Fa when Fa >= 0)
      TVA_CHECK_EQ(acref::raw(a * b), i128(na) * nb, "mixed * " << na << "," << nb);
      TVA_CHECK_EQ(acref::raw(b * a), i128(na) * nb, "mixed * (reversed) " << na << "," << nb);
      TVA_CHECK_EQ(acref::raw(a + b), na + sb, "mixed + " << na << "," << nb);
      TVA_CHECK_EQ(acref::raw(b - a), sb - na, "mixed - (reversed) " << na << "," << nb);
      if (nb != 0) TVA_CHECK_EQ(acref::raw(a / b), i128(na) / nb, "mixed / " << na << "," << nb);
      if (na != 0) {
        constexpr int ExtA = imax(Fa, 0);
        TVA_CHECK_EQ(acref::raw(b / a), (i128(nb) << ExtA) / na, "mixed / (reversed) " << na << "," << nb);
      }
      const int c = acref::ref_cmp(na, Fa, nb, 0);
      TVA_CHECK_EQ((a < b) + 2 * (a == b) + 4 * (b < a), (c < 0) + 2 * (c == 0) + 4 * (c > 0), "mixed compare " << na << "," << nb);
    }
  }
}

template <class A>
void with_c_int(Tally& tally) {
  static_assert(std::is_same_v<decltype(A() * 1), decltype(A() * ac_fixed<32, 32, true>())>, "fixed * int type");
  static_assert(std::is_same_v<decltype(2u + A()), decltype(ac_fixed<32, 32, false>() + A())>, "unsigned + fixed type");
  static_assert(std::is_same_v<decltype(A() - true), decltype(A() - ac_fixed<1, 1, false>())>, "fixed - bool type");
  static_assert(std::is_same_v<decltype(A() * 3LL), decltype(A() * ac_fixed<64, 64, true>())>, "fixed * long long type");
  constexpr int Fa = frac_bits<A>();
  static_assert(Fa >= 0 && Fa < 20, "grid below keeps products inside 64 bits");
  const int ints[] = {0, 1, -1, 2, -3, 7, -8, 100, -129, 32767, -32768, INT_MAX, INT_MIN};
  for (long long pa = 0; pa < (1LL << A::width); ++pa) {
    const long long na = signed_value<A>(pa);
    const A a = acref::from_raw<A>(pa);
    for (const int k : ints) {
      TVA_CHECK_EQ(acref::raw(a * k), i128(na) * k, "fixed * int " << na << "," << k);
      TVA_CHECK_EQ(acref::raw(k * a), i128(na) * k, "int * fixed " << na << "," << k);
      TVA_CHECK_EQ(acref::raw(a + k), na + (i128(k) << Fa), "fixed + int " << na << "," << k);
      TVA_CHECK_EQ(acref::raw(k - a), (i128(k) << Fa) - na, "int - fixed " << na << "," << k);
      if (k != 0) TVA_CHECK_EQ(acref::raw(a / k), i128(na) / k, "fixed / int " << na << "," << k);
      if (na != 0) TVA_CHECK_EQ(acref::raw(k / a), (i128(k) << Fa) / na, "int / fixed " << na << "," << k);
      const int c = acref::ref_cmp(na, Fa, k, 0);
      TVA_CHECK_EQ((a < k) + 2 * (a == k) + 4 * (k < a) + 8 * (a >= k), (c < 0) + 2 * (c == 0) + 4 * (c > 0) + 8 * (c >= 0),
                   "fixed vs int compare " << na << "," << k);
    }
  }
}

// ---- unary minus and shifts (shifts keep the operand's type, bits beyond it are lost) ----
template <class A>
void unary_and_shifts(Tally& tally) {
  using N = decltype(-A());
  static_assert(N::width == A::width + 1 && N::i_width == A::i_width + 1 && N::sign, "unary minus widens by one bit");
  static_assert(std::is_same_v<decltype(A() << 1), A> && std::is_same_v<decltype(A() >> 1), A>, "shift keeps type");
  constexpr int W = A::width;
  for (long long pa = 0; pa < (1LL << W); ++pa) {
    const long long na = signed_value<A>(pa);
    const A a = acref::from_raw<A>(pa);
    TVA_CHECK_EQ(acref::raw(-a), -na, "unary minus " << na);
    for (int n = -(W + 2); n <= W + 2; ++n) {
      const i128 left = n >= 0 ? acref::ref_overflow<i128>(i128(na) << n, W, A::sign, AC_WRAP) : i128(na) >> -n;
      const i128 right = n >= 0 ? i128(na) >> n : acref::ref_overflow<i128>(i128(na) << -n, W, A::sign, AC_WRAP);
      TVA_CHECK_EQ(acref::raw(a << n), left, acref::type_name<A>() << " " << na << " << " << n);
      TVA_CHECK_EQ(acref::raw(a >> n), right, acref::type_name<A>() << " " << na << " >> " << n);
      A x = a;
      x <<= n;
      TVA_CHECK_EQ(acref::raw(x), left, "<<= " << na << " by " << n);
      x = a;
      x >>= ac_int<8, true>(n);
      TVA_CHECK_EQ(acref::raw(x), right, ">>= ac_int " << na << " by " << n);
    }
  }
}

// ---- compound assignment: the exact result converted back with the left type's Q and O ----
template <class T, class B>
void compound(Tally& tally) {
  constexpr int Ft = frac_bits<T>(), Fb = frac_bits<B>();
  constexpr int F = imax(Ft, Fb);
  for (long long pt = 0; pt < (1LL << T::width); ++pt) {
    const long long nt = signed_value<T>(pt);
    const T t = acref::from_raw<T>(pt);
    for (long long pb = 0; pb < (1LL << B::width); ++pb) {
      const long long nb = signed_value<B>(pb);
      const B b = acref::from_raw<B>(pb);
      const i128 sum = (i128(nt) << (F - Ft)) + (i128(nb) << (F - Fb));
      const i128 dif = (i128(nt) << (F - Ft)) - (i128(nb) << (F - Fb));
      T x = t;
      x += b;
      TVA_CHECK_EQ(acref::raw(x), acref::ref_convert<i128>(sum, F - Ft, T::width, T::sign, T::q_mode, T::o_mode),
                   acref::type_name<T>() << " += " << nt << "," << nb);
      x = t;
      x -= b;
      TVA_CHECK_EQ(acref::raw(x), acref::ref_convert<i128>(dif, F - Ft, T::width, T::sign, T::q_mode, T::o_mode),
                   acref::type_name<T>() << " -= " << nt << "," << nb);
      x = t;
      x *= b;
      TVA_CHECK_EQ(acref::raw(x), acref::ref_convert<i128>(i128(nt) * nb, Fb, T::width, T::sign, T::q_mode, T::o_mode),
                   acref::type_name<T>() << " *= " << nt << "," << nb);
    }
    // ++ / -- step by one quantum and convert back (so they saturate in SAT types)
    T x = t;
    ++x;
    TVA_CHECK_EQ(acref::raw(x), acref::ref_overflow<i128>(i128(nt) + 1, T::width, T::sign, T::o_mode), acref::type_name<T>() << " ++" << nt);
    x = t;
    x--;
    TVA_CHECK_EQ(acref::raw(x), acref::ref_overflow<i128>(i128(nt) - 1, T::width, T::sign, T::o_mode), acref::type_name<T>() << " --" << nt);
  }
}

// The operand grid.
using F0 = ac_fixed<1, 1, false>;
using F1 = ac_fixed<1, 0, true>;
using F2 = ac_fixed<3, -1, true>;
using F3 = ac_fixed<4, 6, false>;
using F4 = ac_fixed<5, 2, true>;
using F5 = ac_fixed<6, 3, false>;
using F6 = ac_fixed<6, 8, true>;
using F7 = ac_fixed<8, 4, true>;
using F8 = ac_fixed<8, 0, false>;

template <class A, class... Bs>
void fixed_row(Tally& t) {
  (fixed_pair<A, Bs>(t), ...);
}
template <class... As>
void fixed_all(Tally& t) {
  (fixed_row<As, As...>(t), ...);
}
template <class A, class... Bs>
void int_row(Tally& t) {
  (int_pair<A, Bs>(t), ...);
}
template <class... As>
void int_all(Tally& t) {
  (int_row<As, As...>(t), ...);
}

void print(const char* what, const Tally& t) {
  std::printf("[ ops ] %s: %lld results checked, %d mismatches\n", what, t.checked, t.failures);
}

}  // namespace

TEST(AcOpsExhaustive, FixedPairsAllOperands) {
  Tally t;
  fixed_all<F0, F1, F2, F3, F4, F5, F6, F7, F8>(t);
  print("ac_fixed x ac_fixed, 81 type pairs, + - * and 6 comparisons", t);
  EXPECT_EQ(t.failures, 0);
  EXPECT_GT(t.checked, 1000000);
}

TEST(AcOpsExhaustive, IntPairsAllOperands) {
  Tally t;
  int_all<ac_int<1, false>, ac_int<1, true>, ac_int<3, true>, ac_int<5, false>, ac_int<8, true>, ac_int<8, false>>(t);
  print("ac_int x ac_int, 36 type pairs, + - * & | ^, comparisons, += -= *=", t);
  EXPECT_EQ(t.failures, 0);
  EXPECT_GT(t.checked, 100000);
}

TEST(AcOpsExhaustive, MixedFixedIntAndCInt) {
  Tally t;
  mixed_pair<F4, ac_int<3, false>>(t);
  mixed_pair<F7, ac_int<4, true>>(t);
  mixed_pair<F8, ac_int<8, true>>(t);
  mixed_pair<ac_fixed<6, 6, false>, ac_int<1, true>>(t);
  with_c_int<F4>(t);
  with_c_int<F5>(t);
  with_c_int<F7>(t);
  with_c_int<F8>(t);
  print("ac_fixed with ac_int and C integers", t);
  EXPECT_EQ(t.failures, 0);
  EXPECT_GT(t.checked, 10000);
}

TEST(AcOpsExhaustive, UnaryMinusAndShifts) {
  Tally t;
  unary_and_shifts<F0>(t);
  unary_and_shifts<F1>(t);
  unary_and_shifts<F2>(t);
  unary_and_shifts<F3>(t);
  unary_and_shifts<F6>(t);
  unary_and_shifts<F7>(t);
  unary_and_shifts<F8>(t);
  unary_and_shifts<ac_fixed<8, 4, true, AC_RND, AC_SAT>>(t);  // shifts ignore Q and O
  print("unary minus, << >> <<= >>= by -(W+2)..W+2", t);
  EXPECT_EQ(t.failures, 0);
  EXPECT_GT(t.checked, 1000);
}

TEST(AcOpsExhaustive, CompoundAssignmentQuantisesAndSaturates) {
  Tally t;
  compound<ac_fixed<5, 2, true, AC_RND_CONV, AC_SAT>, ac_fixed<6, 3, true>>(t);
  compound<ac_fixed<5, 2, true, AC_TRN, AC_WRAP>, ac_fixed<6, 3, true>>(t);
  compound<ac_fixed<5, 3, false, AC_RND, AC_SAT_ZERO>, ac_fixed<4, 1, true>>(t);
  compound<ac_fixed<4, 1, true, AC_TRN_ZERO, AC_SAT_SYM>, ac_fixed<6, 2, false>>(t);
  compound<ac_fixed<6, 4, true, AC_RND_INF, AC_SAT>, ac_fixed<3, 3, true>>(t);
  print("+= -= *= ++ -- with Q/O on the left type", t);
  EXPECT_EQ(t.failures, 0);
  EXPECT_GT(t.checked, 1000);
}
