// tva_bench_rtl: cycles per solve of the RTL allocator and Verilator's simulation speed (a
// benchmark: figures are printed and written as JSON, never asserted; the cycle count itself is
// asserted in tests/rtl/top).
//
// Prints the cycles per solve counted on the RTL (request edge to response pulse) beside the C++
// cycle model, the paper's 344,741 cycles and the ratio, the lower bound of a one-particle-per-clock
// evaluator (cost evaluations / parallel lanes + pipeline depth) and where the rest goes, and the
// simulation speed in cycles per second for back-to-back solves and for the full closed loop.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "alloc/cycle_model.hpp"
#include "alloc/quality.hpp"
#include "alloc/target.hpp"
#include "apps/cli.hpp"
#include "apps/common_opts.hpp"
#include "report.hpp"
#include "rtl/rtl_allocator.hpp"
#include "scenario.hpp"

namespace tva {
namespace {

// The paper's hardware (Table 3) and the board clock (hls/alloc/target.hpp).
constexpr double kPaperCycles = static_cast<double>(hls::target::kPaperCycles);
constexpr double kClockMhz = static_cast<double>(hls::target::kClockHz) / 1e6;

int run(int argc, char** argv) {
  cli::Parser p("tva_bench_rtl",
                "Cycles per solve of the Verilated RTL allocator against the C++ cycle model and the\n"
                "paper (344,741 cycles at 50 MHz), the one-particle-per-clock bound, and Verilator's\n"
                "speed (cycles per second) for back-to-back solves and the full closed loop.");
  p.option("solves", "N", "back-to-back solves on realistic requests (default 2000)");
  p.option("scenario", "NAME", "closed-loop scenario for the loop speed (default dlc_mu0.3_60kmh)");
  p.option("json", "FILE", "also write the figures as a JSON object to FILE");
  p.flag("help", "this text");
  p.parse(argc, argv);
  if (p.has("help")) {
    std::printf("%s", p.help().c_str());
    return 0;
  }
  const auto n = static_cast<std::size_t>(p.integer("solves", 1, 10000000).value_or(2000));
  const std::string scn = p.str("scenario").value_or("dlc_mu0.3_60kmh");
  const Scenario sc = scenario_by_name(scn);  // throws with the list of names

  using C = hls::FxConfig;
  const VehicleParams vp{};
  const auto reqs = realistic_requests(n, 2026, vp);
  rtl::RtlAllocator core;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < reqs.size(); ++k) {
    core.allocate(reqs[k]);
    if (k % 200 == 0 || k + 1 == reqs.size())
      cli::progress_line("solves", static_cast<int>(k + 1), static_cast<int>(reqs.size()));
  }
  const double solve_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double solve_rate = static_cast<double>(core.total_cycles()) / solve_s;

  rtl::RtlAllocator loop_core;
  const RunResult r = run_with(sc, loop_core, ControlParams{}, false,
                               [&](int k, int m) { cli::progress_line(scn, k, m); });
  const double loop_rate = static_cast<double>(loop_core.total_cycles()) / r.wall_s;

  const long long cycles = static_cast<long long>(core.max_cycles());
  const int model = hls::solve_cycles();
  const int evaluations = C::particles * (C::iterations + 1);
  const int interval = C::eval_interval;  // clocks per particle entering the evaluator
  const int bound = evaluations * interval + C::eval_latency;
  const int drains = (C::iterations + 1) * C::eval_latency - C::eval_latency;
  std::printf("cycles per solve (RTL)      %lld (min %llu, max %llu over %llu solves)\n", cycles,
              static_cast<unsigned long long>(core.min_cycles()),
              static_cast<unsigned long long>(core.max_cycles()),
              static_cast<unsigned long long>(core.solves()));
  std::printf("cycles per solve (model)    %d\n", model);
  std::printf("paper                       %.0f cycles -> %.1fx fewer\n", kPaperCycles, kPaperCycles / static_cast<double>(cycles));
  std::printf("solve time at %.0f MHz       %.2f us (paper %.3f ms)\n", kClockMhz,
              static_cast<double>(cycles) / kClockMhz, kPaperCycles / kClockMhz / 1000.0);
  std::printf("bound (evaluations x clocks per particle + pipeline depth) = %d x %d + %d = %d; this design is %.2fx it:\n"
              "  set-up %d + synchronous-gbest drains %d (L = %d cycles after each of the first %d of the I + N + 1 iterations)"
              " + final %d\n",
              evaluations, interval, C::eval_latency, bound, static_cast<double>(cycles) / bound,
              hls::setup_cycles(), drains, C::eval_latency, C::iterations, hls::kFinalCycles);
  std::printf("Verilator speed             %.3g cycles/s back to back, %.3g cycles/s in the closed loop (%s, %.2f s)\n",
              solve_rate, loop_rate, scn.c_str(), r.wall_s);
  if (auto f = p.str("json")) {
    std::ofstream os(*f);
    if (!os) throw std::runtime_error("cannot write " + *f);
    os << "{\"cycles_per_solve\": " << cycles << ", \"cycles_per_solve_model\": " << model
       << ", \"paper_cycles\": " << kPaperCycles << ", \"ratio_to_paper\": "
       << kPaperCycles / static_cast<double>(cycles) << ", \"bound_cycles\": " << bound
       << ", \"ratio_to_bound\": " << static_cast<double>(cycles) / bound
       << ", \"sim_cycles_per_s_solves\": " << solve_rate
       << ", \"sim_cycles_per_s_closed_loop\": " << loop_rate << "}\n";
    if (!os) throw std::runtime_error("error writing " + *f);
  }
  return 0;
}

}  // namespace
}  // namespace tva

int main(int argc, char** argv) { return tva::cli::run_main("tva_bench_rtl", argc, argv, tva::run); }
