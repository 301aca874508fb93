// Running scenario x allocator combinations and turning them into report.json / report.md.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "alloc/allocator.hpp"
#include "alloc/mpc_config.hpp"
#include "closed_loop.hpp"
#include "json.hpp"
#include "metrics.hpp"
#ifdef TVA_HAVE_RTL
#include "line_model.hpp"
#include "link_client.hpp"
#endif

namespace tva {

// Allocator by name: make_allocator()'s (none, sca, mpc_golden, mpc_exact), with the PSO settings
// for "mpc_golden", "mpc_csim", the fixed-point C simulation of hls/alloc, and (when the RTL is
// built, TVA_HAVE_RTL) "mpc_rtl_core", the Verilated RTL top called directly, and "mpc_rtl", the
// Verilated board top over the virtual RS232 line at 921,600 baud.
// `mc`: the MPC cost of mpc_golden and mpc_exact (the fixed-point and RTL allocators have the
// one of mpc_config.hpp compiled in).
std::unique_ptr<Allocator> make_allocator_with(const std::string& name, const VehicleParams& vp,
                                               const PsoConfig& pso, const MpcConfig& mc = {});

#ifdef TVA_HAVE_RTL
// "mpc_rtl" at any of the board's baud rates, with line faults in either direction.
std::unique_ptr<link::LinkAllocator> make_link_allocator(long long baud,
                                                         const link::LineFaults& h2b = {},
                                                         const link::LineFaults& b2h = {},
                                                         const std::string& fst_path = {});
// The counters of a link allocator as JSON (requests, answered, timeouts, refused, stale,
// bad_frames, long_requests, fallbacks, loop_latency_us_min/mean/max).
Json link_stats_json(const link::LinkStats& s);
// report.json "link": frame sizes, frame times and measured loop latencies at 921,600 baud (from
// `fast`, the fault-free mpc_rtl runs) and at 115,200 baud (a short run made here), and the mu = 0.3
// manoeuvre at a bit-error rate of 1e-4 in both directions (the whole run, or 1.5 s if quick).
Json link_section(const std::vector<link::LinkStats>& fast, const Json& fast_runs, bool quick,
                  const std::function<void(const std::string&, int, int)>& progress);
#endif

struct RunResult {
  Scenario scenario;
  std::string allocator;
  Metrics metrics;
  std::vector<TraceRow> trace;
  std::vector<AllocRequest> requests;  // filled when asked for
  Wheels tc_initial{};
  bool stopped = false;
  std::string aborted;                 // ClosedLoop::aborted()
  double wall_s = 0.0;                 // run time of the closed loop [s]
};

// One closed-loop run. Steering compensation is on except for "none" (see LoopOptions).
RunResult run_one(const Scenario& sc, const std::string& allocator, const PsoConfig& pso = {},
                  const ControlParams& cp = {}, bool record_requests = false,
                  const std::function<void(int, int)>& progress = {}, const MpcConfig& mc = {});

// The same closed loop on an allocator the caller owns (to read its state afterwards).
RunResult run_with(const Scenario& sc, Allocator& alloc, const ControlParams& cp = {},
                   bool record_requests = false, const std::function<void(int, int)>& progress = {});

// Step-by-step comparison of the commanded torques of two runs (bit-exact: the torques of the
// fixed-point allocators are exact dyadic values).
struct TorqueComparison {
  std::size_t steps_compared = 0, steps_mismatched = 0;
  long long first_mismatch = -1;  // step index, -1: none
  bool length_differs = false;
};
TorqueComparison compare_torques(const std::vector<TraceRow>& a, const std::vector<TraceRow>& b);

// {"mu", "speed_kmh", "grade", ..., "course": {lanes, cones}, "allocators": {}} for a scenario.
Json scenario_json(const Scenario& sc, const DlcCourse& course);

// Improvement of b over a in percent: 100 (a - b) / a (positive: b is better).
double improvement_pct(double a, double b);

// The paper's Table 2 (MPCA over SCA): J1e, J2e, J3e improvement ratios [%].
inline constexpr double kPaperImprovementJ1 = 47.0;
inline constexpr double kPaperImprovementJ2 = 41.0;
inline constexpr double kPaperImprovementJ3 = 86.0;

// report.md from the report JSON (tva_report's). PNG names are those plot_report.py writes.
std::string report_markdown(const Json& report);

}  // namespace tva
