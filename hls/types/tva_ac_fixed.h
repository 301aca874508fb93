// tva_ac_fixed.h - clean-room ac_fixed<W, I, S, Q, O>: the subset of the hlslibs ac_types ac_fixed
// API that the project's HLS design uses, with the same names and bit-exact semantics, W <= 128.
//
// Include "types/fixed.hpp" rather than this file (it can switch to the real ac_types headers).
//
// W bits in total, I of them integer bits (I may be negative or larger than W), F = W - I
// fractional bits: value = pattern * 2^-F. Arithmetic + - * never loses bits (result types
// rt<W2,I2,S2>::mult / plus / minus, the ac_types rules); the quantisation mode Q and overflow mode
// O of a type act only when a value is converted (constructed or assigned) into it; defaults are
// AC_TRN (floor) and AC_WRAP. An ac_int<W2,S2> operand acts as ac_fixed<W2,W2,S2> and a C integer
// as ac_fixed<its width, its width, its signedness>. Header-only, no heap, no exceptions,
// constexpr except to_double() and stream output.
#ifndef TVA_AC_FIXED_H
#define TVA_AC_FIXED_H

#include <cmath>
#include <ostream>

#include "types/tva_ac_int.h"

template <int W, int I, bool S, ac_q_mode Q, ac_o_mode O>
class ac_fixed {
  static_assert(W >= 1, "ac_fixed: width must be at least 1");
  static_assert(W <= tva_ac::kMaxWidth, "ac_fixed: width above 128 bits is not supported by this implementation");

  using u128 = tva_ac::u128;
  static constexpr int kF = W - I;
  tva_ac::store_t<W, S> v_ = 0;  // canonical pattern; value = v_ * 2^-kF

  template <int, int, bool, ac_q_mode, ac_o_mode>
  friend class ac_fixed;
  friend struct tva_ac::access;

  constexpr void set_bits(u128 v) { v_ = tva_ac::canon_store<W, S>(v); }
  constexpr bool is_neg() const { return tva_ac::pattern_neg(v_, S); }
  constexpr void shift_left_by(long long n) {
    if (n < 0)
      v_ = tva_ac::canon_store<W, S>(tva_ac::shr(v_, is_neg(), -n));
    else
      set_bits(tva_ac::shl(v_, n));
  }
  constexpr void shift_right_by(long long n) {
    if (n < 0)
      set_bits(tva_ac::shl(v_, -n));
    else
      v_ = tva_ac::canon_store<W, S>(tva_ac::shr(v_, is_neg(), n));
  }
  // Pattern of a fixed source (W2, I2, S2, *, O2) converted into this type with Q and O.
  template <int W2, int I2, bool S2, ac_o_mode O2>
  static constexpr tva_ac::store_t<W, S> convert_from(tva_ac::store_t<W2, S2> src) {
    constexpr long long kL = static_cast<long long>(kF) - (W2 - I2);
    if constexpr (W <= 62 && W2 <= 62 && kL >= -61 && W2 + (kL > 0 ? kL : 0) <= 62) {
      // Both sides fit a 64-bit integer with room: the same rules in native arithmetic.
      return tva_ac::convert64<W, S, Q, O, kL, S2>(src, tva_ac::sat_gate<W, I, S, Q, O, W2, I2, S2, O2>());
    } else {
      return tva_ac::convert<W, S, Q, O>(tva_ac::make_wide(src, S2), kL,
                                         tva_ac::sat_gate<W, I, S, Q, O, W2, I2, S2, O2>(), S2);
    }
  }
  // floor(value) modulo 2^128.
  constexpr u128 int_part() const { return kF >= 0 ? tva_ac::shr(v_, is_neg(), kF) : tva_ac::shl(v_, -static_cast<long long>(kF)); }

 public:
  static constexpr int width = W;
  static constexpr int i_width = I;
  static constexpr bool sign = S;
  static constexpr ac_q_mode q_mode = Q;
  static constexpr ac_o_mode o_mode = O;
  static constexpr int e_width = 0;

