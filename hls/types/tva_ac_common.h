// tva_ac_common.h - shared core of the project's clean-room ac_int / ac_fixed (hlslibs ac_types
// subset): mode enums, storage, the bit-pattern helpers, the quantisation/overflow routine every
// conversion goes through (general, and its native 64-bit form), exact double decomposition and
// exact mixed-scale comparison.
//
// Do not include this file directly: include "types/fixed.hpp", which selects either this
// implementation or the real ac_types headers (TVA_USE_AC_TYPES).
//
// Representation used throughout: a value of a W-bit type is its bit pattern in canonical form,
// bits above W equal to the sign bit (signed types) or zero (unsigned types); for ac_fixed<W,I,...>
// the value is pattern * 2^-(W-I). The general routines work on the pattern as an unsigned
// 128-bit integer. A type whose pattern fits a signed 64-bit integer stores it in one (store_t),
// and its operations take native 64-bit paths where the exact result fits.
#ifndef TVA_AC_COMMON_H
#define TVA_AC_COMMON_H

#include <bit>
#include <climits>
#include <cstdint>
#include <limits>
#include <type_traits>

// Same spelling and order as ac_types (ac_int.h) so that code and tables port unchanged.
enum ac_q_mode { AC_TRN, AC_RND, AC_TRN_ZERO, AC_RND_ZERO, AC_RND_INF, AC_RND_MIN_INF, AC_RND_CONV, AC_RND_CONV_ODD };
enum ac_o_mode { AC_WRAP, AC_SAT, AC_SAT_ZERO, AC_SAT_SYM };
enum ac_special_val { AC_VAL_DC, AC_VAL_0, AC_VAL_MIN, AC_VAL_MAX, AC_VAL_QUANTUM };

template <int W, bool S = true>
class ac_int;
template <int W, int I, bool S = true, ac_q_mode Q = AC_TRN, ac_o_mode O = AC_WRAP>
class ac_fixed;

