// uart_scenarios.hpp - line scenarios with their expected receiver behaviour, the receiver run
// that logs what comes out, and an independent transmitter reference. Shared by the model tests
// (tests/hls_uart: the device is the C++ model) and the RTL benches (tests/rtl/uart: the device
// is the Verilated RTL clocked in lockstep with the model).
//
// A device is anything with `RxOut clock(const RxIn&)` (one rising edge) for a receiver, or
// `TxOut clock(const TxIn&)` for a transmitter.
//
// Edge numbering: edge c is the c-th call of clock() (from 0) since the scenario began; it
// samples the line level at time c of the UartLine. The expectations are derived from the line's
// real-valued times and the receiver's documented timing (hls/uart/README.md), not from the model:
//   byte:        valid after edge L + 2 + 9 T + floor(T/2), L = first edge of the start bit (one
//                sample time T/8 later when noise splits the stop bit's first two samples)
//   break_o:     rises after edge L + 1 + kBreakBits T, falls after edge H + 2
//   idle_o:      rises after edge H + 1 + kIdleBits T, falls after edge L + 2
// (L: first edge that samples the low, H: first edge that samples the high again).
#ifndef TVA_TESTS_HLS_UART_UART_SCENARIOS_HPP
#define TVA_TESTS_HLS_UART_UART_SCENARIOS_HPP

#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "link/protocol.hpp"
#include "uart/uart_common.hpp"
#include "uart/uart_rx.hpp"
#include "uart/uart_tx.hpp"
#include "uart_line.hpp"

namespace tva::test::uart {

namespace hu = tva::hls::uart;
using tva::link::sim::LineMix;
using tva::link::sim::LineStats;
using tva::link::sim::RandomLine;
using tva::link::sim::UartLine;
using hu::RxIn;
using hu::RxOut;
using hu::TxIn;
using hu::TxOut;

// The documented thresholds, restated from the protocol (not taken from the model's header, so
// that a change there is caught): break after one bit time more than a character, idle after one
// character time.
inline constexpr int kBreakBitsSpec = tva::hls::link::kBitsPerChar + 1;
inline constexpr int kIdleBitsSpec = tva::hls::link::kBitsPerChar;

// First edge that samples a level starting at time t.
inline long long first_edge(double t) { return static_cast<long long>(std::ceil(t - 1e-9)); }

// Edge after which valid_o shows a character whose start bit is first sampled at edge L (clean
// stop bit: decided at its middle sample); `late`: the stop bit's first two samples disagreed and
// the third decided.
inline long long valid_edge(long long first_low_edge, int t, bool late = false) {
  return first_low_edge + 2 + static_cast<long long>(hu::kStopBit) * t + t / 2 + (late ? t / 8 : 0);
}

// ---------------------------------------------------------------- what the receiver did
struct RxLog {
  std::vector<std::uint8_t> bytes;
  std::vector<long long> valid_edges, frame_err_edges;
  std::vector<std::pair<long long, long long>> breaks;  // (rise edge, fall edge or -1)
  std::vector<long long> idle_rises, idle_falls;
  long long valid_with_error = 0;  // valid and frame_err after the same edge
  long long events_in_break = 0;   // valid or frame_err while break_o is high
  long long data_changes = 0;      // data_o changed without valid_o
  long long edges = 0;
  RxOut last{};

