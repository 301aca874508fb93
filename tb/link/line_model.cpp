// line_model.cpp - the host side of the virtual RS232 line (see line_model.hpp).
#include "line_model.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "link/protocol.hpp"

namespace tva::link {

namespace proto = tva::hls::link;

namespace {

using Time = LineModel::Time;

constexpr int kStopBit = proto::kBitsPerChar - 1;  // slot index of the stop bit (0 = start bit)
constexpr long long kMaxClocksPerBit = (1LL << proto::kClocksPerBitWidth) - 1;

Time operator+(Time a, Time b) {
  const std::uint64_t f = std::uint64_t{a.frac} + b.frac;
  return {a.whole + b.whole + (f >> 32), static_cast<std::uint32_t>(f)};
}
Time& operator+=(Time& a, Time b) { return a = a + b; }
Time times(Time a, std::uint32_t n) {
  const std::uint64_t f = std::uint64_t{a.frac} * n;
  return {a.whole * n + (f >> 32), static_cast<std::uint32_t>(f)};
}
// A duration in board clocks as 32.32 fixed point, rounded to nearest.
Time to_time(double clocks) {
  const double w = std::floor(clocks);
  const double f = std::round((clocks - w) * 4294967296.0);
  Time t{static_cast<std::uint64_t>(w), 0};
  if (f >= 4294967296.0) {
    t.whole += 1;
  } else {
    t.frac = static_cast<std::uint32_t>(f);
  }
  return t;
}

std::uint64_t splitmix_finalize(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}
// Seed of fault stream `tag` (direction x process): distinct for equal user seeds.
std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t tag) {
  return splitmix_finalize(seed ^ ((tag + 1) * 0xD1B54A32D192ED03ULL));
}

void check_faults(const LineFaults& f, const char* which) {
  auto fail = [&](const char* field, double v, const char* range) {
    std::ostringstream os;
    os << "LineModel: " << which << '.' << field << " = " << v << " is outside " << range;
    throw std::invalid_argument(os.str());
  };
  auto rate = [&](const char* field, double v) {
    if (!std::isfinite(v) || v < 0 || v > 1) fail(field, v, "[0, 1]");
  };
  rate("bit_error_rate", f.bit_error_rate);
  rate("drop_byte_rate", f.drop_byte_rate);
  rate("glitch_rate", f.glitch_rate);
  if (!std::isfinite(f.baud_error) || std::fabs(f.baud_error) > kMaxBaudError) {
    fail("baud_error", f.baud_error, "[-0.25, 0.25]");
  }
  if (f.idle_bits_between_chars < 0 || f.idle_bits_between_chars > 1'000'000) {
    fail("idle_bits_between_chars", f.idle_bits_between_chars, "[0, 1000000]");
  }
}

int checked_clocks_per_bit(long long baud) {
  if (baud <= 0) {
    throw std::invalid_argument("LineModel: baud rate " + std::to_string(baud) +
                                " must be positive");
  }
  const long long cpb = proto::clocks_per_bit(baud);
  if (cpb < proto::kMinClocksPerBit || cpb > kMaxClocksPerBit) {
    throw std::invalid_argument("LineModel: baud rate " + std::to_string(baud) + " gives " +
                                std::to_string(cpb) + " board clocks per bit at " +
                                std::to_string(proto::kBoardClockHz) + " Hz; the UART supports " +
                                std::to_string(proto::kMinClocksPerBit) + " .. " +
                                std::to_string(kMaxClocksPerBit));
  }
  return static_cast<int>(cpb);
}

}  // namespace

std::uint64_t LineModel::Rng::next() {
  s += 0x9E3779B97F4A7C15ULL;
  return splitmix_finalize(s);
}
bool LineModel::Rng::chance(double p) {
  if (p <= 0) return false;
  return static_cast<double>(next() >> 11) * 0x1.0p-53 < p;
}
int LineModel::Rng::uniform(int lo, int hi) {
  const auto span = static_cast<std::uint64_t>(hi - lo) + 1;
  return lo + static_cast<int>(next() % span);
}