  template <int W2, int I2, bool S2>
  struct rt {
    using fr = tva_ac::fx_rt<W, I, S, W2, I2, S2>;
    static constexpr int F = fr::F;
    static constexpr int F2 = fr::F2;
    static constexpr int mult_w = fr::mult_w;
    static constexpr int mult_i = fr::mult_i;
    static constexpr bool mult_s = fr::mult_s;
    static constexpr int plus_w = fr::plus_w;
    static constexpr int plus_i = fr::plus_i;
    static constexpr bool plus_s = fr::plus_s;
    static constexpr int minus_w = fr::minus_w;
    static constexpr int minus_i = fr::minus_i;
    static constexpr bool minus_s = fr::minus_s;
    static constexpr int logic_w = fr::logic_w;
    static constexpr int logic_i = fr::logic_i;
    static constexpr bool logic_s = fr::logic_s;
    static constexpr int div_w = fr::div_w;
    static constexpr int div_i = fr::div_i;
    static constexpr bool div_s = fr::div_s;
    typedef ac_fixed<div_w, div_i, div_s> div;
    typedef ac_fixed<mult_w, mult_i, mult_s> mult;
    typedef ac_fixed<plus_w, plus_i, plus_s> plus;
    typedef ac_fixed<minus_w, minus_i, minus_s> minus;
    typedef ac_fixed<logic_w, logic_i, logic_s> logic;
    typedef ac_fixed<W, I, S> arg1;
  };
  struct rt_unary {
    static constexpr int neg_w = W + 1;
    static constexpr int neg_i = I + 1;
    static constexpr bool neg_s = true;
    static constexpr int mag_sqr_w = 2 * W - (S ? 1 : 0);
    static constexpr int mag_sqr_i = 2 * I - (S ? 1 : 0);
    static constexpr bool mag_sqr_s = false;
    static constexpr int mag_w = W + (S ? 1 : 0);
    static constexpr int mag_i = I + (S ? 1 : 0);
    static constexpr bool mag_s = false;
    typedef ac_fixed<neg_w, neg_i, neg_s> neg;
    typedef ac_fixed<mag_sqr_w, mag_sqr_i, mag_sqr_s> mag_sqr;
    typedef ac_fixed<mag_w, mag_i, mag_s> mag;
    template <unsigned N>
    struct set {
      static constexpr int sum_w = W + tva_ac::log2_ceil(N);
      static constexpr int sum_i = I + tva_ac::log2_ceil(N);
      static constexpr bool sum_s = S;
      typedef ac_fixed<sum_w, sum_i, sum_s> sum;
    };
  };

  // ---- construction: every conversion applies this type's Q and O ----
  // Default construction gives 0 (ac_types leaves the value undefined outside AC_DEFAULT_IN_RANGE).
  constexpr ac_fixed() = default;
  constexpr ac_fixed(const ac_fixed&) = default;
  constexpr ac_fixed& operator=(const ac_fixed&) = default;
  template <int W2, int I2, bool S2, ac_q_mode Q2, ac_o_mode O2>
  constexpr ac_fixed(const ac_fixed<W2, I2, S2, Q2, O2>& op) : v_(convert_from<W2, I2, S2, O2>(op.v_)) {}
  template <int W2, bool S2>
  constexpr ac_fixed(const ac_int<W2, S2>& op) : v_(convert_from<W2, W2, S2, AC_WRAP>(op.v_)) {}
  template <tva_ac::c_integer T>
  constexpr ac_fixed(T x)
      : v_(convert_from<tva_ac::c_int_traits<T>::W, tva_ac::c_int_traits<T>::W, tva_ac::c_int_traits<T>::S, AC_WRAP>(
            tva_ac::canon_store<tva_ac::c_int_traits<T>::W, tva_ac::c_int_traits<T>::S>(tva_ac::c_pattern(x)))) {}
  // Quantises the double's exact value (no intermediate rounding) with Q, then applies O.
  // NaN gives 0; an infinity overflows in its direction.
  constexpr ac_fixed(double d) : v_(tva_ac::canon_store<W, S>(tva_ac::from_double<W, kF, S, Q, O>(d))) {}

