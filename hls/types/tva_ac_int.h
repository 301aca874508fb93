// tva_ac_int.h - clean-room ac_int<W, S>: the subset of the hlslibs ac_types ac_int API that the
// project's HLS design uses, with the same names and bit-exact semantics, for W <= 128.
//
// Include "types/fixed.hpp" rather than this file (it can switch to the real ac_types headers).
//
// Semantics (as ac_types): + - * return a type wide enough for the exact result (rt<W2,S2>);
// compound assignment, construction and assignment from another width wrap modulo 2^W; shifts keep
// the left operand's type; comparisons are exact for any widths and signedness; a C integer
// operand acts as ac_int<its width, its signedness>. Header-only, no heap, no exceptions,
// constexpr throughout.
#ifndef TVA_AC_INT_H
#define TVA_AC_INT_H

#include <ostream>

#include "types/tva_ac_common.h"

template <int W, bool S>
class ac_int {
  static_assert(W >= 1, "ac_int: width must be at least 1");
  static_assert(W <= tva_ac::kMaxWidth, "ac_int: width above 128 bits is not supported by this implementation");

  using u128 = tva_ac::u128;
  tva_ac::store_t<W, S> v_ = 0;  // canonical pattern (see tva_ac_common.h)

  template <int, bool>
  friend class ac_int;
  template <int, int, bool, ac_q_mode, ac_o_mode>
  friend class ac_fixed;
  friend struct tva_ac::access;

  constexpr void set_bits(u128 v) { v_ = tva_ac::canon_store<W, S>(v); }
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
  constexpr bool is_neg() const { return tva_ac::pattern_neg(v_, S); }
  // Shift amount held in this ac_int, clamped like a C integer amount.
  constexpr long long shift_value() const {
    if (is_neg()) {
      const tva_ac::i128 x = static_cast<tva_ac::i128>(v_);
      return x < -1024 ? -1024 : static_cast<long long>(x);
    }
    return v_ > 1024 ? 1024 : static_cast<long long>(v_);
  }

 public:
  static constexpr int width = W;
  static constexpr int i_width = W;
  static constexpr bool sign = S;
  static constexpr ac_q_mode q_mode = AC_TRN;
  static constexpr ac_o_mode o_mode = AC_WRAP;
  static constexpr int e_width = 0;

  template <int W2, bool S2>
  struct rt {
    using fr = tva_ac::fx_rt<W, W, S, W2, W2, S2>;
    static constexpr int mult_w = fr::mult_w;
    static constexpr bool mult_s = fr::mult_s;
    static constexpr int plus_w = fr::plus_w;
    static constexpr bool plus_s = fr::plus_s;
    static constexpr int minus_w = fr::minus_w;
    static constexpr bool minus_s = fr::minus_s;
    static constexpr int logic_w = fr::logic_w;
    static constexpr bool logic_s = fr::logic_s;
    static constexpr int div_w = W + (S2 ? 1 : 0);  // ac_int.h rt::div
    static constexpr bool div_s = S || S2;
    typedef ac_int<div_w, div_s> div;
    typedef ac_int<mult_w, mult_s> mult;
    typedef ac_int<plus_w, plus_s> plus;
    typedef ac_int<minus_w, minus_s> minus;
    typedef ac_int<logic_w, logic_s> logic;
    typedef ac_int<W, S> arg1;
  };
  struct rt_unary {
    static constexpr int neg_w = W + 1;
    static constexpr bool neg_s = true;
    static constexpr int mag_sqr_w = 2 * W - (S ? 1 : 0);
    static constexpr bool mag_sqr_s = false;
    static constexpr int mag_w = W + (S ? 1 : 0);
    static constexpr bool mag_s = false;
    typedef ac_int<neg_w, neg_s> neg;
    typedef ac_int<mag_sqr_w, mag_sqr_s> mag_sqr;
    typedef ac_int<mag_w, mag_s> mag;
    template <unsigned N>
    struct set {
      static constexpr int sum_w = W + tva_ac::log2_ceil(N);
      static constexpr bool sum_s = S;
      typedef ac_int<sum_w, sum_s> sum;
    };
  };

