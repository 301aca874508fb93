// serial_port.hpp - the host's serial port: a real board on /dev/ttyUSB0 or /dev/ttyS0, or a
// simulated one on a pty slave (PtyBridge). termios raw 8N1, no flow control, exclusive access.
//
//   tva::link::SerialPort port("/dev/ttyUSB0", 921'600);
//   port.write(frame);
//   auto reply = port.read_exact(15, std::chrono::milliseconds(5));
//
// Settings: cfmakeraw, CS8, no parity, one stop bit, CLOCAL | CREAD, CRTSCTS off, IXON / IXOFF /
// IXANY off, VMIN = 0 and VTIME = 0 (reads never block; poll() implements the timeouts), the
// speed by its termios Bxxx constant (std::invalid_argument for a rate termios has no constant
// for), opened with O_NOCTTY | O_NONBLOCK, then TIOCEXCL and flock(LOCK_EX) so that a second
// program cannot open the port meanwhile. Errors are std::system_error / std::invalid_argument
// whose message names the device.
#pragma once

#include <termios.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace tva::link {

// The termios constant (B115200, B921600, ...) for a baud rate; empty when termios has none.
std::optional<speed_t> termios_speed(long long baud);

class SerialPort {
 public:
  SerialPort(const std::string& path, long long baud);
  ~SerialPort();
  SerialPort(SerialPort&& other) noexcept;
  SerialPort& operator=(SerialPort&& other) noexcept;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  // Writes every byte (waits while the driver's buffer is full). Throws std::system_error on an
  // error, or when the driver takes nothing for `stall_timeout` (a wedged device).
  void write(std::span<const std::uint8_t> bytes,
             std::chrono::milliseconds stall_timeout = std::chrono::seconds(2));
  // Waits up to `timeout` for input, then returns everything available at that moment (empty:
  // nothing arrived in time). Returns as soon as the first bytes are there.
  std::vector<std::uint8_t> read_for(std::chrono::microseconds timeout);
  // Reads until `n` bytes have arrived or `timeout` has passed since the call; returns at most n
  // (fewer on timeout). Bytes beyond n are kept for the next read.
  std::vector<std::uint8_t> read_exact(std::size_t n, std::chrono::microseconds timeout);
  void flush_input();  // drop received bytes not yet read (tcflush TCIFLUSH)
  void drain();        // wait until every written byte has left (tcdrain)

  const std::string& path() const { return path_; }
  long long baud() const { return baud_; }
  int fd() const { return fd_; }

 private:
  [[noreturn]] void fail(const std::string& what) const;  // system_error from errno, naming path_
  void close_fd();

  std::string path_;
  long long baud_ = 0;
  int fd_ = -1;
  std::vector<std::uint8_t> pending_;  // read beyond what read_exact() was asked for
};

}  // namespace tva::link
