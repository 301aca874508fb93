// pty_serve.cpp - command line and signal-driven serve loop of a board-on-a-pty program.
#include "pty_serve.hpp"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string_view>
#include <system_error>

#include "link/protocol.hpp"

namespace tva::link {

namespace proto = tva::hls::link;

namespace {

std::string common_usage() {
  return "  --baud N             line rate (default " + std::to_string(proto::kBaudFast) +
         "; the board's rates are " + std::to_string(proto::kBaudSlow) + " and " +
         std::to_string(proto::kBaudFast) +
         ")\n"
         "  --link PATH          also make PATH a symlink to the pty slave while serving\n"
         "  --exit-on-hangup     stop when the client closes the port after sending to it\n"
         "  --linger-clocks N    board clocks run on after the line falls quiet (default: two\n"
         "                       character times)\n"
         "  Line faults (both directions; see tb/link/README.md):\n"
         "  --bit-error-rate P   probability that a bit on the wire is inverted\n"
         "  --drop-rate P        probability that a character is lost\n"
         "  --glitch-rate P      probability of a short low pulse per idle bit time\n"
         "  --baud-error E       host bit time off by the fraction E (e.g. 0.03), |E| <= 0.25\n"
         "  --gap-bits N         idle bits the host leaves after every character it sends\n"
         "  --seed S             seed of the fault generators (default 1)\n"
         "  --help               this text\n";
}

std::string usage_text(const std::string& program, const std::string& about,
                       const std::string& extra_usage) {
  return "usage: " + program + " [options]\n\n" + about + "\n\n" +
         "Prints the pty slave's path (one line) on stdout, then serves until SIGINT or SIGTERM.\n"
         "Open that path with any serial program (8N1, raw), e.g. picocom -b 921600 PATH.\n\n" +
         "Options:\n" + extra_usage + common_usage();
}

struct UsageContext {
  const std::string& program;
  const std::string& about;
  const std::string& extra_usage;
};

[[noreturn]] void usage_error(const UsageContext& u, const std::string& msg) {
  std::fprintf(stderr, "%s: %s\n\n%s", u.program.c_str(), msg.c_str(),
               usage_text(u.program, u.about, u.extra_usage).c_str());
  std::exit(2);
}

[[noreturn]] void bad_value(const std::string& program, const std::string& msg) {
  std::fprintf(stderr, "%s: %s (see --help)\n", program.c_str(), msg.c_str());
  std::exit(2);
}

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void on_stop_signal(int) { g_stop.store(true); }

}  // namespace

long long parse_int_option(const std::string& program, const std::string& name,
                           const std::string& text, long long lo, long long hi) {
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 0);
  if (text.empty() || errno != 0 || end == text.c_str() || *end != '\0' || v < lo || v > hi) {
    bad_value(program, name + " expects an integer in [" + std::to_string(lo) + ", " +
                           std::to_string(hi) + "], got '" + text + "'");
  }
  return v;
}

double parse_double_option(const std::string& program, const std::string& name,
                           const std::string& text, double lo, double hi) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || errno != 0 || end == text.c_str() || *end != '\0' || !std::isfinite(v) ||
      v < lo || v > hi) {
    bad_value(program, name + " expects a number in [" + std::to_string(lo) + ", " +
                           std::to_string(hi) + "], got '" + text + "'");
  }
  return v;
}