  void observe(long long edge, const RxOut& o) {
    if (o.valid) {
      bytes.push_back(o.data);
      valid_edges.push_back(edge);
    }
    if (o.frame_err) frame_err_edges.push_back(edge);
    if (o.valid && o.frame_err) ++valid_with_error;
    if ((o.valid || o.frame_err) && (o.brk || last.brk)) ++events_in_break;
    if (!o.valid && o.data != last.data) ++data_changes;
    if (o.brk && !last.brk) breaks.emplace_back(edge, -1);
    if (!o.brk && last.brk && !breaks.empty()) breaks.back().second = edge;
    if (o.idle && !last.idle) idle_rises.push_back(edge);
    if (!o.idle && last.idle) idle_falls.push_back(edge);
    last = o;
    ++edges;
  }
};

// ---------------------------------------------------------------- a scenario and its expectations
struct RxPlan {
  explicit RxPlan(double bit_cycles, double start = 0.0) : line(bit_cycles, start) {}
  UartLine line;
  std::vector<std::uint8_t> bytes;           // exact sequence
  long long frame_errs = 0;                  // exact count
  std::vector<long long> valid_edges;        // exact, when check_valid_edges
  bool check_valid_edges = false;
  std::vector<std::pair<long long, long long>> breaks;  // exact (rise, fall)
  std::vector<long long> idle_rises;         // exact, when check_idle
  bool check_idle = false;
  std::string what;
};

// Runs the receiver over the plan's line until it is drained, plus `tail_bits` bit times.
template <class Rx>
RxLog run_rx(Rx& rx, RxPlan& plan, double tail_bits = 3 * hu::kCharBits) {
  RxLog log;
  const double bit = plan.line.bit_cycles();
  const long long stop = first_edge(plan.line.end_time() + tail_bits * bit);
  for (long long e = 0; e < stop; ++e) {
    const bool level = plan.line.next();
    log.observe(e, rx.clock(RxIn{level}));
  }
  return log;
}

// Empty when the log meets the plan; otherwise what differs first.
inline std::string plan_mismatch(const RxLog& log, const RxPlan& plan) {
  std::ostringstream m;
  m << plan.what << ": ";
  if (log.valid_with_error) return m.str() + "valid_o and frame_err_o after the same edge";
  if (log.events_in_break) return m.str() + "a byte or an error reported during a break";
  if (log.data_changes) return m.str() + "data_o changed without valid_o";
  if (log.bytes.size() != plan.bytes.size()) {
    m << log.bytes.size() << " bytes received, " << plan.bytes.size() << " sent";
    return m.str();
  }
  for (std::size_t k = 0; k < plan.bytes.size(); ++k) {
    if (log.bytes[k] != plan.bytes[k]) {
      m << "byte " << k << " received 0x" << std::hex << int{log.bytes[k]} << ", sent 0x"
        << int{plan.bytes[k]};
      return m.str();
    }
  }
  if (plan.check_valid_edges) {
    for (std::size_t k = 0; k < plan.valid_edges.size(); ++k) {
      if (log.valid_edges[k] != plan.valid_edges[k]) {
        m << "byte " << k << " valid after edge " << log.valid_edges[k] << ", expected "
          << plan.valid_edges[k];
        return m.str();
      }
    }
  }
  if (static_cast<long long>(log.frame_err_edges.size()) != plan.frame_errs) {
    m << log.frame_err_edges.size() << " framing errors, expected " << plan.frame_errs;
    return m.str();
  }
  if (log.breaks.size() != plan.breaks.size()) {
    m << log.breaks.size() << " breaks, expected " << plan.breaks.size();
    return m.str();
  }
  for (std::size_t k = 0; k < plan.breaks.size(); ++k) {
    if (log.breaks[k] != plan.breaks[k]) {
      m << "break " << k << " high after edges " << log.breaks[k].first << " .. "
        << log.breaks[k].second << ", expected " << plan.breaks[k].first << " .. "
        << plan.breaks[k].second;
      return m.str();
    }
  }
  if (plan.check_idle) {
    if (log.idle_rises != plan.idle_rises) {
      m << log.idle_rises.size() << " idle rises (first after edge "
        << (log.idle_rises.empty() ? -1 : log.idle_rises[0]) << "), expected "
        << plan.idle_rises.size() << " (first " << (plan.idle_rises.empty() ? -1 : plan.idle_rises[0])
        << ")";
      return m.str();
    }
  }
  return {};
}

// ---------------------------------------------------------------- scenario builders
// T: the receiver's clocks per bit; mismatch: the sender's bit time is T (1 + mismatch).

// Random bytes, back to back or with random idle gaps (a fifth of them longer than a character,
// so that idle_o rises); exact valid edges.
inline RxPlan stream_plan(int t, double mismatch, std::uint64_t seed, int n_chars) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RxPlan p(t * (1 + mismatch), u(rng));
  p.what = "stream T=" + std::to_string(t) + " mismatch=" + std::to_string(mismatch);
  p.check_valid_edges = true;
  p.line.put_idle_bits(2);
  for (int k = 0; k < n_chars; ++k) {
    const auto b = static_cast<std::uint8_t>(rng());
    const double t0 = p.line.end_time();
    p.line.put_char(b);
    p.bytes.push_back(b);
    p.valid_edges.push_back(valid_edge(first_edge(t0), t));
    const double r = u(rng);
    if (r < 0.5) continue;                                   // back to back
    p.line.put_idle_bits(r < 0.8 ? u(rng) * 3 : (1 + u(rng)) * hu::kCharBits);
  }
  return p;
}

