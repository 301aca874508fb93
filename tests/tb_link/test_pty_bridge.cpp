// The pty bridge (tb/link/pty_bridge.hpp) with the software echo board, driven by real serial
// clients: pyserial under /usr/bin/python3, socat, SerialPort; and the program tva_pty_echo.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <future>
#include <iterator>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "link/protocol.hpp"
#include "pty_bridge.hpp"
#include "serial_port.hpp"
#include "soft_board.hpp"

extern char** environ;

namespace tva::link {
namespace {

namespace proto = tva::hls::link;
using namespace std::chrono_literals;

std::uint8_t invert(std::uint8_t b) { return static_cast<std::uint8_t>(b ^ 0xFF); }

std::vector<std::uint8_t> all_bytes(int repeat) {
  std::vector<std::uint8_t> v;
  for (int r = 0; r < repeat; ++r) {
    for (int b = 0; b < 256; ++b) v.push_back(static_cast<std::uint8_t>(b));
  }
  return v;
}

std::vector<std::uint8_t> transformed(const std::vector<std::uint8_t>& v) {
  std::vector<std::uint8_t> out;
  for (const auto b : v) out.push_back(invert(b));
  return out;
}

std::string hex(const std::vector<std::uint8_t>& v) {
  static const char* d = "0123456789abcdef";
  std::string s;
  for (const auto b : v) {
    s += d[b >> 4];
    s += d[b & 15];
  }
  return s;
}

// A bridge serving in a thread of its own; stopped and joined on destruction.
class Served {
 public:
  Served(PinDevice& board, long long baud, BridgeOptions options = {}) : bridge_(board, baud) {
    done_ = std::async(std::launch::async, [this, options] { bridge_.serve(stop_, options); });
  }
  ~Served() {
    stop_ = true;
    done_.wait();
  }
  PtyBridge& bridge() { return bridge_; }
  // True when serve() returned within `timeout` (rethrows what it threw).
  bool finished_within(std::chrono::milliseconds timeout) {
    if (done_.wait_for(timeout) != std::future_status::ready) return false;
    done_.get();
    done_ = std::async(std::launch::deferred, [] {});
    return true;
  }
  // Waits until the bridge has stopped clocking the board (no change for 100 ms).
  void wait_quiet() {
    std::uint64_t last = bridge_.clocks();
    for (int i = 0; i < 100; ++i) {
      std::this_thread::sleep_for(100ms);
      const std::uint64_t now = bridge_.clocks();
      if (now == last) return;
      last = now;
    }
    FAIL() << "the bridge kept clocking an idle board";
  }

 private:
  PtyBridge bridge_;
  std::atomic<bool> stop_{false};
  std::future<void> done_;
};

// Runs a shell command, returns its stdout and exit status.
std::string run(const std::string& cmd, int& status) {
  std::string out;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) {
    status = -1;
    return out;
  }
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int st = ::pclose(p);
  status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return out;
}

constexpr const char* kPython = "/usr/bin/python3";

bool python_has_serial() {
  if (::access(kPython, X_OK) != 0) return false;
  return std::system("/usr/bin/python3 -c 'import serial' >/dev/null 2>&1") == 0;
}

constexpr const char* kPyserialClient = R"PY(
import sys, serial
port, baud, n = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
data = bytes(i % 256 for i in range(n))
with serial.Serial(port, baud, bytesize=8, parity='N', stopbits=1, timeout=5,
                   xonxoff=False, rtscts=False, exclusive=True) as s:
    s.reset_input_buffer()
    s.write(data)
    got = s.read(n)
sys.stdout.write(got.hex())
)PY";

