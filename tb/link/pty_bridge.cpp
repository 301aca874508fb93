// pty_bridge.cpp - the simulated board behind a pseudo-terminal (see pty_bridge.hpp).
#include "pty_bridge.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <string>
#include <system_error>
#include <vector>

#include "link/protocol.hpp"
#include "serial_port.hpp"

namespace tva::link {

namespace proto = tva::hls::link;

namespace {

// Bytes of client input kept queued on the line before the bridge stops reading the pty (the
// pty's own buffer then holds the client back, as a real UART's would).
constexpr std::size_t kMaxQueuedBytes = 4096;

[[noreturn]] void throw_errno(const std::string& what) {
  throw std::system_error(errno, std::generic_category(), "PtyBridge: " + what);
}

void set_nonblocking(int fd, const std::string& what) {
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags < 0 || ::fcntl(fd, F_SETFL, flags | O_NONBLOCK) < 0) throw_errno(what);
}

// Programs the board's process starts (a serial client in a test, say) must not inherit the pty:
// a stray slave handle would hide the client's hang-up.
void set_cloexec(int fd, const std::string& what) {
  const int flags = ::fcntl(fd, F_GETFD);
  if (flags < 0 || ::fcntl(fd, F_SETFD, flags | FD_CLOEXEC) < 0) throw_errno(what);
}

}  // namespace

PtyBridge::PtyBridge(PinDevice& board, long long baud) : board_(board), baud_(baud) {
  const LineModel probe(baud);  // rejects a baud rate the board's UART cannot run
  if (::openpty(&master_fd_, &slave_fd_, nullptr, nullptr, nullptr) != 0) {
    throw_errno("openpty");
  }
  std::array<char, 256> name{};
  if (::ttyname_r(slave_fd_, name.data(), name.size()) != 0) {
    const int err = errno;
    ::close(master_fd_);
    ::close(slave_fd_);
    throw std::system_error(err, std::generic_category(), "PtyBridge: ttyname of the pty slave");
  }
  slave_path_ = name.data();
  termios tio{};
  if (::tcgetattr(slave_fd_, &tio) == 0) {
    ::cfmakeraw(&tio);
    tio.c_cflag |= CLOCAL | CREAD;
    if (const auto speed = termios_speed(baud)) {
      ::cfsetispeed(&tio, *speed);
      ::cfsetospeed(&tio, *speed);
    }
    ::tcsetattr(slave_fd_, TCSANOW, &tio);
  }
  try {
    set_nonblocking(master_fd_, "O_NONBLOCK on the pty master");
    set_cloexec(master_fd_, "FD_CLOEXEC on the pty master");
    set_cloexec(slave_fd_, "FD_CLOEXEC on the pty slave");
  } catch (...) {
    ::close(master_fd_);
    ::close(slave_fd_);
    throw;
  }
}

PtyBridge::~PtyBridge() {
  release_slave();
  if (master_fd_ >= 0) ::close(master_fd_);
}

