// tva_ac_dump - what the fixed-point C++ computes, written so that two builds can be compared
// line by line: one against the project's types (hls/types), one against the real ac_types
// headers (-DTVA_AC_TYPES_DIR). The ctest `ac_compare` of the ac_types tree runs both and requires
// the files equal (tests/ac_compare/CMakeLists.txt).
//
// Parts (--part, default all), every input deterministic and computed in double by golden/ code:
//   responses  PsoMpc::run() on 20,000 realistic requests, 10,000 at the friction limit and
//              10,000 edge cases, in that order, warm-started one after the other: one line per
//              request with the raw patterns of the four torques, the status and the gbest cost.
//   loops      the closed loops dlc_mu0.3_60kmh, dlc_mu0.8_80kmh and the critical
//              dlc_mu0.3_60kmh_traction with mpc_csim: one line per step (the commanded torques,
//              exact dyadic values, in hexadecimal floating point).
//   ops        random operations between ac_fixed / ac_int types of 1 to 128 bits (+ - * / unary
//              minus, shifts, the six comparisons) and conversions of their results into targets
//              under every quantisation and overflow mode: one line per (type pair, operation)
//              with the count and a 64-bit FNV-1a hash of every result's bit pattern (--verbose:
//              every result). Integer widths stay at -16 or above: ac_types 28.4.1 reads outside
//              its source when converting into a type with a very negative integer width
//              (../shared/third_party/ac_types/README.md).
// The request sets are tests/alloc's generators (alloc_test_util.hpp). --time adds the time per
// solve of the responses part [us] to stderr. --help lists the options.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "alloc/csim_allocator.hpp"
#include "alloc/quality.hpp"
#include "alloc_test_util.hpp"
#include "apps/cli.hpp"
#include "report.hpp"
#include "scenario.hpp"

