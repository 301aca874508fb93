// tva_report: every scenario of tb/scenario.cpp with every allocator, the allocator-quality
// evaluation, and report.json + report.md + per-run trace and request CSVs in one directory.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "alloc/csim_quality.hpp"
#include "alloc/cycle_model.hpp"
#include "alloc/quality.hpp"
#include "alloc/request_io.hpp"
#include "common_opts.hpp"
#include "report.hpp"
#include "trace_io.hpp"
#ifdef TVA_HAVE_RTL
#include "rtl/rtl_allocator.hpp"
#endif

#ifndef TVA_DEFAULT_REPORT_DIR
#define TVA_DEFAULT_REPORT_DIR "report"
#endif

namespace {

namespace fs = std::filesystem;

void write_text(const fs::path& f, const std::string& s) {
  std::ofstream os(f);
  if (!os) throw std::runtime_error("cannot write '" + f.string() + "'");
  os << s;
  if (!os) throw std::runtime_error("error while writing '" + f.string() + "'");
}

// The scenario whose requests make "allocator_quality_critical" and whose results are held
// against the paper's claims (tb/scenario.cpp).
constexpr const char* kCriticalScenario = tva::kTractionScenario;

// The critical driving condition against the paper's Section 5.2.2 (Fig. 5a): without control
// the slip goes beyond 0.3, with MPC allocation it stays within 0.02. Per critical scenario and
// allocator: max |kappa|, wheel-spin time, yaw stability, completion; and the paper's figures.
tva::Json critical_condition_json(const tva::Json& report) {
  using tva::Json;
  Json c = Json::object();
  Json paper = Json::object();
  paper["none_max_abs_kappa_beyond"] = 0.3;
  paper["mpc_max_abs_kappa_within"] = 0.02;
  c["paper"] = paper;
  const Json* scs = report.find("scenarios");
  Json runs = Json::object();
  for (const char* name : {kCriticalScenario, tva::kGripScenario}) {
    const Json* sc = scs ? scs->find(name) : nullptr;
    const Json* al = sc ? sc->find("allocators") : nullptr;
    if (!al || !al->members()) continue;
    Json sj = Json::object();
    for (const auto& [an, a] : *al->members()) {
      Json aj = Json::object();
      for (const char* k : {"max_abs_kappa", "spin_time_max_s", "slip_penalty_active_steps",
                            "demand_beyond_road_steps", "demand_beyond_road_first_s", "first_spin_s"}) {
        if (const Json* v = a.find(k)) aj[k] = v->as_number();
      }
      for (const char* k : {"yaw_stable", "completed", "aborted"}) {
        if (const Json* v = a.find(k)) aj[k] = v->as_bool();
      }
      if (const Json* v = a.find("max_abs_kappa")) {
        aj["within_paper_mpc_range"] = v->as_number() <= 0.02;
        aj["beyond_paper_none_figure"] = v->as_number() > 0.3;
      }
      sj[an] = aj;
    }
    runs[name] = sj;
  }
  c["runs"] = runs;
  return c;
}

tva::Json quality_section(const tva::QualityReport& q) {
  tva::Json j = tva::Json::object();
  for (const tva::QualityField& f : tva::quality_fields(q)) j[f.key] = f.value;
  return j;
}

int run(int argc, char** argv) {
  using namespace tva;
  cli::Parser p("tva_report",
                "Runs every scenario (the paper's dlc_mu0.8_80kmh and dlc_mu0.3_60kmh, and the\n"
                "critical condition's traction, grip and climb) with the allocators none, sca,\n"
                "mpc_golden, mpc_csim (the fixed-point C simulation) and mpc_exact (unless\n"
                "--no-exact), the Verilated RTL top in the loop (mpc_rtl_core, compared with\n"
                "mpc_csim step by step; unless --no-rtl) and the board over the serial link\n"
                "(mpc_rtl; unless --no-link), evaluates the PSO against the exact optimum on the\n"
                "recorded mpc_golden requests and the fixed-point allocator against the golden\n"
                "PSO on the requests of every run, and\n"
                "writes report.json, report.md, trace_<scenario>_<allocator>.csv and\n"
                "requests_<scenario>_<allocator>.csv. Plots: scripts/plot_report.py --report DIR.");
  p.flag("help", "this text");
  p.option("out", "DIR", std::string("output directory (default ") + TVA_DEFAULT_REPORT_DIR + ")");
  p.flag("no-exact", "leave out the mpc_exact runs");
  p.flag("no-rtl", "leave out the RTL-in-the-loop runs (mpc_rtl_core, the \"rtl\" section)");
  p.option("quality-instances", "N",
           "requests for the allocator-quality section: a block of N/2 from each scenario's "
           "mpc_golden run (default: all of them)");
  p.flag("no-quality", "leave out the allocator-quality and fixed-point sections");
  p.flag("link-quick", "link section: a 1.5 s bit-error run instead of the whole manoeuvre");
  p.flag("no-link", "leave out the board over the serial link (mpc_rtl, the \"link\" section)");
  cli::add_pso_options(p);
  p.parse(argc, argv);
  if (p.has("help")) {
    std::cout << p.help();
    return 0;
  }
  const fs::path out = p.str("out").value_or(TVA_DEFAULT_REPORT_DIR);
  fs::create_directories(out);
  const PsoConfig pso = cli::pso_from(p);
  const auto n_quality =
      static_cast<std::size_t>(p.integer("quality-instances", 2, 1000000).value_or(0));
  std::vector<std::string> allocators{"none", "sca", "mpc_golden", "mpc_csim"};
  if (!p.has("no-exact")) allocators.push_back("mpc_exact");

  const VehicleParams vp{};
  Json report = Json::object();
  Json scs = Json::object();
  std::vector<std::vector<AllocRequest>> per_scenario;
  std::vector<std::vector<AllocRequest>> every_run;  // requests of every run, for fixed_point
  std::vector<std::vector<TraceRow>> golden_traces;
  std::vector<std::string> golden_names;
  std::vector<double> dlc_entry;
  Json rtl_runs = Json::object();
#ifdef TVA_HAVE_RTL
  Json link_runs = Json::object();
  std::vector<link::LinkStats> link_fast;
#endif
  std::uint64_t rtl_cycles = 0, rtl_cycles_min = 0, rtl_cycles_max = 0;
  std::size_t rtl_steps = 0, rtl_mismatched = 0;
  double rtl_wall = 0.0;
  bool rtl_lengths_differ = false;
  for (const Scenario& sc : standard_scenarios()) {
    Json sj = scenario_json(sc, DlcCourse(vp, sc.dlc_entry_x));
    std::vector<TraceRow> csim_trace;
    for (const std::string& a : allocators) {
      const std::string label = sc.name + "/" + a;
      const RunResult r = run_one(sc, a, pso, ControlParams{}, true,
                                  [&](int k, int n) { cli::progress_line(label, k, n); });
      const std::string trace = "trace_" + sc.name + "_" + a + ".csv";
      const std::string reqs = "requests_" + sc.name + "_" + a + ".csv";
      write_trace_csv((out / trace).string(), r.trace);
      save_requests((out / reqs).string(), r.requests);
      every_run.push_back(r.requests);
      Json aj = metrics_json(r.metrics);
      aj["trace"] = trace;
      aj["requests"] = reqs;
      aj["wall_s"] = r.wall_s;
      if (a == "mpc_golden") {
        aj["particles"] = pso.particles;
        aj["iterations"] = pso.iterations;
        aj["pattern_iterations"] = pso.pattern_iterations;
        per_scenario.push_back(r.requests);
        golden_names.push_back(sc.name);
        golden_traces.push_back(r.trace);
        dlc_entry.push_back(sc.dlc_entry_x);
      }
      if (a == "mpc_csim") csim_trace = r.trace;
      sj["allocators"][a] = aj;
      std::fprintf(stderr, "  J1e %.4g J2e %.4g J3e %.4g max|beta| %.2f deg  %s  (%.2f s)\n",
                   r.metrics.j1e, r.metrics.j2e, r.metrics.j3e, r.metrics.max_abs_beta_deg,
                   r.metrics.verdict.c_str(), r.wall_s);
    }
#ifdef TVA_HAVE_RTL
    if (!p.has("no-rtl")) {
      // The RTL top in the loop, called directly: its torques against mpc_csim's, step by step.
      const std::string label = sc.name + "/mpc_rtl_core";
      rtl::RtlAllocator core;
      const RunResult r = run_with(sc, core, ControlParams{}, false,
                                   [&](int k, int n) { cli::progress_line(label, k, n); });
      const std::string trace = "trace_" + sc.name + "_mpc_rtl_core.csv";
      write_trace_csv((out / trace).string(), r.trace);
      Json aj = metrics_json(r.metrics);
      aj["trace"] = trace;
      aj["wall_s"] = r.wall_s;
      sj["allocators"]["mpc_rtl_core"] = aj;
      const TorqueComparison c = compare_torques(r.trace, csim_trace);
      Json rj = Json::object();
      rj["steps_compared"] = static_cast<double>(c.steps_compared);
      rj["steps_mismatched"] = static_cast<double>(c.steps_mismatched);
      rj["first_mismatch_step"] = static_cast<double>(c.first_mismatch);
      rj["solves"] = static_cast<double>(core.solves());
      rj["cycles"] = static_cast<double>(core.total_cycles());
      rj["sim_cycles_per_s"] = static_cast<double>(core.total_cycles()) / r.wall_s;
      rtl_runs[sc.name] = rj;
      rtl_steps += c.steps_compared;
      rtl_mismatched += c.steps_mismatched;
      rtl_lengths_differ = rtl_lengths_differ || c.length_differs;
      rtl_cycles += core.total_cycles();
      rtl_wall += r.wall_s;
      rtl_cycles_min = rtl_cycles_min == 0 ? core.min_cycles() : std::min(rtl_cycles_min, core.min_cycles());
      rtl_cycles_max = std::max(rtl_cycles_max, core.max_cycles());
      std::fprintf(stderr, "  rtl vs csim: %zu steps, %zu mismatched; %llu cycles per solve; %.3g cycles/s\n",
                   c.steps_compared, c.steps_mismatched,
                   static_cast<unsigned long long>(core.max_cycles()),
                   static_cast<double>(core.total_cycles()) / r.wall_s);
    }
    if (!p.has("no-rtl") && !p.has("no-link")) {
      // The board top over the virtual RS232 line at 921,600 baud, bit by bit (mpc_rtl).
      const std::string label = sc.name + "/mpc_rtl";
      auto link = make_link_allocator(hls::link::kBaudFast);
      const RunResult r = run_with(sc, *link, ControlParams{}, false,
                                   [&](int k, int n) { cli::progress_line(label, k, n); });
      const std::string trace = "trace_" + sc.name + "_mpc_rtl.csv";
      write_trace_csv((out / trace).string(), r.trace);
      Json aj = metrics_json(r.metrics);
      aj["trace"] = trace;
      aj["wall_s"] = r.wall_s;
      sj["allocators"]["mpc_rtl"] = aj;
      const TorqueComparison c = compare_torques(r.trace, csim_trace);
      Json lj = link_stats_json(link->stats());
      lj["steps_compared"] = static_cast<double>(c.steps_compared);
      lj["steps_mismatched"] = static_cast<double>(c.steps_mismatched + (c.length_differs ? 1 : 0));
      lj["first_mismatch_step"] = static_cast<double>(c.first_mismatch);
      link_runs[sc.name] = lj;
      link_fast.push_back(link->stats());
      std::fprintf(stderr, "  link vs csim: %zu steps, %zu mismatched; loop %.1f us; fallbacks %llu\n",
                   c.steps_compared, c.steps_mismatched,
                   link->stats().latency_us_mean(),
                   static_cast<unsigned long long>(link->stats().fallbacks()));
    }
#endif
    scs[sc.name] = sj;
  }
  report["scenarios"] = scs;
#ifdef TVA_HAVE_RTL
  if (!link_fast.empty()) {
    report["link"] = link_section(link_fast, link_runs, p.has("link-quick"),
                                  [&](const std::string& label, int k, int n) { cli::progress_line(label, k, n); });
  }
#endif
  if (rtl_steps > 0) {
    Json rj = Json::object();
    rj["allocator"] = "mpc_rtl_core";
    rj["cycles_per_solve"] = static_cast<double>(rtl_cycles_max);
    rj["cycles_per_solve_min"] = static_cast<double>(rtl_cycles_min);
    rj["cycles_per_solve_model"] = hls::solve_cycles();
    rj["steps_compared"] = static_cast<double>(rtl_steps);
    rj["steps_mismatched"] = static_cast<double>(rtl_mismatched + (rtl_lengths_differ ? 1 : 0));
    rj["sim_cycles_per_s"] = static_cast<double>(rtl_cycles) / rtl_wall;
    rj["runs"] = rtl_runs;
    report["rtl"] = rj;
  }

  if (!p.has("no-quality")) {
    // Every recorded mpc_golden request of both runs, in order (the PSO's warm start needs the
    // sequence). With --quality-instances N, a contiguous block of N / 2 requests per scenario
    // starting 10 m before the lane-change entry (the demanding part of the run).
    std::vector<AllocRequest> sample;
    for (std::size_t s = 0; s < per_scenario.size(); ++s) {
      const auto& rs = per_scenario[s];
      std::size_t first = 0, take = rs.size();
      if (n_quality > 0) {
        take = std::min(rs.size(), (n_quality + per_scenario.size() - 1) / per_scenario.size());
        const auto& tr = golden_traces[s];
        while (first < tr.size() && tr[first].x < dlc_entry[s] - 10.0) ++first;
        first = std::min(first, rs.size() - take);
      }
      sample.insert(sample.end(), rs.begin() + static_cast<std::ptrdiff_t>(first),
                    rs.begin() + static_cast<std::ptrdiff_t>(first + take));
    }
    const QualityReport q = evaluate_quality(
        sample, vp, MpcConfig{}, pso, ExactConfig{},
        [&](std::size_t k, std::size_t n) {
          if (k % 50 == 0 || k == n) {
            cli::progress_line("allocator_quality", static_cast<int>(k), static_cast<int>(n));
          }
        });
    report["allocator_quality"] = quality_section(q);

    // The same on the critical condition's requests alone (the traction scenario's mpc_golden
    // run, in order): where the slip penalty acts.
    for (std::size_t s = 0; s < per_scenario.size(); ++s) {
      if (golden_names[s] != kCriticalScenario) continue;
      const QualityReport qc = evaluate_quality(
          per_scenario[s], vp, MpcConfig{}, pso, ExactConfig{},
          [&](std::size_t k, std::size_t n) {
            if (k % 50 == 0 || k == n) {
              cli::progress_line("allocator_quality_critical", static_cast<int>(k), static_cast<int>(n));
            }
          });
      Json cj = quality_section(qc);
      cj["scenario"] = golden_names[s];
      report["allocator_quality_critical"] = cj;
    }

    // Fixed point against the golden PSO on the requests of every closed-loop run (each run's
    // sequence replayed in order through fresh allocators, so the warm starts are as in a loop).
    const hls::FixedPointQuality f =
        hls::evaluate_fixed_point(every_run, [&](std::size_t k, std::size_t n) {
          if (k % 250 == 0 || k == n) {
            cli::progress_line("fixed_point", static_cast<int>(k), static_cast<int>(n));
          }
        });
    Json fx = Json::object();
    fx["instances"] = static_cast<double>(f.instances);
    fx["runs"] = static_cast<double>(every_run.size());
    fx["cost_gap_vs_golden_median_pct"] = f.gap_median_pct;
    fx["cost_gap_vs_golden_p99_pct"] = f.gap_p99_pct;
    fx["cost_gap_vs_golden_max_pct"] = f.gap_max_pct;
    fx["cost_gap_vs_golden_min_pct"] = f.gap_min_pct;
    fx["max_abs_torque_nm"] = f.max_abs_torque;
    fx["max_sum_error_nm"] = f.max_sum_error;
    fx["cycles_per_solve_model"] = f.cycles_per_solve_model;
    report["fixed_point"] = fx;
  }
  // The project's acceptance criteria on mu = 0.3 (tests/tb/test_closed_loop.cpp).
  // (report["scenarios"] is looked up again: adding members to `report` may move it.)
  if (const Json* lo = report.find("scenarios")->find("dlc_mu0.3_60kmh")) {
    const Json& al = *lo->find("allocators");
    auto m = [&](const char* a, const char* k) { return al.find(a)->find(k); };
    Json acc = Json::object();
    acc["none_loses_yaw_stability"] = !m("none", "yaw_stable")->as_bool();
    acc["sca_completes"] = m("sca", "completed")->as_bool();
    acc["mpc_golden_completes"] = m("mpc_golden", "completed")->as_bool();
    for (const char* k : {"J1e", "J2e", "J3e"}) {
      acc[std::string("mpc_golden_lower_") + k] =
          m("mpc_golden", k)->as_number() < m("sca", k)->as_number();
    }
    report["acceptance_mu0.3"] = acc;
  }
  report["critical_condition"] = critical_condition_json(report);
  Json& notes = report["notes"];
  notes = Json::array();
  notes.push_back(std::string("mpc_exact: ") +
                  (p.has("no-exact") ? "left out (--no-exact)"
                                     : "NLopt SLSQP optimum of the same MPC cost, an extra line"));
  notes.push_back(std::string(
      "Why mpc_golden gains about 1 % over sca, not the paper's 47 / 41 / 86 %: with the paper's "
      "weights in kNm, the tracking term along the yaw differential (q (0.96 d / Re)^2, about "
      "1.9e5 per kNm^2) outweighs the torque-rate term (s0 = 1050 per kNm^2) about 180 to 1, so "
      "the MPC follows Mz_ref almost as closely as the pseudo-inverse and its torques take the "
      "same course; the sca here is an ideal pseudo-inverse that keeps the sum, fed a smooth, "
      "noise-free Mz_ref; the wheels stay near the friction limit only at the peaks (max |kappa| "
      "0.015 with sca on mu = 0.3), so the slip penalty, the paper's lever on low friction, acts "
      "rarely; and the upper controller's integral action makes up for tracking differences."));
  notes.push_back(std::string(
      "mpc_golden against mpc_exact: the PSO's J3e is above the exact optimum's by the torque "
      "noise that a 1,040-evaluation swarm leaves in the flat directions of the cost (front/rear "
      "and diagonal splits, where only r0 and s0 act)."));
  {
    std::ofstream os(out / "report.json");
    if (!os) throw std::runtime_error("cannot write '" + (out / "report.json").string() + "'");
    report.write(os);
    os << '\n';
  }
  write_text(out / "report.md", report_markdown(report));
  std::printf("report: %s\n", (out / "report.md").string().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return tva::cli::run_main("tva_report", argc, argv, run); }
