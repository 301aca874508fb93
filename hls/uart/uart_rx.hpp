// uart_rx.hpp - the link UART's receiver (8N1) as a cycle-accurate, synthesizable C++ model: the
// specification that rtl/uart/tva_uart_rx.sv matches output for output at every clock edge.
//
// One call of clock() is one rising edge of the 50 MHz board clock: it samples rx (the
// asynchronous line, idle high) and the clocks-per-bit setting T, loads every register with its
// next value and returns the outputs after that edge. reset() is rst_ni low (asynchronous: the
// registers take their reset values at once). All state is fixed-width (ac_int / bool); there is
// no heap and no floating point.
//
// Registers and what they do (README.md has the timing diagram in words):
//   sync1, sync2   two-flop synchroniser; `line` = sync2 is what the logic sees, two edges after
//                  rx_i. Reset 0: the line counts as high only once it has been seen high.
//   line_q         line at the previous edge (run-length counter reference, idle/break level)
//   run_cnt/bits   run length of the current line level: cycles within a bit time and whole
//                  bit times, saturating at kBreakBits
//   state          kWaitHigh (after reset, a framing error or a break: wait until the line is
//                  high), kHunt (armed: the next low is a start bit), kFrame (receiving)
//   cnt, bit       cycle within the current bit (0 .. T-1) and bit index (0 start .. 9 stop)
//   v0, v1         first two samples of the current bit; the third is the line at `last`
//   shift          data bits, LSB first (shifted in from the top)
//   data, valid, frame_err   output registers
// Outputs: valid / data / frame_err are registers; idle = line_q && run_bits >= kIdleBits and
// brk = !line_q && run_bits >= kBreakBits are functions of registers only.
//
// Character timing (T = clocks per bit; edge L = the first edge that samples the start bit's low
// on rx): the logic sees the low at edge L + 2 and counts cycle 0 of the start bit there; bit b's
// samples are the line at L + b T + {mid - d, mid, mid + d} (uart_common.hpp) and its vote is
// their majority. The start bit's vote must be 0 (else back to kHunt: false start); data bits
// are votes 1..8. The stop bit is decided as soon as its majority is known: at its middle sample
// when the first two samples agree (always on a clean line), else at its third sample. Then
// valid pulses with the byte (vote 1) or frame_err pulses (vote 0, byte discarded, wait for the
// line high), and the receiver hunts again. Latency on a clean line: valid after edge
//   L + 2 + 9 T + floor(T/2)     (+ floor(T/8) when the stop bit's first two samples disagree).
// Deciding at the stop bit's middle keeps back-to-back characters from a fast sender in step:
// the receiver hunts again from 9.5 T, before the next start bit at 10 T (1 + m) for m > -5 %.
#ifndef TVA_HLS_UART_UART_RX_HPP
#define TVA_HLS_UART_UART_RX_HPP

#include <cstdint>

#include "types/fixed.hpp"
#include "types/hls_pragma.hpp"
#include "uart/uart_common.hpp"

namespace tva::hls::uart {

struct RxIn {
  bool rx = true;  // the serial line (asynchronous, idle high)
};

struct RxOut {
  bool valid = false;      // 1-cycle pulse: data holds a received byte
  std::uint8_t data = 0;   // last received byte, held until the next one
  bool frame_err = false;  // 1-cycle pulse: the stop bit's vote was 0 (byte discarded)
  bool brk = false;        // level: the line has been low for kBreakBits bit times
  bool idle = false;       // level: the line has been high for kIdleBits bit times
  bool operator==(const RxOut&) const = default;
};

TVA_HLS_PRAGMA(hls_design)
template <class Sampling = MidBitSampling>
class UartRxT {
 public:
  explicit UartRxT(int clks_per_bit) : t_(checked_clocks_per_bit(clks_per_bit)) {}

  // The clks_per_bit_i port. The RTL reads it at every edge; change it only in reset or while
  // the line is idle (the model follows the RTL for any change, this is the supported use).
  void set_clocks_per_bit(int clks_per_bit) { t_ = checked_clocks_per_bit(clks_per_bit); }
  int clocks_per_bit() const { return t_.to_int(); }

  // rst_ni low: every register takes its reset value.
  void reset() {
    sync1_ = false;
    sync2_ = false;
    line_q_ = false;
    run_cnt_ = 0;
    run_bits_ = 0;
    state_ = kWaitHigh;
    cnt_ = 0;
    bit_ = 0;
    v0_ = false;
    v1_ = false;
    shift_ = 0;
    data_ = 0;
    valid_ = false;
    frame_err_ = false;
  }