namespace {

using namespace tva;
using hls::FxConfig;

// ---------------------------------------------------------------- requests
constexpr int kResponseCount = 40000;  // the three sets below

double part_responses(std::FILE* f) {
  const VehicleParams p{};
  struct Set {
    const char* name;
    std::vector<AllocRequest> reqs;
  };
  const Set sets[] = {{"realistic", realistic_requests(20000, 1, p)},
                      {"friction_limit", test::friction_limit_requests(10000, 2, p)},
                      {"edge", test::edge_requests(10000, 3)}};
  hls::PsoMpc core;
  double solve_s = 0.0;
  long solves = 0;
  for (const Set& s : sets) {
    for (std::size_t k = 0; k < s.reqs.size(); ++k) {
      validate(s.reqs[k], hls::kVp);
      const hls::FxRequest q = hls::quantise_request<FxConfig>(s.reqs[k]);
      const auto t0 = std::chrono::steady_clock::now();
      const hls::FxResponse r = core.run(q);
      solve_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      ++solves;
      std::fprintf(f, "response %s %zu", s.name, k);
      for (int i = 0; i < kWheels; ++i) std::fprintf(f, " %llx", static_cast<unsigned long long>(hls::to_raw(r.tc[i])));
      std::fprintf(f, " s%d c%llx\n", static_cast<int>(r.status), static_cast<unsigned long long>(hls::to_raw(core.last_cost())));
    }
  }
  return solves ? 1e6 * solve_s / static_cast<double>(solves) : 0.0;
}

void part_loops(std::FILE* f) {
  for (const char* name : {"dlc_mu0.3_60kmh", "dlc_mu0.8_80kmh", "dlc_mu0.3_60kmh_traction"}) {
    hls::CsimAllocator csim;
    const RunResult r = run_with(scenario_by_name(name), csim);
    for (std::size_t k = 0; k < r.trace.size(); ++k) {
      std::fprintf(f, "loop %s %zu", name, k);
      for (int i = 0; i < kWheels; ++i) std::fprintf(f, " %a", r.trace[k].tc[i]);
      std::fprintf(f, "\n");
    }
    std::fprintf(f, "loop_end %s steps %zu completed %d\n", name, r.trace.size(), r.metrics.completed ? 1 : 0);
  }
}

// ---------------------------------------------------------------- random operations
struct Hash {
  std::uint64_t h = 1469598103934665603ull;
  long n = 0;
  void add(const std::string& s) {
    for (char c : s) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    h = (h ^ 0xffu) * 1099511628211ull;
    ++n;
  }
};

struct OpsOut {
  std::FILE* f;
  bool verbose;
  std::string group;
  Hash hash;
  void begin(const std::string& g) {
    group = g;
    hash = Hash{};
  }
  void add(const std::string& s) {
    if (verbose) std::fprintf(f, "op %s %s\n", group.c_str(), s.c_str());
    hash.add(s);
  }
  void end() { std::fprintf(f, "ops %s n %ld fnv %016llx\n", group.c_str(), hash.n, static_cast<unsigned long long>(hash.h)); }
};

// The bit pattern of any ac_int / ac_fixed, most significant bit first, in hexadecimal digits.
template <class T>
std::string bits_hex(const T& x) {
  constexpr int W = T::width;
  std::string s;
  for (int top = ((W + 3) / 4) * 4 - 4; top >= 0; top -= 4) {
    int d = 0;
    for (int b = 3; b >= 0; --b) d = 2 * d + ((top + b < W && x[top + b]) ? 1 : 0);
    s += "0123456789abcdef"[d];
  }
  return s;
}

template <class T>
T random_value(std::mt19937_64& g) {
  constexpr int W = T::width;
  T x = 0;
  const int pick = static_cast<int>(g() % 16);
  if (pick == 0) return x;  // zero
  ac_int<W, false> bits = 0;
  for (int lsb = 0; lsb < W; lsb += 32) {
    const unsigned word = static_cast<unsigned>(g());
    for (int b = 0; b < 32 && lsb + b < W; ++b) bits[lsb + b] = (word >> b) & 1u;
  }
  if (pick == 1 || pick == 2) {  // the largest or the smallest pattern, or one next to them
    for (int b = 0; b < W; ++b) bits[b] = (b == W - 1) ? (T::sign ? pick == 2 : pick == 1) : (T::sign ? pick == 1 : pick == 1);
    if (g() % 2 == 0) bits[0] = !bits[0];
  } else if (pick == 3) {  // -1 or 1 LSB
    for (int b = 0; b < W; ++b) bits[b] = T::sign ? 1 : (b == 0);
  }
  x.set_slc(0, bits);
  return x;
}

template <int W, int I, bool S>
using Fx = ac_fixed<W, I, S>;

// Conversions of `r` into a (W, I, S) target under every quantisation mode (8) and overflow
// mode (4): one result string of 32 patterns.
template <int W, int I, bool S, ac_q_mode Q, class R, std::size_t... O>
std::string convert_q(const R& r, std::index_sequence<O...>) {
  return (bits_hex(ac_fixed<W, I, S, Q, static_cast<ac_o_mode>(O)>(r)) + ...);
}
template <int W, int I, bool S, class R, std::size_t... Q>
std::string convert_modes(const R& r, std::index_sequence<Q...>) {
  return (convert_q<W, I, S, static_cast<ac_q_mode>(Q)>(r, std::make_index_sequence<4>{}) + ...);
}
template <int W, int I, bool S, class R>
void convert_all(OpsOut& out, const R& r) {
  out.add(convert_modes<W, I, S>(r, std::make_index_sequence<8>{}));
}

template <class A, class B>
void pair_ops(OpsOut& out, const char* name, std::uint64_t seed, int n) {
  std::mt19937_64 g(seed);
  const std::string base = std::string(name) + " " + std::to_string(A::width) + "," + std::to_string(A::i_width) +
                           (A::sign ? "s" : "u") + " " + std::to_string(B::width) + "," + std::to_string(B::i_width) +
                           (B::sign ? "s" : "u");
  std::vector<A> as;
  std::vector<B> bs;
  std::vector<int> sh;
  for (int k = 0; k < n; ++k) {
    as.push_back(random_value<A>(g));
    bs.push_back(random_value<B>(g));
    sh.push_back(static_cast<int>(g() % (2 * A::width + 5)) - A::width - 2);
  }
  out.begin(base + " add_sub");
  for (int k = 0; k < n; ++k) out.add(bits_hex(as[k] + bs[k]) + " " + bits_hex(as[k] - bs[k]) + " " + bits_hex(-as[k]));
  out.end();
  out.begin(base + " compare");
  for (int k = 0; k < n; ++k) {
    const A& a = as[k];
    const B& b = bs[k];
    out.add(std::to_string((a == b) | ((a != b) << 1) | ((a < b) << 2) | ((a <= b) << 3) | ((a > b) << 4) | ((a >= b) << 5)));
  }
  out.end();
  out.begin(base + " shift");
  for (int k = 0; k < n; ++k) out.add(bits_hex(as[k] << sh[k]) + " " + bits_hex(as[k] >> sh[k]));
  out.end();
  if constexpr (A::width + B::width <= 128) {
    out.begin(base + " mul");
    for (int k = 0; k < n; ++k) out.add(bits_hex(as[k] * bs[k]));
    out.end();
  }
  if constexpr (A::width + (B::width > B::i_width ? B::width - B::i_width : 0) + 1 <= 128) {
    out.begin(base + " div");
    for (int k = 0; k < n; ++k) {
      if (bs[k] != 0) out.add(bits_hex(as[k] / bs[k]));
    }
    out.end();
  }
  // Conversions of the sum (exact, wider than both) into narrower, wider and shifted targets.
  out.begin(base + " convert");
  for (int k = 0; k < n; ++k) {
    const auto s = as[k] + bs[k];
    convert_all<9, 3, true>(out, s);
    convert_all<16, 16, false>(out, s);
    convert_all<24, -6, true>(out, s);
    convert_all<40, 30, true>(out, s);
    convert_all<70, 12, false>(out, s);
    convert_all<128, 64, true>(out, s);
    convert_all<1, 1, true>(out, s);
  }
  out.end();
}

void part_ops(std::FILE* f, bool verbose) {
  OpsOut out{f, verbose, {}, {}};
  constexpr int n = 3000;
  pair_ops<Fx<7, 3, true>, Fx<5, 7, false>>(out, "p01", 11, n);
  pair_ops<Fx<12, -2, true>, Fx<18, 6, true>>(out, "p02", 12, n);
  pair_ops<Fx<16, 20, false>, Fx<16, 0, false>>(out, "p03", 13, n);
  pair_ops<Fx<33, 17, true>, Fx<31, 1, true>>(out, "p04", 14, n);
  pair_ops<Fx<48, 8, false>, Fx<24, 24, true>>(out, "p05", 15, n);
  pair_ops<Fx<64, 30, true>, Fx<64, 60, true>>(out, "p06", 16, n);
  pair_ops<Fx<90, 40, true>, Fx<20, -4, false>>(out, "p07", 17, n);
  pair_ops<Fx<126, 60, false>, Fx<1, 1, true>>(out, "p08", 18, n);
  pair_ops<Fx<100, 100, true>, Fx<27, 13, true>>(out, "p09", 19, n);
  pair_ops<Fx<2, -16, true>, Fx<3, 19, false>>(out, "p10", 20, n);
  pair_ops<ac_int<37, true>, ac_int<29, false>>(out, "i01", 21, n);
  pair_ops<ac_int<64, false>, ac_int<63, true>>(out, "i02", 22, n);
  pair_ops<ac_int<120, true>, ac_int<7, true>>(out, "i03", 23, n);
}

int compare_files(const std::string& pa, const std::string& pb) {
  std::FILE* fa = std::fopen(pa.c_str(), "r");
  std::FILE* fb = std::fopen(pb.c_str(), "r");
  if (fa == nullptr || fb == nullptr) throw std::runtime_error("cannot read " + (fa == nullptr ? pa : pb));
  auto line = [](std::FILE* f, std::string& s) {
    s.clear();
    int c;
    while ((c = std::fgetc(f)) != EOF && c != '\n') s += static_cast<char>(c);
    return c != EOF || !s.empty();
  };
  std::string a, b;
  long n = 0, differ = 0, responses = 0;
  for (;;) {
    const bool ha = line(fa, a), hb = line(fb, b);
    if (!ha && !hb) break;
    if (ha != hb) {
      std::printf("tva_ac_dump: %s has %s lines than %s\n", pa.c_str(), ha ? "more" : "fewer", pb.c_str());
      return 1;
    }
    ++n;
    responses += a.rfind("response ", 0) == 0 || a.rfind("loop ", 0) == 0;
    if (a != b && differ++ == 0) std::printf("first difference, line %ld:\n  %s\n  %s\n", n, a.c_str(), b.c_str());
  }
  std::fclose(fa);
  std::fclose(fb);
  std::printf("tva_ac_dump: %ld lines (%ld responses and closed-loop steps), %ld differ\n", n, responses, differ);
  return n == 0 || differ != 0 ? 1 : 0;
}

int run(int argc, char** argv) {
  cli::Parser ps("tva_ac_dump",
                 "Writes what the fixed-point C++ computes (allocator responses, closed-loop torques, "
                 "random ac_fixed / ac_int operations) in a form two builds can be compared with line "
                 "by line: one built against the project's types, one against the real ac_types "
                 "(-DTVA_AC_TYPES_DIR).");
  ps.option("part", "P", "responses (40,000 requests), loops (three closed loops), ops, or all (default)");
  ps.option("out", "FILE", "write there instead of stdout");
  ps.option("json", "FILE", "write {types, version, responses, csim_us_per_solve} there (responses part)");
  ps.option("compare", "A", "run nothing: compare the dump A with the dump given by --with, line by "
            "line; prints the count and the first difference, exits 1 if they differ");
  ps.option("with", "B", "see --compare");
  ps.flag("time", "print the C simulation's time per solve to stderr");
  ps.flag("verbose", "ops: every result instead of one hash per type pair and operation");
  ps.flag("help", "this text");
  ps.parse(argc, argv);
  if (ps.has("help")) {
    std::printf("%s", ps.help().c_str());
    return 0;
  }
  if (ps.has("compare") != ps.has("with")) throw cli::UsageError("--compare and --with go together");
  if (ps.has("compare")) return compare_files(*ps.str("compare"), *ps.str("with"));
  const std::string part = ps.str("part").value_or("all");
  if (part != "responses" && part != "loops" && part != "ops" && part != "all")
    throw cli::UsageError("unknown part '" + part + "'");
  const std::string out_path = ps.str("out").value_or(""), json_path = ps.str("json").value_or("");
  if (!json_path.empty() && part != "responses" && part != "all")
    throw cli::UsageError("--json needs the responses part");
  std::FILE* f = out_path.empty() ? stdout : std::fopen(out_path.c_str(), "w");
  if (f == nullptr) throw std::runtime_error("cannot write " + out_path);
#ifdef TVA_USE_AC_TYPES
  const std::string types = "ac_types";
  const std::string version = std::to_string(AC_VERSION) + "." + std::to_string(AC_VERSION_MINOR);
#else
  const std::string types = "project";
  const std::string version = "hls/types";
#endif
  std::fprintf(stderr, "tva_ac_dump: %s types (%s)\n", types.c_str(), version.c_str());
  if (part == "responses" || part == "all") {
    const double us = part_responses(f);
    if (ps.has("time")) std::fprintf(stderr, "tva_ac_dump: responses %.2f us per solve\n", us);
    if (!json_path.empty()) {
      std::FILE* j = std::fopen(json_path.c_str(), "w");
      if (j == nullptr) throw std::runtime_error("cannot write " + json_path);
      std::fprintf(j, "{\"types\": \"%s\", \"version\": \"%s\", \"responses\": %d, \"csim_us_per_solve\": %.3f}\n",
                   types.c_str(), version.c_str(), kResponseCount, us);
      if (std::fclose(j) != 0) throw std::runtime_error("write error on " + json_path);
    }
  }
  if (part == "loops" || part == "all") part_loops(f);
  if (part == "ops" || part == "all") part_ops(f, ps.has("verbose"));
  if (std::ferror(f) || (f != stdout && std::fclose(f) != 0)) throw std::runtime_error("write error on " + out_path);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return tva::cli::run_main("tva_ac_dump", argc, argv, run); }