  // ---- construction (every conversion wraps modulo 2^W) ----
  // Default construction gives 0, as ac_types does outside synthesis.
  constexpr ac_int() = default;
  constexpr ac_int(const ac_int&) = default;
  constexpr ac_int& operator=(const ac_int&) = default;
  template <int W2, bool S2>
  constexpr ac_int(const ac_int<W2, S2>& op) : v_(tva_ac::canon_store<W, S>(op.v_)) {}
  template <tva_ac::c_integer T>
  constexpr ac_int(T x) : v_(tva_ac::canon_store<W, S>(tva_ac::c_pattern(x))) {}
  // floor of the double's exact value, then modulo 2^W (NaN and infinities give 0).
  constexpr ac_int(double d) : v_(tva_ac::canon_store<W, S>(tva_ac::from_double<W, 0, S, AC_TRN, AC_WRAP>(d))) {}

  // ac_types converts ac_int of up to 64 bits implicitly to long long / unsigned long long, which
  // is what makes array indexing and plain-int expressions work; so does this implementation.
  constexpr operator long long() const
    requires(S && W <= 64)
  {
    return to_int64();
  }
  constexpr operator unsigned long long() const
    requires(!S && W <= 64)
  {
    return to_uint64();
  }

  template <ac_special_val V>
  constexpr ac_int& set_val() {
    if constexpr (V == AC_VAL_MIN)
      v_ = tva_ac::canon_store<W, S>(tva_ac::min_pattern(W, S));
    else if constexpr (V == AC_VAL_MAX)
      v_ = tva_ac::canon_store<W, S>(tva_ac::max_pattern(W, S));
    else if constexpr (V == AC_VAL_QUANTUM)
      set_bits(1);
    else
      v_ = 0;  // AC_VAL_0; AC_VAL_DC (don't care) is also 0 here
    return *this;
  }

  // ---- conversion to C types (low bits, two's complement) ----
  constexpr int to_int() const { return static_cast<int>(static_cast<std::uint32_t>(v_)); }
  constexpr unsigned to_uint() const { return static_cast<unsigned>(v_); }
  constexpr long to_long() const { return static_cast<long>(static_cast<unsigned long>(v_)); }
  constexpr unsigned long to_ulong() const { return static_cast<unsigned long>(v_); }
  constexpr long long to_int64() const { return static_cast<long long>(static_cast<std::uint64_t>(v_)); }
  constexpr unsigned long long to_uint64() const { return static_cast<unsigned long long>(v_); }
  // Correctly rounded (nearest, ties to even) for more than 53 significant bits.
  constexpr double to_double() const {
    return S ? static_cast<double>(static_cast<tva_ac::i128>(v_)) : static_cast<double>(v_);
  }
  constexpr int length() const { return W; }