TEST(PtyBridge, PyserialClientGetsTheBoardsAnswers) {
  // scripts/setup.sh installs python3-serial: a machine without it is not set up, and the test
  // fails rather than passing unseen.
  ASSERT_TRUE(python_has_serial()) << kPython << " has no 'serial' module (Debian python3-serial; "
                                   << "scripts/setup.sh installs it)";
  for (const long long baud : {proto::kBaudFast, proto::kBaudSlow}) {
    SCOPED_TRACE("baud " + std::to_string(baud));
    EchoBoard board(baud, invert);
    Served s(board, baud, {.board_busy = [&board] { return board.busy(); }});
    const int n = 512;
    const std::string script = std::filesystem::temp_directory_path() /
                               ("tva_pyserial_client_" + std::to_string(::getpid()) + ".py");
    std::ofstream(script) << kPyserialClient;
    int status = 0;
    const std::string out =
        run(std::string(kPython) + " " + script + " " + s.bridge().slave_path() + " " +
                std::to_string(baud) + " " + std::to_string(n),
            status);
    std::filesystem::remove(script);
    EXPECT_EQ(status, 0);
    EXPECT_EQ(out, hex(transformed(all_bytes(2))));
    EXPECT_EQ(board.framing_errors(), 0u);
    const auto st = s.bridge().stats();
    EXPECT_EQ(st.bytes_from_client, static_cast<std::uint64_t>(n));
    EXPECT_EQ(st.bytes_to_client, static_cast<std::uint64_t>(n));
  }
}

TEST(PtyBridge, SocatClientGetsTheBoardsAnswers) {
  ASSERT_EQ(::access("/usr/bin/socat", X_OK), 0) << "/usr/bin/socat not installed (scripts/setup.sh installs it)";
  const long long baud = proto::kBaudFast;
  EchoBoard board(baud, invert);
  Served s(board, baud);
  const auto data = all_bytes(1);
  const std::string in = std::filesystem::temp_directory_path() /
                         ("tva_socat_in_" + std::to_string(::getpid()) + ".bin");
  std::ofstream(in, std::ios::binary)
      .write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(data.size()));
  int status = 0;
  // After its input ends socat waits up to -t seconds for the answers, then exits.
  const std::string out =
      run("/usr/bin/socat -t 1 STDIO FILE:" + s.bridge().slave_path() + ",rawer,b921600 < " + in,
          status);
  std::filesystem::remove(in);
  EXPECT_EQ(status, 0);
  EXPECT_EQ(std::vector<std::uint8_t>(out.begin(), out.end()), transformed(data));
}

TEST(PtyBridge, SerialPortTalksToTheBridgeFrameByFrame) {
  const long long baud = proto::kBaudFast;
  EchoBoard board(baud, invert);
  Served s(board, baud, {.board_busy = [&board] { return board.busy(); }});
  SerialPort port(s.bridge().slave_path(), baud);
  const auto data = all_bytes(4);
  const std::size_t frame = proto::kRequestFrameBytes;
  std::size_t frames = 0;
  for (std::size_t i = 0; i < data.size(); i += frame, ++frames) {
    const std::vector<std::uint8_t> req(
        data.begin() + static_cast<std::ptrdiff_t>(i),
        data.begin() + static_cast<std::ptrdiff_t>(std::min(i + frame, data.size())));
    port.write(req);
    const auto got = port.read_exact(req.size(), 5s);
    ASSERT_EQ(got, transformed(req)) << "frame " << frames;
  }
  // The board was clocked only while characters moved: per frame its characters, the echo of the
  // last one and the linger (here at most 8 character times beyond the frame's own).
  s.wait_quiet();
  const std::uint64_t char_clocks = static_cast<std::uint64_t>(proto::kBitsPerChar) *
                                    static_cast<std::uint64_t>(proto::clocks_per_bit(baud));
  const auto st = s.bridge().stats();
  EXPECT_LE(st.clocks, (data.size() + 8 * frames) * char_clocks);
  EXPECT_GE(st.clocks, data.size() * char_clocks);
  const std::uint64_t quiet = s.bridge().clocks();
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(s.bridge().clocks(), quiet) << "an idle bridge must not clock the board";
  EXPECT_EQ(st.line.host_to_board.chars_sent, data.size());
  EXPECT_EQ(st.line.board_to_host.chars_received, data.size());
}

