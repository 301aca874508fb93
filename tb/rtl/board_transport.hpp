// board_transport.hpp - the Verilated board top (rtl/board/tva_board_top) on its pins, and the
// transport that reaches it through the virtual RS232 line (tb/link/line_model.hpp), bit by bit:
// allocator "mpc_rtl" = LinkAllocator (tb/link/link_client.hpp) over a SimBoardTransport.
//
// Time between exchanges is not simulated: the board is idle then (no state changes but its LED
// timers), so read() clocks the board only while a request or its response is on the line.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "line_model.hpp"
#include "link_client.hpp"
#include "pin_device.hpp"

namespace tva::rtl {

// Setting of the board's baud switch for one of its rates (protocol.hpp); throws
// std::invalid_argument for any other rate.
int baud_switch_for(long long baud);

class VerilatedBoard final : public link::PinDevice {
 public:
  // fst_path: FST trace of every clock (empty: none).
  VerilatedBoard(long long baud, const std::string& fst_path = {});
  ~VerilatedBoard() override;
  VerilatedBoard(const VerilatedBoard&) = delete;
  VerilatedBoard& operator=(const VerilatedBoard&) = delete;

  bool clock(bool rx_pin) override;  // one rising edge; returns uart_tx_o after it
  void reset();                      // push button: rst_ni low for a few clocks
  unsigned leds() const;             // led_o: bit 0 link alive, 1 frame error, 2 solve busy
  bool tx_pin() const;
  std::uint64_t cycles() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class SimBoardTransport final : public link::Transport {
 public:
  SimBoardTransport(long long baud, link::LineFaults host_to_board = {},
                    link::LineFaults board_to_host = {}, const std::string& fst_path = {});
  void write(std::span<const std::uint8_t> bytes) override;
  std::vector<std::uint8_t> read(double timeout_us) override;
  double now_us() const override;
  // A break: the rx pin held low for three characters, then idle for two.
  void clear_board() override;
  double last_latency_us() const override { return last_latency_us_; }

  VerilatedBoard& board() { return board_; }
  link::LineModel& line() { return line_; }
  long long baud() const { return baud_; }

 private:
  void clock_once();
  long long baud_;
  VerilatedBoard board_;
  link::LineModel line_;
  bool tx_ = true;
  double last_latency_us_ = -1.0;
};

}  // namespace tva::rtl
