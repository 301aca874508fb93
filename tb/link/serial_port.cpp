// serial_port.cpp - termios serial port for the host (see serial_port.hpp).
#include "serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace tva::link {

namespace {

struct SpeedEntry {
  long long baud;
  speed_t constant;
};

// The standard Linux termios rates; others need the non-portable BOTHER / termios2 interface.
constexpr std::array kSpeeds = {
    SpeedEntry{1200, B1200},       SpeedEntry{2400, B2400},       SpeedEntry{4800, B4800},
    SpeedEntry{9600, B9600},       SpeedEntry{19200, B19200},     SpeedEntry{38400, B38400},
    SpeedEntry{57600, B57600},     SpeedEntry{115200, B115200},   SpeedEntry{230400, B230400},
    SpeedEntry{460800, B460800},   SpeedEntry{500000, B500000},   SpeedEntry{576000, B576000},
    SpeedEntry{921600, B921600},   SpeedEntry{1000000, B1000000}, SpeedEntry{1152000, B1152000},
    SpeedEntry{1500000, B1500000}, SpeedEntry{2000000, B2000000}, SpeedEntry{2500000, B2500000},
    SpeedEntry{3000000, B3000000}, SpeedEntry{3500000, B3500000}, SpeedEntry{4000000, B4000000},
};

std::string speed_list() {
  std::string s;
  for (const auto& e : kSpeeds) s += (s.empty() ? "" : ", ") + std::to_string(e.baud);
  return s;
}

using Clock = std::chrono::steady_clock;

int remaining_ms(Clock::time_point deadline) {
  const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - Clock::now());
  return left.count() > 0 ? static_cast<int>(left.count()) : 0;
}

}  // namespace

std::optional<speed_t> termios_speed(long long baud) {
  for (const auto& e : kSpeeds) {
    if (e.baud == baud) return e.constant;
  }
  return std::nullopt;
}

void SerialPort::fail(const std::string& what) const {
  throw std::system_error(errno, std::generic_category(), "serial port " + path_ + ": " + what);
}

SerialPort::SerialPort(const std::string& path, long long baud) : path_(path), baud_(baud) {
  const auto speed = termios_speed(baud);
  if (!speed) {
    throw std::invalid_argument("serial port " + path + ": termios has no speed constant for " +
                                std::to_string(baud) + " baud (available: " + speed_list() + ")");
  }
  fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) fail("open");
  try {
    if (!::isatty(fd_)) {
      errno = ENOTTY;
      fail("not a terminal device");
    }
    if (::ioctl(fd_, TIOCEXCL) != 0) fail("ioctl TIOCEXCL");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      if (errno == EWOULDBLOCK) fail("in use by another program (flock)");
      fail("flock");
    }
    termios tio{};
    if (::tcgetattr(fd_, &tio) != 0) fail("tcgetattr");
    ::cfmakeraw(&tio);
    tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY | INPCK | IGNPAR);
    tio.c_cflag &= ~static_cast<tcflag_t>(CSIZE | PARENB | CSTOPB | CRTSCTS);
    tio.c_cflag |= CS8 | CLOCAL | CREAD;
    tio.c_cc[VMIN] = 0;
    tio.c_cc[VTIME] = 0;
    if (::cfsetispeed(&tio, *speed) != 0 || ::cfsetospeed(&tio, *speed) != 0) fail("cfsetspeed");
    if (::tcsetattr(fd_, TCSANOW, &tio) != 0) fail("tcsetattr");
    // tcsetattr succeeds if any part was applied: read back what the driver took.
    termios got{};
    if (::tcgetattr(fd_, &got) != 0) fail("tcgetattr");
    if (::cfgetospeed(&got) != *speed || ::cfgetispeed(&got) != *speed) {
      errno = EINVAL;
      fail("the driver did not accept " + std::to_string(baud) + " baud");
    }
    if ((got.c_cflag & (CSIZE | PARENB | CSTOPB | CRTSCTS)) != CS8) {
      errno = EINVAL;
      fail("the driver did not accept 8N1 without flow control");
    }
    ::tcflush(fd_, TCIOFLUSH);
  } catch (...) {
    close_fd();
    throw;
  }
}