TEST(PtyBridge, ReturnsWhenTheClientHangsUpAndServesAgain) {
  const long long baud = proto::kBaudFast;
  EchoBoard board(baud, invert);
  Served s(board, baud, {.exit_on_hangup = true});
  {
    SerialPort port(s.bridge().slave_path(), baud);
    EXPECT_FALSE(s.finished_within(200ms)) << "serve() returned while the client was open";
    const std::vector<std::uint8_t> req{1, 2, 3};
    port.write(req);
    EXPECT_EQ(port.read_exact(3, 5s), transformed(req));
  }
  EXPECT_TRUE(s.finished_within(5000ms)) << "serve() did not return after the client closed";
  // The bridge holds the slave again for the next serve().
  std::atomic<bool> stop{false};
  auto again = std::async(std::launch::async, [&] { s.bridge().serve(stop); });
  {
    SerialPort port(s.bridge().slave_path(), baud);
    const std::vector<std::uint8_t> req{9, 8};
    port.write(req);
    EXPECT_EQ(port.read_exact(2, 5s), transformed(req));
  }
  stop = true;
  again.get();
}

// A board that answers 10 character times after a byte, more than the linger: only the
// board_busy hook keeps it clocked to its answer.
TEST(PtyBridge, BusyHookKeepsAWorkingBoardClocked) {
  const long long baud = proto::kBaudFast;
  const std::uint64_t char_clocks = static_cast<std::uint64_t>(proto::kBitsPerChar) *
                                    static_cast<std::uint64_t>(proto::clocks_per_bit(baud));
  {
    EchoBoard board(baud, invert, 10 * char_clocks);
    Served s(board, baud, {.board_busy = [&board] { return board.busy(); }});
    SerialPort port(s.bridge().slave_path(), baud);
    port.write(std::vector<std::uint8_t>{0x3C});
    EXPECT_EQ(port.read_exact(1, 5s), std::vector<std::uint8_t>{invert(0x3C)});
  }
  {
    EchoBoard board(baud, invert, 10 * char_clocks);
    Served s(board, baud);  // no hook
    SerialPort port(s.bridge().slave_path(), baud);
    port.write(std::vector<std::uint8_t>{0x3C});
    s.wait_quiet();
    EXPECT_TRUE(port.read_for(200ms).empty())
        << "the answer came although the board was not clocked";
    EXPECT_LT(s.bridge().clocks(), 10 * char_clocks);
    // Further bytes clock the board on: the first answer comes out.
    std::vector<std::uint8_t> got;
    for (int i = 0; i < 20 && got.empty(); ++i) {
      port.write(std::vector<std::uint8_t>{0x00});
      s.wait_quiet();
      got = port.read_for(50ms);
    }
    ASSERT_FALSE(got.empty());
    EXPECT_EQ(got[0], invert(0x3C));
  }
}

TEST(PtyBridge, LineFaultsApplyThroughTheBridge) {
  const long long baud = proto::kBaudFast;
  EchoBoard board(baud, invert);
  BridgeOptions opt;
  opt.host_to_board.drop_byte_rate = 1.0;  // nothing reaches the board
  Served s(board, baud, opt);
  SerialPort port(s.bridge().slave_path(), baud);
  port.write(std::vector<std::uint8_t>(20, 0x11));
  s.wait_quiet();
  EXPECT_TRUE(port.read_for(100ms).empty());
  EXPECT_EQ(board.bytes_received(), 0u);
  EXPECT_EQ(s.bridge().stats().line.host_to_board.chars_dropped, 20u);
}

TEST(PtyBridge, RejectsABaudRateTheBoardCannotRun) {
  EchoBoard board(proto::kBaudFast);
  EXPECT_THROW(PtyBridge(board, 0), std::invalid_argument);
  EXPECT_THROW(PtyBridge(board, 100), std::invalid_argument);  // 500,000 clocks per bit
}

// ---------------------------------------------------------------- tva_pty_echo

struct Child {
  pid_t pid = -1;
  int out = -1;  // its stdout
};

