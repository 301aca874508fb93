// line_model.hpp - the virtual RS232 line between the host (the plant program) and the board's
// UART pins, called once per board clock, in the manner of ZipCPU wbuart32's `uartsim`.
//
// The board is clocked at hls/link/protocol.hpp's kBoardClockHz; one LineModel::clock() call is
// one board clock. The model holds the host's UART: a transmitter that sends queued host bytes
// onto the board's rx pin (8N1, idle high, LSB first) and a receiver that decodes the board's tx
// pin at mid-bit. Both run on the HOST's bit time, clocks_per_bit(baud) * (1 + baud_error) board
// clocks (fractional: bit edges are accumulated in 32.32 fixed point, so a long stream never
// drifts by more than the rounding of one edge to a board clock).
//
// Faults (LineFaults, all off by default, one set per direction, randomness from the seed only):
//   host -> board: bits inverted on the wire, whole characters left out (line idle for their
//                  time), short low glitches in idle bit times, a mismatched host bit time and
//                  extra idle bits after every stop bit;
//   board -> host: the same faults applied to what the host receiver sees: inverted samples,
//                  decoded characters lost, glitches injected into the board's idle tx line, the
//                  receiver's own mismatched bit time. Board-side gaps are the board's business,
//                  so idle_bits_between_chars has no meaning in this direction.
// The tb/link README describes the timing rules exactly.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <vector>

namespace tva::link {

// All off by default.
struct LineFaults {
  double bit_error_rate = 0;  // each bit sent (start, data, stop) inverted with this probability
  double drop_byte_rate = 0;  // a whole character not sent (the line stays idle for its time)
  double glitch_rate = 0;     // per idle bit time: a low pulse shorter than half a bit
                              // (length uniform in [1, clocks_per_bit/2 - 1] clocks)
  double baud_error = 0;      // the host's bit time is clocks_per_bit * (1 + baud_error) board
                              // clocks; |baud_error| <= kMaxBaudError
  int idle_bits_between_chars = 0;  // extra idle bit times after each stop bit (host -> board only)
  std::uint64_t seed = 1;
};

// Largest |baud_error| accepted: far beyond what an 8N1 receiver follows (about 5 % over ten bits),
// and it keeps every bit time longer than the longest glitch (clocks_per_bit/2 - 1 clocks).
inline constexpr double kMaxBaudError = 0.25;

// Host transmitter (host -> board) counters.
struct TxStats {
  std::uint64_t chars_sent = 0;      // characters put on the line (dropped ones not included)
  std::uint64_t chars_dropped = 0;   // characters left out by drop_byte_rate
  std::uint64_t bits_sent = 0;       // start, data and stop bits of the characters sent
  std::uint64_t bits_flipped = 0;    // of these, inverted by bit_error_rate
  std::uint64_t idle_bit_times = 0;  // idle bit times begun (free idle, gaps, dropped characters)
  std::uint64_t glitches = 0;        // glitch pulses driven
};

// Host receiver (board -> host) counters.
struct RxStats {
  std::uint64_t chars_received = 0;  // characters decoded and handed to take_received()
  std::uint64_t chars_dropped = 0;   // characters decoded but lost by drop_byte_rate
  std::uint64_t framing_errors = 0;  // stop bit sampled low (the character is still delivered)
  std::uint64_t false_starts = 0;    // falling edge whose start bit was high at mid-bit
  std::uint64_t bits_sampled = 0;    // mid-bit samples taken (start, data, stop)
  std::uint64_t bits_flipped = 0;    // of these, inverted by bit_error_rate
  std::uint64_t idle_bit_times = 0;  // receiver idle bit times begun (glitch opportunities)
  std::uint64_t glitches = 0;        // glitch pulses injected into the board's tx line
};

struct LineStats {
  TxStats host_to_board;
  RxStats board_to_host;
};

class LineModel {
 public:
  // baud: a rate whose clocks_per_bit() (protocol.hpp) lies in [kMinClocksPerBit, 65535].
  // Throws std::invalid_argument naming the bad value.
  LineModel(long long baud, LineFaults host_to_board = {}, LineFaults board_to_host = {});