  template <ac_special_val V>
  constexpr ac_fixed& set_val() {
    if constexpr (V == AC_VAL_MIN) {
      v_ = tva_ac::canon_store<W, S>(tva_ac::min_pattern(W, S));
      if constexpr (S && O == AC_SAT_SYM) set_bits((W == 1) ? u128(0) : (tva_ac::min_pattern(W, S) | 1));
    } else if constexpr (V == AC_VAL_MAX) {
      v_ = tva_ac::canon_store<W, S>(tva_ac::max_pattern(W, S));
    } else if constexpr (V == AC_VAL_QUANTUM) {
      set_bits(1);
    } else {
      v_ = 0;  // AC_VAL_0; AC_VAL_DC (don't care) is also 0 here
    }
    return *this;
  }

  // ---- conversion to C types and ac_int ----
  // Integer part by truncation toward minus infinity (the TRN + WRAP conversion of ac_types).
  constexpr ac_int<tva_ac::imax(I, 1), S> to_ac_int() const {
    return tva_ac::access::make<ac_int<tva_ac::imax(I, 1), S>>(int_part());
  }
  constexpr int to_int() const { return static_cast<int>(static_cast<std::uint32_t>(int_part())); }
  constexpr unsigned to_uint() const { return static_cast<unsigned>(int_part()); }
  constexpr long to_long() const { return static_cast<long>(static_cast<unsigned long>(int_part())); }
  constexpr unsigned long to_ulong() const { return static_cast<unsigned long>(int_part()); }
  constexpr long long to_int64() const { return static_cast<long long>(static_cast<std::uint64_t>(int_part())); }
  constexpr unsigned long long to_uint64() const { return static_cast<unsigned long long>(int_part()); }
  // Exact when the value has at most 53 significant bits; otherwise rounded to nearest (ties to
  // even), except for results in the subnormal range.
  double to_double() const {
    const double m = S ? static_cast<double>(static_cast<tva_ac::i128>(v_)) : static_cast<double>(v_);
    return std::ldexp(m, -kF);
  }
  constexpr int length() const { return W; }

  // ---- arithmetic assignment: the exact result converted back with this type's Q and O ----
#define TVA_AC_FIXED_ASSIGN_OP(AOP, BOP)                                           \
  template <int W2, int I2, bool S2, ac_q_mode Q2, ac_o_mode O2>                   \
  constexpr ac_fixed& operator AOP(const ac_fixed<W2, I2, S2, Q2, O2>& b) {        \
    *this = *this BOP b;                                                           \
    return *this;                                                                  \
  }                                                                                \
  template <int W2, bool S2>                                                       \
  constexpr ac_fixed& operator AOP(const ac_int<W2, S2>& b) {                      \
    *this = *this BOP b;                                                           \
    return *this;                                                                  \
  }                                                                                \
  template <tva_ac::c_integer T>                                                   \
  constexpr ac_fixed& operator AOP(T b) {                                          \
    *this = *this BOP b;                                                           \
    return *this;                                                                  \
  }
  TVA_AC_FIXED_ASSIGN_OP(+=, +)
  TVA_AC_FIXED_ASSIGN_OP(-=, -)
  TVA_AC_FIXED_ASSIGN_OP(*=, *)
  TVA_AC_FIXED_ASSIGN_OP(/=, /)
  TVA_AC_FIXED_ASSIGN_OP(&=, &)
  TVA_AC_FIXED_ASSIGN_OP(|=, |)
  TVA_AC_FIXED_ASSIGN_OP(^=, ^)
#undef TVA_AC_FIXED_ASSIGN_OP

