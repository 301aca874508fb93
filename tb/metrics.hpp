// Evaluation of a closed-loop run: eqs. (26)-(28) of the paper and the manoeuvre verdicts.
//
// Integrals: every trace sample stands for its control period (zero-order hold, as the commands
// are held), so integral f dt = sum_k f_k Ts (rectangle rule).
// J1e = integral (e_beta^2 + e_gamma^2) dt, e_beta = beta - beta_r, e_gamma = gamma - gamma_r.
// J2e = integral (delta - delta_f)^2 dt. DECISION: delta is the front-wheel angle applied and
//       delta_f the controller's compensation, so delta - delta_f is the driver's own steering
//       angle delta_d: the driver's workload, as the paper's text says.
// J3e = integral sum_i (dTc_i/dt)^2 dt on the commanded torques, dTc/dt by backward difference
//       (the first period differences against the command held before the run).
#pragma once

#include <string>
#include <vector>

#include "closed_loop.hpp"
#include "dlc.hpp"
#include "scenario.hpp"

namespace tva {

// Sum of f_k * dt (rectangle rule; see above).
double integrate(const std::vector<double>& f, double dt);
// J3e of a command sequence: sum_k sum_i ((tc_i(k) - tc_i(k-1)) / dt)^2 dt with tc(-1) = tc0.
double torque_rate_integral(const std::vector<Wheels>& tc, const Wheels& tc0, double dt);

// DECISION (yaw stability measure): the Bosch ESP sideslip bound |beta| <= atan(0.02 mu g)
// (van Zanten, "Bosch ESP systems: 5 years of experience", SAE 2000-01-1633): 3.4 deg on
// mu = 0.3, 8.9 deg on mu = 0.8. Beyond it the tyres have no side force left to bring the
// sideslip back under control. A run is "yaw stable" if |beta| stays inside the bound.
double beta_stability_bound(double mu);

// Slip at the force peak of wheel i's tyre on friction mu at its static load (the plant's Magic
// Formula, pure slip): the edge of the tyre's stable range. Past it the tyre gives less force
// for more slip and the wheel spins up.
double peak_slip(const VehicleParams& vp, double mu, int wheel);

// DECISION (slip-penalty activity, the same measure for every allocator): in period k the slip
// penalty of eq. (18) is active if the prediction model of golden/alloc/mpc_model.hpp, set up
// from that period's request, puts x_i(k+1) under the commanded torques past the dead zone
// (|x| > kl_i) on some wheel.
bool slip_penalty_active(const TraceRow& r, const Wheels& t_prev, double mu,
                         const VehicleParams& vp);

// DECISION (demand beyond the road, the physical witness of the critical condition): the most
// drive torque the four tyres can put on the road in a period, at that period's loads and slip
// angles: road_traction_limit() = Re sum_i max_kappa Fx_i(kappa; Fz_i, alpha_i, mu) with the
// plant's combined-slip Magic Formula (tyre_peak_fx). In a period whose demand Tt is above it,
// no allocation that meets the sum of eq. (24) keeps every wheel gripping at those slip angles:
// the excess spins wheels up. (The slip angles are the period's own: less lateral grip asked
// would leave more for traction. The wheels' inertia and the resistances are left out.)
double road_traction_limit(const TraceRow& r, double mu, const VehicleParams& vp);
// The same with the axles' tyres given (make_tyre of vp), for a loop over a whole trace.
double road_traction_limit(const TraceRow& r, double mu, const VehicleParams& vp,
                           const TyreParams& front, const TyreParams& rear);

struct Metrics {
  double j1e = 0, j2e = 0, j3e = 0;
  double max_abs_beta_deg = 0;
  double max_abs_kappa = 0;
  Wheels kappa_peak{};               // peak_slip() of each wheel
  Wheels spin_time_s{};              // time with |kappa_i| beyond kappa_peak_i (wheel spin)
  double spin_time_max_s = 0;        // the largest of spin_time_s
  int slip_penalty_active_steps = 0; // periods with slip_penalty_active()
  int demand_beyond_road_steps = 0;  // periods with tt > road_traction_limit()
  double demand_beyond_road_first_s = -1;  // time of the first of them (-1: none)
  double first_spin_s = -1;          // first time a wheel is past its force peak (-1: never)
  bool aborted = false;              // the run ended before its duration (see verdict)
  double max_abs_e_gamma = 0;        // [rad/s]
  double energy_drive_kj = 0;        // integral sum_i max(Te_i omega_i, 0) dt
  double energy_net_kj = 0;          // integral sum_i Te_i omega_i dt
  int cone_hits = 0;                 // cones inside the body outline at some sample
  double max_lane_excess_m = 0;      // body outside the lane lines in sections 1, 3, 5 (0: inside)
  double max_lateral_dev_m = 0;      // max |Y - y_ref(X)| over the run (CG)
  double max_heading_err_deg = 0;    // max |psi - heading_ref(X)| over the run
  double final_lateral_dev_m = 0;    // |Y - y_ref(X)| at the end of the run
  bool lanes_passed = false;         // the CG inside lanes 1, 3 and 5 wherever it is there
  bool reached_exit = false;         // X beyond the exit line of section 5
  bool completed = false;
  std::string verdict;               // "completed" or the first criterion that failed
  double beta_bound_deg = 0;
  bool yaw_stable = false;
  double min_speed_kmh = 0, final_speed_kmh = 0;
  double duration = 0;
};

// Completion thresholds (DECISION, see README.md): the vehicle passes through all three lanes
// with its centre (cone hits are reported separately), never exceeds |beta| of 10 deg nor a
// heading error of 30 deg, reaches the exit line and ends within 1 m of the centre-line.
struct CompletionCriteria {
  double max_beta_deg = 10.0;
  double max_heading_err_deg = 30.0;
  double max_final_dev_m = 1.0;
};

Metrics compute_metrics(const std::vector<TraceRow>& trace, const Wheels& tc_initial,
                        const DlcCourse& course, const Scenario& sc, const VehicleParams& vp,
                        bool stopped = false, const std::string& aborted = {},
                        const BodyOutline& body = {},
                        const CompletionCriteria& crit = {});
inline Metrics compute_metrics(const ClosedLoop& loop, const VehicleParams& vp) {
  return compute_metrics(loop.trace(), loop.tc_initial(), loop.course(), loop.scenario(), vp,
                         loop.stopped(), loop.aborted());
}

}  // namespace tva
