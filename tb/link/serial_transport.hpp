// serial_transport.hpp - LinkAllocator's transport over a serial device (SerialPort): a real
// board on /dev/ttyUSB0 / /dev/ttyS0, or the simulated one served by tva_pty_serve. Link time is
// wall time. clear_board() sends a break (tcsendbreak).
#pragma once

#include <chrono>
#include <string>

#include "link_client.hpp"
#include "serial_port.hpp"

namespace tva::link {

class SerialTransport final : public Transport {
 public:
  SerialTransport(const std::string& path, long long baud);
  void write(std::span<const std::uint8_t> bytes) override;
  std::vector<std::uint8_t> read(double timeout_us) override;
  double now_us() const override;
  void clear_board() override;

 private:
  SerialPort port_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace tva::link
