// uart_line.hpp - a serial line for the UART benches and tools, called once per clock edge (in
// the manner of wbuart32's uartsim): a queue of line levels with real-valued end times, so that a
// sender whose bit time is not a whole number of clocks (baud mismatch, e.g. 54 * 1.03 = 55.62
// cycles) is modelled without drift. The level for edge c is the level of the segment holding
// time c. RandomLine draws an endless line of characters, gaps, glitches, noise, framing errors
// and breaks.
//
// Bench code, not design: it allocates and uses floating point freely. Header-only (target
// tva_tb_uart_line); used by tests/hls_uart, tests/rtl/uart and tb/bench/tva_uart_margin. The
// character format is the UART's (hls/uart/uart_format.hpp).
#ifndef TVA_TB_LINK_UART_LINE_HPP
#define TVA_TB_LINK_UART_LINE_HPP

#include <algorithm>
#include <cstdint>
#include <deque>
#include <random>
#include <stdexcept>
#include <vector>

#include "uart/uart_common.hpp"

namespace tva::link::sim {

using hls::uart::kCharBits;
using hls::uart::kDataBits;
using hls::uart::kStopBit;

class UartLine {
 public:
  // bit_cycles: the sender's bit time in clock cycles; start: time of the first queued segment
  // (a fraction shifts every edge of the line against the clock).
  explicit UartLine(double bit_cycles, double start = 0.0) : bit_(bit_cycles), end_(start) {
    if (!(bit_cycles >= 1.0)) throw std::invalid_argument("UartLine: bit time below one cycle");
  }

  double bit_cycles() const { return bit_; }
  long long cycle() const { return c_; }
  // Time at which everything queued so far has been sent.
  double end_time() const { return std::max(end_, static_cast<double>(c_)); }
  bool drained() const { return static_cast<double>(c_) >= end_; }

  // A level held for `cycles` (real) after what is queued.
  void put_level(bool level, double cycles) {
    if (end_ < static_cast<double>(c_)) end_ = static_cast<double>(c_);  // queue ran dry: from now
    end_ += cycles;
    q_.push_back(Segment{level, end_});
  }
  void put_idle_bits(double bits) { put_level(true, bits * bit_); }
  void put_low_bits(double bits) { put_level(false, bits * bit_); }

  // The ten levels of a character: start 0, data LSB first, stop (1, or 0 for a framing error).
  static std::vector<bool> char_bits(std::uint8_t byte, bool stop_high = true) {
    std::vector<bool> b;
    b.push_back(false);
    for (int k = 0; k < kDataBits; ++k) b.push_back(((byte >> k) & 1) != 0);
    b.push_back(stop_high);
    return b;
  }
  void put_char(std::uint8_t byte, bool stop_high = true) {
    for (bool level : char_bits(byte, stop_high)) put_level(level, bit_);
  }
  // A character with bit `bit` (0 start .. 9 stop) inverted over [frac0, frac0 + len) of its
  // bit time (fractions of a bit): a noise spike inside a character.
  void put_char_noisy(std::uint8_t byte, bool stop_high, int bit, double frac0, double len) {
    const std::vector<bool> b = char_bits(byte, stop_high);
    for (int k = 0; k < static_cast<int>(b.size()); ++k) {
      if (k != bit) {
        put_level(b[static_cast<std::size_t>(k)], bit_);
        continue;
      }
      const double a = std::clamp(frac0, 0.0, 1.0), e = std::clamp(frac0 + len, a, 1.0);
      const bool v = b[static_cast<std::size_t>(k)];
      if (a > 0) put_level(v, a * bit_);
      if (e > a) put_level(!v, (e - a) * bit_);
      if (e < 1) put_level(v, (1 - e) * bit_);
    }
  }

  // Level for the next edge; advances one cycle. An empty queue is an idle (high) line.
  bool next() {
    const double t = static_cast<double>(c_);
    while (!q_.empty() && q_.front().end <= t) q_.pop_front();
    ++c_;
    return q_.empty() ? true : q_.front().level;
  }

 private:
  struct Segment {
    bool level;
    double end;
  };
  double bit_;
  double end_;
  long long c_ = 0;
  std::deque<Segment> q_;
};

// What a random line contains (weights of the events drawn when the queue runs low).
struct LineMix {
  int chars = 40;          // good characters, back to back
  int idle_gaps = 10;      // idle of 0 .. 3 character times
  int glitches = 10;       // low pulses of up to 0.8 bit (either side of the half-bit limit)
  int noisy_chars = 6;     // a good character with a sub-bit spike inverted somewhere
  int frame_errors = 5;    // a character with a low stop bit
  int breaks = 3;          // low for 11.5 .. 40 bit times
  int long_idles = 2;      // idle of 10 .. 30 character times
};

// Counts of what a RandomLine has sent.
struct LineStats {
  long long chars = 0, glitches = 0, noisy = 0, frame_errors = 0, breaks = 0, gaps = 0;
};

// An endless random line for the equivalence benches: every edge's level comes from a UartLine
// refilled with random events from `mix`.
class RandomLine {
 public:
  RandomLine(double bit_cycles, std::uint64_t seed, LineMix mix = {})
      : line_(bit_cycles, 0.37), rng_(seed), mix_(mix) {}
  bool next() {
    while (line_.end_time() < static_cast<double>(line_.cycle()) + 4 * line_.bit_cycles()) refill();
    return line_.next();
  }
  const LineStats& stats() const { return stats_; }
  double bit_cycles() const { return line_.bit_cycles(); }

 private:
  void refill() {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int total = mix_.chars + mix_.idle_gaps + mix_.glitches + mix_.noisy_chars +
                      mix_.frame_errors + mix_.breaks + mix_.long_idles;
    int r = std::uniform_int_distribution<int>(0, total - 1)(rng_);
    const auto byte = static_cast<std::uint8_t>(rng_());
    const double bit = line_.bit_cycles();
    if ((r -= mix_.chars) < 0) {
      line_.put_char(byte);
      ++stats_.chars;
    } else if ((r -= mix_.idle_gaps) < 0) {
      line_.put_idle_bits(u(rng_) * 3 * kCharBits);
      ++stats_.gaps;
    } else if ((r -= mix_.glitches) < 0) {
      line_.put_idle_bits(u(rng_) * 2);
      line_.put_level(false, std::max(1.0, u(rng_) * 0.8 * bit));
      line_.put_idle_bits(u(rng_) * 2);
      ++stats_.glitches;
    } else if ((r -= mix_.noisy_chars) < 0) {
      line_.put_char_noisy(byte, true, std::uniform_int_distribution<int>(0, kStopBit)(rng_),
                           u(rng_), u(rng_) * 0.6);
      ++stats_.noisy;
    } else if ((r -= mix_.frame_errors) < 0) {
      line_.put_char(byte, false);
      ++stats_.frame_errors;
    } else if ((r -= mix_.breaks) < 0) {
      line_.put_low_bits(11.5 + u(rng_) * 28.5);
      line_.put_idle_bits(u(rng_) * 3);
      ++stats_.breaks;
    } else {
      line_.put_idle_bits((10 + u(rng_) * 20) * kCharBits);
      ++stats_.gaps;
    }
  }

  UartLine line_;
  std::mt19937_64 rng_;
  LineMix mix_;
  LineStats stats_;
};

}  // namespace tva::link::sim

#endif  // TVA_TB_LINK_UART_LINE_HPP
