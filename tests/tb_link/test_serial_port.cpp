// The host serial port (tb/link/serial_port.hpp) on a pty slave: termios settings, reads with
// timeouts, exclusive access, errors that name the device.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "link/protocol.hpp"
#include "serial_port.hpp"

namespace tva::link {
namespace {

namespace proto = tva::hls::link;
using namespace std::chrono_literals;

// A bare pseudo-terminal: the test plays the device on the master side.
struct Pty {
  Pty() {
    if (::openpty(&master, &slave, nullptr, nullptr, nullptr) != 0) {
      throw std::system_error(errno, std::generic_category(), "openpty");
    }
    char name[256] = {};
    ::ttyname_r(slave, name, sizeof name);
    path = name;
  }
  ~Pty() {
    ::close(master);
    ::close(slave);
  }
  int master = -1, slave = -1;
  std::string path;
};

std::string error_of(auto&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(SerialPort, ConfiguresRaw8N1WithoutFlowControl) {
  Pty pty;
  for (const long long baud : {proto::kBaudSlow, proto::kBaudFast}) {
    SerialPort port(pty.path, baud);
    termios t{};
    ASSERT_EQ(::tcgetattr(port.fd(), &t), 0);
    EXPECT_EQ(t.c_cflag & CSIZE, static_cast<tcflag_t>(CS8));
    EXPECT_EQ(t.c_cflag & (PARENB | CSTOPB | CRTSCTS), 0u);
    EXPECT_EQ(t.c_cflag & (CLOCAL | CREAD), static_cast<tcflag_t>(CLOCAL | CREAD));
    EXPECT_EQ(t.c_iflag & (IXON | IXOFF | IXANY | ICRNL | INLCR | IGNCR | ISTRIP), 0u);
    EXPECT_EQ(t.c_oflag & OPOST, 0u);
    EXPECT_EQ(t.c_lflag & (ICANON | ECHO | ISIG | IEXTEN), 0u);
    EXPECT_EQ(t.c_cc[VMIN], 0);
    EXPECT_EQ(t.c_cc[VTIME], 0);
    const speed_t want = baud == proto::kBaudSlow ? B115200 : B921600;
    EXPECT_EQ(::cfgetospeed(&t), want);
    EXPECT_EQ(::cfgetispeed(&t), want);
    EXPECT_EQ(::fcntl(port.fd(), F_GETFD) & FD_CLOEXEC, FD_CLOEXEC);
  }
}

TEST(SerialPort, ReadsAndWritesWithTimeouts) {
  Pty pty;
  SerialPort port(pty.path, proto::kBaudFast);
  EXPECT_TRUE(port.read_for(50ms).empty());  // nothing sent: nothing read, no error
  EXPECT_TRUE(port.read_exact(4, 20ms).empty());

  const std::vector<std::uint8_t> out{0x00, 0x0A, 0x0D, 0x11, 0x13, 0x7F, 0xA5, 0xFF};
  port.write(out);  // bytes a cooked tty would change (NUL, LF, CR, XON, XOFF, DEL) go raw
  std::vector<std::uint8_t> seen(out.size());
  std::size_t n = 0;
  while (n < out.size()) {
    const ssize_t r = ::read(pty.master, seen.data() + n, seen.size() - n);
    ASSERT_GT(r, 0);
    n += static_cast<std::size_t>(r);
  }
  EXPECT_EQ(seen, out);

  ASSERT_EQ(::write(pty.master, out.data(), out.size()), static_cast<ssize_t>(out.size()));
  // read_exact returns exactly what was asked and keeps the rest for the next read.
  EXPECT_EQ(port.read_exact(3, 2s), std::vector<std::uint8_t>(out.begin(), out.begin() + 3));
  EXPECT_EQ(port.read_exact(5, 2s), std::vector<std::uint8_t>(out.begin() + 3, out.end()));
  ASSERT_EQ(::write(pty.master, out.data(), 2), 2);
  EXPECT_EQ(port.read_exact(5, 100ms).size(), 2u) << "a short read on timeout";
  ASSERT_EQ(::write(pty.master, out.data(), 4), 4);
  port.read_exact(1, 2s);
  port.flush_input();
  EXPECT_TRUE(port.read_for(20ms).empty()) << "flush_input() dropped the rest";
}

TEST(SerialPort, ExclusiveAccess) {
  Pty pty;
  SerialPort port(pty.path, proto::kBaudFast);
  const std::string e = error_of([&] { SerialPort second(pty.path, proto::kBaudFast); });
  EXPECT_NE(e.find("serial port " + pty.path), std::string::npos) << e;
  // Root passes TIOCEXCL, the flock stops it; anyone else is stopped by TIOCEXCL (EBUSY).
  EXPECT_TRUE(e.find("in use") != std::string::npos || e.find("busy") != std::string::npos) << e;
  // A move hands the port over; closing releases it.
  {
    SerialPort moved = std::move(port);
    EXPECT_EQ(port.fd(), -1);
    EXPECT_GE(moved.fd(), 0);
  }
  SerialPort again(pty.path, proto::kBaudSlow);
  EXPECT_EQ(again.baud(), proto::kBaudSlow);
}

TEST(SerialPort, ErrorsNameTheDevice) {
  const std::string missing = "/dev/tva_no_such_tty";
  std::string e = error_of([&] { SerialPort p(missing, proto::kBaudFast); });
  EXPECT_NE(e.find("serial port " + missing + ": open"), std::string::npos) << e;
  e = error_of([] { SerialPort p("/dev/null", proto::kBaudFast); });
  EXPECT_NE(e.find("serial port /dev/null: not a terminal"), std::string::npos) << e;
  Pty pty;
  e = error_of([&] { SerialPort p(pty.path, 12345); });
  EXPECT_NE(e.find("serial port " + pty.path), std::string::npos) << e;
  EXPECT_NE(e.find("12345 baud"), std::string::npos) << e;
  EXPECT_THROW(SerialPort(pty.path, 12345), std::invalid_argument);
}

TEST(SerialPort, TermiosSpeedConstants) {
  EXPECT_EQ(termios_speed(proto::kBaudSlow), B115200);
  EXPECT_EQ(termios_speed(proto::kBaudFast), B921600);
  EXPECT_EQ(termios_speed(9600), B9600);
  EXPECT_FALSE(termios_speed(12345).has_value());
  EXPECT_FALSE(termios_speed(0).has_value());
}

}  // namespace
}  // namespace tva::link
