// bits.hpp - the little-endian bit string of the link's payloads (protocol.hpp: bit b of a
// payload is bit b % 8 of byte b / 8, fields LSB first): a writer and a reader over fixed-size
// byte arrays, shared by the request (wire.cpp) and response (response.cpp) packing.
#ifndef TVA_HLS_LINK_BITS_HPP
#define TVA_HLS_LINK_BITS_HPP

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace tva::hls::link::bits {

constexpr std::uint64_t mask_of(int n) { return n >= 64 ? ~0ull : ((1ull << n) - 1); }

// The low n bits of x as a signed value.
constexpr std::int64_t sign_extend(std::uint64_t x, int n) {
  const std::uint64_t m = 1ull << (n - 1);
  x &= mask_of(n);
  return static_cast<std::int64_t>((x ^ m) - m);
}

// Writes fields one after the other from bit 0; the array starts all zero, so bits never written
// (padding) stay 0.
template <std::size_t N>
class Writer {
 public:
  explicit Writer(std::array<std::uint8_t, N>& out) : out_(out) { out_.fill(0); }
  // The low n bits of value (n <= 64); bits beyond the array are not written.
  void put(std::uint64_t value, int n) {
    for (int k = 0; k < n; ++k, ++pos_) {
      if (((value >> k) & 1u) && pos_ < 8 * static_cast<int>(N)) {
        out_[pos_ / 8] = static_cast<std::uint8_t>(out_[pos_ / 8] | (1u << (pos_ % 8)));
      }
    }
  }
  int pos() const { return pos_; }

 private:
  std::array<std::uint8_t, N>& out_;
  int pos_ = 0;
};

// Reads fields one after the other from bit 0; bits beyond the span read as 0 (never touched).
template <std::size_t N>
class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t, N> in) : in_(in) {}
  std::uint64_t get(int n) {
    std::uint64_t v = 0;
    for (int k = 0; k < n; ++k, ++pos_) {
      if (pos_ < 8 * static_cast<int>(N)) {
        v |= static_cast<std::uint64_t>((in_[pos_ / 8] >> (pos_ % 8)) & 1u) << k;
      }
    }
    return v;
  }
  int pos() const { return pos_; }

 private:
  std::span<const std::uint8_t, N> in_;
  int pos_ = 0;
};

}  // namespace tva::hls::link::bits

#endif  // TVA_HLS_LINK_BITS_HPP
