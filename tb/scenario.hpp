// Test scenarios: the paper's two double-lane-change runs (Section 5.2), its critical driving
// condition (_traction, _grip), the climb, and user-made ones.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "alloc/mpc_config.hpp"
#include "control/drive_demand.hpp"
#include "plant/plant.hpp"

namespace tva {

struct Scenario {
  std::string name = "custom";
  double mu = 0.8;              // road friction
  double speed_kmh = 80.0;      // initial and target speed
  double grade = 0.0;           // tan(theta) after slope_start_x
  double slope_start_x = 200.0; // [m] (Section 5.2: "after 200 m")
  double duration = 15.0;       // [s] (Section 5.1)
  double ts = MpcConfig{}.ts;   // control period [s] (Section 5.1)
  double dlc_entry_x = 70.0;    // [m] (Section 5.2: 0-70 m straight)
  // The driver's pedal (eq. (14)); position 0: the speed controller holds speed_kmh throughout.
  PedalProfile pedal{};

  double v0() const { return speed_kmh / 3.6; }
  int steps() const;
  Road road() const { return Road{mu, slope_start_x, grade}; }
  // Throws std::invalid_argument naming the bad field.
  void validate() const;
};

// The paper's runs of Section 5.2 and its critical driving condition (scenario.cpp):
//   "dlc_mu0.8_80kmh"           mu 0.8, 80 km/h, 17 % grade, speed held
//   "dlc_mu0.3_60kmh"           mu 0.3, 60 km/h, 8 % grade, speed held
//   "dlc_mu0.3_60kmh_traction"  mu 0.3, 60 km/h, the pedal at which the uncontrolled car spins
//                               a wheel past kappa = 0.3 (the paper's critical condition)
//   "dlc_mu0.3_60kmh_grip"      mu 0.3, 60 km/h, the pedal at the grip the lane change leaves
//   "dlc_mu0.8_80kmh_climb"     mu 0.8, 80 km/h, 17 % grade climbed on the pedal near saturation
std::vector<Scenario> standard_scenarios();
// Names of the critical-condition scenarios, for the programs that single them out.
inline constexpr const char* kTractionScenario = "dlc_mu0.3_60kmh_traction";
inline constexpr const char* kGripScenario = "dlc_mu0.3_60kmh_grip";
// The traction scenario's demand as a share of mu M g Re: the smallest on a grid of 0.01 at
// which `none` spins a wheel past kappa = 0.3 there (scenario.cpp; tests/tb checks both ends).
inline constexpr double kCriticalTractionShare = 0.66;
inline constexpr double kCriticalShareGrid = 0.01;
// The pedal position whose demand p x 4 Te_max equals the traction the road can give the whole
// car on the flat, mu M g Re, times `share` (clamped to [0, 1]).
double grip_pedal(double mu, double share, const VehicleParams& vp = {});
// Full pedal (every motor at Te_max, Tt = 2,000 Nm) from the start on friction mu, 60 km/h
// initial speed, no grade, through the double lane change: far more than any road below mu ~ 0.5
// carries, so every wheel spins up; the run must still go on to its 15 s.
Scenario full_pedal_scenario(double mu = 0.1);
// Throws std::invalid_argument with the list of names for an unknown name.
Scenario scenario_by_name(std::string_view name);

}  // namespace tva
