// tva_pty_echo: a software echo board (soft_board.hpp) served on a pseudo-terminal - a serial
// device to try clients (picocom, pyserial, the plant's serial-port allocator) and line faults on
// without the Verilated board. Also the model of tva_pty_serve's main().
#include <cstdio>
#include <exception>
#include <string>

#include "pty_serve.hpp"
#include "soft_board.hpp"

int main(int argc, char** argv) {
  const std::string prog = "tva_pty_echo";
  bool invert = false;
  long long delay = 0;
  const tva::link::ExtraOption extra = [&](const std::string& name, const auto& value) {
    if (name == "--invert") return invert = true;
    if (name != "--delay-clocks") return false;
    delay = tva::link::parse_int_option(prog, name, value(), 0, 1'000'000'000);
    return true;
  };
  try {
    auto cfg = tva::link::parse_pty_serve_args(
        argc, argv, prog,
        "A software board that answers every byte it receives with the same byte.",
        "  --invert             answer with the byte's complement (b ^ 0xFF)\n"
        "  --delay-clocks N     answer N board clocks after the stop bit (default 0)\n",
        extra);
    tva::link::EchoBoard board(
        cfg.baud,
        [invert](std::uint8_t b) { return static_cast<std::uint8_t>(invert ? b ^ 0xFF : b); },
        static_cast<std::uint64_t>(delay));
    cfg.bridge.board_busy = [&board] { return board.busy(); };
    tva::link::PtyBridge bridge(board, cfg.baud);
    return tva::link::serve_until_signal(bridge, cfg);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", prog.c_str(), e.what());
    return 1;
  }
}