Child spawn(const std::vector<std::string>& args) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::system_error(errno, std::generic_category(), "pipe");
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&fa, fds[0]);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  Child c;
  const int rc = ::posix_spawn(&c.pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(fds[1]);
  if (rc != 0) throw std::system_error(rc, std::generic_category(), "posix_spawn " + args[0]);
  c.out = fds[0];
  return c;
}

// First line of the child's stdout (empty if none within 5 s).
std::string read_line(int fd) {
  std::string line;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (std::chrono::steady_clock::now() < deadline) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    char ch = 0;
    if (::read(fd, &ch, 1) != 1) break;
    if (ch == '\n') return line;
    line += ch;
  }
  return line;
}

// Exit status of the child, or -1 if it did not end within 5 s (then it is killed).
int wait_exit(pid_t pid) {
  for (int i = 0; i < 500; ++i) {
    int st = 0;
    if (::waitpid(pid, &st, WNOHANG) == pid)
      return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    std::this_thread::sleep_for(10ms);
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  return -1;
}

TEST(PtyEchoProgram, PrintsThePathServesAndStopsOnSigterm) {
  const std::string link =
      std::filesystem::temp_directory_path() / ("tva_pty_echo_test_" + std::to_string(::getpid()));
  Child c = spawn({TVA_PTY_ECHO_EXE, "--invert", "--baud", "115200", "--link", link});
  const std::string path = read_line(c.out);
  ASSERT_EQ(path.rfind("/dev/pts/", 0), 0u) << "got '" << path << "'";
  EXPECT_EQ(std::filesystem::read_symlink(link).string(), path);
  {
    SerialPort port(link, proto::kBaudSlow);
    const std::vector<std::uint8_t> req{0x00, 0x0F, 0xA5};
    port.write(req);
    EXPECT_EQ(port.read_exact(3, 5s), transformed(req));
  }
  ::kill(c.pid, SIGTERM);
  EXPECT_EQ(wait_exit(c.pid), 0);
  EXPECT_FALSE(std::filesystem::is_symlink(link)) << "the link outlived the program";
  ::close(c.out);
}

TEST(PtyEchoProgram, ExitOnHangupEndsWithTheClient) {
  Child c = spawn({TVA_PTY_ECHO_EXE, "--exit-on-hangup"});
  const std::string path = read_line(c.out);
  ASSERT_FALSE(path.empty());
  {
    SerialPort port(path, proto::kBaudFast);
    port.write(std::vector<std::uint8_t>{0x42});
    EXPECT_EQ(port.read_exact(1, 5s), std::vector<std::uint8_t>{0x42});
  }
  EXPECT_EQ(wait_exit(c.pid), 0);
  ::close(c.out);
}

TEST(PtyEchoProgram, HelpAndBadOptions) {
  const std::string exe = TVA_PTY_ECHO_EXE;
  int status = -1;
  const std::string help = run(exe + " --help", status);
  EXPECT_EQ(status, 0);
  EXPECT_NE(help.find("usage: tva_pty_echo"), std::string::npos);
  EXPECT_NE(help.find("--bit-error-rate"), std::string::npos);
  struct Bad {
    const char* args;
    const char* message;
  };
  for (const Bad b : {Bad{"--frobnicate", "unknown option '--frobnicate'"},
                      Bad{"--baud 100", "500000 board clocks per bit"},
                      Bad{"--baud fast", "--baud expects an integer"},
                      Bad{"--bit-error-rate 2", "--bit-error-rate expects a number in [0"},
                      Bad{"--baud-error 0.5", "--baud-error expects a number"},
                      Bad{"--invert=1", "--invert takes no value"},
                      Bad{"--delay-clocks -3", "--delay-clocks expects an integer"},
                      Bad{"--link", "--link needs a value"}}) {
    const std::string err = run(exe + " " + b.args + " 2>&1", status);
    EXPECT_EQ(status, 2) << b.args;
    EXPECT_NE(err.find(b.message), std::string::npos) << b.args << " said: " << err;
  }
}

}  // namespace
}  // namespace tva::link
