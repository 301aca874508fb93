#include "report.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <array>
#include <sstream>

#include "alloc/csim_allocator.hpp"
#include "alloc/cycle_model.hpp"
#include "alloc/mpc_allocators.hpp"
#include "link/protocol.hpp"
#include "link_client.hpp"
#include "serial_transport.hpp"
#ifdef TVA_HAVE_RTL
#include "rtl/board_transport.hpp"
#include "rtl/rtl_allocator.hpp"
#endif
#include "trace_io.hpp"

namespace tva {

std::unique_ptr<Allocator> make_allocator_with(const std::string& name, const VehicleParams& vp,
                                               const PsoConfig& pso, const MpcConfig& mc) {
  if (name == "mpc_golden") return std::make_unique<MpcGoldenAllocator>(vp, mc, pso);
  if (name == "mpc_exact") return std::make_unique<MpcExactAllocator>(vp, mc);
  // The fixed-point C simulation has the one configuration of hls/alloc/config.hpp.
  if (name == "mpc_csim") return std::make_unique<hls::CsimAllocator>();
#ifdef TVA_HAVE_RTL
  // The Verilated RTL top, called directly (no serial link).
  if (name == "mpc_rtl_core") return std::make_unique<rtl::RtlAllocator>();
  // The Verilated board top behind the virtual RS232 line at 921,600 baud, bit by bit.
  if (name == "mpc_rtl") return make_link_allocator(hls::link::kBaudFast);
#endif
  // The board on a serial device (a real board, or tva_pty_serve's pty):
  // "mpc_serial:<device>[@<baud>]", default 921,600 baud.
  if (name.rfind("mpc_serial:", 0) == 0) {
    std::string dev = name.substr(11);
    long long baud = hls::link::kBaudFast;
    if (const auto at = dev.rfind('@'); at != std::string::npos) {
      baud = std::stoll(dev.substr(at + 1));
      dev = dev.substr(0, at);
    }
    if (dev.empty()) throw std::invalid_argument("mpc_serial: no device (mpc_serial:/dev/ttyUSB0@921600)");
    // Wall-clock deadline: a real board answers within the nominal loop time, so twice that plus
    // 5 ms for the operating system's serial driver; a pseudo-terminal is served by the
    // simulated board (tva_pty_serve), about 100 times slower than real time: 2 s.
    const bool pty = dev.rfind("/dev/pts/", 0) == 0;
    const double deadline_us = pty ? 2e6 : 2.0 * link::nominal_loop_us(baud) + 5000.0;
    return std::make_unique<link::LinkAllocator>(
        "mpc_serial", std::make_unique<link::SerialTransport>(dev, baud), deadline_us);
  }
  return make_allocator(name, vp);
}

#ifdef TVA_HAVE_RTL
std::unique_ptr<link::LinkAllocator> make_link_allocator(long long baud, const link::LineFaults& h2b,
                                                         const link::LineFaults& b2h,
                                                         const std::string& fst_path) {
  // Deadline: twice the nominal loop time (request, solve, response back to back).
  return std::make_unique<link::LinkAllocator>(
      "mpc_rtl", std::make_unique<rtl::SimBoardTransport>(baud, h2b, b2h, fst_path),
      2.0 * link::nominal_loop_us(baud));
}
#endif

#ifdef TVA_HAVE_RTL
Json link_stats_json(const link::LinkStats& s) {
  Json j = Json::object();
  j["requests"] = static_cast<double>(s.requests);
  j["answered"] = static_cast<double>(s.answered);
  j["fallbacks"] = static_cast<double>(s.fallbacks());
  j["timeouts"] = static_cast<double>(s.timeouts);
  j["refused"] = static_cast<double>(s.refused);
  j["stale"] = static_cast<double>(s.stale);
  j["bad_frames"] = static_cast<double>(s.bad_frames);
  j["long_requests"] = static_cast<double>(s.long_requests);
  if (s.latency_count > 0) {
    j["loop_latency_us_min"] = s.latency_us_min;
    j["loop_latency_us_mean"] = s.latency_us_mean();
    j["loop_latency_us_max"] = s.latency_us_max;
  }
  return j;
}

namespace {

Json link_rate_json(long long baud, const std::vector<link::LinkStats>& runs) {
  namespace hl = hls::link;
  // The board's UART runs at 50 MHz / clocks_per_bit(baud), the host's at the same rate (the
  // line model): one character takes kBitsPerChar of those bits.
  const int cpb = hl::clocks_per_bit(baud);
  const double char_us = 1e6 * hl::kBitsPerChar * cpb / static_cast<double>(hl::kBoardClockHz);
  Json j = Json::object();
  j["baud"] = static_cast<double>(baud);
  j["clocks_per_bit"] = cpb;
  j["baud_actual"] = static_cast<double>(hl::kBoardClockHz) / cpb;
  j["request_bytes"] = hl::kRequestFrameBytes;
  j["request_bytes_with_tprev"] = hl::kRequestTprevFrameBytes;
  j["response_bytes"] = hl::kResponseFrameBytes;
  j["frame_time_us"] = hl::kRequestFrameBytes * char_us;
  j["response_frame_time_us"] = hl::kResponseFrameBytes * char_us;
  j["solve_us"] = 1e6 * hls::solve_cycles() / static_cast<double>(hl::kBoardClockHz);
  j["header_bytes"] = hl::kHeaderBytes;
  j["bytes_during_solve"] = hl::kBytesDuringSolve;
  j["char_time_us"] = char_us;
  // The character-time limit of one loop: both frames back to back, nothing else.
  j["frames_time_us"] = (hl::kRequestFrameBytes + hl::kResponseFrameBytes) * char_us;
  j["control_period_us"] = 1e6 * MpcConfig{}.ts;
  double lo = 0, hi = 0, sum = 0;
  std::uint64_t n = 0;
  for (const auto& s : runs) {
    if (s.latency_count == 0) continue;
    lo = n == 0 ? s.latency_us_min : std::min(lo, s.latency_us_min);
    hi = std::max(hi, s.latency_us_max);
    sum += s.latency_us_sum;
    n += s.latency_count;
  }
  if (n > 0) {
    // The loop latency of a normal (short) request is the minimum: every short exchange takes the
    // same number of clocks; the maximum is the long request (t_prev carried).
    j["loop_latency_us"] = lo;
    j["loop_latency_us_max"] = hi;
    j["loop_latency_us_mean"] = sum / static_cast<double>(n);
    j["exchanges"] = static_cast<double>(n);
    j["share_of_control_period_pct"] = 100.0 * lo / (1e6 * MpcConfig{}.ts);
  }
  return j;
}

}  // namespace

Json link_section(const std::vector<link::LinkStats>& fast, const Json& fast_runs, bool quick,
                  const std::function<void(const std::string&, int, int)>& progress) {
  namespace hl = hls::link;
  Json j = link_rate_json(hl::kBaudFast, fast);
  j["runs"] = fast_runs;
  // 115,200 baud: the first 0.3 s of the mu = 0.3 run (30 exchanges) measure the latency (the
  // first, long request among them).
  Scenario sc = scenario_by_name("dlc_mu0.3_60kmh");
  Scenario slow_sc = sc;
  slow_sc.duration = 0.3;
  auto slow = make_link_allocator(hl::kBaudSlow);
  run_with(slow_sc, *slow, ControlParams{}, false,
           [&](int k, int n) { progress("link 115200 baud", k, n); });
  // 3,000,000 baud (the board's third baud setting, 17 clocks per bit: 2.94 Mbaud), the same way.
  auto bringup = make_link_allocator(hl::kBaudBringUp);
  run_with(slow_sc, *bringup, ControlParams{}, false,
           [&](int k, int n) { progress("link 3000000 baud", k, n); });
  Json rates = Json::array();
  rates.push_back(link_rate_json(hl::kBaudSlow, {slow->stats()}));
  rates.push_back(link_rate_json(hl::kBaudFast, fast));
  rates.push_back(link_rate_json(hl::kBaudBringUp, {bringup->stats()}));
  j["rates"] = rates;
  // Bit errors at 1e-4 in both directions, in the critical driving condition (the slip penalty
  // acting, a lost answer replaced by sca's allocation, which spins wheels there).
  link::LineFaults f;
  f.bit_error_rate = 1e-4;
  f.seed = 7;
  link::LineFaults fb = f;
  fb.seed = 8;
  Scenario ber_sc = scenario_by_name(kTractionScenario);
  if (quick) ber_sc.duration = 1.5;
  auto ber = make_link_allocator(hl::kBaudFast, f, fb);
  const RunResult r = run_with(ber_sc, *ber, ControlParams{}, false,
                               [&](int k, int n) { progress("link bit errors 1e-4", k, n); });
  Json bj = link_stats_json(ber->stats());
  bj["bit_error_rate"] = f.bit_error_rate;
  bj["scenario"] = ber_sc.name;
  bj["duration_s"] = ber_sc.duration;
  bj["completed"] = r.metrics.completed;
  bj["yaw_stable"] = r.metrics.yaw_stable;
  bj["J1e"] = r.metrics.j1e;
  bj["max_abs_kappa"] = r.metrics.max_abs_kappa;
  bj["spin_time_max_s"] = r.metrics.spin_time_max_s;
  const auto ls = dynamic_cast<rtl::SimBoardTransport&>(ber->transport()).line().stats();
  bj["bits_flipped_to_board"] = static_cast<double>(ls.host_to_board.bits_flipped);
  bj["bits_flipped_to_host"] = static_cast<double>(ls.board_to_host.bits_flipped);
  j["bit_errors"] = bj;
  return j;
}
#endif

RunResult run_with(const Scenario& sc, Allocator& alloc, const ControlParams& cp,
                   bool record_requests, const std::function<void(int, int)>& progress) {
  const VehicleParams vp{};
  const std::string name(alloc.name());
  LoopOptions opt;
  opt.steering_compensation = name != "none";
  opt.record_requests = record_requests;
  ClosedLoop loop(sc, alloc, vp, cp, opt);
  const auto t0 = std::chrono::steady_clock::now();
  loop.run(progress);
  const auto t1 = std::chrono::steady_clock::now();
  RunResult r;
  r.scenario = sc;
  r.allocator = name;
  r.metrics = compute_metrics(loop, vp);
  r.trace = loop.trace();
  r.requests = loop.requests();
  r.tc_initial = loop.tc_initial();
  r.stopped = loop.stopped();
  r.aborted = loop.aborted();
  r.wall_s = std::chrono::duration<double>(t1 - t0).count();
  return r;
}

RunResult run_one(const Scenario& sc, const std::string& allocator, const PsoConfig& pso,
                  const ControlParams& cp, bool record_requests,
                  const std::function<void(int, int)>& progress, const MpcConfig& mc) {
  const VehicleParams vp{};
  std::unique_ptr<Allocator> alloc = make_allocator_with(allocator, vp, pso, mc);
  return run_with(sc, *alloc, cp, record_requests, progress);
}

TorqueComparison compare_torques(const std::vector<TraceRow>& a, const std::vector<TraceRow>& b) {
  TorqueComparison c;
  const std::size_t n = std::min(a.size(), b.size());
  c.steps_compared = n;
  c.length_differs = a.size() != b.size();
  for (std::size_t k = 0; k < n; ++k) {
    bool same = true;
    for (int i = 0; i < kWheels; ++i) same = same && a[k].tc[i] == b[k].tc[i];
    if (!same) {
      if (c.steps_mismatched == 0) c.first_mismatch = static_cast<long long>(k);
      ++c.steps_mismatched;
    }
  }
  return c;
}

Json scenario_json(const Scenario& sc, const DlcCourse& course) {
  Json j = Json::object();
  j["mu"] = sc.mu;
  j["speed_kmh"] = sc.speed_kmh;
  j["grade"] = sc.grade;
  j["slope_start_x"] = sc.slope_start_x;
  j["pedal_position"] = sc.pedal.position;
  j["pedal_torque_nm"] = sc.pedal.position * 4.0 * VehicleParams{}.te_max;
  j["pedal_from_x"] = sc.pedal.from_x;
  if (std::isfinite(sc.pedal.to_x)) j["pedal_to_x"] = sc.pedal.to_x;
  j["duration_s"] = sc.duration;
  j["ts"] = sc.ts;
  j["beta_bound_deg"] = beta_stability_bound(sc.mu) * 180.0 / 3.14159265358979323846;
  Json c = Json::object();
  c["x_entry"] = course.x_entry();
  c["x_exit"] = course.x_exit();
  Json lanes = Json::array();
  for (const Lane& l : course.lanes()) {
    Json lj = Json::object();
    lj["section"] = l.section;
    lj["x0"] = l.x0;
    lj["x1"] = l.x1;
    lj["y_centre"] = l.y_centre;
    lj["width"] = l.width;
    lanes.push_back(lj);
  }
  c["lanes"] = lanes;
  Json cones = Json::array();
  for (const Cone& k : course.cones()) {
    Json p = Json::array();
    p.push_back(k.x);
    p.push_back(k.y);
    cones.push_back(p);
  }
  c["cones"] = cones;
  j["course"] = c;
  j["allocators"] = Json::object();
  return j;
}

double improvement_pct(double a, double b) { return a != 0.0 ? 100.0 * (a - b) / a : 0.0; }

namespace {

std::string num(double v, const char* fmt = "%.4g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

double get(const Json& o, const char* k) {
  const Json* v = o.find(k);
  return v ? v->as_number() : NAN;
}
bool getb(const Json& o, const char* k) {
  const Json* v = o.find(k);
  return v && v->as_bool();
}
std::string gets(const Json& o, const char* k) {
  const Json* v = o.find(k);
  return v ? v->as_string() : std::string();
}
// "0 0 1.2 0.4": each wheel's time past its tyre's force peak [s]; "-" without the field.
std::string spin_cell(const Json& a) {
  const Json* v = a.find("spin_time_s");
  if (!v || !v->elements()) return "-";
  std::string s;
  for (const Json& e : *v->elements()) {
    if (!s.empty()) s.push_back(' ');
    s.append(num(e.as_number(), "%.2f"));
  }
  return s;
}

}  // namespace

std::string report_markdown(const Json& report) {
  std::ostringstream md;
  md << "# Closed-loop report: PSO-MPC torque allocation on the ISO 3888-1 double lane change\n\n";
  md << "Generated by `tva_report` (tb/). Scenarios of Section 5.2 of Zhao et al. (IET CTA 2015):"
        " 0-70 m straight, 70-180 m ISO 3888-1 double lane change, grade from 200 m; 15 s at"
        " Ts = 0.01 s. Metrics of eqs. (26)-(28): J1e = int(e_beta^2 + e_gamma^2) dt [rad^2/s],"
        " J2e = int(delta - delta_f)^2 dt [rad^2 s] (the driver's own steering),"
        " J3e = int sum_i (dTc_i/dt)^2 dt [Nm^2/s].\n\n";
  md << "Verdicts:\n\n"
        "- **completed**: the centre of gravity passes inside lanes 1, 3 and 5, |beta| never"
        " above 10 deg, heading error never above 30 deg, the exit line is reached and the run"
        " ends within 1 m of the centre-line. Cone hits are counted separately (cones inside"
        " the body outline, 4.25 m x vehicle width; 30 cones).\n"
        "- **yaw stable**: |beta| stays inside the Bosch ESP sideslip bound atan(0.02 mu g)"
        " (3.4 deg on mu = 0.3, 8.9 deg on mu = 0.8).\n\n";
  const Json* scs = report.find("scenarios");
  if (scs && scs->members()) {
    for (const auto& [name, sc] : *scs->members()) {
      md << "## " << name << "\n\n";
      md << "mu = " << num(get(sc, "mu")) << ", " << num(get(sc, "speed_kmh")) << " km/h, grade "
         << num(100.0 * get(sc, "grade")) << " % from X = " << num(get(sc, "slope_start_x"))
         << " m, yaw-stability bound |beta| <= " << num(get(sc, "beta_bound_deg"), "%.2f")
         << " deg";
      if (get(sc, "pedal_position") > 0.0) {
        md << "; drive demand from the pedal: " << num(100.0 * get(sc, "pedal_position"), "%.1f")
           << " % (Tt = " << num(get(sc, "pedal_torque_nm"), "%.0f") << " Nm) from X = "
           << num(get(sc, "pedal_from_x")) << " m"
           ;
        if (sc.find("pedal_to_x")) md << " to " << num(get(sc, "pedal_to_x")) << " m";
        md << ", the speed controller elsewhere";
      } else {
        md << "; drive demand from the speed controller (holds the initial speed)";
      }
      md << ". Wheel spin: time with |kappa| past the tyre's force peak (kappa_peak in"
            " report.json); slip penalty steps: periods in which eq. (18) acts on the command.\n\n";
      md << "| allocator | completed | yaw stable | J1e | J2e | J3e | max abs beta [deg] |"
            " max abs kappa | wheel spin [s] FL FR RL RR | slip penalty steps |"
            " drive energy [kJ] | net energy [kJ] | cone hits |"
            " lane excess [m] | max lat. dev. [m] | final speed [km/h] | run time [s] |\n";
      md << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
      const Json* al = sc.find("allocators");
      if (!al || !al->members()) continue;
      for (const auto& [an, a] : *al->members()) {
        md << "| " << an << " | " << (getb(a, "completed") ? "yes" : "no (" + gets(a, "verdict") + ")")
           << " | " << (getb(a, "yaw_stable") ? "yes" : "no") << " | " << num(get(a, "J1e"))
           << " | " << num(get(a, "J2e")) << " | " << num(get(a, "J3e")) << " | "
           << num(get(a, "max_abs_beta_deg"), "%.2f") << " | "
           << num(get(a, "max_abs_kappa"), "%.3f") << " | " << spin_cell(a) << " | "
           << num(get(a, "slip_penalty_active_steps"), "%.0f") << " | "
           << num(get(a, "energy_drive_kj"), "%.1f") << " | "
           << num(get(a, "energy_net_kj"), "%.1f") << " | " << num(get(a, "cone_hits"), "%.0f")
           << " | " << num(get(a, "max_lane_excess_m"), "%.2f") << " | "
           << num(get(a, "max_lateral_dev_m"), "%.2f") << " | "
           << num(get(a, "final_speed_kmh"), "%.1f") << " | " << num(get(a, "wall_s"), "%.2f")
           << " |\n";
      }
      md << "\n";
      const Json* sca = al->find("sca");
      const Json* mpc = al->find("mpc_golden");
      if (sca && mpc) {
        md << "Improvement of mpc_golden over sca, 100 (SCA - MPC) / SCA, next to the paper's"
              " Table 2:\n\n| metric | sca | mpc_golden | improvement [%] | paper [%] |\n"
              "|---|---|---|---|---|\n";
        const std::array<const char*, 3> keys{"J1e", "J2e", "J3e"};
        const std::array<double, 3> paper{kPaperImprovementJ1, kPaperImprovementJ2,
                                          kPaperImprovementJ3};
        for (std::size_t i = 0; i < keys.size(); ++i) {
          const double a = get(*sca, keys[i]), b = get(*mpc, keys[i]);
          md << "| " << keys[i] << " | " << num(a) << " | " << num(b) << " | "
             << num(improvement_pct(a, b), "%.1f") << " | " << num(paper[i], "%.0f") << " |\n";
        }
        md << "\n";
      }
      for (const char* fig : {"states", "path", "steering", "slip", "torque"}) {
        md << "![" << name << " " << fig << "](" << name << "_" << fig << ".png)\n\n";
      }
    }
  }
  if (const Json* q = report.find("allocator_quality"); q && q->members()) {
    md << "## Allocator quality (PSO against the exact optimum)\n\n";
    md << "Requests recorded in the closed-loop mpc_golden runs of both scenarios, replayed in"
          " order through a fresh PSO (warm-started as in the loop) and the exact solver (NLopt"
          " SLSQP). gap = 100 (J_pso - J*) / J*.\n\n| key | value |\n|---|---|\n";
    for (const auto& [k, v] : *q->members()) {
      if (v.is_object() || v.is_array()) continue;
      md << "| " << k << " | " << v.dump() << " |\n";
    }
    md << "\n";
  }
  if (const Json* q = report.find("allocator_quality_critical"); q && q->members()) {
    md << "## Allocator quality on the critical condition\n\n";
    md << "The same evaluation on the requests of the " << gets(*q, "scenario")
       << " mpc_golden run alone, where the slip penalty of eq. (18) acts.\n\n"
          "| key | value |\n|---|---|\n";
    for (const auto& [k, v] : *q->members()) {
      if (v.is_object() || v.is_array() || k == "scenario") continue;
      md << "| " << k << " | " << v.dump() << " |\n";
    }
    md << "\n";
  }
  if (const Json* c = report.find("critical_condition"); c && c->find("runs")) {
    md << "## The critical driving condition against the paper (Section 5.2.2, Fig. 5a)\n\n"
          "The paper: without control \"the kappa on no-control condition is beyond 0.3\", with"
          " MPC allocation \"kappa is controlled in the range of 0.02\". Per critical scenario"
          " and allocator, what this project measures (wheel spin: the longest time a wheel"
          " spends past its tyre's force peak; demand beyond the road: periods in which the drive"
          " demand Tt exceeds Re sqrt((mu M g cos theta)^2 - (M ay)^2), the most the four tyres"
          " together carry along the car beside the lateral acceleration, tb/metrics.hpp):\n\n"
          "| scenario | allocator | max abs kappa | beyond 0.3 | within 0.02 | wheel spin [s] |"
          " slip penalty steps | demand beyond the road [steps] | ... first [s] | first spin [s] |"
          " yaw stable | completed | aborted |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    const Json* runs = c->find("runs");
    if (runs->members()) {
      for (const auto& [sn, sj] : *runs->members()) {
        if (!sj.members()) continue;
        for (const auto& [an, a] : *sj.members()) {
          md << "| " << sn << " | " << an << " | " << num(get(a, "max_abs_kappa"), "%.3g")
             << " | " << (getb(a, "beyond_paper_none_figure") ? "yes" : "no") << " | "
             << (getb(a, "within_paper_mpc_range") ? "yes" : "no") << " | "
             << num(get(a, "spin_time_max_s"), "%.2f") << " | "
             << num(get(a, "slip_penalty_active_steps"), "%.0f") << " | "
             << num(get(a, "demand_beyond_road_steps"), "%.0f") << " | "
             << (get(a, "demand_beyond_road_first_s") < 0 ? std::string("-") : num(get(a, "demand_beyond_road_first_s"), "%.2f")) << " | "
             << (get(a, "first_spin_s") < 0 ? std::string("-") : num(get(a, "first_spin_s"), "%.2f")) << " | "
             << (getb(a, "yaw_stable") ? "yes" : "no") << " | "
             << (getb(a, "completed") ? "yes" : "no") << " | "
             << (getb(a, "aborted") ? "yes" : "no") << " |\n";
        }
      }
    }
    md << "\n";
  }
  if (const Json* q = report.find("fixed_point"); q && q->members()) {
    md << "## Fixed-point allocator (mpc_csim) against the golden PSO\n\n";
    md << "The requests of every closed-loop run, each run replayed in order through a fresh"
          " golden PSO and a fresh fixed-point C simulation (hls/alloc); the fixed-point plan's"
          " cost is evaluated in double by the golden model. gap = 100 (J_fx - J_golden) /"
          " J_golden. cycles_per_solve_model: hls/alloc/cycle_model.hpp.\n\n"
          "| key | value |\n|---|---|\n";
    for (const auto& [k, v] : *q->members()) {
      if (v.is_object() || v.is_array()) continue;
      md << "| " << k << " | " << v.dump() << " |\n";
    }
    md << "\n";
  }
  if (const Json* q = report.find("rtl"); q && q->members()) {
    md << "## RTL allocator (mpc_rtl_core) in the loop\n\n";
    md << "The Verilated RTL top (rtl/top/tva_pso_mpc) called directly by the closed loop of"
          " each scenario (no serial link); its torques are compared with mpc_csim's at every"
          " step, bit for bit. cycles_per_solve is counted on the RTL (request edge to response"
          " pulse), cycles_per_solve_model is hls/alloc/cycle_model.hpp; sim_cycles_per_s is"
          " Verilator's speed over the whole closed loop (plant and controller included) on this"
          " machine.\n\n| key | value |\n|---|---|\n";
    for (const auto& [k, v] : *q->members()) {
      if (v.is_object() || v.is_array()) continue;
      md << "| " << k << " | " << v.dump() << " |\n";
    }
    md << "\n";
  }
  if (const Json* q = report.find("link"); q && q->members()) {
    md << "## Board over the serial link (mpc_rtl)\n\n";
    md << "The Verilated board top (rtl/board/tva_board_top: UART, frame codec, allocator) in the"
          " closed loop, reached bit by bit through the virtual RS232 line (tb/link/line_model)."
          " loop_latency_us is measured on the simulated pins from the first request bit to the"
          " last response bit; frame_time_us is the request frame alone (10-bit characters back to"
          " back). The character time dominates: ";
    {
      auto num = [&](const char* k) { const Json* v = q->find(k); return v ? v->as_number() : 0.0; };
      char line[200];
      std::snprintf(line, sizeof line, "%.0f characters of %.2f us at %.0f baud against a %.0f us solve.",
                    num("request_bytes") + num("response_bytes"), num("char_time_us"), num("baud"),
                    num("solve_us"));
      md << line;
    }
    md << "\n\n| baud | request bytes | response bytes | request frame [us] |"
          " solve [us] | loop latency [us] | of the 10 ms period |\n|---|---|---|---|---|---|---|\n";
    if (const Json* rates = q->find("rates"); rates && rates->elements()) {
      for (const Json& r : *rates->elements()) {
        auto num = [&](const char* k) { const Json* v = r.find(k); return v ? v->as_number() : -1.0; };
        char row[256];
        std::snprintf(row, sizeof row, "| %.0f | %.0f | %.0f | %.1f | %.1f | %.1f | %.2f %% |\n",
                      num("baud"), num("request_bytes"), num("response_bytes"), num("frame_time_us"),
                      num("solve_us"), num("loop_latency_us"), num("share_of_control_period_pct"));
        md << row;
      }
    }
    md << "\n";
    if (const Json* runs = q->find("runs"); runs && runs->members()) {
      md << "| run at 921,600 baud | key | value |\n|---|---|---|\n";
      for (const auto& [name, run] : *runs->members()) {
        if (!run.members()) continue;
        for (const auto& [k, v] : *run.members()) md << "| " << name << " | " << k << " | " << v.dump() << " |\n";
      }
      md << "\n";
    }
    if (const Json* b = q->find("bit_errors"); b && b->members()) {
      md << "Bit errors in both directions (a lost or refused answer falls back to sca for that"
            " step; the next request then carries t_prev):\n\n| key | value |\n|---|---|\n";
      for (const auto& [k, v] : *b->members()) md << "| " << k << " | " << v.dump() << " |\n";
      md << "\n";
    }
  }
  if (const Json* a = report.find("acceptance_mu0.3"); a && a->members()) {
    md << "## Acceptance criteria (mu = 0.3)\n\n| criterion | met |\n|---|---|\n";
    for (const auto& [k, v] : *a->members()) {
      md << "| " << k << " | " << (v.as_bool() ? "yes" : "**no**") << " |\n";
    }
    md << "\n";
  }
  if (const Json* n = report.find("notes"); n && n->elements()) {
    md << "## Notes\n\n";
    for (const Json& s : *n->elements()) md << "- " << s.as_string() << "\n";
    md << "\n";
  }
  return md.str();
}

}  // namespace tva