SerialPort::~SerialPort() { close_fd(); }

SerialPort::SerialPort(SerialPort&& other) noexcept
    : path_(std::move(other.path_)),
      baud_(other.baud_),
      fd_(std::exchange(other.fd_, -1)),
      pending_(std::move(other.pending_)) {}

SerialPort& SerialPort::operator=(SerialPort&& other) noexcept {
  if (this != &other) {
    close_fd();
    path_ = std::move(other.path_);
    baud_ = other.baud_;
    fd_ = std::exchange(other.fd_, -1);
    pending_ = std::move(other.pending_);
  }
  return *this;
}

void SerialPort::close_fd() {
  if (fd_ >= 0) ::close(fd_);  // also releases the flock; TIOCEXCL ends with the last close
  fd_ = -1;
}

void SerialPort::write(std::span<const std::uint8_t> bytes,
                       std::chrono::milliseconds stall_timeout) {
  if (fd_ < 0) throw std::logic_error("serial port " + path_ + ": write on a closed port");
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) fail("write");
    pollfd p{fd_, POLLOUT, 0};
    const int r = ::poll(&p, 1, static_cast<int>(stall_timeout.count()));
    if (r < 0 && errno != EINTR) fail("poll");
    if (r == 0) {
      errno = ETIMEDOUT;
      fail("write stalled (" + std::to_string(bytes.size() - done) + " bytes not taken)");
    }
  }
}

std::vector<std::uint8_t> SerialPort::read_for(std::chrono::microseconds timeout) {
  if (fd_ < 0) throw std::logic_error("serial port " + path_ + ": read on a closed port");
  std::vector<std::uint8_t> out;
  out.swap(pending_);
  const auto deadline = Clock::now() + timeout;
  std::array<std::uint8_t, 4096> buf{};
  for (;;) {
    const ssize_t n = ::read(fd_, buf.data(), buf.size());
    if (n > 0) {
      out.insert(out.end(), buf.begin(), buf.begin() + n);
      continue;  // take everything that is there
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) fail("read");
    if (!out.empty() || Clock::now() >= deadline) return out;
    pollfd p{fd_, POLLIN, 0};
    const int r = ::poll(&p, 1, remaining_ms(deadline));
    if (r < 0 && errno != EINTR) fail("poll");
    if (r > 0 && (p.revents & POLLIN) == 0 && (p.revents & (POLLERR | POLLHUP | POLLNVAL)) != 0) {
      errno = EIO;
      fail("device error or hang-up while waiting for input");
    }
  }
}

std::vector<std::uint8_t> SerialPort::read_exact(std::size_t n, std::chrono::microseconds timeout) {
  std::vector<std::uint8_t> out;
  const auto deadline = Clock::now() + timeout;
  while (out.size() < n) {
    const auto left =
        std::chrono::duration_cast<std::chrono::microseconds>(deadline - Clock::now());
    const auto got = read_for(left.count() > 0 ? left : std::chrono::microseconds(0));
    if (got.empty()) break;
    out.insert(out.end(), got.begin(), got.end());
  }
  if (out.size() > n) {  // keep what belongs to the next read
    pending_.assign(out.begin() + static_cast<std::ptrdiff_t>(n), out.end());
    out.resize(n);
  }
  return out;
}

void SerialPort::flush_input() {
  pending_.clear();
  if (fd_ >= 0 && ::tcflush(fd_, TCIFLUSH) != 0) fail("tcflush");
}

void SerialPort::drain() {
  if (fd_ >= 0 && ::tcdrain(fd_) != 0) fail("tcdrain");
}

}  // namespace tva::link