  // ---- shifts: the result keeps this type (bits shifted out are lost, no Q/O applied) ----
  template <int W2, bool S2>
  constexpr ac_fixed operator<<(const ac_int<W2, S2>& n) const {
    ac_fixed r = *this;
    r.shift_left_by(n.shift_value());
    return r;
  }
  template <int W2, bool S2>
  constexpr ac_fixed operator>>(const ac_int<W2, S2>& n) const {
    ac_fixed r = *this;
    r.shift_right_by(n.shift_value());
    return r;
  }
  template <int W2, bool S2>
  constexpr ac_fixed& operator<<=(const ac_int<W2, S2>& n) {
    shift_left_by(n.shift_value());
    return *this;
  }
  template <int W2, bool S2>
  constexpr ac_fixed& operator>>=(const ac_int<W2, S2>& n) {
    shift_right_by(n.shift_value());
    return *this;
  }
  template <tva_ac::c_integer T>
  constexpr ac_fixed operator<<(T n) const {
    ac_fixed r = *this;
    r.shift_left_by(tva_ac::shift_amount(n));
    return r;
  }
  template <tva_ac::c_integer T>
  constexpr ac_fixed operator>>(T n) const {
    ac_fixed r = *this;
    r.shift_right_by(tva_ac::shift_amount(n));
    return r;
  }
  template <tva_ac::c_integer T>
  constexpr ac_fixed& operator<<=(T n) {
    shift_left_by(tva_ac::shift_amount(n));
    return *this;
  }
  template <tva_ac::c_integer T>
  constexpr ac_fixed& operator>>=(T n) {
    shift_right_by(tva_ac::shift_amount(n));
    return *this;
  }

  // ---- increment / decrement by one quantum (2^-F), converted back with Q and O ----
  constexpr ac_fixed& operator++() { return *this += tva_ac::access::make<ac_fixed<1, I - W + 1, false>>(1); }
  constexpr ac_fixed& operator--() { return *this -= tva_ac::access::make<ac_fixed<1, I - W + 1, false>>(1); }
  constexpr ac_fixed operator++(int) {
    const ac_fixed t = *this;
    ++*this;
    return t;
  }
  constexpr ac_fixed operator--(int) {
    const ac_fixed t = *this;
    --*this;
    return t;
  }

  // ---- unary ----
  constexpr ac_fixed operator+() const { return *this; }
  constexpr typename rt_unary::neg operator-() const {
    return tva_ac::access::make<typename rt_unary::neg>(u128(0) - v_);
  }
  constexpr bool operator!() const { return v_ == 0; }
  constexpr ac_fixed<W + (S ? 0 : 1), I + (S ? 0 : 1), true> operator~() const {
    return tva_ac::access::make<ac_fixed<W + (S ? 0 : 1), I + (S ? 0 : 1), true>>(~v_);
  }
  constexpr ac_fixed<W, I, false> bit_complement() const { return tva_ac::access::make<ac_fixed<W, I, false>>(~v_); }

  // ---- bit access (bit 0 is the LSB of the pattern, weight 2^-F) ----
  class ac_bitref {
    ac_fixed* d_;
    unsigned i_;

   public:
    constexpr ac_bitref(ac_fixed* d, unsigned i) : d_(d), i_(i) {}
    constexpr ac_bitref(const ac_bitref&) = default;
    constexpr operator bool() const { return i_ < unsigned(W) && ((d_->v_ >> i_) & 1) != 0; }
    constexpr ac_bitref& operator=(int val) {
      if (i_ < unsigned(W)) {
        const u128 m = u128(1) << i_;
        d_->set_bits((val & 1) ? (d_->v_ | m) : (d_->v_ & ~m));
      }
      return *this;
    }
    template <int W2, bool S2>
    constexpr ac_bitref& operator=(const ac_int<W2, S2>& val) {
      return *this = val.to_int();
    }
    constexpr ac_bitref& operator=(const ac_bitref& val) { return *this = static_cast<int>(static_cast<bool>(val)); }
  };
  constexpr ac_bitref operator[](unsigned i) { return ac_bitref(this, i); }
  constexpr ac_bitref operator[](int i) { return ac_bitref(this, static_cast<unsigned>(i)); }
  template <int W2, bool S2>
  constexpr ac_bitref operator[](const ac_int<W2, S2>& i) {
    return ac_bitref(this, i.to_uint());
  }
  constexpr bool operator[](unsigned i) const { return i < unsigned(W) && ((v_ >> i) & 1) != 0; }
  constexpr bool operator[](int i) const { return (*this)[static_cast<unsigned>(i)]; }
  template <int W2, bool S2>
  constexpr bool operator[](const ac_int<W2, S2>& i) const {
    return (*this)[i.to_uint()];
  }

