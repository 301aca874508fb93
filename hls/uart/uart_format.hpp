// uart_format.hpp - the numbers that define the link UART: its character format (8N1) and the
// range of its clocks-per-bit setting. Plain constants, no types: the UART models
// (uart_common.hpp) build their register types from them, and the protocol
// (hls/link/protocol.hpp) names them for the rest of the link and for the RTL package generator
// (rtl/gen), which writes them into tva_cfg_pkg. The clock and the baud rates are not the UART's:
// the clocks-per-bit setting is an input of the models (constructor, set_clocks_per_bit) and of
// the RTL (clks_per_bit_i), and the protocol supplies the project's settings.
#ifndef TVA_HLS_UART_UART_FORMAT_HPP
#define TVA_HLS_UART_UART_FORMAT_HPP

namespace tva::hls::uart {

// 8N1: one start bit, eight data bits LSB first, one stop bit, no parity; idle high.
inline constexpr int kDataBits = 8;
inline constexpr int kCharBits = 1 + kDataBits + 1;  // start + data + stop

// Width of the clocks-per-bit setting (the clks_per_bit_i port): up to 65,535.
inline constexpr int kClocksPerBitWidth = 16;
// Smallest setting the UART supports: below it the three sample points of a bit (the mid-bit
// majority vote, uart_common.hpp MidBitSampling) are not distinct.
inline constexpr int kMinClocksPerBit = 8;

}  // namespace tva::hls::uart

#endif  // TVA_HLS_UART_UART_FORMAT_HPP