  // ---- arithmetic assignment (wraps into this type) ----
  template <int W2, bool S2>
  constexpr ac_int& operator+=(const ac_int<W2, S2>& b) {
    set_bits(v_ + b.v_);
    return *this;
  }
  template <int W2, bool S2>
  constexpr ac_int& operator-=(const ac_int<W2, S2>& b) {
    set_bits(v_ - b.v_);
    return *this;
  }
  template <int W2, bool S2>
  constexpr ac_int& operator*=(const ac_int<W2, S2>& b) {
    set_bits(v_ * b.v_);
    return *this;
  }
  template <int W2, bool S2>
  constexpr ac_int& operator/=(const ac_int<W2, S2>& b) {
    *this = *this / b;
    return *this;
  }
  template <int W2, bool S2>
  constexpr ac_int& operator&=(const ac_int<W2, S2>& b) {
    set_bits(v_ & b.v_);
    return *this;
  }
  template <int W2, bool S2>
  constexpr ac_int& operator|=(const ac_int<W2, S2>& b) {
    set_bits(v_ | b.v_);
    return *this;
  }
  template <int W2, bool S2>
  constexpr ac_int& operator^=(const ac_int<W2, S2>& b) {
    set_bits(v_ ^ b.v_);
    return *this;
  }
  template <tva_ac::c_integer T>
  constexpr ac_int& operator+=(T b) {
    return *this += ac_int<tva_ac::c_int_traits<T>::W, tva_ac::c_int_traits<T>::S>(b);
  }
  template <tva_ac::c_integer T>
  constexpr ac_int& operator-=(T b) {
    return *this -= ac_int<tva_ac::c_int_traits<T>::W, tva_ac::c_int_traits<T>::S>(b);
  }
  template <tva_ac::c_integer T>
  constexpr ac_int& operator*=(T b) {
    return *this *= ac_int<tva_ac::c_int_traits<T>::W, tva_ac::c_int_traits<T>::S>(b);
  }
  template <tva_ac::c_integer T>
  constexpr ac_int& operator/=(T b) {
    *this = *this / b;
    return *this;
  }
  template <tva_ac::c_integer T>
  constexpr ac_int& operator&=(T b) {
    return *this &= ac_int<tva_ac::c_int_traits<T>::W, tva_ac::c_int_traits<T>::S>(b);
  }
  template <tva_ac::c_integer T>
  constexpr ac_int& operator|=(T b) {
    return *this |= ac_int<tva_ac::c_int_traits<T>::W, tva_ac::c_int_traits<T>::S>(b);
  }
  template <tva_ac::c_integer T>
  constexpr ac_int& operator^=(T b) {
    return *this ^= ac_int<tva_ac::c_int_traits<T>::W, tva_ac::c_int_traits<T>::S>(b);
  }

  // ---- shifts: the result keeps this type; a negative amount shifts the other way ----
  template <int W2, bool S2>
  constexpr ac_int operator<<(const ac_int<W2, S2>& n) const {
    ac_int r = *this;
    r.shift_left_by(n.shift_value());
    return r;
  }
  template <int W2, bool S2>
  constexpr ac_int operator>>(const ac_int<W2, S2>& n) const {
    ac_int r = *this;
    r.shift_right_by(n.shift_value());
    return r;
  }
  template <int W2, bool S2>
  constexpr ac_int& operator<<=(const ac_int<W2, S2>& n) {
    shift_left_by(n.shift_value());
    return *this;
  }
  template <int W2, bool S2>
  constexpr ac_int& operator>>=(const ac_int<W2, S2>& n) {
    shift_right_by(n.shift_value());
    return *this;
  }
  template <tva_ac::c_integer T>
  constexpr ac_int operator<<(T n) const {
    ac_int r = *this;
    r.shift_left_by(tva_ac::shift_amount(n));
    return r;
  }
  template <tva_ac::c_integer T>
  constexpr ac_int operator>>(T n) const {
    ac_int r = *this;
    r.shift_right_by(tva_ac::shift_amount(n));
    return r;
  }
  template <tva_ac::c_integer T>
  constexpr ac_int& operator<<=(T n) {
    shift_left_by(tva_ac::shift_amount(n));
    return *this;
  }
  template <tva_ac::c_integer T>
  constexpr ac_int& operator>>=(T n) {
    shift_right_by(tva_ac::shift_amount(n));
    return *this;
  }
  // ---- increment / decrement (wrap) ----
  constexpr ac_int& operator++() {
    set_bits(v_ + 1);
    return *this;
  }
  constexpr ac_int& operator--() {
    set_bits(v_ - 1);
    return *this;
  }
  constexpr ac_int operator++(int) {
    const ac_int t = *this;
    ++*this;
    return t;
  }
  constexpr ac_int operator--(int) {
    const ac_int t = *this;
    --*this;
    return t;
  }

