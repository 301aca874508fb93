// soft_board.hpp - a board in software, bit by bit on its UART pins: the board-side 8N1 receiver
// and transmitter at the board's integer clocks_per_bit (hls/link/protocol.hpp) and EchoBoard, a
// PinDevice that answers every byte it receives with a transformation of it.
//
// They stand in for the Verilated board where the board's logic is not the subject: the line
// model's and the pty bridge's tests, and tva_pty_echo (a serial device to try clients on).
// Timing follows a plain RTL UART: the receiver starts on a falling edge of rx and samples each
// bit once, clocks_per_bit/2 + n * clocks_per_bit clocks after it; the transmitter holds every bit
// for clocks_per_bit clocks and sends queued bytes back to back.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <optional>

#include "pin_device.hpp"

namespace tva::link {

class UartRxBits {
 public:
  explicit UartRxBits(int clocks_per_bit);  // throws std::invalid_argument below kMinClocksPerBit
  // One clock with the rx level; a byte when its stop bit was sampled high. A character whose
  // stop bit is low is counted as a framing error and not delivered.
  std::optional<std::uint8_t> clock(bool rx);
  bool busy() const { return in_char_; }
  std::uint64_t framing_errors() const { return framing_errors_; }
  std::uint64_t false_starts() const { return false_starts_; }

 private:
  int cpb_;
  bool prev_ = true, in_char_ = false;
  int count_ = 0, bit_ = 0;  // clocks since the edge, bit index (0 start .. 9 stop)
  std::uint8_t shift_ = 0;
  std::uint64_t framing_errors_ = 0, false_starts_ = 0;
};

class UartTxBits {
 public:
  explicit UartTxBits(int clocks_per_bit);  // throws std::invalid_argument below kMinClocksPerBit
  void push(std::uint8_t byte) { queue_.push_back(byte); }
  bool clock();  // the tx level for this clock; starts a queued byte at once when idle
  bool busy() const { return in_char_ || !queue_.empty(); }
  std::size_t pending() const { return queue_.size(); }

 private:
  int cpb_;
  bool in_char_ = false;
  int count_ = 0, bit_ = 0;
  std::uint16_t frame_ = 0;  // start, data LSB first, stop: bit i is slot i
  std::deque<std::uint8_t> queue_;
};

// Answers every received byte b with transform(b), delay_clocks clocks after its stop bit was
// sampled (0: at once). busy() is true while a character is being received, a reply waits or is
// being sent: the hook PtyBridge needs to keep clocking a board that is working.
class EchoBoard : public PinDevice {
 public:
  using Transform = std::function<std::uint8_t(std::uint8_t)>;
  explicit EchoBoard(long long baud, Transform transform = {}, std::uint64_t delay_clocks = 0);
  bool clock(bool rx_pin) override;
  bool busy() const { return rx_.busy() || tx_.busy() || !waiting_.empty(); }
  std::uint64_t bytes_received() const { return bytes_received_; }
  std::uint64_t framing_errors() const { return rx_.framing_errors(); }
  std::uint64_t clocks() const { return clock_; }

 private:
  struct Pending {
    std::uint64_t due;
    std::uint8_t byte;
  };
  UartRxBits rx_;
  UartTxBits tx_;
  Transform transform_;
  std::uint64_t delay_;
  std::deque<Pending> waiting_;
  std::uint64_t clock_ = 0, bytes_received_ = 0;
};

}  // namespace tva::link