  template <int WS>
  constexpr ac_int<WS, S> slc(unsigned lsb) const {
    return tva_ac::access::make<ac_int<WS, S>>(tva_ac::shr(v_, is_neg(), lsb));
  }
  template <int WS>
  constexpr ac_int<WS, S> slc(int lsb) const {
    return slc<WS>(static_cast<unsigned>(lsb));
  }
  template <int WS, int WX, bool SX>
  constexpr ac_int<WS, S> slc(const ac_int<WX, SX>& lsb) const {
    return slc<WS>(lsb.to_uint());
  }
  template <int W2, bool S2>
  constexpr ac_fixed& set_slc(unsigned lsb, const ac_int<W2, S2>& x) {
    const u128 m = tva_ac::shl(tva_ac::low_ones(W2), lsb);
    set_bits((v_ & ~m) | (tva_ac::shl(tva_ac::access::bits(x), lsb) & m));
    return *this;
  }
  template <int W2, bool S2>
  constexpr ac_fixed& set_slc(int lsb, const ac_int<W2, S2>& x) {
    return set_slc(static_cast<unsigned>(lsb), x);
  }
  template <int W2, bool S2, int WX, bool SX>
  constexpr ac_fixed& set_slc(const ac_int<WX, SX>& lsb, const ac_int<W2, S2>& x) {
    return set_slc(lsb.to_uint(), x);
  }

  constexpr bool and_reduce() const { return slc<W>(0u).and_reduce(); }
  constexpr bool or_reduce() const { return v_ != 0; }
  constexpr bool xor_reduce() const { return slc<W>(0u).xor_reduce(); }
};

namespace tva_ac {
// The ac_fixed<W,W,S> an ac_int<W,S> or a C integer stands for in mixed expressions.
template <int W, bool S>
constexpr ac_fixed<W, W, S> as_fixed(const ac_int<W, S>& x) {
  return access::make<ac_fixed<W, W, S>>(access::bits(x));
}
template <c_integer T>
constexpr ac_fixed<c_int_traits<T>::W, c_int_traits<T>::W, c_int_traits<T>::S> as_fixed(T x) {
  return access::make<ac_fixed<c_int_traits<T>::W, c_int_traits<T>::W, c_int_traits<T>::S>>(c_pattern(x));
}
template <int W, int I, bool S, ac_q_mode Q, ac_o_mode O>
constexpr wide fixed_wide(const ac_fixed<W, I, S, Q, O>& x) {
  return make_wide(access::bits(x), S);
}
}  // namespace tva_ac

// ---- binary arithmetic between ac_fixed values: exact, binary points aligned ----
template <int W, int I, bool S, ac_q_mode Q, ac_o_mode O, int W2, int I2, bool S2, ac_q_mode Q2, ac_o_mode O2>
constexpr typename ac_fixed<W, I, S>::template rt<W2, I2, S2>::mult operator*(const ac_fixed<W, I, S, Q, O>& a,
                                                                            const ac_fixed<W2, I2, S2, Q2, O2>& b) {
  using R = typename ac_fixed<W, I, S>::template rt<W2, I2, S2>::mult;
  return tva_ac::access::make<R>(tva_ac::mul_bits<R::width>(tva_ac::access::bits(a), tva_ac::access::bits(b)));
}
// Division as ac_types: the numerator's pattern with max(F2, 0) more fractional bits, divided by
// the denominator's pattern, truncated toward zero, is the quotient's pattern in rt::div.
template <int W, int I, bool S, ac_q_mode Q, ac_o_mode O, int W2, int I2, bool S2, ac_q_mode Q2, ac_o_mode O2>
constexpr typename ac_fixed<W, I, S>::template rt<W2, I2, S2>::div operator/(const ac_fixed<W, I, S, Q, O>& a,
                                                                           const ac_fixed<W2, I2, S2, Q2, O2>& b) {
  using R = typename ac_fixed<W, I, S>::template rt<W2, I2, S2>::div;
  constexpr int F2 = W2 - I2, Ext = F2 > 0 ? F2 : 0;
  static_assert(W + Ext <= tva_ac::kMaxWidth, "ac_fixed division: the extended numerator exceeds 128 bits");
  return tva_ac::access::make<R>(
      tva_ac::div_trunc(tva_ac::shl(tva_ac::access::bits(a), Ext), S, tva_ac::access::bits(b), S2));
}
#define TVA_AC_FIXED_ALIGNED_OP(OP, KIND)                                                                       \
  template <int W, int I, bool S, ac_q_mode Q, ac_o_mode O, int W2, int I2, bool S2, ac_q_mode Q2, ac_o_mode O2> \
  constexpr typename ac_fixed<W, I, S>::template rt<W2, I2, S2>::KIND operator OP(                              \
      const ac_fixed<W, I, S, Q, O>& a, const ac_fixed<W2, I2, S2, Q2, O2>& b) {                                \
    using R = typename ac_fixed<W, I, S>::template rt<W2, I2, S2>::KIND;                                        \
    constexpr int F = W - I, F2 = W2 - I2, FR = F > F2 ? F : F2;                                                \
    if constexpr (tva_ac::kNative<R::width, R::sign> && FR - F < 64 && FR - F2 < 64) {                         \
      return tva_ac::access::make<R>((static_cast<std::uint64_t>(tva_ac::access::bits(a)) << (FR - F)) OP        \
                                     (static_cast<std::uint64_t>(tva_ac::access::bits(b)) << (FR - F2)));        \
    }                                                                                                           \
    return tva_ac::access::make<R>(tva_ac::shl(tva_ac::access::bits(a), FR - F) OP                              \
                                   tva_ac::shl(tva_ac::access::bits(b), FR - F2));                              \
  }