namespace tva_ac {

__extension__ typedef unsigned __int128 u128;
__extension__ typedef __int128 i128;

inline constexpr int kMaxWidth = 128;
// Stand-in shift for "infinitely far out of range" (infinite doubles): any shift >= 129 behaves
// the same, this one just keeps every sum well inside long long.
inline constexpr long long kHugeShift = 1LL << 20;

constexpr int imax(int a, int b) { return a > b ? a : b; }

// ceil(log2(n)) for n >= 1 (ac_types' ac::log2_ceil, used by rt_unary::set<N>).
constexpr int log2_ceil(unsigned n) {
  int r = 0;
  while ((1ULL << r) < n) ++r;
  return r;
}

// ---- C integer operands ------------------------------------------------------------------------
// ac_types treats a C integer operand as ac_int<digits + signed, signed>; bool is ac_int<1,false>
// and char is always ac_int<8,true> (whatever the platform's char signedness).
template <class T>
concept c_integer = std::is_integral_v<T>;

template <class T>
struct c_int_traits {
  static constexpr bool S = std::is_signed_v<T>;
  static constexpr int W = std::numeric_limits<T>::digits + (S ? 1 : 0);
};
template <>
struct c_int_traits<bool> {
  static constexpr bool S = false;
  static constexpr int W = 1;
};
template <>
struct c_int_traits<char> {
  static constexpr bool S = true;
  static constexpr int W = 8;
};

// ---- bit-pattern helpers -----------------------------------------------------------------------
constexpr u128 low_ones(long long n) {
  return n <= 0 ? u128(0) : (n >= 128 ? ~u128(0) : (u128(1) << n) - 1);
}
// Left shift, n >= 0; shifting by 128 or more gives 0 (C++ would be undefined).
constexpr u128 shl(u128 v, long long n) { return n >= 128 ? u128(0) : (n <= 0 ? v : v << n); }
// Right shift, n >= 0, filling with `fill_ones` (arithmetic shift when fill_ones = sign).
constexpr u128 shr(u128 v, bool fill_ones, long long n) {
  if (n <= 0) return v;
  if (n >= 128) return fill_ones ? ~u128(0) : u128(0);
  u128 r = v >> n;
  if (fill_ones) r |= ~(~u128(0) >> n);
  return r;
}
constexpr bool top_bit(u128 v) { return (v >> 127) != 0; }
// Canonical pattern of a W-bit type: keep W bits, sign- or zero-extend above.
constexpr u128 canon(u128 v, int W, bool S) {
  if (W >= 128) return v;
  const u128 m = low_ones(W);
  v &= m;
  if (S && ((v >> (W - 1)) & 1) != 0) v |= ~m;
  return v;
}
constexpr bool pattern_neg(u128 canon_v, bool S) { return S && top_bit(canon_v); }

// ---- storage ---------------------------------------------------------------------------------
// A type whose canonical pattern fits a signed 64-bit integer (W <= 63, or W = 64 signed) stores
// it in one: the value is then the integer itself, and converting it to u128 sign-extends, which
// is the canonical 128-bit form. Wider types store the u128 pattern.
template <int W, bool S>
inline constexpr bool kNative = W < 64 || (W == 64 && S);
template <int W, bool S>
using store_t = std::conditional_t<kNative<W, S>, std::int64_t, u128>;

// canon() straight into the storage of a (W, S) type.
template <int W, bool S>
constexpr store_t<W, S> canon_store(u128 v) {
  if constexpr (kNative<W, S>) {
    const auto lo = static_cast<std::uint64_t>(v);
    if constexpr (S) {
      return static_cast<std::int64_t>(lo << (64 - W)) >> (64 - W);
    } else {
      return static_cast<std::int64_t>(lo & ((std::uint64_t{1} << W) - 1));
    }
  } else {
    return canon(v, W, S);
  }
}
constexpr u128 max_pattern(int W, bool S) { return low_ones(S ? W - 1 : W); }
constexpr u128 min_pattern(int W, bool S) { return S ? ~low_ones(W - 1) : u128(0); }

// Clamp any C integer shift amount to [-1024, 1024]: every |n| >= 128 has the same effect.
template <c_integer T>
constexpr long long shift_amount(T n) {
  if constexpr (std::is_signed_v<T>) {
    const long long x = static_cast<long long>(n);
    return x > 1024 ? 1024 : (x < -1024 ? -1024 : x);
  } else {
    const unsigned long long x = static_cast<unsigned long long>(n);
    return x > 1024 ? 1024 : static_cast<long long>(x);
  }
}
// Pattern of a C integer, canonical for its own (W, S).
template <c_integer T>
constexpr u128 c_pattern(T x) {
  using tr = c_int_traits<T>;
  if constexpr (std::is_same_v<T, bool>) {
    return x ? u128(1) : u128(0);
  } else if constexpr (std::is_signed_v<T>) {
    return canon(static_cast<u128>(static_cast<i128>(x)), tr::W, tr::S);
  } else {
    return canon(static_cast<u128>(x), tr::W, tr::S);
  }
}

// ---- 129-bit exact values ----------------------------------------------------------------------
// value = lo - (neg ? 2^128 : 0). Holds every signed or unsigned value of up to 128 bits, which is
// what an exact conversion from any source type needs (an unsigned 128-bit source has no room for
// a sign in 128 bits).
struct wide {
  u128 lo;
  bool neg;
};
constexpr wide make_wide(u128 canon_v, bool S) { return wide{canon_v, pattern_neg(canon_v, S)}; }
constexpr wide wide_from_sign_mag(bool negative, std::uint64_t m) {
  if (!negative || m == 0) return wide{u128(m), false};
  return wide{u128(0) - u128(m), true};
}
constexpr bool is_zero(wide a) { return a.lo == 0 && !a.neg; }
constexpr int signum(wide a) { return a.neg ? -1 : (a.lo != 0 ? 1 : 0); }
// Bit i (i >= 0) of the infinite two's-complement expansion.
constexpr bool bit_of(wide a, long long i) { return i >= 128 ? a.neg : ((a.lo >> i) & 1) != 0; }
// Any of bits 0 .. n-1 set.
constexpr bool any_below(wide a, long long n) {
  if (n <= 0) return false;
  if (n >= 128) return a.lo != 0 || (a.neg && n > 128);
  return (a.lo & low_ones(n)) != 0;
}
// floor(a / 2^k), k >= 0.
constexpr wide asr(wide a, long long k) {
  if (k <= 0) return a;
  if (k >= 128) return wide{a.neg ? ~u128(0) : u128(0), a.neg};
  return wide{shr(a.lo, a.neg, k), a.neg};
}
// a + 1; only used after a right shift by >= 1 bit, where the result cannot reach 2^128.
constexpr wide inc(wide a) {
  const u128 lo = a.lo + 1;
  return wide{lo, lo == 0 ? false : a.neg};
}
constexpr int cmp(wide a, wide b) {
  if (a.neg != b.neg) return a.neg ? -1 : 1;
  return a.lo < b.lo ? -1 : (a.lo > b.lo ? 1 : 0);
}
// out = a * 2^d (d >= 0) if that still fits in 129 bits; false otherwise.
constexpr bool shl_fits(wide a, long long d, wide& out) {
  if (is_zero(a) || d <= 0) {
    out = a;
    return true;
  }
  if (d > 128) return false;
  if (!a.neg) {
    if (d < 128 && (a.lo >> (128 - d)) != 0) return false;
    if (d == 128) return false;  // a >= 1 -> a * 2^128 > 2^128 - 1
  } else {
    // a >= -2^(128-d)  <=>  the top d bits of lo are all ones
    if (a.lo < ~low_ones(128 - d)) return false;
  }
  out = wide{shl(a.lo, d), a.neg};
  return true;
}
// Does r * 2^s (s >= 0, r != 0) lie in the range of a (W, S) type?
constexpr bool fits(wide r, long long s, int W, bool S) {
  if (S) {
    if (s > W - 1) return false;
    const long long k = W - 1 - s;  // need -2^k <= r < 2^k, k <= 127
    if (!r.neg) return r.lo < (u128(1) << k);
    return r.lo >= ~low_ones(k);
  }
  if (r.neg || s >= W) return false;
  const long long k = W - s;  // need r < 2^k, 1 <= k <= 128
  return k >= 128 || r.lo < (u128(1) << k);
}
// r * 2^s == -2^(W-1) (the most negative value of a signed W-bit type)?
constexpr bool is_signed_min(wide r, long long s, int W) {
  if (!r.neg || s > W - 1) return false;
  return r.lo == ~low_ones(W - 1 - s);
}

// a * 2^-fa compared with b * 2^-fb, exactly, for any scales: -1, 0 or 1.
constexpr int cmp_scaled(wide a, long long fa, wide b, long long fb) {
  const int sa = signum(a), sb = signum(b);
  if (sa != sb) return sa < sb ? -1 : 1;
  if (sa == 0) return 0;
  wide t{};
  if (fa >= fb) {
    if (!shl_fits(b, fa - fb, t)) return sb > 0 ? -1 : 1;  // |b| scaled beyond any 129-bit a
    return cmp(a, t);
  }
  if (!shl_fits(a, fb - fa, t)) return sa > 0 ? 1 : -1;
  return cmp(t, b);
}

// ---- division -----------------------------------------------------------------------------------
// Quotient of two canonical patterns (signedness sa, sb), truncated toward zero as ac_types'
// ac_int division does (the caller canonicalises it into the result type). ac_types leaves a
// zero divisor undefined; here it gives 0.
constexpr u128 div_trunc(u128 a, bool sa, u128 b, bool sb) {
  const bool na = pattern_neg(a, sa), nb = pattern_neg(b, sb);
  const u128 ma = na ? u128(0) - a : a, mb = nb ? u128(0) - b : b;
  if (mb == 0) return u128(0);
  const u128 q = ma / mb;
  return na != nb ? u128(0) - q : q;
}

// ---- the one quantisation + overflow routine ---------------------------------------------------
// Converts the exact value v * 2^lshift (source LSB units rescaled to target LSB units; a negative
// lshift drops -lshift bits) into a (W, S, Q, O) target and returns the canonical target pattern.
//
// Quantisation follows the ac_types definition on two's-complement bits: qb = first dropped bit
// (the half-LSB), rb = OR of the remaining dropped bits, s = the source is negative, lsb = lowest
// kept bit; the truncated (floor) result is incremented by
//   TRN 0 | RND qb | TRN_ZERO s&(qb|rb) | RND_ZERO qb&(s|rb) | RND_INF qb&(!s|rb)
//   RND_MIN_INF qb&rb | RND_CONV qb&(lsb|rb) | RND_CONV_ODD qb&(!lsb|rb)
// i.e. floor, half-up, toward zero, ties toward zero, ties away from zero, ties toward -inf,
// ties to even, ties to odd. Overflow then acts on the rounded value: WRAP keeps the low W bits,
// SAT clamps to [min, max], SAT_ZERO gives 0, SAT_SYM clamps to [-max, max] for signed types.
//
// sat_gate and sym_src reproduce when ac_types evaluates overflow at all (cpy_from_fxpt): the only
// observable effect is that a SAT_SYM source already holding the most negative value is not
// pushed to -max by a SAT_SYM target with the same scale and as many integer bits.
// For W = 1 signed SAT_SYM ac_types forms "-max" as min | 1, which is -1 (the only bit is the
// sign bit); this routine does the same, so that type saturates like AC_SAT.
// The pattern an overflowing value takes in a (W, S) target under O (not AC_WRAP): 0 for
// SAT_ZERO, else the maximum for a positive value, the minimum (SAT_SYM: -max) for a negative one.
template <int W, bool S, ac_o_mode O>
constexpr u128 saturated(bool positive) {
  if constexpr (O == AC_SAT_ZERO) {
    return u128(0);
  } else {
    if (positive) return max_pattern(W, S);
    if constexpr (!S) {
      return u128(0);
    } else {
      u128 mn = min_pattern(W, true);
      if constexpr (O == AC_SAT_SYM) mn |= 1;
      return mn;
    }
  }
}

// Whether quantisation mode Q increments the truncated (floor) value, from qb (the first dropped
// bit), rb (any other dropped bit), sn (the value is negative) and lsb (the lowest kept bit).
template <ac_q_mode Q>
constexpr bool round_up(bool qb, bool rb, bool sn, bool lsb) {
  switch (Q) {
    case AC_TRN: return false;
    case AC_RND: return qb;
    case AC_TRN_ZERO: return sn && (qb || rb);
    case AC_RND_ZERO: return qb && (sn || rb);
    case AC_RND_INF: return qb && (!sn || rb);
    case AC_RND_MIN_INF: return qb && rb;
    case AC_RND_CONV: return qb && (lsb || rb);
    case AC_RND_CONV_ODD: return qb && (!lsb || rb);
  }
  return false;
}

template <int W, bool S, ac_q_mode Q, ac_o_mode O>
constexpr u128 convert(wide v, long long lshift, bool sat_gate, bool sym_src) {
  wide r = v;
  long long s = 0;
  if (lshift >= 0) {
    s = lshift;
  } else {
    const long long k = -lshift;
    const bool qb = bit_of(v, k - 1);
    const bool rb = any_below(v, k - 1);
    const bool sn = v.neg;
    r = asr(v, k);
    const bool lsb = (r.lo & 1) != 0;
    const bool up = round_up<Q>(qb, rb, sn, lsb);
    if (up) r = inc(r);
  }
  const u128 wrapped = canon(shl(r.lo, s), W, S);
  if constexpr (O == AC_WRAP) {
    return wrapped;
  } else {
    if (!sat_gate || is_zero(r)) return wrapped;
    bool ovf = !fits(r, s, W, S);
    if constexpr (O == AC_SAT_SYM && S) {
      if (!ovf && sym_src && is_signed_min(r, s, W)) ovf = true;
    }
    return ovf ? saturated<W, S, O>(!r.neg) : wrapped;
  }
}

// convert() for a source of at most 62 bits whose value, rescaled by 2^L (L >= -61), fits 62
// bits, into a target of at most 62 bits: the same rules on a native 64-bit integer (the
// fixed-point C simulation's common case). `x` is the source's value in its LSB units (its
// native storage); the result is the target's storage.
template <int W, bool S, ac_q_mode Q, ac_o_mode O, long long L, bool S2>
constexpr std::int64_t convert64(std::int64_t x, bool sat_gate) {
  static_assert(W <= 62 && L >= -61, "convert64: the native path needs room in 64 bits");
  std::int64_t r;
  if constexpr (L >= 0) {
    r = static_cast<std::int64_t>(static_cast<std::uint64_t>(x) << L);  // exact: fits 62 bits
  } else {
    constexpr int k = static_cast<int>(-L);
    const bool qb = ((x >> (k - 1)) & 1) != 0;
    const bool rb = (x & ((std::int64_t{1} << (k - 1)) - 1)) != 0;
    const bool sn = x < 0;
    r = x >> k;  // floor
    const bool lsb = (r & 1) != 0;
    const bool up = round_up<Q>(qb, rb, sn, lsb);
    r += up ? 1 : 0;
  }
  const std::int64_t wrapped = canon_store<W, S>(static_cast<u128>(static_cast<std::uint64_t>(r)));
  if constexpr (O == AC_WRAP) {
    return wrapped;
  } else {
    if (!sat_gate || r == 0) return wrapped;
    constexpr std::int64_t kMax = S ? (std::int64_t{1} << (W - 1)) - 1 : (std::int64_t{1} << W) - 1;
    constexpr std::int64_t kMin = S ? -(std::int64_t{1} << (W - 1)) : 0;
    bool ovf = r > kMax || r < kMin;
    if constexpr (O == AC_SAT_SYM && S) {
      if (!ovf && S2 && r == kMin) ovf = true;
    }
    return ovf ? static_cast<std::int64_t>(saturated<W, S, O>(r > 0)) : wrapped;
  }
}

// The low bits of a product, for a result of RW bits: a 64-bit product where that suffices.
template <int RW>
constexpr u128 mul_bits(u128 a, u128 b) {
  if constexpr (RW <= 64) {
    return static_cast<u128>(static_cast<std::uint64_t>(a) * static_cast<std::uint64_t>(b));
  } else {
    return a * b;
  }
}

// Whether ac_types evaluates overflow when converting fixed (W2,I2,S2,*,O2) into (W,I,S,Q,O).
template <int W, int I, bool S, ac_q_mode Q, ac_o_mode O, int W2, int I2, bool S2, ac_o_mode O2>
constexpr bool sat_gate() {
  constexpr int F = W - I, F2 = W2 - I2;
  constexpr bool quan_inc = F2 > F && !(Q == AC_TRN || (Q == AC_TRN_ZERO && !S2));
  constexpr bool sym = S2 && O == AC_SAT_SYM && (O2 != AC_SAT_SYM || F2 > F);
  return (!S && S2) || (I - (S ? 1 : 0) < I2 - (S2 ? 1 : 0) + ((quan_inc || sym) ? 1 : 0));
}

// ---- doubles -----------------------------------------------------------------------------------
// d = (neg ? -1 : 1) * m * 2^e exactly (m < 2^53), or NaN / infinity.
struct double_parts {
  bool nan;
  bool inf;
  bool neg;
  std::uint64_t m;
  int e;
};
constexpr double_parts split_double(double d) {
  const auto b = std::bit_cast<std::uint64_t>(d);
  const bool neg = (b >> 63) != 0;
  const int ex = static_cast<int>((b >> 52) & 0x7FF);
  const std::uint64_t fr = b & ((std::uint64_t{1} << 52) - 1);
  if (ex == 0x7FF) return double_parts{fr != 0, fr == 0, neg, 0, 0};
  if (ex == 0) return double_parts{false, false, neg, fr, -1074};
  return double_parts{false, false, neg, fr | (std::uint64_t{1} << 52), ex - 1075};
}
// Exact conversion of a double into a type with F fractional bits. NaN gives 0 and an infinity
// overflows in its direction (ac_types leaves both undefined).
template <int W, int F, bool S, ac_q_mode Q, ac_o_mode O>
constexpr u128 from_double(double d) {
  const double_parts p = split_double(d);
  if (p.nan) return u128(0);
  if (p.inf) return convert<W, S, Q, O>(wide_from_sign_mag(p.neg, 1), kHugeShift, true, true);
  return convert<W, S, Q, O>(wide_from_sign_mag(p.neg, p.m), static_cast<long long>(p.e) + F, true,
                             true);
}
// Exact comparison of pattern * 2^-F with a double: -1, 0, 1, or 2 when d is NaN (unordered).
constexpr int cmp_double(wide a, long long F, double d) {
  const double_parts p = split_double(d);
  if (p.nan) return 2;
  if (p.inf) return p.neg ? 1 : -1;
  return cmp_scaled(a, F, wide_from_sign_mag(p.neg, p.m), -static_cast<long long>(p.e));
}

// ---- result types (the ac_types rt rules) ------------------------------------------------------
// Fixed-point operands (W, I, S) and (W2, I2, S2), F = W - I. An unsigned operand mixed with a
// signed one needs one more integer bit to stay exact in the signed result.
template <int W, int I, bool S, int W2, int I2, bool S2>
struct fx_rt {
  static constexpr int F = W - I;
  static constexpr int F2 = W2 - I2;
  static constexpr int mult_w = W + W2;
  static constexpr int mult_i = I + I2;
  static constexpr bool mult_s = S || S2;
  static constexpr int plus_i = imax(I + ((S2 && !S) ? 1 : 0), I2 + ((S && !S2) ? 1 : 0)) + 1;
  static constexpr int plus_w = plus_i + imax(F, F2);
  static constexpr bool plus_s = S || S2;
  static constexpr int minus_i = plus_i;
  static constexpr int minus_w = plus_w;
  static constexpr bool minus_s = true;
  static constexpr int logic_i = imax(I + ((S2 && !S) ? 1 : 0), I2 + ((S && !S2) ? 1 : 0));
  static constexpr int logic_w = logic_i + imax(F, F2);
  static constexpr bool logic_s = S || S2;
  // Division (ac_fixed.h rt::div): the numerator gains max(F2, 0) fractional bits, the quotient
  // of the patterns is truncated toward zero.
  static constexpr int div_w = W + imax(F2, 0) + (S2 ? 1 : 0);
  static constexpr int div_i = I + F2 + (S2 ? 1 : 0);
  static constexpr bool div_s = S || S2;
};

// Friend gateway: free operator templates read and build bit patterns through it.
struct access {
  template <class T>
  static constexpr u128 bits(const T& x) {
    return x.v_;
  }
  // The stored pattern of a native (64-bit) type, as the integer value it is.
  template <class T>
  static constexpr std::int64_t value64(const T& x) {
    static_assert(kNative<T::width, T::sign>);
    return x.v_;
  }
  template <class T>
  static constexpr T make(u128 v) {
    T r;
    r.v_ = canon_store<T::width, T::sign>(v);
    return r;
  }
};

// Exact comparison of x * 2^-fx with y * 2^-fy for native types (W, S) and (W2, S2), -1, 0 or 1,
// in 64-bit arithmetic when the operand with fewer fractional bits, aligned, still fits 63 bits.
template <int W, bool S, int F, int W2, bool S2, int F2>
inline constexpr bool kNativeCmp =
    kNative<W, S> && kNative<W2, S2> && (F >= F2 ? W2 + (F - F2) <= 63 : W + (F2 - F) <= 63);
template <int F, int F2>
constexpr int cmp_native(std::int64_t x, std::int64_t y) {
  if constexpr (F >= F2) {
    y = static_cast<std::int64_t>(static_cast<std::uint64_t>(y) << (F - F2));
  } else {
    x = static_cast<std::int64_t>(static_cast<std::uint64_t>(x) << (F2 - F));
  }
  return (x > y) - (x < y);
}

// Decimal text of a canonical pattern (for operator<<); returns a pointer into buf (>= 41 chars).
constexpr const char* to_dec(u128 v, bool S, char* buf, int size) {
  const bool neg = pattern_neg(v, S);
  u128 mag = neg ? u128(0) - v : v;
  int i = size - 1;
  buf[i] = '\0';
  do {
    buf[--i] = static_cast<char>('0' + static_cast<int>(mag % 10));
    mag /= 10;
  } while (mag != 0 && i > 1);
  if (neg) buf[--i] = '-';
  return buf + i;
}

}  // namespace tva_ac

#endif  // TVA_AC_COMMON_H