LineModel::LineModel(long long baud, LineFaults host_to_board, LineFaults board_to_host)
    : baud_(baud),
      cpb_(checked_clocks_per_bit(baud)),
      tx_faults_(host_to_board),
      rx_faults_(board_to_host),
      tx_flip_rng_{stream_seed(host_to_board.seed, 0)},
      tx_drop_rng_{stream_seed(host_to_board.seed, 1)},
      tx_glitch_rng_{stream_seed(host_to_board.seed, 2)},
      rx_flip_rng_{stream_seed(board_to_host.seed, 4)},
      rx_drop_rng_{stream_seed(board_to_host.seed, 5)},
      rx_glitch_rng_{stream_seed(board_to_host.seed, 6)} {
  check_faults(tx_faults_, "host_to_board");
  check_faults(rx_faults_, "board_to_host");
  tx_period_ = to_time(host_tx_bit_clocks());
  rx_period_ = to_time(host_rx_bit_clocks());
  rx_half_period_ = to_time(host_rx_bit_clocks() / 2);
  tx_begin_idle_slot(TxSlot::kFreeIdle, Time{});
  rx_idle_next_ = Time{};
}

double LineModel::host_tx_bit_clocks() const { return cpb_ * (1.0 + tx_faults_.baud_error); }
double LineModel::host_rx_bit_clocks() const { return cpb_ * (1.0 + rx_faults_.baud_error); }

void LineModel::send(std::span<const std::uint8_t> bytes) {
  queue_.insert(queue_.end(), bytes.begin(), bytes.end());
}

std::vector<std::uint8_t> LineModel::take_received() {
  std::vector<std::uint8_t> out;
  out.swap(received_);
  return out;
}

bool LineModel::tx_idle() const { return queue_.empty() && tx_kind_ == TxSlot::kFreeIdle; }

void LineModel::reset_timestamps() {
  first_start_.reset();
  last_stop_end_.reset();
}

bool LineModel::clock(bool board_tx) {
  const std::uint64_t k = clock_;
  // A character leaves a quiet line at once, provided the line was high on the previous clock
  // (a glitch in progress is let through first, so every character begins with a falling edge).
  if (tx_kind_ == TxSlot::kFreeIdle && !queue_.empty() && tx_prev_level_) {
    tx_start_char(Time{k, 0});
  }
  bool level = tx_level_;
  if (k >= tx_glitch_begin_ && k < tx_glitch_end_) {
    if (k == tx_glitch_begin_) ++tx_stats_.glitches;
    level = false;
  }
  tx_prev_level_ = level;
  rx_step(k, board_tx);
  ++clock_;
  // Move the transmitter to the slot of the next clock now, so tx_idle() is exact between calls.
  while (clock_ >= tx_slot_end_.first_clock()) tx_next_slot();
  return level;
}

// ---------------------------------------------------------------- host transmitter

void LineModel::tx_begin_idle_slot(TxSlot kind, Time at) {
  tx_kind_ = kind;
  tx_level_ = true;
  tx_slot_end_ = at + tx_period_;
  ++tx_stats_.idle_bit_times;
  if (tx_glitch_rng_.chance(tx_faults_.glitch_rate)) {
    tx_glitch_begin_ = at.first_clock();
    tx_glitch_end_ =
        tx_glitch_begin_ + static_cast<std::uint64_t>(tx_glitch_rng_.uniform(1, cpb_ / 2 - 1));
  }
}

void LineModel::tx_set_bit_level() {
  bool bit = true;
  if (tx_bit_ == 0) {
    bit = false;
  } else if (tx_bit_ < kStopBit) {
    bit = ((tx_byte_ >> (tx_bit_ - 1)) & 1) != 0;
  }
  ++tx_stats_.bits_sent;
  if (tx_flip_rng_.chance(tx_faults_.bit_error_rate)) {
    bit = !bit;
    ++tx_stats_.bits_flipped;
  }
  tx_level_ = bit;
}

void LineModel::tx_start_char(Time at) {
  tx_byte_ = queue_.front();
  queue_.pop_front();
  tx_bit_ = 0;
  tx_glitch_begin_ = tx_glitch_end_ = 0;
  if (tx_drop_rng_.chance(tx_faults_.drop_byte_rate)) {
    ++tx_stats_.chars_dropped;
    tx_begin_idle_slot(TxSlot::kDropped, at);
    return;
  }
  ++tx_stats_.chars_sent;
  tx_kind_ = TxSlot::kChar;
  tx_slot_end_ = at + tx_period_;
  tx_set_bit_level();
  if (!first_start_) first_start_ = at.first_clock();
}