PtyServeConfig parse_pty_serve_args(int argc, char** argv, const std::string& program,
                                    const std::string& about, const std::string& extra_usage,
                                    const ExtraOption& extra) {
  const UsageContext u{program, about, extra_usage};
  PtyServeConfig cfg;
  cfg.baud = proto::kBaudFast;
  LineFaults faults;
  std::uint64_t seed = 1;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    std::string value;
    bool has_value = false;
    if (const auto eq = arg.find('='); arg.rfind("--", 0) == 0 && eq != std::string::npos) {
      value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
      has_value = true;
    }
    bool value_taken = false;
    const std::function<std::string()> take = [&]() -> std::string {
      value_taken = true;
      if (has_value) return value;
      if (i + 1 >= argc) usage_error(u, arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--help" || arg == "-h") {
      std::fputs(usage_text(program, about, extra_usage).c_str(), stdout);
      std::exit(0);
    } else if (arg == "--baud") {
      cfg.baud = parse_int_option(program, arg, take(), 1, 1'000'000'000);
    } else if (arg == "--link") {
      cfg.link_path = take();
      if (cfg.link_path.empty()) usage_error(u, "--link needs a non-empty path");
    } else if (arg == "--exit-on-hangup") {
      cfg.bridge.exit_on_hangup = true;
    } else if (arg == "--linger-clocks") {
      cfg.bridge.linger_clocks = parse_int_option(program, arg, take(), 0, 1'000'000'000);
    } else if (arg == "--bit-error-rate") {
      faults.bit_error_rate = parse_double_option(program, arg, take(), 0, 1);
    } else if (arg == "--drop-rate") {
      faults.drop_byte_rate = parse_double_option(program, arg, take(), 0, 1);
    } else if (arg == "--glitch-rate") {
      faults.glitch_rate = parse_double_option(program, arg, take(), 0, 1);
    } else if (arg == "--baud-error") {
      faults.baud_error = parse_double_option(program, arg, take(), -kMaxBaudError, kMaxBaudError);
    } else if (arg == "--gap-bits") {
      faults.idle_bits_between_chars =
          static_cast<int>(parse_int_option(program, arg, take(), 0, 1'000'000));
    } else if (arg == "--seed") {
      seed = static_cast<std::uint64_t>(parse_int_option(program, arg, take(), 0, INT64_MAX));
    } else if (!(extra && extra(arg, take))) {
      usage_error(u, "unknown option '" + std::string(argv[i]) + "'");
    }
    if (has_value && !value_taken) usage_error(u, arg + " takes no value");
  }
  faults.seed = seed;
  cfg.bridge.host_to_board = faults;
  cfg.bridge.board_to_host = faults;
  cfg.bridge.board_to_host.idle_bits_between_chars = 0;  // board-side gaps are the board's own
  // Reject a rate the line cannot run before the program builds its board.
  try {
    const LineModel probe(cfg.baud);
  } catch (const std::invalid_argument& e) {
    bad_value(program, e.what());
  }
  return cfg;
}

int serve_until_signal(PtyBridge& bridge, const PtyServeConfig& config, std::FILE* out) {
  bool linked = false;
  if (!config.link_path.empty()) {
    struct stat st {};
    if (::lstat(config.link_path.c_str(), &st) == 0) {
      if (!S_ISLNK(st.st_mode)) {
        throw std::runtime_error("--link " + config.link_path +
                                 ": exists and is not a symlink; not replacing it");
      }
      ::unlink(config.link_path.c_str());
    }
    if (::symlink(bridge.slave_path().c_str(), config.link_path.c_str()) != 0) {
      throw std::system_error(errno, std::generic_category(),
                              "--link " + config.link_path + ": symlink");
    }
    linked = true;
  }

  g_stop.store(false);
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: poll() returns at once with EINTR
  constexpr std::array kSignals = {SIGINT, SIGTERM, SIGHUP};
  std::array<struct sigaction, kSignals.size()> old{};
  for (std::size_t i = 0; i < kSignals.size(); ++i) ::sigaction(kSignals[i], &sa, &old[i]);

  std::fprintf(out, "%s\n", bridge.slave_path().c_str());
  std::fflush(out);

  auto restore = [&] {
    for (std::size_t i = 0; i < kSignals.size(); ++i) ::sigaction(kSignals[i], &old[i], nullptr);
    if (linked) {
      std::array<char, 4096> target{};
      const ssize_t n = ::readlink(config.link_path.c_str(), target.data(), target.size() - 1);
      if (n > 0 &&
          std::string_view(target.data(), static_cast<std::size_t>(n)) == bridge.slave_path()) {
        ::unlink(config.link_path.c_str());
      }
    }
  };
  try {
    bridge.serve(g_stop, config.bridge);
  } catch (...) {
    restore();
    throw;
  }
  restore();
  return 0;
}

}  // namespace tva::link
