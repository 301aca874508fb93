// The driver's total drive torque demand Tt of eq. (14): "the total drive torque Tt from driver
// pedal command determines the driving torque of four motors" (paper, before eq. (14)).
//
// Two sources, one at a time, chosen by the vehicle's position X along the course:
//  - the pedal: inside [pedal_from_x, pedal_to_x) the driver holds the pedal at a position
//    p in [0, 1]; the demand is p x 4 Te_max (full pedal = every motor at Te_max) through a
//    first-order lag (the foot and the pedal map, PedalParams::time_constant), started from the
//    demand of the period before, so pressing the pedal ramps Tt instead of stepping it;
//  - the speed controller (SpeedController) everywhere else: it holds the initial speed until
//    the pedal phase, and after it the speed the car has when the pedal is released, taken over
//    bumplessly (its integral set so that its first output equals the pedal's last demand).
// A scenario without a pedal phase (pedal position 0) is the speed controller alone, unchanged.
#pragma once

#include <limits>

#include "control/control_params.hpp"
#include "control/driver.hpp"
#include "model/vehicle_params.hpp"

namespace tva {

struct PedalProfile {
  double position = 0.0;  // pedal position while pressed, fraction of 4 Te_max, in [0, 1]
  double from_x = 0.0;    // [m] the pedal is pressed for from_x <= X < to_x
  double to_x = std::numeric_limits<double>::infinity();
  bool active() const { return position > 0.0; }
  bool pressed_at(double x) const { return active() && x >= from_x && x < to_x; }
};

class DriveDemand {
 public:
  DriveDemand(const VehicleParams& vp, const SpeedParams& sp, const PedalParams& pp,
              const PedalProfile& pedal);
  // Demand for the coming period at position x, speed v, road grade under the car; v_ref is the
  // speed to hold while the pedal has not yet been pressed.
  double update(double x, double v, double grade, double v_ref, double dt);
  bool pedal_pressed() const { return pressed_; }
  double pedal_torque() const;  // p x 4 Te_max [Nm]

 private:
  VehicleParams vp_;
  PedalParams pp_;
  PedalProfile pedal_;
  SpeedController speed_;
  bool pressed_ = false;
  bool released_ = false;   // the pedal phase is over: hold v_hold_
  double v_hold_ = 0.0;
  double tt_ = 0.0;         // demand of the period before
};

}  // namespace tva
