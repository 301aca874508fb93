// tva_sim: one scenario with one allocator; prints the metrics (and optionally writes the
// trace, the allocation requests and the metrics as JSON).
#include <cstdio>
#include <fstream>
#include <memory>
#include <iostream>

#ifdef TVA_HAVE_RTL
#include "link/protocol.hpp"
#include "rtl/rtl_allocator.hpp"
#endif
#include "alloc/request_io.hpp"
#include "common_opts.hpp"
#include "report.hpp"
#include "trace_io.hpp"

namespace {

int run(int argc, char** argv) {
  using namespace tva;
  cli::Parser p("tva_sim",
                "Runs one closed-loop scenario (driver, reference model, upper controller,\n"
                "allocator, plant) and prints the metrics of eqs. (26)-(28) and the verdicts.\n"
                "Start from a named scenario and/or set the road and speed yourself.");
  p.flag("help", "this text");
  p.option("scenario", "NAME", "dlc_mu0.8_80kmh, dlc_mu0.3_60kmh, dlc_mu0.3_60kmh_traction, "
                               "dlc_mu0.3_60kmh_grip or dlc_mu0.8_80kmh_climb (default: custom, mu 0.8, 80 km/h, flat)");
  p.option("mu", "MU", "road friction coefficient (0, 1.5]");
  p.option("speed-kmh", "V", "initial and target speed [km/h]");
  p.option("grade", "G", "grade after the slope start, tan(theta) (0.17 = 17 %)");
  p.option("slope-start", "X", "X position where the grade begins [m] (default 200)");
  p.option("duration", "T", "simulated time [s] (default 15)");
  p.option("pedal", "P", "driver's pedal position in [0, 1] (drive demand P x 4 Te_max; 0: the "
                         "speed controller holds the speed)");
  p.option("pedal-grip", "S", "pedal position asking S times the road's traction mu M g Re");
  p.option("pedal-from", "X", "X position where the pedal is pressed [m] (default 0)");
  p.option("pedal-to", "X", "X position where the pedal is released [m] (default: never)");
  p.option("allocator", "NAME",
           "none, sca, mpc_golden (default), mpc_exact, mpc_csim (fixed-point C simulation), "
           "mpc_rtl_core (the Verilated RTL top, when built), mpc_rtl (the Verilated board over "
           "the virtual RS232 line at 921,600 baud) or mpc_serial:DEVICE[@BAUD] (a board, or "
           "tva_pty_serve, on a serial device)");
  p.option("fst", "OUT.fst", "with mpc_rtl_core or mpc_rtl: write an FST trace of every clock (GTKWave)");
  cli::add_pso_options(p);
  cli::add_weight_options(p);
  cli::add_control_options(p);
  p.option("trace", "OUT.csv", "write the per-period trace");
  p.option("requests", "OUT.csv", "write every AllocRequest (golden/alloc/request_io.hpp format)");
  p.option("json", "OUT", "write the metrics as JSON");
  p.flag("quiet", "no progress line");
  p.parse(argc, argv);
  if (p.has("help")) {
    std::cout << p.help();
    return 0;
  }
  Scenario sc;
  if (auto s = p.str("scenario")) sc = scenario_by_name(*s);
  if (auto v = p.num("mu", 1e-3, 1.5)) sc.mu = *v;
  if (auto v = p.num("speed-kmh", 5.0, 200.0)) sc.speed_kmh = *v;
  if (auto v = p.num("grade", -0.6, 0.6)) sc.grade = *v;
  if (auto v = p.num("slope-start", -1e6, 1e6)) sc.slope_start_x = *v;
  if (auto v = p.num("duration", 0.01, 600.0)) sc.duration = *v;
  if (p.has("pedal") && p.has("pedal-grip")) {
    throw std::runtime_error("--pedal and --pedal-grip exclude each other");
  }
  if (auto v = p.num("pedal", 0.0, 1.0)) sc.pedal.position = *v;
  if (auto v = p.num("pedal-grip", 0.0, 10.0)) sc.pedal.position = grip_pedal(sc.mu, *v);
  if (auto v = p.num("pedal-from", -1e6, 1e6)) sc.pedal.from_x = *v;
  if (auto v = p.num("pedal-to", -1e6, 1e6)) sc.pedal.to_x = *v;
  if (!p.has("scenario") && (p.has("mu") || p.has("speed-kmh") || p.has("grade") ||
                             p.has("pedal") || p.has("pedal-grip"))) {
    sc.name = "custom";
  }
  sc.validate();
  // Fail on an unwritable output before the run, not after it.
  for (const char* o : {"trace", "requests", "json"}) {
    if (auto f = p.str(o)) {
      std::ofstream probe(*f);
      if (!probe) throw std::runtime_error("cannot write '" + *f + "' (--" + o + ")");
    }
  }
  const std::string alloc = p.str("allocator").value_or("mpc_golden");
  const PsoConfig pso = cli::pso_from(p);
  const MpcConfig mpc = cli::mpc_from(p);
  if (cli::has_weight_options(p) && alloc != "mpc_golden" && alloc != "mpc_exact") {
    throw std::runtime_error("--q, --r0, --s0, --p-scale and --w-slip need --allocator mpc_golden or "
                             "mpc_exact (the fixed-point and RTL allocators have the weights of "
                             "golden/alloc/mpc_config.hpp compiled in)");
  }
  const bool quiet = p.has("quiet");
  const std::string label = sc.name + "/" + alloc;
  const auto progress = [&](int k, int n) {
    if (!quiet) cli::progress_line(label, k, n);
  };
  if (p.has("fst") && alloc != "mpc_rtl_core" && alloc != "mpc_rtl") {
    throw std::runtime_error("--fst needs --allocator mpc_rtl_core or mpc_rtl");
  }
  std::unique_ptr<Allocator> owned;
#ifdef TVA_HAVE_RTL
  if (auto f = p.str("fst")) {
    if (alloc == "mpc_rtl") {
      owned = make_link_allocator(hls::link::kBaudFast, {}, {}, *f);
    } else {
      owned = std::make_unique<rtl::RtlAllocator>(*f);
    }
  }
#else
  if (alloc == "mpc_rtl_core" || alloc == "mpc_rtl") {
    throw std::runtime_error(alloc + ": this build has no RTL (TVA_BUILD_RTL=OFF)");
  }
#endif
  const RunResult r = owned ? run_with(sc, *owned, cli::control_from(p), p.has("requests"), progress)
                            : run_one(sc, alloc, pso, cli::control_from(p), p.has("requests"), progress, mpc);
  const Metrics& m = r.metrics;
  std::printf("scenario %s: mu %.2f, %.0f km/h, grade %.1f %% from %.0f m, %.1f s\n",
              sc.name.c_str(), sc.mu, sc.speed_kmh, 100 * sc.grade, sc.slope_start_x,
              sc.duration);
  std::printf("allocator %s%s\n", alloc.c_str(),
              alloc == "mpc_golden"
                  ? (" (" + std::to_string(pso.particles) + " particles x " +
                     std::to_string(pso.iterations) + " iterations + " +
                     std::to_string(pso.pattern_iterations) + " pattern iterations)").c_str()
                  : "");
  std::printf("  J1e %.6g  J2e %.6g  J3e %.6g\n", m.j1e, m.j2e, m.j3e);
  std::printf("  max|beta| %.2f deg  max|kappa| %.3f  max|e_gamma| %.3f rad/s\n",
              m.max_abs_beta_deg, m.max_abs_kappa, m.max_abs_e_gamma);
  std::printf("  wheel spin (|kappa| past the force peak %.3f / %.3f front / rear) FL %.2f FR %.2f "
              "RL %.2f RR %.2f s;  slip penalty active in %d periods\n",
              m.kappa_peak[0], m.kappa_peak[2], m.spin_time_s[0], m.spin_time_s[1],
              m.spin_time_s[2], m.spin_time_s[3], m.slip_penalty_active_steps);
  std::printf("  drive demand beyond the road's traction limit in %d periods (first at %.2f s); first wheel spin at %.2f s (-1: none)\n",
              m.demand_beyond_road_steps, m.demand_beyond_road_first_s, m.first_spin_s);
  std::printf("  energy drive %.1f kJ  net %.1f kJ\n", m.energy_drive_kj, m.energy_net_kj);
  std::printf("  cone hits %d  lane excess %.2f m  max lateral dev %.2f m  max heading err "
              "%.1f deg\n",
              m.cone_hits, m.max_lane_excess_m, m.max_lateral_dev_m, m.max_heading_err_deg);
  std::printf("  speed min %.1f final %.1f km/h\n", m.min_speed_kmh, m.final_speed_kmh);
  std::printf("  completed: %s (%s)\n", m.completed ? "yes" : "no", m.verdict.c_str());
  std::printf("  yaw stable: %s (max|beta| %.2f deg vs bound atan(0.02 mu g) = %.2f deg)\n",
              m.yaw_stable ? "yes" : "no", m.max_abs_beta_deg, m.beta_bound_deg);
  std::printf("  run time %.2f s\n", r.wall_s);
  if (auto f = p.str("trace")) write_trace_csv(*f, r.trace);
  if (auto f = p.str("requests")) save_requests(*f, r.requests);
  if (auto f = p.str("json")) {
    Json j = metrics_json(m);
    j["scenario"] = sc.name;
    j["allocator"] = alloc;
    j["mu"] = sc.mu;
    j["speed_kmh"] = sc.speed_kmh;
    j["wall_s"] = r.wall_s;
    std::ofstream os(*f);
    if (!os) throw std::runtime_error("cannot write '" + *f + "'");
    j.write(os);
    os << '\n';
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return tva::cli::run_main("tva_sim", argc, argv, run); }