// Every low pulse of 1 .. ceil(T/2) - 1 cycles (all shorter than half a bit), each followed by
// 1 .. 2 bit times of high line; then one character, which must still arrive. Nothing else may
// come out: no byte, no framing error, no break.
inline RxPlan glitch_plan(int t, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RxPlan p(t, 0.0);
  p.what = "glitches T=" + std::to_string(t);
  p.line.put_idle_bits(2);
  const int longest = (t + 1) / 2 - 1;  // < T / 2
  for (int len = 1; len <= longest; ++len) {
    p.line.put_level(false, len);
    p.line.put_idle_bits(1 + u(rng));
  }
  p.line.put_idle_bits(1);
  const auto b = static_cast<std::uint8_t>(rng());
  p.line.put_char(b);
  p.bytes.push_back(b);
  return p;
}

// Characters with glitches (< T/2) in the gaps between them: each glitch starts after the
// previous stop bit and ends at least 1.2 bit times before the next start bit.
inline RxPlan glitchy_stream_plan(int t, double mismatch, std::uint64_t seed, int n_chars) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RxPlan p(t * (1 + mismatch), u(rng));
  p.what = "glitchy stream T=" + std::to_string(t) + " mismatch=" + std::to_string(mismatch);
  p.line.put_idle_bits(2);
  const double longest = t / 2.0 - 1.0;  // cycles, < T / 2 in the receiver's clock
  for (int k = 0; k < n_chars; ++k) {
    const auto b = static_cast<std::uint8_t>(rng());
    p.line.put_char(b);
    p.bytes.push_back(b);
    p.line.put_idle_bits(u(rng) * 0.5);
    p.line.put_level(false, 1.0 + u(rng) * (longest - 1.0));
    p.line.put_idle_bits(1.2 + u(rng));
  }
  return p;
}

// Characters with a low stop bit among good ones; after a bad one the line is high for 1 .. 2
// bit times (the receiver resumes hunting only after it has seen the line high).
inline RxPlan frame_error_plan(int t, double mismatch, std::uint64_t seed, int n_chars) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RxPlan p(t * (1 + mismatch), u(rng));
  p.what = "framing errors T=" + std::to_string(t) + " mismatch=" + std::to_string(mismatch);
  p.line.put_idle_bits(2);
  for (int k = 0; k < n_chars; ++k) {
    const auto b = static_cast<std::uint8_t>(k == 0 ? 0 : rng());  // includes a character of zeros
    const bool bad = k == 0 || u(rng) < 0.4;
    p.line.put_char(b, !bad);
    if (bad) {
      ++p.frame_errs;
      p.line.put_idle_bits(1 + u(rng));
    } else {
      p.bytes.push_back(b);
      if (u(rng) < 0.5) p.line.put_idle_bits(u(rng) * 2);
    }
  }
  return p;
}

// A good character, a break of 12 .. 40 bit times, 1 .. 3 bit times high, repeated; then a good
// character. Each break: exactly one framing error (its first character time) and break_o high
// exactly from edge L + 1 + kBreakBits T to edge H + 2.
inline RxPlan break_plan(int t, double mismatch, std::uint64_t seed, int n_breaks) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RxPlan p(t * (1 + mismatch), u(rng));
  p.what = "breaks T=" + std::to_string(t) + " mismatch=" + std::to_string(mismatch);
  p.line.put_idle_bits(2);
  for (int k = 0; k <= n_breaks; ++k) {
    const auto b = static_cast<std::uint8_t>(rng());
    p.line.put_char(b);
    p.bytes.push_back(b);
    if (k == n_breaks) break;
    const double t0 = p.line.end_time();
    p.line.put_low_bits(12 + u(rng) * 28);
    const double t1 = p.line.end_time();
    p.line.put_idle_bits(1 + u(rng) * 2);
    ++p.frame_errs;
    p.breaks.emplace_back(first_edge(t0) + 1 + static_cast<long long>(kBreakBitsSpec) * t,
                          first_edge(t1) + 2);
  }
  return p;
}

