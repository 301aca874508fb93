// uart_tx.hpp - the link UART's transmitter (8N1) as a cycle-accurate, synthesizable C++ model:
// the specification that rtl/uart/tva_uart_tx.sv matches output for output at every clock edge.
//
// One call of clock() is one rising edge: it samples valid / data and the clocks-per-bit setting
// T, loads the registers and returns the outputs after the edge. reset() is rst_ni low.
//
// Registers: busy, cnt (cycles left in the current bit, counting down from T-1), bit (0 start,
// 1..8 data, 9 stop), shift (data bits still to send, LSB next; 1s enter from the top so that the
// stop bit comes out of it after the eighth shift), tx (the line register, idle high).
//   ready = !busy || (bit == stop && cnt == 0)   (a function of registers only)
//   take  = valid && ready at an edge: tx loads the start bit (0) at that same edge, cnt = T-1.
// Every bit is on the line for exactly T edges; ready is high during the stop bit's last cycle,
// so a byte offered then (valid held) starts its start bit right after the stop bit: characters
// follow each other every 10 T cycles with no gap. Without a byte the line stays high.
#ifndef TVA_HLS_UART_UART_TX_HPP
#define TVA_HLS_UART_UART_TX_HPP

#include <cstdint>

#include "types/fixed.hpp"
#include "types/hls_pragma.hpp"
#include "uart/uart_common.hpp"

namespace tva::hls::uart {

struct TxIn {
  bool valid = false;     // a byte is offered
  std::uint8_t data = 0;  // the byte
};

struct TxOut {
  bool ready = true;  // the next edge takes the byte if valid
  bool tx = true;     // the serial line (registered, idle high)
  bool operator==(const TxOut&) const = default;
};

TVA_HLS_PRAGMA(hls_design)
class UartTx {
 public:
  explicit UartTx(int clks_per_bit) : t_(checked_clocks_per_bit(clks_per_bit)) {}

  // The clks_per_bit_i port (read when a bit starts); change it only in reset or while idle.
  void set_clocks_per_bit(int clks_per_bit) { t_ = checked_clocks_per_bit(clks_per_bit); }
  int clocks_per_bit() const { return t_.to_int(); }

  // rst_ni low: the line goes high at once, the transmitter is ready.
  void reset() {
    busy_ = false;
    cnt_ = 0;
    bit_ = 0;
    shift_ = 0;
    tx_ = true;
  }

  // One rising edge.
  TVA_HLS_PRAGMA(hls_design interface)
  TVA_HLS_PRAGMA(hls_pipeline_init_interval 1)
  TxOut clock(const TxIn& in) {
    const BitCount reload = t_ - 1;
    bool busy_d = busy_;
    BitCount cnt_d = cnt_;
    BitIndex bit_d = bit_;
    Byte shift_d = shift_;
    bool tx_d = tx_;
    if (in.valid && ready()) {
      busy_d = true;
      bit_d = 0;
      cnt_d = reload;
      shift_d = in.data;
      tx_d = false;  // start bit
    } else if (busy_) {
      if (cnt_ != 0) {
        cnt_d = cnt_ - 1;
      } else if (bit_ == kStopBit) {
        busy_d = false;  // the stop bit (1) stays on the line
      } else {
        bit_d = bit_ + 1;
        cnt_d = reload;
        tx_d = shift_[0];
        shift_d = shift_ >> 1;
        shift_d[kDataBits - 1] = 1;
      }
    }
    busy_ = busy_d;
    cnt_ = cnt_d;
    bit_ = bit_d;
    shift_ = shift_d;
    tx_ = tx_d;
    return out();
  }

  // Outputs after the last edge (or during reset).
  TxOut out() const { return TxOut{ready(), tx_}; }

 private:
  bool ready() const { return !busy_ || (bit_ == kStopBit && cnt_ == 0); }

  ClocksPerBit t_;
  bool busy_ = false;
  BitCount cnt_ = 0;
  BitIndex bit_ = 0;
  Byte shift_ = 0;
  bool tx_ = true;
};

}  // namespace tva::hls::uart

#endif  // TVA_HLS_UART_UART_TX_HPP
