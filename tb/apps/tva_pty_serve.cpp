// tva_pty_serve - serves the Verilated board top (rtl/board/tva_board_top) on a pseudo-terminal,
// so that any serial program talks to it as to a real board: picocom, pyserial, socat, or the
// plant itself (tva_sim --allocator mpc_serial:<pty>). Prints the slave's path, serves until
// SIGINT / SIGTERM. Options: tb/link/pty_serve.hpp (--baud, faults, --link, --exit-on-hangup).
#include <cstdio>
#include <exception>

#include "alloc/cycle_model.hpp"
#include "link/protocol.hpp"
#include "pty_serve.hpp"
#include "rtl/board_transport.hpp"

namespace {

// The board is clocked while it may still answer although its tx line is quiet: for a solve's
// length after the last edge on its rx pin (its response starts within a few clocks of that).
class ServedBoard final : public tva::link::PinDevice {
 public:
  explicit ServedBoard(long long baud) : board_(baud) {}
  bool clock(bool rx) override {
    if (rx != last_rx_) quiet_ = 0;
    last_rx_ = rx;
    ++quiet_;
    return board_.clock(rx);
  }
  bool busy() const { return quiet_ < 2 * tva::hls::solve_cycles(); }

 private:
  tva::rtl::VerilatedBoard board_;
  bool last_rx_ = true;
  long long quiet_ = 1 << 30;
};

}  // namespace

int main(int argc, char** argv) {
  try {
    auto cfg = tva::link::parse_pty_serve_args(
        argc, argv, "tva_pty_serve",
        "Serves the Verilated board top (UART, frame codec, PSO-MPC allocator) on a pseudo-terminal:\n"
        "prints the slave's path (e.g. /dev/pts/5) and serves until SIGINT or SIGTERM. Any serial\n"
        "program can open it; the protocol is hls/link/protocol.hpp.");
    ServedBoard board(cfg.baud);
    cfg.bridge.board_busy = [&] { return board.busy(); };
    tva::link::PtyBridge bridge(board, cfg.baud);
    return tva::link::serve_until_signal(bridge, cfg);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tva_pty_serve: %s\n", e.what());
    return 1;
  }
}
