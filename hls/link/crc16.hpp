// crc16.hpp - CRC-16/CCITT-FALSE of the serial link (protocol.hpp: poly kCrcPoly = 0x1021, init
// kCrcInit = 0xFFFF, no reflection, no final XOR), bytewise through a 256-entry table computed at
// compile time from kCrcPoly, and the two linear-algebra helpers the frame decoder's rolling
// check is built from (frame_rx_model.hpp, rtl/link/tva_frame_rx.sv).
//
// Conventions. The register r is the CRC state; one byte b steps it as
//   r' = (r << 8) ^ table[(r >> 8) ^ b]   (= (r x^8 + b x^16) mod G over GF(2), G = x^16 + poly)
// crc16(data, init) starts from `init` and returns the register after the last byte; the frame
// sends it high byte first, so the CRC over SEQ..PAYLOAD followed by its own two CRC bytes is 0
// (the residue of a non-reflected CRC without final XOR). The check value of "123456789" is
// 0x29B1 (tests/hls_link).
//
// Rolling window (why the helpers exist). For a window of L bytes the CRC is linear:
//   crc16(D, init) = crc16(D, 0) ^ crc16(L zero bytes, init)         (init term, a constant)
// and sliding the window by one byte (b enters, a leaves) updates the init-0 remainder without
// reading the window again:
//   rem' = crc16_step(rem, b) ^ crc16_drop(a, L)    with crc16_drop(a, L) = a x^(8 L + 16) mod G
// crc16_drop is linear in a, so hardware keeps it as 8 constant 16-bit rows (crc16_drop_row).
#ifndef TVA_HLS_LINK_CRC16_HPP
#define TVA_HLS_LINK_CRC16_HPP

#include <array>
#include <cstdint>
#include <span>

#include "link/protocol.hpp"

namespace tva::hls::link {

// One byte through the register bit by bit (MSB first): the definition the table is built from.
constexpr std::uint16_t crc16_step_bitwise(std::uint16_t r, std::uint8_t b,
                                           std::uint16_t poly = kCrcPoly) {
  r = static_cast<std::uint16_t>(r ^ (static_cast<std::uint16_t>(b) << 8));
  for (int k = 0; k < 8; ++k) {
    const bool msb = (r & 0x8000u) != 0;
    r = static_cast<std::uint16_t>(r << 1);
    if (msb) r = static_cast<std::uint16_t>(r ^ poly);
  }
  return r;
}

// table[x] = the register x << 8 after eight shift-and-reduce steps (crc16_step_bitwise(0, x)).
constexpr std::array<std::uint16_t, 256> make_crc16_table(std::uint16_t poly = kCrcPoly) {
  std::array<std::uint16_t, 256> t{};
  for (int x = 0; x < 256; ++x) t[x] = crc16_step_bitwise(0, static_cast<std::uint8_t>(x), poly);
  return t;
}
inline constexpr std::array<std::uint16_t, 256> kCrc16Table = make_crc16_table();

// One byte, table-driven (equal to crc16_step_bitwise for every r and b: tested exhaustively).
constexpr std::uint16_t crc16_step(std::uint16_t r, std::uint8_t b) {
  return static_cast<std::uint16_t>((r << 8) ^ kCrc16Table[((r >> 8) ^ b) & 0xFFu]);
}

// CRC of a byte string from register value `init` (default: the protocol's kCrcInit).
constexpr std::uint16_t crc16(std::span<const std::uint8_t> data, std::uint16_t init = kCrcInit) {
  std::uint16_t r = init;
  for (const std::uint8_t b : data) r = crc16_step(r, b);
  return r;
}

// The register after `n` zero bytes from r: r x^(8 n) mod G (n >= 0).
constexpr std::uint16_t crc16_zeros(std::uint16_t r, int n) {
  for (int k = 0; k < n; ++k) r = crc16_step(r, 0);
  return r;
}

// Contribution of byte `a` leaving the front of an L-byte window: a x^(8 L + 16) mod G, i.e. the
// init-0 CRC of `a` followed by L zero bytes.
constexpr std::uint16_t crc16_drop(std::uint8_t a, int window_bytes) {
  return crc16_zeros(crc16_step(0, a), window_bytes);
}
// Row i of that linear map: crc16_drop(1 << i, L); crc16_drop(a, L) = XOR of the rows of a's set
// bits (the RTL's form: 8 constants, an XOR of at most 8 terms per output bit).
constexpr std::uint16_t crc16_drop_row(int bit, int window_bytes) {
  return crc16_drop(static_cast<std::uint8_t>(1u << bit), window_bytes);
}

}  // namespace tva::hls::link

#endif  // TVA_HLS_LINK_CRC16_HPP