TVA_AC_FIXED_ALIGNED_OP(+, plus)
TVA_AC_FIXED_ALIGNED_OP(-, minus)
TVA_AC_FIXED_ALIGNED_OP(&, logic)
TVA_AC_FIXED_ALIGNED_OP(|, logic)
TVA_AC_FIXED_ALIGNED_OP(^, logic)
#undef TVA_AC_FIXED_ALIGNED_OP

// ---- comparisons: exact for any scales, widths and signedness ----
template <int W, int I, bool S, ac_q_mode Q, ac_o_mode O, int W2, int I2, bool S2, ac_q_mode Q2, ac_o_mode O2>
constexpr int tva_ac_cmp(const ac_fixed<W, I, S, Q, O>& a, const ac_fixed<W2, I2, S2, Q2, O2>& b) {
  if constexpr (tva_ac::kNativeCmp<W, S, W - I, W2, S2, W2 - I2>) {
    return tva_ac::cmp_native<W - I, W2 - I2>(tva_ac::access::value64(a), tva_ac::access::value64(b));
  }
  return tva_ac::cmp_scaled(tva_ac::fixed_wide(a), W - I, tva_ac::fixed_wide(b), W2 - I2);
}
#define TVA_AC_FIXED_REL_OP(OP)                                                                                 \
  template <int W, int I, bool S, ac_q_mode Q, ac_o_mode O, int W2, int I2, bool S2, ac_q_mode Q2, ac_o_mode O2> \
  constexpr bool operator OP(const ac_fixed<W, I, S, Q, O>& a, const ac_fixed<W2, I2, S2, Q2, O2>& b) {         \
    return tva_ac_cmp(a, b) OP 0;                                                                               \
  }
TVA_AC_FIXED_REL_OP(==)
TVA_AC_FIXED_REL_OP(!=)
TVA_AC_FIXED_REL_OP(<)
TVA_AC_FIXED_REL_OP(<=)
TVA_AC_FIXED_REL_OP(>)
TVA_AC_FIXED_REL_OP(>=)
#undef TVA_AC_FIXED_REL_OP

