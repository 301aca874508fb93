#include "metrics.hpp"

#include "alloc/mpc_model.hpp"
#include "model/tyre.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tva {

namespace {
constexpr double kDeg = 180.0 / std::numbers::pi;
double wrap_pi(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }
}  // namespace

double integrate(const std::vector<double>& f, double dt) {
  double s = 0.0;
  for (double v : f) s += v;
  return s * dt;
}

double torque_rate_integral(const std::vector<Wheels>& tc, const Wheels& tc0, double dt) {
  double s = 0.0;
  Wheels prev = tc0;
  for (const Wheels& w : tc) {
    for (int i = 0; i < kWheels; ++i) {
      const double d = (w[i] - prev[i]) / dt;
      s += d * d;
    }
    prev = w;
  }
  return s * dt;
}

double beta_stability_bound(double mu) { return std::atan(0.02 * mu * kGravity); }

double peak_slip(const VehicleParams& vp, double mu, int wheel) {
  return tyre_peak_slip(make_tyre(vp, is_front(wheel)), mu, vp.static_load(wheel));
}

double road_traction_limit(const TraceRow& r, double mu, const VehicleParams& vp) {
  return road_traction_limit(r, mu, vp, make_tyre(vp, true), make_tyre(vp, false));
}

double road_traction_limit(const TraceRow& r, double mu, const VehicleParams& vp,
                           const TyreParams& front, const TyreParams& rear) {
  double sum = 0.0;
  for (int i = 0; i < kWheels; ++i) sum += tyre_peak_fx(i < 2 ? front : rear, mu, r.fz[i], r.alpha[i]);
  return vp.r_e * sum;
}

bool slip_penalty_active(const TraceRow& r, const Wheels& t_prev, double mu,
                         const VehicleParams& vp) {
  AllocRequest q;
  q.kappa = r.kappa;
  q.fz = r.fz;
  q.mu = mu;
  q.v = r.v;
  q.mz_ref = r.mz_ref;
  q.tt = r.tt;
  q.t_prev = t_prev;
  const MpcModel model(q, vp);
  const SlipTrajectory x = model.predict(hold(r.tc));
  for (int i = 0; i < kWheels; ++i) {
    if (std::abs(x[1][i]) > model.kappa_lim()[i]) return true;
  }
  return false;
}

