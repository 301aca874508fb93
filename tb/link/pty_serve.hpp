// pty_serve.hpp - what a "board on a pty" program needs around PtyBridge, so that its main() only
// builds the board: the common command line (baud, faults, hang-up, a stable symlink) and a serve
// loop that prints the slave's path and runs until SIGINT / SIGTERM / SIGHUP.
//
//   int main(int argc, char** argv) {
//     try {
//       auto cfg = tva::link::parse_pty_serve_args(argc, argv, "tva_pty_serve",
//                                                  "Serves the Verilated board on a pty.");
//       MyBoard board(cfg.baud);                         // a tva::link::PinDevice
//       cfg.bridge.board_busy = [&] { return board.busy(); };
//       tva::link::PtyBridge bridge(board, cfg.baud);
//       return tva::link::serve_until_signal(bridge, cfg);
//     } catch (const std::exception& e) {
//       std::fprintf(stderr, "tva_pty_serve: %s\n", e.what());
//       return 1;
//     }
//   }
#pragma once

#include <cstdio>
#include <functional>
#include <string>

#include "pty_bridge.hpp"

namespace tva::link {

struct PtyServeConfig {
  long long baud = 0;      // --baud (default: the protocol's fast rate, 921,600)
  BridgeOptions bridge{};  // faults (both directions), --exit-on-hangup, --linger-clocks
  std::string link_path;   // --link: a symlink to the slave made while serving (empty: none)
};

// A program's own option: called with the option's name (e.g. "--invert") and a function that
// takes its value (from "--name=value" or the next argument; exits with a usage error if there is
// none). Returns false for a name it does not know.
using ExtraOption =
    std::function<bool(const std::string& name, const std::function<std::string()>& value)>;

// Parses the common options. --help prints `about`, the options and `extra_usage` to stdout and
// exits with 0; a bad option or value prints the problem and the usage to stderr and exits with 2.
PtyServeConfig parse_pty_serve_args(int argc, char** argv, const std::string& program,
                                    const std::string& about, const std::string& extra_usage = {},
                                    const ExtraOption& extra = {});

// Number parsers for ExtraOption handlers: the whole text must be a number in [lo, hi], else a
// usage error naming the option (exit 2).
long long parse_int_option(const std::string& program, const std::string& name,
                           const std::string& text, long long lo, long long hi);
double parse_double_option(const std::string& program, const std::string& name,
                           const std::string& text, double lo, double hi);

// Makes the --link symlink, writes the slave's path as one line to `out` (flushed), serves until
// SIGINT, SIGTERM or SIGHUP (or the client's hang-up with --exit-on-hangup), removes the symlink
// and restores the signal handlers. Returns 0 (the exit status); throws on errors.
int serve_until_signal(PtyBridge& bridge, const PtyServeConfig& config, std::FILE* out = stdout);

}  // namespace tva::link