// Characters separated by idle gaps of 1.5 .. 3 character times at the exact baud: idle_o rises
// exactly after edge H + 1 + kIdleBits T, H = first edge of the character's last high run.
inline RxPlan idle_plan(int t, std::uint64_t seed, int n_chars) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RxPlan p(t, 0.0);
  p.what = "idle T=" + std::to_string(t);
  p.check_idle = true;
  p.line.put_idle_bits(2);
  // From reset the line counts as low until seen high: idle_o first rises kIdleBits T after it.
  p.idle_rises.push_back(0 + 1 + static_cast<long long>(kIdleBitsSpec) * t);
  p.line.put_idle_bits(hu::kIdleBits + 2);
  for (int k = 0; k < n_chars; ++k) {
    const auto b = static_cast<std::uint8_t>(rng());
    const double t0 = p.line.end_time();
    p.line.put_char(b);
    p.bytes.push_back(b);
    int last_zero = 0;  // the start bit at least
    for (int i = 0; i < hu::kDataBits; ++i) {
      if (((b >> i) & 1) == 0) last_zero = i + 1;
    }
    const double high_from = t0 + (last_zero + 1) * static_cast<double>(t);
    p.idle_rises.push_back(first_edge(high_from) + 1 + static_cast<long long>(kIdleBitsSpec) * t);
    p.line.put_idle_bits((1.5 + 1.5 * u(rng)) * hu::kCharBits);
  }
  return p;
}

// Noise inside characters at the exact baud. one_sample: a spike of two cycles over exactly one
// of a bit's three sample points, for every bit (start, data, stop) and every sample point: the
// majority vote must outvote it, every byte arrives unchanged. Otherwise: a spike over the
// middle and the last sample point of one data bit: the vote flips that bit, the byte arrives
// with it inverted. Needs floor(T/8) >= 2 (sample points at least two cycles apart).
inline RxPlan spike_plan(int t, std::uint64_t seed, bool one_sample) {
  std::mt19937_64 rng(seed);
  RxPlan p(t, 0.0);
  p.what = std::string(one_sample ? "one-sample" : "two-sample") + " spikes T=" + std::to_string(t);
  p.check_valid_edges = true;
  p.line.put_idle_bits(2);
  const int mid = t / 2, d = t / 8;
  const int offsets[3] = {mid - d, mid, mid + d};
  for (int bit = 0; bit < hu::kCharBits; ++bit) {
    for (int s = 0; s < 3; ++s) {
      if (!one_sample && (bit == 0 || bit == hu::kStopBit || s > 0)) continue;
      const auto b = static_cast<std::uint8_t>(rng());
      const double t0 = p.line.end_time();
      const double from = one_sample ? offsets[s] - 0.5 : mid - 0.5;
      const double len = one_sample ? 2.0 : d + 1.0;
      p.line.put_char_noisy(b, true, bit, from / t, len / t);
      p.bytes.push_back(one_sample ? b : static_cast<std::uint8_t>(b ^ (1u << (bit - 1))));
      // A spike on the stop bit's first or middle sample splits them: the third decides.
      p.valid_edges.push_back(valid_edge(first_edge(t0), t, bit == hu::kStopBit && s < 2));
      p.line.put_idle_bits(1);
    }
  }
  return p;
}

// The line low from reset for 30 bit times, then high, then one character: no byte and no error
// from the low line, break_o from edge kBreakBits T - 1 (the run counts from reset) until the
// line is seen high; then the character arrives.
inline RxPlan stuck_low_plan(int t, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  RxPlan p(t, 0.0);
  p.what = "stuck low at reset T=" + std::to_string(t);
  p.line.put_low_bits(30);
  const double t1 = p.line.end_time();
  p.line.put_idle_bits(3);
  const auto b = static_cast<std::uint8_t>(rng());
  p.line.put_char(b);
  p.bytes.push_back(b);
  p.breaks.emplace_back(static_cast<long long>(kBreakBitsSpec) * t - 1, first_edge(t1) + 2);
  return p;
}