Metrics compute_metrics(const std::vector<TraceRow>& trace, const Wheels& tc_initial,
                        const DlcCourse& course, const Scenario& sc, const VehicleParams& vp,
                        bool stopped, const std::string& aborted, const BodyOutline& body,
                        const CompletionCriteria& crit) {
  Metrics m;
  const double dt = sc.ts;
  m.duration = static_cast<double>(trace.size()) * dt;
  m.beta_bound_deg = beta_stability_bound(sc.mu) * kDeg;
  if (trace.empty()) {
    m.verdict = "empty trace";
    return m;
  }
  std::vector<double> e1, e2;
  std::vector<Wheels> tc;
  e1.reserve(trace.size());
  e2.reserve(trace.size());
  tc.reserve(trace.size());
  double e_drive = 0.0, e_net = 0.0;
  m.min_speed_kmh = 1e300;
  m.lanes_passed = true;
  int lane_left = 0;  // first lane section whose lines the CG crossed
  for (int i = 0; i < kWheels; ++i) m.kappa_peak[i] = peak_slip(vp, sc.mu, i);
  Wheels t_prev = tc_initial;
  const TyreParams tyre_front = make_tyre(vp, true), tyre_rear = make_tyre(vp, false);
  for (const TraceRow& r : trace) {
    if (slip_penalty_active(r, t_prev, sc.mu, vp)) ++m.slip_penalty_active_steps;
    if (r.tt > road_traction_limit(r, sc.mu, vp, tyre_front, tyre_rear)) {
      if (m.demand_beyond_road_steps++ == 0) m.demand_beyond_road_first_s = r.t;
    }
    t_prev = r.tc;
    const double eb = r.beta - r.beta_r, eg = r.gamma - r.gamma_r;
    e1.push_back(eb * eb + eg * eg);
    const double driver = r.delta - r.delta_f;
    e2.push_back(driver * driver);
    tc.push_back(r.tc);
    m.max_abs_beta_deg = std::max(m.max_abs_beta_deg, std::abs(r.beta) * kDeg);
    m.max_abs_e_gamma = std::max(m.max_abs_e_gamma, std::abs(eg));
    for (int i = 0; i < kWheels; ++i) {
      m.max_abs_kappa = std::max(m.max_abs_kappa, std::abs(r.kappa[i]));
      if (std::abs(r.kappa[i]) > m.kappa_peak[i]) {
        m.spin_time_s[i] += dt;
        if (m.first_spin_s < 0) m.first_spin_s = r.t;
      }
      const double p = r.te[i] * r.omega[i];
      e_net += p * dt;
      e_drive += std::max(p, 0.0) * dt;
    }
    m.min_speed_kmh = std::min(m.min_speed_kmh, r.v * 3.6);
    m.max_lateral_dev_m = std::max(m.max_lateral_dev_m, std::abs(r.y - course.y(r.x)));
    m.max_heading_err_deg =
        std::max(m.max_heading_err_deg, std::abs(wrap_pi(r.psi - course.heading(r.x))) * kDeg);

    for (const Lane& lane : course.lanes()) {
      if (r.x >= lane.x0 && r.x <= lane.x1 && std::abs(r.y - lane.y_centre) > 0.5 * lane.width) {
        if (m.lanes_passed) lane_left = lane.section;
        m.lanes_passed = false;
      }
      for (const auto& c : body_corners(vp, body, r.x, r.y, r.psi)) {
        if (c[0] >= lane.x0 && c[0] <= lane.x1) {
          m.max_lane_excess_m = std::max(
              m.max_lane_excess_m, std::abs(c[1] - lane.y_centre) - 0.5 * lane.width);
        }
      }
    }
  }
  m.j1e = integrate(e1, dt);
  m.j2e = integrate(e2, dt);
  m.j3e = torque_rate_integral(tc, tc_initial, dt);
  m.energy_drive_kj = e_drive / 1000.0;
  m.energy_net_kj = e_net / 1000.0;

  const double body_reach = vp.wheelbase() + body.front_overhang + body.rear_overhang;
  for (const Cone& c : course.cones()) {
    for (const TraceRow& r : trace) {
      if (std::abs(r.x - c.x) > body_reach) continue;
      if (body_contains(vp, body, r.x, r.y, r.psi, c.x, c.y)) {
        ++m.cone_hits;
        break;
      }
    }
  }

  const TraceRow& last = trace.back();
  m.final_speed_kmh = last.v * 3.6;
  m.final_lateral_dev_m = std::abs(last.y - course.y(last.x));
  m.reached_exit = std::any_of(trace.begin(), trace.end(),
                               [&](const TraceRow& r) { return r.x >= course.x_exit(); });
  if (!m.reached_exit) m.lanes_passed = false;
  m.yaw_stable = m.max_abs_beta_deg <= m.beta_bound_deg;
  m.spin_time_max_s = *std::max_element(m.spin_time_s.begin(), m.spin_time_s.end());
  m.aborted = !aborted.empty() || stopped;

  if (!aborted.empty()) {
    m.verdict = "run aborted: " + aborted;
  } else if (stopped) {
    m.verdict = "vehicle stopped";
  } else if (!m.reached_exit) {
    m.verdict = "did not reach the exit line";
  } else if (!m.lanes_passed) {
    m.verdict = lane_left > 0 ? "centre left the lane of section " + std::to_string(lane_left)
                              : "centre left a lane";
  } else if (m.max_abs_beta_deg > crit.max_beta_deg) {
    m.verdict = "|beta| above the limit";
  } else if (m.max_heading_err_deg > crit.max_heading_err_deg) {
    m.verdict = "heading error above the limit";
  } else if (m.final_lateral_dev_m > crit.max_final_dev_m) {
    m.verdict = "ended off the centre-line";
  } else {
    m.verdict = "completed";
    m.completed = true;
  }
  return m;
}

}  // namespace tva
