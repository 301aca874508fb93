// uart_common.hpp - character format, register types and the receiver's sample points of the
// link UART (8N1), shared by the cycle-accurate models uart_rx.hpp and uart_tx.hpp.
//
// Every number comes from uart_format.hpp (bits per character, width and minimum of the
// clocks-per-bit setting); the RTL (rtl/uart) takes the same numbers from tva_cfg_pkg, which is
// generated from them (through hls/link/protocol.hpp). The two design decisions made here
// (sample spacing, break threshold) are written once in each language and checked against each
// other cycle by cycle by tests/rtl/uart.
#ifndef TVA_HLS_UART_UART_COMMON_HPP
#define TVA_HLS_UART_UART_COMMON_HPP

#include <cstdint>
#include <stdexcept>
#include <string>

#include "types/fixed.hpp"
#include "uart/uart_format.hpp"

namespace tva::hls::uart {

// ---------------------------------------------------------------- character format (8N1)
inline constexpr int kStopBit = kCharBits - 1;  // bit index of the stop bit (start = 0)

// DECISION (break threshold): a break is the line held low for kBreakBits bit times. One bit
// more than a character, so that a character of zeros with a low stop bit (a plain framing
// error, 10 bit times low) sent by a transmitter less than 10 % slow is not taken for a break.
inline constexpr int kBreakBits = kCharBits + 1;
// DECISION (idle): idle_o = the line has been high for one character time (kCharBits bit times).
inline constexpr int kIdleBits = kCharBits;

// ---------------------------------------------------------------- register types
inline constexpr int kCountWidth = kClocksPerBitWidth;
using ClocksPerBit = ac_int<kCountWidth, false>;  // the clks_per_bit_i port
using BitCount = ac_int<kCountWidth, false>;      // cycle within a bit, 0 .. clks_per_bit - 1
// Bit index within a character (0 .. kStopBit) and run length in bit times (0 .. kBreakBits).
inline constexpr int kBitIndexWidth = 4;
static_assert((1 << kBitIndexWidth) > kBreakBits, "bit index / run counter too narrow");
using BitIndex = ac_int<kBitIndexWidth, false>;
using Byte = ac_int<kDataBits, false>;

// Host-side check of a clocks-per-bit setting (the RTL takes any value on its port; below
// kMinClocksPerBit the three sample points of a bit are not distinct).
inline int checked_clocks_per_bit(int clks_per_bit) {
  if (clks_per_bit < kMinClocksPerBit || clks_per_bit >= (1 << kCountWidth)) {
    throw std::invalid_argument("uart: clocks per bit must be in [" +
                                std::to_string(kMinClocksPerBit) + ", " +
                                std::to_string((1 << kCountWidth) - 1) + "], got " +
                                std::to_string(clks_per_bit));
  }
  return clks_per_bit;
}

// ---------------------------------------------------------------- receiver sample points
// DECISION (majority vote): three samples of each bit at offsets mid - d, mid, mid + d from the
// bit's first cycle, with mid = floor(T / 2) and d = floor(T / 8) (T = clocks per bit): the
// middle quarter of the bit; the vote is their majority. At +-3 % baud mismatch all three
// samples of the stop bit stay inside it (offsets 9.375 T .. 9.625 T against a stop bit at
// 9.27 T .. 10.3 T at +3 % and 8.73 T .. 9.7 T at -3 %); back-to-back characters are received
// from -4.8 % to +5.5 % (tb/bench/tva_uart_margin). A glitch shorter than half a bit (< T / 2
// cycles) ends before `mid`, so the start bit's vote is 1.
// The policy is a template argument of the receiver so that a test can build a variant with
// other sample points (tests/hls_uart, tests/rtl/uart: a receiver sampling at the bit's start
// must be told apart from the design).
struct MidBitSampling {
  static BitCount first(const ClocksPerBit& t) { return (t >> 1) - (t >> 3); }
  static BitCount middle(const ClocksPerBit& t) { return t >> 1; }
  static BitCount last(const ClocksPerBit& t) { return (t >> 1) + (t >> 3); }
};

}  // namespace tva::hls::uart

#endif  // TVA_HLS_UART_UART_COMMON_HPP
