// serial_transport.cpp - see serial_transport.hpp.
#include "serial_transport.hpp"

#include <termios.h>

#include <system_error>
#include <thread>

#include "link/protocol.hpp"

namespace tva::link {

SerialTransport::SerialTransport(const std::string& path, long long baud)
    : port_(path, baud), t0_(std::chrono::steady_clock::now()) {}

void SerialTransport::write(std::span<const std::uint8_t> bytes) { port_.write(bytes); }

std::vector<std::uint8_t> SerialTransport::read(double timeout_us) {
  return port_.read_for(std::chrono::microseconds(static_cast<long long>(timeout_us) + 1));
}

double SerialTransport::now_us() const {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0_).count();
}

void SerialTransport::clear_board() {
  port_.drain();
  // A break of 0.25-0.5 s (tcsendbreak(fd, 0)); a pty has no line, so a served simulated board is
  // cleared by restarting tva_pty_serve instead.
  if (tcsendbreak(port_.fd(), 0) != 0 && errno != ENOTTY && errno != EINVAL) {
    throw std::system_error(errno, std::generic_category(), "tcsendbreak " + port_.path());
  }
  port_.flush_input();
}

}  // namespace tva::link