  // ---- unary ----
  constexpr ac_int operator+() const { return *this; }
  constexpr typename rt_unary::neg operator-() const {
    return tva_ac::access::make<typename rt_unary::neg>(u128(0) - v_);
  }
  constexpr bool operator!() const { return v_ == 0; }
  constexpr ac_int<W + (S ? 0 : 1), true> operator~() const {
    return tva_ac::access::make<ac_int<W + (S ? 0 : 1), true>>(~v_);
  }
  constexpr ac_int<W, false> bit_complement() const { return tva_ac::access::make<ac_int<W, false>>(~v_); }

  // ---- bit access ----
  class ac_bitref {
    ac_int* d_;
    unsigned i_;

   public:
    constexpr ac_bitref(ac_int* d, unsigned i) : d_(d), i_(i) {}
    constexpr ac_bitref(const ac_bitref&) = default;
    constexpr operator bool() const { return i_ < unsigned(W) && ((d_->v_ >> i_) & 1) != 0; }
    // The lowest bit of val is written; writes beyond the width are ignored (as ac_types).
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
  // Reading beyond the width gives 0 (as ac_types).
  constexpr bool operator[](unsigned i) const { return i < unsigned(W) && ((v_ >> i) & 1) != 0; }
  constexpr bool operator[](int i) const { return (*this)[static_cast<unsigned>(i)]; }
  template <int W2, bool S2>
  constexpr bool operator[](const ac_int<W2, S2>& i) const {
    return (*this)[i.to_uint()];
  }

  // Bits [lsb, lsb + WS) as ac_int<WS, S>; bits above the width read as the sign extension.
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
  // Writes the W2 bits of x at [lsb, lsb + W2); bits that would land above the width are dropped.
  template <int W2, bool S2>
  constexpr ac_int& set_slc(unsigned lsb, const ac_int<W2, S2>& x) {
    const u128 m = tva_ac::shl(tva_ac::low_ones(W2), lsb);
    set_bits((v_ & ~m) | (tva_ac::shl(x.v_, lsb) & m));
    return *this;
  }
  template <int W2, bool S2>
  constexpr ac_int& set_slc(int lsb, const ac_int<W2, S2>& x) {
    return set_slc(static_cast<unsigned>(lsb), x);
  }
  template <int W2, bool S2, int WX, bool SX>
  constexpr ac_int& set_slc(const ac_int<WX, SX>& lsb, const ac_int<W2, S2>& x) {
    return set_slc(lsb.to_uint(), x);
  }