// Reset in the middle of a character: `rx.reset()` pulses rst_ni between two edges at a random
// point of the second character. Expected: the first byte before; right after the reset every
// output at its reset value; at most one event (a byte or an error) from the cut character's
// remainder; after one character time of idle line the following bytes arrive exactly.
template <class Rx>
std::string reset_mid_char(Rx& rx, int t, double mismatch, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double bit = t * (1 + mismatch);
  UartLine line(bit, u(rng));
  line.put_idle_bits(2);
  std::vector<std::uint8_t> sent;
  for (int k = 0; k < 7; ++k) sent.push_back(static_cast<std::uint8_t>(rng()));
  line.put_char(sent[0]);
  const double cut_char = line.end_time();
  line.put_char(sent[1]);
  line.put_idle_bits(hu::kCharBits + 1);
  const double resync = line.end_time();
  for (int k = 2; k < 7; ++k) line.put_char(sent[static_cast<std::size_t>(k)]);
  const long long reset_edge = first_edge(cut_char + (0.5 + 8.5 * u(rng)) * bit);  // before its stop bit
  const long long resync_edge = first_edge(resync);
  const long long stop = first_edge(line.end_time() + 3 * hu::kCharBits * bit);
  std::vector<std::uint8_t> before, after;
  long long events_cut = 0, errors_after = 0;
  std::ostringstream m;
  m << "reset mid character T=" << t << " mismatch=" << mismatch << " at edge " << reset_edge
    << ": ";
  for (long long e = 0; e < stop; ++e) {
    if (e == reset_edge) {
      rx.reset();
      if (!(rx.out() == RxOut{})) return m.str() + "outputs not at their reset values";
    }
    const RxOut o = rx.clock(RxIn{line.next()});
    if (e < reset_edge) {
      if (o.valid) before.push_back(o.data);
    } else if (e < resync_edge) {
      events_cut += (o.valid || o.frame_err) ? 1 : 0;
    } else {
      if (o.valid) after.push_back(o.data);
      if (o.frame_err || o.brk) ++errors_after;
    }
  }
  if (before != std::vector<std::uint8_t>{sent[0]}) return m.str() + "first byte lost";
  if (events_cut > 1) return m.str() + std::to_string(events_cut) + " events from the cut character";
  if (errors_after) return m.str() + "errors after the resynchronising idle";
  if (after != std::vector<std::uint8_t>(sent.begin() + 2, sent.end())) {
    return m.str() + std::to_string(after.size()) + " bytes after the idle, 5 expected or wrong";
  }
  return {};
}

// ---------------------------------------------------------------- transmitter reference
// An independent reference of the transmitter's line and ready (from the README's timing, not
// from the model): the byte taken at edge E is on the line after edges E .. E + 10 T - 1, bit b
// after edges E + b T .. E + (b + 1) T - 1; ready after edge k = no character in progress at
// edge k + 1.
class TxReference {
 public:
  explicit TxReference(int t) : t_(t) {}
  // rst_ni pulse: the line goes high, ready.
  void reset() {
    busy_ = false;
    ready_ = true;
  }
  bool ready() const { return ready_; }
  // One edge with input `in` (the device's ready before this edge is ready()).
  TxOut clock(const TxIn& in) {
    ++edge_;
    if (in.valid && ready_) {
      busy_ = true;
      start_ = edge_;
      bits_ = UartLine::char_bits(in.data);
      taken_.push_back(in.data);
    }
    bool tx = true;
    if (busy_) {
      const long long k = edge_ - start_;
      if (k >= static_cast<long long>(hu::kCharBits) * t_) {
        busy_ = false;
      } else {
        tx = bits_[static_cast<std::size_t>(k / t_)];
      }
    }
    ready_ = !busy_ || edge_ + 1 - start_ >= static_cast<long long>(hu::kCharBits) * t_;
    return TxOut{ready_, tx};
  }
  const std::vector<std::uint8_t>& taken() const { return taken_; }

 private:
  int t_;
  bool busy_ = false;
  bool ready_ = true;
  long long edge_ = -1;
  long long start_ = 0;
  std::vector<bool> bits_;
  std::vector<std::uint8_t> taken_;
};

// Random offers: valid held for long runs (back to back) or toggled at random; the byte changes
// only after it was taken (a well-behaved source) or at random while not taken.
class TxSource {
 public:
  explicit TxSource(std::uint64_t seed) : rng_(seed) {}
  TxIn next(bool ready_before_edge) {
    if (taken_last_) byte_ = static_cast<std::uint8_t>(rng_());
    const std::uint64_t r = rng_();
    if ((r & 0xfff) == 0) held_ = !held_;
    const bool valid = held_ || ((r >> 12) & 7) == 0;
    if (!valid && ((r >> 16) & 3) == 0) byte_ = static_cast<std::uint8_t>(r >> 24);
    taken_last_ = valid && ready_before_edge;
    return TxIn{valid, byte_};
  }

 private:
  std::mt19937_64 rng_;
  std::uint8_t byte_ = 0x55;
  bool held_ = true;
  bool taken_last_ = false;
};

}  // namespace tva::test::uart

#endif  // TVA_TESTS_HLS_UART_UART_SCENARIOS_HPP
