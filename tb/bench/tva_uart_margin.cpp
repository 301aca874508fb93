// tva_uart_margin - how much baud mismatch the receiver model (hls/uart/uart_rx.hpp) takes.
//
// For each clocks-per-bit setting T, random bytes are sent back to back (the hardest case: no
// idle to resynchronise on) by a sender whose bit time is T (1 + m) clock cycles, through the
// receiver model; m steps outwards from 0 in both directions until a byte is lost, corrupted or
// reported as a framing error. Each m is tried at several random line phases. Prints, per
// setting, the largest |m| on each side for which every byte arrived. A long run, kept out of
// ctest (the tests check +-3 % at both link settings).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "link/protocol.hpp"
#include "uart/uart_rx.hpp"
#include "uart_line.hpp"

namespace {

namespace hu = tva::hls::uart;
namespace l = tva::hls::link;

struct Options {
  std::vector<int> settings{l::kClocksPerBitSlow, l::kClocksPerBitFast, l::kMinClocksPerBit};
  int chars = 2000;
  double step = 0.1;  // percent
  double max = 10.0;  // percent
  int phases = 4;
};

void usage(std::FILE* f) {
  std::fprintf(f,
               "usage: tva_uart_margin [--clocks-per-bit T[,T...]] [--chars N] [--step PERCENT]\n"
               "                       [--max PERCENT] [--phases N] [--help]\n"
               "Baud-mismatch margin of the UART receiver model (hls/uart): for each setting T,\n"
               "N random bytes back to back from a sender with bit time T (1 + m), m stepped from\n"
               "0 outwards by PERCENT up to +-max, each at `phases` random line phases; prints the\n"
               "largest mismatch on each side at which every byte arrived without error.\n"
               "Defaults: --clocks-per-bit %d,%d,%d --chars 2000 --step 0.1 --max 10 --phases 4\n",
               l::kClocksPerBitSlow, l::kClocksPerBitFast, l::kMinClocksPerBit);
}

double number(const char* flag, const char* text) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(v)) {
    throw std::invalid_argument(std::string(flag) + ": not a number: '" + text + "'");
  }
  return v;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--help" || a == "-h") {
      usage(stdout);
      std::exit(0);
    }
    if (k + 1 >= argc) throw std::invalid_argument(a + ": missing value (or unknown option)");
    const char* v = argv[++k];
    if (a == "--clocks-per-bit") {
      o.settings.clear();
      std::stringstream s(v);
      std::string item;
      while (std::getline(s, item, ',')) {
        const double t = number("--clocks-per-bit", item.c_str());
        if (t != std::floor(t)) throw std::invalid_argument("--clocks-per-bit: not an integer: " + item);
        o.settings.push_back(hu::checked_clocks_per_bit(static_cast<int>(t)));
      }
      if (o.settings.empty()) throw std::invalid_argument("--clocks-per-bit: empty list");
    } else if (a == "--chars") {
      const double n = number("--chars", v);
      if (n < 1 || n > 1e7 || n != std::floor(n)) throw std::invalid_argument("--chars: 1 .. 10^7");
      o.chars = static_cast<int>(n);
    } else if (a == "--step") {
      o.step = number("--step", v);
      if (!(o.step > 0 && o.step <= 10)) throw std::invalid_argument("--step: (0, 10] percent");
    } else if (a == "--max") {
      o.max = number("--max", v);
      if (!(o.max > 0 && o.max <= 50)) throw std::invalid_argument("--max: (0, 50] percent");
    } else if (a == "--phases") {
      const double n = number("--phases", v);
      if (n < 1 || n > 1000 || n != std::floor(n)) throw std::invalid_argument("--phases: 1 .. 1000");
      o.phases = static_cast<int>(n);
    } else {
      throw std::invalid_argument("unknown option " + a + " (see --help)");
    }
  }
  return o;
}

// True when every byte of a back-to-back stream at mismatch m arrives, with no framing error.
bool clean(int t, double m, int chars, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  tva::link::sim::UartLine line(t * (1 + m), u(rng) * t);
  line.put_idle_bits(2);
  std::vector<std::uint8_t> sent;
  for (int k = 0; k < chars; ++k) {
    sent.push_back(static_cast<std::uint8_t>(rng()));
    line.put_char(sent.back());
  }
  hu::UartRx rx(t);
  const auto stop = static_cast<long long>(line.end_time() + 3.0 * hu::kCharBits * t);
  std::size_t got = 0;
  for (long long e = 0; e < stop; ++e) {
    const hu::RxOut o = rx.clock(hu::RxIn{line.next()});
    if (o.frame_err || o.brk) return false;
    if (o.valid && (got >= sent.size() || o.data != sent[got++])) return false;
  }
  return got == sent.size();
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    std::printf("| clocks per bit | baud at %lld Hz | slow sender (+) | fast sender (-) |\n",
                l::kBoardClockHz);
    std::printf("|---|---|---|---|\n");
    for (int t : o.settings) {
      double side[2] = {0, 0};
      for (int s = 0; s < 2; ++s) {
        const double sign = s == 0 ? 1.0 : -1.0;
        for (double p = o.step; p <= o.max + 1e-9; p += o.step) {
          bool ok = true;
          for (int ph = 0; ph < o.phases && ok; ++ph) {
            ok = clean(t, sign * p / 100.0, o.chars, 1000u * static_cast<unsigned>(ph) + 7u);
          }
          if (!ok) break;
          side[s] = p;
        }
      }
      std::printf("| %d | %.0f | +%.2f %% | -%.2f %% |\n", t,
                  static_cast<double>(l::kBoardClockHz) / t, side[0], side[1]);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tva_uart_margin: %s\n", e.what());
    return 2;
  }
}