  constexpr bool and_reduce() const { return (v_ & tva_ac::low_ones(W)) == tva_ac::low_ones(W); }
  constexpr bool or_reduce() const { return v_ != 0; }
  constexpr bool xor_reduce() const {
    const u128 m = v_ & tva_ac::low_ones(W);
    const int n = std::popcount(static_cast<std::uint64_t>(m)) + std::popcount(static_cast<std::uint64_t>(m >> 64));
    return (n & 1) != 0;
  }
};

// ---- binary arithmetic: exact, result type rt<W2,S2>::mult / plus / minus / logic ----
template <int W, bool S, int W2, bool S2>
constexpr typename ac_int<W, S>::template rt<W2, S2>::mult operator*(const ac_int<W, S>& a, const ac_int<W2, S2>& b) {
  using R = typename ac_int<W, S>::template rt<W2, S2>::mult;
  return tva_ac::access::make<R>(tva_ac::mul_bits<R::width>(tva_ac::access::bits(a), tva_ac::access::bits(b)));
}
// Division truncated toward zero (C's rule), result rt<W2,S2>::div.
template <int W, bool S, int W2, bool S2>
constexpr typename ac_int<W, S>::template rt<W2, S2>::div operator/(const ac_int<W, S>& a, const ac_int<W2, S2>& b) {
  using R = typename ac_int<W, S>::template rt<W2, S2>::div;
  return tva_ac::access::make<R>(tva_ac::div_trunc(tva_ac::access::bits(a), S, tva_ac::access::bits(b), S2));
}
template <int W, bool S, int W2, bool S2>
constexpr typename ac_int<W, S>::template rt<W2, S2>::plus operator+(const ac_int<W, S>& a, const ac_int<W2, S2>& b) {
  using R = typename ac_int<W, S>::template rt<W2, S2>::plus;
  if constexpr (tva_ac::kNative<R::width, R::sign>) {
    return tva_ac::access::make<R>(static_cast<std::uint64_t>(tva_ac::access::bits(a)) +
                                   static_cast<std::uint64_t>(tva_ac::access::bits(b)));
  }
  return tva_ac::access::make<R>(tva_ac::access::bits(a) + tva_ac::access::bits(b));
}
template <int W, bool S, int W2, bool S2>
constexpr typename ac_int<W, S>::template rt<W2, S2>::minus operator-(const ac_int<W, S>& a, const ac_int<W2, S2>& b) {
  using R = typename ac_int<W, S>::template rt<W2, S2>::minus;
  if constexpr (tva_ac::kNative<R::width, R::sign>) {
    return tva_ac::access::make<R>(static_cast<std::uint64_t>(tva_ac::access::bits(a)) -
                                   static_cast<std::uint64_t>(tva_ac::access::bits(b)));
  }
  return tva_ac::access::make<R>(tva_ac::access::bits(a) - tva_ac::access::bits(b));
}
template <int W, bool S, int W2, bool S2>
constexpr typename ac_int<W, S>::template rt<W2, S2>::logic operator&(const ac_int<W, S>& a, const ac_int<W2, S2>& b) {
  using R = typename ac_int<W, S>::template rt<W2, S2>::logic;
  if constexpr (tva_ac::kNative<R::width, R::sign>) {
    return tva_ac::access::make<R>(static_cast<std::uint64_t>(tva_ac::access::bits(a)) &
                                   static_cast<std::uint64_t>(tva_ac::access::bits(b)));
  }
  return tva_ac::access::make<R>(tva_ac::access::bits(a) & tva_ac::access::bits(b));
}
template <int W, bool S, int W2, bool S2>
constexpr typename ac_int<W, S>::template rt<W2, S2>::logic operator|(const ac_int<W, S>& a, const ac_int<W2, S2>& b) {
  using R = typename ac_int<W, S>::template rt<W2, S2>::logic;
  if constexpr (tva_ac::kNative<R::width, R::sign>) {
    return tva_ac::access::make<R>(static_cast<std::uint64_t>(tva_ac::access::bits(a)) |
                                   static_cast<std::uint64_t>(tva_ac::access::bits(b)));
  }
  return tva_ac::access::make<R>(tva_ac::access::bits(a) | tva_ac::access::bits(b));
}
template <int W, bool S, int W2, bool S2>
constexpr typename ac_int<W, S>::template rt<W2, S2>::logic operator^(const ac_int<W, S>& a, const ac_int<W2, S2>& b) {
  using R = typename ac_int<W, S>::template rt<W2, S2>::logic;
  if constexpr (tva_ac::kNative<R::width, R::sign>) {
    return tva_ac::access::make<R>(static_cast<std::uint64_t>(tva_ac::access::bits(a)) ^
                                   static_cast<std::uint64_t>(tva_ac::access::bits(b)));
  }
  return tva_ac::access::make<R>(tva_ac::access::bits(a) ^ tva_ac::access::bits(b));
}

// ---- comparisons: exact for any widths and signedness ----
template <int W, bool S, int W2, bool S2>
constexpr int tva_ac_cmp(const ac_int<W, S>& a, const ac_int<W2, S2>& b) {
  if constexpr (tva_ac::kNative<W, S> && tva_ac::kNative<W2, S2>) {
    return tva_ac::cmp_native<0, 0>(tva_ac::access::value64(a), tva_ac::access::value64(b));
  }
  return tva_ac::cmp(tva_ac::make_wide(tva_ac::access::bits(a), S), tva_ac::make_wide(tva_ac::access::bits(b), S2));
}
template <int W, bool S, int W2, bool S2>
constexpr bool operator==(const ac_int<W, S>& a, const ac_int<W2, S2>& b) {
  return tva_ac_cmp(a, b) == 0;
}
template <int W, bool S, int W2, bool S2>
constexpr bool operator!=(const ac_int<W, S>& a, const ac_int<W2, S2>& b) {
  return tva_ac_cmp(a, b) != 0;
}
template <int W, bool S, int W2, bool S2>
constexpr bool operator<(const ac_int<W, S>& a, const ac_int<W2, S2>& b) {
  return tva_ac_cmp(a, b) < 0;
}
template <int W, bool S, int W2, bool S2>
constexpr bool operator<=(const ac_int<W, S>& a, const ac_int<W2, S2>& b) {
  return tva_ac_cmp(a, b) <= 0;
}
template <int W, bool S, int W2, bool S2>
constexpr bool operator>(const ac_int<W, S>& a, const ac_int<W2, S2>& b) {
  return tva_ac_cmp(a, b) > 0;
}
template <int W, bool S, int W2, bool S2>
constexpr bool operator>=(const ac_int<W, S>& a, const ac_int<W2, S2>& b) {
  return tva_ac_cmp(a, b) >= 0;
}

// ---- mixed with C integers: the integer acts as ac_int<its width, its signedness> ----
#define TVA_AC_INT_C_BINOP(OP)                                                       \
  template <int W, bool S, tva_ac::c_integer T>                                      \
  constexpr auto operator OP(const ac_int<W, S>& a, T b) {                           \
    return a OP ac_int<tva_ac::c_int_traits<T>::W, tva_ac::c_int_traits<T>::S>(b);   \
  }                                                                                  \
  template <int W, bool S, tva_ac::c_integer T>                                      \
  constexpr auto operator OP(T a, const ac_int<W, S>& b) {                           \
    return ac_int<tva_ac::c_int_traits<T>::W, tva_ac::c_int_traits<T>::S>(a) OP b;   \
  }
TVA_AC_INT_C_BINOP(*)
TVA_AC_INT_C_BINOP(/)
TVA_AC_INT_C_BINOP(+)
TVA_AC_INT_C_BINOP(-)
TVA_AC_INT_C_BINOP(&)
TVA_AC_INT_C_BINOP(|)
TVA_AC_INT_C_BINOP(^)
TVA_AC_INT_C_BINOP(==)
TVA_AC_INT_C_BINOP(!=)
TVA_AC_INT_C_BINOP(<)
TVA_AC_INT_C_BINOP(<=)
TVA_AC_INT_C_BINOP(>)
TVA_AC_INT_C_BINOP(>=)
#undef TVA_AC_INT_C_BINOP

// C integer shifted by an ac_int: the result is the integer's ac_int type (as ac_types).
template <int W, bool S, tva_ac::c_integer T>
constexpr ac_int<tva_ac::c_int_traits<T>::W, tva_ac::c_int_traits<T>::S> operator<<(T a, const ac_int<W, S>& n) {
  return ac_int<tva_ac::c_int_traits<T>::W, tva_ac::c_int_traits<T>::S>(a) << n;
}
template <int W, bool S, tva_ac::c_integer T>
constexpr ac_int<tva_ac::c_int_traits<T>::W, tva_ac::c_int_traits<T>::S> operator>>(T a, const ac_int<W, S>& n) {
  return ac_int<tva_ac::c_int_traits<T>::W, tva_ac::c_int_traits<T>::S>(a) >> n;
}

// value<AC_VAL_MAX>(x) etc. (ac_types' global helpers).
template <ac_special_val V, int W, bool S>
constexpr ac_int<W, S> value(ac_int<W, S>) {
  ac_int<W, S> r;
  r.template set_val<V>();
  return r;
}

// Exact decimal text.
template <int W, bool S>
std::ostream& operator<<(std::ostream& os, const ac_int<W, S>& x) {
  char buf[48];
  return os << tva_ac::to_dec(tva_ac::access::bits(x), S, buf, static_cast<int>(sizeof buf));
}

#endif  // TVA_AC_INT_H
