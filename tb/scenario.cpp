#include "scenario.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tva {

int Scenario::steps() const { return static_cast<int>(std::lround(duration / ts)); }

void Scenario::validate() const {
  auto bad = [](const std::string& what) { throw std::invalid_argument("scenario: " + what); };
  if (!(mu > 0.0 && mu <= 1.5)) bad("mu must be in (0, 1.5], got " + std::to_string(mu));
  if (!(speed_kmh > 5.0 && speed_kmh <= 200.0)) {
    bad("speed must be in (5, 200] km/h, got " + std::to_string(speed_kmh));
  }
  if (!(std::abs(grade) <= 0.6)) bad("|grade| must be <= 0.6, got " + std::to_string(grade));
  if (!std::isfinite(slope_start_x)) bad("slope start must be finite");
  if (!(duration > 0.0 && duration <= 600.0)) {
    bad("duration must be in (0, 600] s, got " + std::to_string(duration));
  }
  if (!(ts > 0.0 && ts <= 0.1)) bad("ts must be in (0, 0.1] s, got " + std::to_string(ts));
  if (!(pedal.position >= 0.0 && pedal.position <= 1.0)) {
    bad("pedal position must be in [0, 1], got " + std::to_string(pedal.position));
  }
  if (pedal.active() && !(pedal.from_x < pedal.to_x)) bad("pedal: from_x must be below to_x");
}

double grip_pedal(double mu, double share, const VehicleParams& vp) {
  const double p = share * mu * vp.mass * kGravity * vp.r_e / (4.0 * vp.te_max);
  return std::clamp(p, 0.0, 1.0);
}

std::vector<Scenario> standard_scenarios() {
  Scenario hi;
  hi.name = "dlc_mu0.8_80kmh";
  hi.mu = 0.8;
  hi.speed_kmh = 80.0;
  hi.grade = 0.17;
  Scenario lo;
  lo.name = "dlc_mu0.3_60kmh";
  lo.mu = 0.3;
  lo.speed_kmh = 60.0;
  lo.grade = 0.08;

  // The paper's critical driving condition (Section 5.2.2, Fig. 5a): on mu = 0.3 "the tire
  // longitudinal slip ratio spread quickly and the kappa on no-control condition is beyond 0.3,
  // which means that the ground cannot provide enough static friction force for tire", with
  // Tt "from driver pedal command" (eq. (14)) and "an initial velocity of about 60 km/h". The
  // paper gives no pedal profile. DECISION: the driver presses the pedal just before the lane
  // change (X = 60 m; the course enters it at 70 m) and holds it through the lane change up to
  // the slope (X = 200 m), then holds the speed reached. Two pedal positions, both set by the
  // road, the manoeuvre and the uncontrolled car, not by any allocator's result:
  //  - "_traction": critical in the paper's sense, the drive demand at which, without control,
  //    the ground cannot carry it and a wheel spins past kappa = 0.3: the smallest demand on a
  //    grid of 0.01 mu M g Re at which the equal split (`none`, no steering compensation)
  //    does, kCriticalTractionShare (scenario.hpp) = 0.66 mu M g Re = 766 Nm. Measured with
  //    `tva_sim --scenario dlc_mu0.3_60kmh_traction --pedal-grip S --allocator none` for
  //    S = 0.44 .. 0.66: max |kappa| rises from 0.028 to 0.209 at 0.65 (past the force peak,
  //    recovering), 298 at 0.66; tests/tb pins both ends. On the lane change's lateral forces
  //    this is more than the road leaves for traction (below), so the sum constraint (24) hands
  //    every allocator more torque than its wheels carry at the lane change's peaks.
  //  - "_grip": the grip the lane change leaves. With the speed held, the lane change on
  //    mu = 0.3 peaks at |ay| = 2.66 m/s^2 = 0.905 mu g (dlc_mu0.3_60kmh); the friction circle
  //    leaves sqrt(1 - 0.905^2) = 0.425 of mu M g for traction: Tt = 0.425 mu M g Re = 494 Nm.
  //    Spread evenly that is 123 Nm a wheel; the yaw moment the upper controller asks for comes
  //    on top of it at the outer wheels while the lane change unloads the inner ones.
  constexpr double kLaneChangeLateralShare = 0.905;  // max |ay| / (mu g), measured as above
  Scenario tr = lo;
  tr.name = kTractionScenario;
  tr.pedal.position = grip_pedal(tr.mu, kCriticalTractionShare);
  tr.pedal.from_x = 60.0;
  tr.pedal.to_x = tr.slope_start_x;
  Scenario gr = tr;
  gr.name = kGripScenario;
  gr.pedal.position = grip_pedal(
      gr.mu, std::sqrt(1.0 - kLaneChangeLateralShare * kLaneChangeLateralShare));

  // Section 5.2.1, Fig. 3: on mu = 0.8 "the vehicle begin climbing at 10 s, the vehicle velocity
  // will be reduced and the motor torque begin to increase for overcoming the influence of
  // slope ... the motor torque keep close to saturation because of the effort of the control
  // input constraints". DECISION: the driver climbs the 17 % grade (from X = 200 m, reached at
  // about 9 s) on 90 % pedal: 1,800 Nm, 450 Nm a wheel on average against Te_max = 500 Nm, so
  // the yaw moment of the upper controller pushes the outer wheels towards it.
  Scenario cl = hi;
  cl.name = "dlc_mu0.8_80kmh_climb";
  cl.pedal.position = 0.9;
  cl.pedal.from_x = cl.slope_start_x;
  return {hi, lo, tr, gr, cl};
}

Scenario full_pedal_scenario(double mu) {
  Scenario s;
  s.name = "full_pedal_mu" + std::to_string(mu).substr(0, 4);
  s.mu = mu;
  s.speed_kmh = 60.0;
  s.grade = 0.0;
  s.pedal.position = 1.0;
  s.pedal.from_x = -1.0;
  return s;
}

Scenario scenario_by_name(std::string_view name) {
  std::string known;
  for (const Scenario& s : standard_scenarios()) {
    if (s.name == name) return s;
    known += (known.empty() ? "" : ", ") + s.name;
  }
  throw std::invalid_argument("unknown scenario '" + std::string(name) + "' (known: " + known +
                              ")");
}

}  // namespace tva