void PtyBridge::hold_slave() {
  if (slave_fd_ >= 0) return;
  slave_fd_ = ::open(slave_path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (slave_fd_ < 0) throw_errno("reopening " + slave_path_);
}

void PtyBridge::release_slave() {
  if (slave_fd_ >= 0) ::close(slave_fd_);
  slave_fd_ = -1;
}

BridgeStats PtyBridge::stats() const {
  std::lock_guard<std::mutex> lock(stats_mutex_);
  BridgeStats s = stats_;
  s.clocks = clocks_.load();
  return s;
}

void PtyBridge::serve(const std::atomic<bool>& stop, const BridgeOptions& options) {
  LineModel line(baud_, options.host_to_board, options.board_to_host);
  const auto char_clocks = static_cast<std::uint64_t>(proto::kBitsPerChar) *
                           static_cast<std::uint64_t>(line.clocks_per_bit());
  const std::uint64_t linger = options.linger_clocks < 0
                                   ? 2 * char_clocks
                                   : static_cast<std::uint64_t>(options.linger_clocks);
  // Clocks per batch: one character time, so new client bytes and board bytes move within a
  // character of simulated time.
  const std::uint64_t batch = char_clocks;
  const int idle_ms = options.idle_poll_ms > 0 ? options.idle_poll_ms : 1;

  // Until the client has sent something we hold the slave ourselves: a pty master whose slave is
  // closed by everyone reports a hang-up continuously. With exit_on_hangup our handle is dropped
  // at the client's first byte, so the client's close becomes visible as a hang-up.
  hold_slave();
  bool client_seen = false;
  std::vector<std::uint8_t> out;
  std::size_t out_pos = 0;
  std::uint64_t quiet_left = 0;
  std::array<std::uint8_t, 4096> buf{};

  while (!stop.load()) {
    const bool line_busy = !line.tx_idle() || line.rx_busy();
    const bool board_busy = options.board_busy && options.board_busy();
    if (line_busy || board_busy) quiet_left = linger;
    const bool active = line_busy || board_busy || quiet_left > 0;

    pollfd p{master_fd_, 0, 0};
    if (line.tx_pending() < kMaxQueuedBytes) p.events |= POLLIN;
    if (out_pos < out.size()) p.events |= POLLOUT;
    const int r = ::poll(&p, 1, active ? 0 : idle_ms);
    if (r < 0) {
      if (errno == EINTR) continue;
      throw_errno("poll on the pty master");
    }
    bool hangup = false;
    bool got_input = false;
    if ((p.revents & POLLIN) != 0) {
      const ssize_t n = ::read(master_fd_, buf.data(), buf.size());
      if (n > 0) {
        line.send(std::span<const std::uint8_t>(buf.data(), static_cast<std::size_t>(n)));
        got_input = true;
        {
          std::lock_guard<std::mutex> lock(stats_mutex_);
          stats_.bytes_from_client += static_cast<std::uint64_t>(n);
        }
        if (!client_seen) {
          client_seen = true;
          if (options.exit_on_hangup) release_slave();
        }
      } else if (n == 0 || errno == EIO) {
        hangup = true;
      } else if (errno != EAGAIN && errno != EINTR) {
        throw_errno("read from the pty master");
      }
    } else if ((p.revents & (POLLHUP | POLLERR)) != 0) {
      hangup = true;
    }
    if (hangup) {
      if (options.exit_on_hangup && client_seen) break;
      // Nobody holds the slave (it cannot happen while we hold it): wait for a client.
      ::poll(nullptr, 0, idle_ms);
      continue;
    }
    if ((p.revents & POLLOUT) != 0 && out_pos < out.size()) {
      const ssize_t n = ::write(master_fd_, out.data() + out_pos, out.size() - out_pos);
      if (n > 0) {
        out_pos += static_cast<std::size_t>(n);
        if (out_pos == out.size()) {
          out.clear();
          out_pos = 0;
        }
      } else if (n < 0 && errno != EAGAIN && errno != EINTR && errno != EIO) {
        throw_errno("write to the pty master");
      }
    }
    if (!active && !got_input) continue;
    if (got_input) quiet_left = linger;

    for (std::uint64_t i = 0; i < batch; ++i) {
      const bool rx = line.clock(board_tx_);
      board_tx_ = board_.clock(rx);
    }
    clocks_ += batch;
    quiet_left = quiet_left > batch ? quiet_left - batch : 0;
    const std::vector<std::uint8_t> got = line.take_received();
    out.insert(out.end(), got.begin(), got.end());
    std::lock_guard<std::mutex> lock(stats_mutex_);
    stats_.bytes_to_client += got.size();
    stats_.line = line.stats();
  }
  // Best effort: what the board said last still reaches a client that reads.
  if (out_pos < out.size()) {
    [[maybe_unused]] const ssize_t n =
        ::write(master_fd_, out.data() + out_pos, out.size() - out_pos);
  }
  std::lock_guard<std::mutex> lock(stats_mutex_);
  stats_.line = line.stats();
}

}  // namespace tva::link
