// soft_board.cpp - board-side bit-level UART and the echo board (see soft_board.hpp).
#include "soft_board.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#include "link/protocol.hpp"

namespace tva::link {

namespace proto = tva::hls::link;

namespace {
constexpr int kStopBit = proto::kBitsPerChar - 1;

int checked(int cpb, const char* who) {
  if (cpb < proto::kMinClocksPerBit) {
    throw std::invalid_argument(std::string(who) + ": " + std::to_string(cpb) +
                                " clocks per bit is below the minimum " +
                                std::to_string(proto::kMinClocksPerBit));
  }
  return cpb;
}

int board_clocks_per_bit(long long baud) {
  if (baud <= 0) {
    throw std::invalid_argument("EchoBoard: baud rate " + std::to_string(baud) +
                                " must be positive");
  }
  return proto::clocks_per_bit(baud);
}
}  // namespace

UartRxBits::UartRxBits(int clocks_per_bit) : cpb_(checked(clocks_per_bit, "UartRxBits")) {}

std::optional<std::uint8_t> UartRxBits::clock(bool rx) {
  std::optional<std::uint8_t> out;
  if (!in_char_) {
    if (prev_ && !rx) {
      in_char_ = true;
      count_ = 0;
      bit_ = 0;
    }
  } else if (++count_ == cpb_ / 2 + bit_ * cpb_) {
    if (bit_ == 0) {
      if (rx) {
        ++false_starts_;
        in_char_ = false;
      }
    } else if (bit_ < kStopBit) {
      shift_ = static_cast<std::uint8_t>((shift_ >> 1) | (rx ? 0x80 : 0));
    } else {
      if (rx) {
        out = shift_;
      } else {
        ++framing_errors_;
      }
      in_char_ = false;
    }
    ++bit_;
  }
  prev_ = rx;
  return out;
}

UartTxBits::UartTxBits(int clocks_per_bit) : cpb_(checked(clocks_per_bit, "UartTxBits")) {}

bool UartTxBits::clock() {
  if (!in_char_) {
    if (queue_.empty()) return true;
    frame_ = static_cast<std::uint16_t>((queue_.front() << 1) | (1u << kStopBit));
    queue_.pop_front();
    in_char_ = true;
    count_ = 0;
    bit_ = 0;
  }
  const bool level = ((frame_ >> bit_) & 1) != 0;
  if (++count_ == cpb_) {
    count_ = 0;
    if (++bit_ == proto::kBitsPerChar) in_char_ = false;
  }
  return level;
}

EchoBoard::EchoBoard(long long baud, Transform transform, std::uint64_t delay_clocks)
    : rx_(board_clocks_per_bit(baud)),
      tx_(board_clocks_per_bit(baud)),
      transform_(std::move(transform)),
      delay_(delay_clocks) {}

bool EchoBoard::clock(bool rx_pin) {
  if (const auto b = rx_.clock(rx_pin)) {
    ++bytes_received_;
    waiting_.push_back({clock_ + delay_, transform_ ? transform_(*b) : *b});
  }
  while (!waiting_.empty() && waiting_.front().due <= clock_) {
    tx_.push(waiting_.front().byte);
    waiting_.pop_front();
  }
  ++clock_;
  return tx_.clock();
}

}  // namespace tva::link