  // One rising edge.
  TVA_HLS_PRAGMA(hls_design interface)
  TVA_HLS_PRAGMA(hls_pipeline_init_interval 1)
  RxOut clock(const RxIn& in) {
    const bool line = sync2_;
    const BitCount last_cycle = t_ - 1;
    const BitCount s_first = Sampling::first(t_);
    const BitCount s_mid = Sampling::middle(t_);
    const BitCount s_last = Sampling::last(t_);

    // ---- run length of the line level (idle and break)
    BitCount run_cnt_d = run_cnt_;
    BitIndex run_bits_d = run_bits_;
    if (line != line_q_) {
      run_cnt_d = 1;  // this edge is the first of the new level
      run_bits_d = 0;
    } else if (run_cnt_ == last_cycle) {
      run_cnt_d = 0;
      if (run_bits_ != kBreakBits) run_bits_d = run_bits_ + 1;
    } else {
      run_cnt_d = run_cnt_ + 1;
    }

    // ---- character state machine
    State state_d = static_cast<State>(state_.to_uint());
    BitCount cnt_d = cnt_;
    BitIndex bit_d = bit_;
    bool v0_d = v0_;
    bool v1_d = v1_;
    Byte shift_d = shift_;
    Byte data_d = data_;
    bool valid_d = false;
    bool frame_err_d = false;
    // Majority of the three samples, taken at the third; the stop bit's majority is already
    // known at its middle sample when the first two agree.
    const bool stop_early = bit_ == kStopBit && cnt_ == s_mid && v0_ == line;
    const bool decide = cnt_ == s_last || stop_early;
    const bool vote = stop_early ? line : ((v0_ && v1_) || (v0_ && line) || (v1_ && line));
    switch (state_.to_uint()) {
      case kWaitHigh:
        if (line) state_d = kHunt;
        break;
      case kHunt:
        if (!line) {  // start bit: this edge is its cycle 0
          state_d = kFrame;
          cnt_d = 1;
          bit_d = 0;
        }
        break;
      case kFrame:
        if (cnt_ == last_cycle) {
          cnt_d = 0;
          bit_d = bit_ + 1;
        } else {
          cnt_d = cnt_ + 1;
        }
        if (cnt_ == s_first) v0_d = line;
        if (cnt_ == s_mid) v1_d = line;
        if (decide) {
          if (bit_ == 0) {
            if (vote) state_d = kHunt;  // false start: the start bit did not hold to mid-bit
          } else if (bit_ == kStopBit) {
            if (vote) {
              valid_d = true;
              data_d = shift_;
              state_d = kHunt;
            } else {
              frame_err_d = true;
              state_d = kWaitHigh;
            }
          } else {
            shift_d = shift_ >> 1;
            shift_d[kDataBits - 1] = vote ? 1 : 0;
          }
        }
        break;
      default:  // unused encoding
        state_d = kWaitHigh;
        break;
    }

    // ---- the edge: every register loads its next value at once
    sync2_ = sync1_;
    sync1_ = in.rx;
    line_q_ = line;
    run_cnt_ = run_cnt_d;
    run_bits_ = run_bits_d;
    state_ = state_d;
    cnt_ = cnt_d;
    bit_ = bit_d;
    v0_ = v0_d;
    v1_ = v1_d;
    shift_ = shift_d;
    data_ = data_d;
    valid_ = valid_d;
    frame_err_ = frame_err_d;
    return out();
  }

  // Outputs after the last edge (or during reset).
  RxOut out() const {
    RxOut o;
    o.valid = valid_;
    o.data = static_cast<std::uint8_t>(data_.to_uint());
    o.frame_err = frame_err_;
    o.brk = !line_q_ && run_bits_ >= kBreakBits;
    o.idle = line_q_ && run_bits_ >= kIdleBits;
    return o;
  }

 private:
  enum State : unsigned { kWaitHigh = 0, kHunt = 1, kFrame = 2 };

  ClocksPerBit t_;
  bool sync1_ = false;
  bool sync2_ = false;
  bool line_q_ = false;
  BitCount run_cnt_ = 0;
  BitIndex run_bits_ = 0;
  ac_int<2, false> state_ = kWaitHigh;
  BitCount cnt_ = 0;
  BitIndex bit_ = 0;
  bool v0_ = false;
  bool v1_ = false;
  Byte shift_ = 0;
  Byte data_ = 0;
  bool valid_ = false;
  bool frame_err_ = false;
};

using UartRx = UartRxT<>;

}  // namespace tva::hls::uart

#endif  // TVA_HLS_UART_UART_RX_HPP
