// pty_bridge.hpp - a simulated board as a serial device: a pseudo-terminal whose slave side any
// serial program opens (pyserial, picocom, socat, the plant with a serial-port allocator), and
// whose master side the bridge turns into bits on the board's pins through a LineModel.
//
//   MyBoard board;                                  // a PinDevice (e.g. the Verilated top)
//   tva::link::PtyBridge bridge(board, 921'600);
//   std::cout << bridge.slave_path() << std::endl;  // e.g. /dev/pts/5
//   std::atomic<bool> stop{false};
//   bridge.serve(stop, {.board_busy = [&] { return board.busy(); }});
//
// Bytes the client writes are queued on the line and sent to the board's rx pin bit by bit at the
// baud; what the host receiver decodes from the board's tx pin goes back to the client. The board
// is clocked only while a character is in flight either way, while board_busy() says so, and for
// a short linger after both; otherwise the bridge sleeps in poll(), so an idle bridge costs no
// CPU. Board time is simulated time: it advances only while the board is clocked and is not tied
// to the wall clock (a Verilated board runs slower than 50 MHz; nothing waits for real time).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>

#include "line_model.hpp"
#include "pin_device.hpp"

namespace tva::link {

struct BridgeOptions {
  LineFaults host_to_board{};  // faults on the client's bytes on their way to the board
  LineFaults board_to_host{};  // faults on the board's bytes as the host receiver sees them
  // True while the board must be clocked although the line is quiet (a solve in progress, a reply
  // being prepared). Called from the serving thread between batches of clocks. Empty: never.
  std::function<bool()> board_busy{};
  // Board clocks run on after the line and the board fell quiet (covers a board that answers a
  // few clocks after a stop bit without saying it is busy). < 0: two character times.
  long long linger_clocks = -1;
  // Return when the client closes the slave after it has sent its first byte. Otherwise the
  // bridge keeps the slave open itself, and clients may come and go.
  bool exit_on_hangup = false;
  int idle_poll_ms = 50;  // how often an idle bridge looks at `stop` (a signal wakes it at once)
};

struct BridgeStats {
  std::uint64_t clocks = 0;             // board clocks run (all serve() calls)
  std::uint64_t bytes_from_client = 0;  // bytes read from the pty and queued on the line
  std::uint64_t bytes_to_client = 0;    // bytes the host receiver decoded for the client
  LineStats line{};                     // the current (or last) serve()'s line statistics
};

class PtyBridge {
 public:
  // Opens the pseudo-terminal (openpty, raw mode by cfmakeraw, the slave's speed set to `baud`
  // where termios has a constant for it). Throws std::invalid_argument for a baud rate the line
  // model rejects and std::system_error when the pty cannot be opened.
  PtyBridge(PinDevice& board, long long baud);
  ~PtyBridge();
  PtyBridge(const PtyBridge&) = delete;
  PtyBridge& operator=(const PtyBridge&) = delete;

  const std::string& slave_path() const { return slave_path_; }  // what a serial client opens
  long long baud() const { return baud_; }

  // Runs the bridge until `stop` becomes true (checked at least every idle_poll_ms and after every
  // batch of clocks) or, with exit_on_hangup, the client closes. Throws std::system_error on an
  // I/O error of the pty. One serve() at a time.
  void serve(const std::atomic<bool>& stop, const BridgeOptions& options = {});

  // Safe to call from any thread, also while serve() runs.
  std::uint64_t clocks() const { return clocks_.load(); }
  BridgeStats stats() const;

 private:
  void hold_slave();
  void release_slave();

  PinDevice& board_;
  long long baud_;
  int master_fd_ = -1;
  int slave_fd_ = -1;  // our own handle on the slave (see exit_on_hangup)
  std::string slave_path_;
  bool board_tx_ = true;  // the board's tx pin of the last clock run
  std::atomic<std::uint64_t> clocks_{0};
  mutable std::mutex stats_mutex_;
  BridgeStats stats_;
};

}  // namespace tva::link