  // One board clock: takes the board's tx pin (its level during this clock), returns the level to
  // drive on the board's rx pin during this clock.
  bool clock(bool board_tx);

  void send(std::span<const std::uint8_t> bytes);  // queue host bytes onto the line
  std::vector<std::uint8_t> take_received();  // bytes the host's receiver decoded from board_tx

  // Nothing queued and nothing in flight host -> board (no character, dropped character or
  // inter-character gap under way): true from the clock after the last stop bit (or gap) ends.
  bool tx_idle() const;
  std::size_t tx_pending() const { return queue_.size(); }  // queued, not yet started
  bool rx_busy() const { return rx_in_char_; }     // the host receiver is inside a character
  std::uint64_t clocks() const { return clock_; }  // clock() calls so far

  long long baud() const { return baud_; }
  int clocks_per_bit() const { return cpb_; }  // nominal board clocks per bit (protocol.hpp)
  double host_tx_bit_clocks() const;           // host transmitter bit time in board clocks
  double host_rx_bit_clocks() const;           // host receiver bit time in board clocks

  LineStats stats() const { return {tx_stats_, rx_stats_}; }

  // Time stamps in board clocks (values of clocks() during the clock concerned), for a latency
  // "first request bit to last response bit": the clock of the first start bit sent since
  // construction or reset_timestamps(), and the clock at which the last stop bit received ended
  // (the first clock after it, by the host receiver's bit time). The difference is the time the
  // host waits for a response, in board clocks.
  std::optional<std::uint64_t> first_start_clock() const { return first_start_; }
  std::optional<std::uint64_t> last_stop_end_clock() const { return last_stop_end_; }
  void reset_timestamps();

  // A point in board-clock time: whole clocks and a 2^-32 fraction.
  struct Time {
    std::uint64_t whole = 0;
    std::uint32_t frac = 0;
    std::uint64_t first_clock() const { return whole + (frac != 0 ? 1 : 0); }  // ceil
  };

 private:
  // splitmix64: one stream per fault process, so enabling one fault leaves the others' draws alone.
  struct Rng {
    std::uint64_t s;
    std::uint64_t next();
    bool chance(double p);        // true with probability p (p = 0: never, no draw)
    int uniform(int lo, int hi);  // integer in [lo, hi]
  };
  enum class TxSlot { kFreeIdle, kChar, kDropped, kGap };

  void tx_next_slot();
  void tx_start_char(Time at);
  void tx_begin_idle_slot(TxSlot kind, Time at);
  void tx_set_bit_level();
  void rx_step(std::uint64_t k, bool board_tx);
  void rx_sample(bool level);

  long long baud_;
  int cpb_;
  LineFaults tx_faults_, rx_faults_;
  Time tx_period_, rx_period_, rx_half_period_;
  Rng tx_flip_rng_, tx_drop_rng_, tx_glitch_rng_;
  Rng rx_flip_rng_, rx_drop_rng_, rx_glitch_rng_;

  std::uint64_t clock_ = 0;
  std::deque<std::uint8_t> queue_;

  // host transmitter: the current slot covers the clocks k with start <= k < tx_slot_end_
  TxSlot tx_kind_ = TxSlot::kFreeIdle;
  int tx_bit_ = 0;       // 0 start, 1..8 data, 9 stop (kChar / kDropped)
  int tx_gap_left_ = 0;  // gap slots after the current one (kGap)
  std::uint8_t tx_byte_ = 0;
  bool tx_level_ = true;
  Time tx_slot_end_{};
  std::uint64_t tx_glitch_begin_ = 0, tx_glitch_end_ = 0;  // low on [begin, end)
  bool tx_prev_level_ = true;

  // host receiver
  bool rx_in_char_ = false;
  int rx_bit_ = 0;
  std::uint8_t rx_shift_ = 0;
  Time rx_edge_{}, rx_next_sample_{};
  Time rx_idle_next_{};  // start of the next receiver idle bit time
  std::uint64_t rx_glitch_end_ = 0;
  bool rx_prev_in_ = true;
  std::vector<std::uint8_t> received_;

  TxStats tx_stats_;
  RxStats rx_stats_;
  std::optional<std::uint64_t> first_start_, last_stop_end_;
};

}  // namespace tva::link