void LineModel::tx_next_slot() {
  const Time at = tx_slot_end_;
  switch (tx_kind_) {
    case TxSlot::kChar:
    case TxSlot::kDropped:
      if (tx_bit_ < kStopBit) {
        ++tx_bit_;
        if (tx_kind_ == TxSlot::kChar) {
          tx_slot_end_ = at + tx_period_;
          tx_set_bit_level();
        } else {
          tx_begin_idle_slot(TxSlot::kDropped, at);
        }
        return;
      }
      if (tx_faults_.idle_bits_between_chars > 0) {
        tx_gap_left_ = tx_faults_.idle_bits_between_chars - 1;
        tx_begin_idle_slot(TxSlot::kGap, at);
        return;
      }
      break;
    case TxSlot::kGap:
      if (tx_gap_left_ > 0) {
        --tx_gap_left_;
        tx_begin_idle_slot(TxSlot::kGap, at);
        return;
      }
      break;
    case TxSlot::kFreeIdle:
      // Queued bytes on a quiet line are started by clock(), which knows the previous level.
      tx_begin_idle_slot(TxSlot::kFreeIdle, at);
      return;
  }
  // A character (and its gap) is over: the next one follows back to back on the host's bit
  // clock, so a stream accumulates the fractional bit time exactly.
  if (!queue_.empty()) {
    tx_start_char(at);
  } else {
    tx_begin_idle_slot(TxSlot::kFreeIdle, at);
  }
}

// ---------------------------------------------------------------- host receiver

void LineModel::rx_step(std::uint64_t k, bool board_tx) {
  if (!rx_in_char_ && k >= rx_idle_next_.first_clock()) {
    rx_idle_next_ += rx_period_;
    ++rx_stats_.idle_bit_times;
    if (rx_glitch_rng_.chance(rx_faults_.glitch_rate)) {
      rx_glitch_end_ = k + static_cast<std::uint64_t>(rx_glitch_rng_.uniform(1, cpb_ / 2 - 1));
      ++rx_stats_.glitches;
    }
  }
  const bool in = board_tx && k >= rx_glitch_end_;
  if (!rx_in_char_) {
    if (rx_prev_in_ && !in) {  // falling edge: a start bit begins
      rx_in_char_ = true;
      rx_bit_ = 0;
      rx_edge_ = Time{k, 0};
      rx_next_sample_ = rx_edge_ + rx_half_period_;
    }
  } else if (k >= rx_next_sample_.first_clock()) {
    rx_sample(in);
  }
  rx_prev_in_ = in;
}

void LineModel::rx_sample(bool level) {
  ++rx_stats_.bits_sampled;
  if (rx_flip_rng_.chance(rx_faults_.bit_error_rate)) {
    level = !level;
    ++rx_stats_.bits_flipped;
  }
  if (rx_bit_ == 0) {
    if (level) {  // the start bit did not hold until mid-bit: a glitch, not a character
      ++rx_stats_.false_starts;
      rx_in_char_ = false;
      rx_idle_next_ = rx_edge_ + rx_period_;
      return;
    }
  } else if (rx_bit_ < kStopBit) {
    rx_shift_ = static_cast<std::uint8_t>((rx_shift_ >> 1) | (level ? 0x80 : 0));
  } else {
    if (!level) ++rx_stats_.framing_errors;
    const Time end = rx_edge_ + times(rx_period_, proto::kBitsPerChar);
    last_stop_end_ = end.first_clock();
    if (rx_drop_rng_.chance(rx_faults_.drop_byte_rate)) {
      ++rx_stats_.chars_dropped;
    } else {
      received_.push_back(rx_shift_);
      ++rx_stats_.chars_received;
    }
    rx_in_char_ = false;
    rx_idle_next_ = end;
    return;
  }
  ++rx_bit_;
  rx_next_sample_ += rx_period_;
}

}  // namespace tva::link
