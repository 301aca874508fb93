// pin_device.hpp - a board seen from its two UART pins, clocked once per board clock.
//
// The Verilated board top, the software boards of soft_board.hpp and any other model implement
// it; PtyBridge (pty_bridge.hpp) and the tests drive it together with a LineModel:
//
//   bool tx = true;                      // board tx of the previous clock (idle high)
//   for (...) { const bool rx = line.clock(tx); tx = board.clock(rx); }
//
// clock(rx_pin) is one rising edge: rx_pin is the level on the board's rx pin during the clock,
// the result is the board's tx pin after the edge (a registered output).
#pragma once

namespace tva::link {

class PinDevice {
 public:
  virtual ~PinDevice() = default;
  virtual bool clock(bool rx_pin) = 0;  // one board clock: rx level in, tx level out
};

}  // namespace tva::link
