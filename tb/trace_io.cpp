#include "trace_io.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace tva {

std::string trace_csv_header() {
  std::string h =
      "t,x,y,psi,v,vx,vy,ax,ay,beta,gamma,gamma_r,beta_r,y_ref,heading_ref,delta_d,delta_f,"
      "delta,mz_ref,mz_x,tt,grade,status";
  for (const char* g : {"tc", "te", "kappa", "fz", "omega", "fx", "alpha"}) {
    for (const char* w : kWheelNames) h += std::string(",") + g + "_" + w;
  }
  return h;
}

void write_trace_csv(const std::string& path, const std::vector<TraceRow>& trace) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write trace file '" + path + "'");
  f << trace_csv_header() << '\n';
  char buf[64];
  auto put = [&](double v) {
    std::snprintf(buf, sizeof buf, ",%.9g", v);
    f << buf;
  };
  for (const TraceRow& r : trace) {
    std::snprintf(buf, sizeof buf, "%.4f", r.t);
    f << buf;
    for (double v : {r.x, r.y, r.psi, r.v, r.vx, r.vy, r.ax, r.ay, r.beta, r.gamma, r.gamma_r,
                     r.beta_r, r.y_ref, r.heading_ref, r.delta_d, r.delta_f, r.delta, r.mz_ref,
                     r.mz_x, r.tt, r.grade}) {
      put(v);
    }
    f << ',' << r.status;
    for (const Wheels* w : {&r.tc, &r.te, &r.kappa, &r.fz, &r.omega, &r.fx, &r.alpha}) {
      for (double v : *w) put(v);
    }
    f << '\n';
  }
  if (!f) throw std::runtime_error("error while writing trace file '" + path + "'");
}

Json metrics_json(const Metrics& m) {
  Json j = Json::object();
  j["J1e"] = m.j1e;
  j["J2e"] = m.j2e;
  j["J3e"] = m.j3e;
  j["max_abs_beta_deg"] = m.max_abs_beta_deg;
  j["max_abs_kappa"] = m.max_abs_kappa;
  Json kp = Json::array(), st = Json::array();
  for (int i = 0; i < kWheels; ++i) {
    kp.push_back(m.kappa_peak[i]);
    st.push_back(m.spin_time_s[i]);
  }
  j["kappa_peak"] = kp;
  j["spin_time_s"] = st;
  j["spin_time_max_s"] = m.spin_time_max_s;
  j["slip_penalty_active_steps"] = m.slip_penalty_active_steps;
  j["demand_beyond_road_steps"] = m.demand_beyond_road_steps;
  j["demand_beyond_road_first_s"] = m.demand_beyond_road_first_s;
  j["first_spin_s"] = m.first_spin_s;
  j["aborted"] = m.aborted;
  j["completed"] = m.completed;
  j["verdict"] = m.verdict;
  j["yaw_stable"] = m.yaw_stable;
  j["beta_bound_deg"] = m.beta_bound_deg;
  j["max_abs_e_gamma"] = m.max_abs_e_gamma;
  j["energy_drive_kj"] = m.energy_drive_kj;
  j["energy_net_kj"] = m.energy_net_kj;
  j["cone_hits"] = m.cone_hits;
  j["max_lane_excess_m"] = m.max_lane_excess_m;
  j["max_lateral_dev_m"] = m.max_lateral_dev_m;
  j["max_heading_err_deg"] = m.max_heading_err_deg;
  j["final_lateral_dev_m"] = m.final_lateral_dev_m;
  j["lanes_passed"] = m.lanes_passed;
  j["reached_exit"] = m.reached_exit;
  j["min_speed_kmh"] = m.min_speed_kmh;
  j["final_speed_kmh"] = m.final_speed_kmh;
  j["duration_s"] = m.duration;
  return j;
}

}  // namespace tva