// ---- mixed with ac_int and C integers (ac_int<W,S> acts as ac_fixed<W,W,S>) ----
#define TVA_AC_FIXED_MIXED_OP(OP)                                                       \
  template <int W, int I, bool S, ac_q_mode Q, ac_o_mode O, int W2, bool S2>            \
  constexpr auto operator OP(const ac_fixed<W, I, S, Q, O>& a, const ac_int<W2, S2>& b) { \
    return a OP tva_ac::as_fixed(b);                                                    \
  }                                                                                     \
  template <int W, int I, bool S, ac_q_mode Q, ac_o_mode O, int W2, bool S2>            \
  constexpr auto operator OP(const ac_int<W2, S2>& a, const ac_fixed<W, I, S, Q, O>& b) { \
    return tva_ac::as_fixed(a) OP b;                                                    \
  }                                                                                     \
  template <int W, int I, bool S, ac_q_mode Q, ac_o_mode O, tva_ac::c_integer T>        \
  constexpr auto operator OP(const ac_fixed<W, I, S, Q, O>& a, T b) {                   \
    return a OP tva_ac::as_fixed(b);                                                    \
  }                                                                                     \
  template <int W, int I, bool S, ac_q_mode Q, ac_o_mode O, tva_ac::c_integer T>        \
  constexpr auto operator OP(T a, const ac_fixed<W, I, S, Q, O>& b) {                   \
    return tva_ac::as_fixed(a) OP b;                                                    \
  }
TVA_AC_FIXED_MIXED_OP(*)
TVA_AC_FIXED_MIXED_OP(/)
TVA_AC_FIXED_MIXED_OP(+)
TVA_AC_FIXED_MIXED_OP(-)
TVA_AC_FIXED_MIXED_OP(&)
TVA_AC_FIXED_MIXED_OP(|)
TVA_AC_FIXED_MIXED_OP(^)
TVA_AC_FIXED_MIXED_OP(==)
TVA_AC_FIXED_MIXED_OP(!=)
TVA_AC_FIXED_MIXED_OP(<)
TVA_AC_FIXED_MIXED_OP(<=)
TVA_AC_FIXED_MIXED_OP(>)
TVA_AC_FIXED_MIXED_OP(>=)
#undef TVA_AC_FIXED_MIXED_OP

// ---- comparisons with double: exact (the double is not rounded); NaN is unordered ----
#define TVA_AC_FIXED_DOUBLE_REL(OP, NAN_RESULT)                                                         \
  template <int W, int I, bool S, ac_q_mode Q, ac_o_mode O>                                             \
  constexpr bool operator OP(const ac_fixed<W, I, S, Q, O>& a, double d) {                              \
    const int c = tva_ac::cmp_double(tva_ac::fixed_wide(a), W - I, d);                                  \
    return c == 2 ? NAN_RESULT : (c OP 0);                                                              \
  }                                                                                                     \
  template <int W, int I, bool S, ac_q_mode Q, ac_o_mode O>                                             \
  constexpr bool operator OP(double d, const ac_fixed<W, I, S, Q, O>& a) {                              \
    const int c = tva_ac::cmp_double(tva_ac::fixed_wide(a), W - I, d);                                  \
    return c == 2 ? NAN_RESULT : (0 OP c);                                                              \
  }
TVA_AC_FIXED_DOUBLE_REL(==, false)
TVA_AC_FIXED_DOUBLE_REL(!=, true)
TVA_AC_FIXED_DOUBLE_REL(<, false)
TVA_AC_FIXED_DOUBLE_REL(<=, false)
TVA_AC_FIXED_DOUBLE_REL(>, false)
TVA_AC_FIXED_DOUBLE_REL(>=, false)
#undef TVA_AC_FIXED_DOUBLE_REL

template <ac_special_val V, int W, int I, bool S, ac_q_mode Q, ac_o_mode O>
constexpr ac_fixed<W, I, S, Q, O> value(ac_fixed<W, I, S, Q, O>) {
  // As ac_types: the special value of the plain (TRN, WRAP) type, converted into the full type.
  ac_fixed<W, I, S> r;
  r.template set_val<V>();
  return r;
}

// Text: the value as a double with 17 significant digits (ac_types prints the exact decimal).
template <int W, int I, bool S, ac_q_mode Q, ac_o_mode O>
std::ostream& operator<<(std::ostream& os, const ac_fixed<W, I, S, Q, O>& x) {
  const auto old = os.precision(17);
  os << x.to_double();
  os.precision(old);
  return os;
}

#endif  // TVA_AC_FIXED_H
