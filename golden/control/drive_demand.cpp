#include "control/drive_demand.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tva {

DriveDemand::DriveDemand(const VehicleParams& vp, const SpeedParams& sp, const PedalParams& pp,
                         const PedalProfile& pedal)
    : vp_(vp), pp_(pp), pedal_(pedal), speed_(vp, sp) {
  if (!(pedal.position >= 0.0 && pedal.position <= 1.0)) {
    throw std::invalid_argument("pedal position must be in [0, 1]");
  }
  if (!(pp.time_constant >= 0.0) || !std::isfinite(pp.time_constant)) {
    throw std::invalid_argument("pedal time constant must be finite and >= 0");
  }
}

double DriveDemand::pedal_torque() const { return pedal_.position * 4.0 * vp_.te_max; }

double DriveDemand::update(double x, double v, double grade, double v_ref, double dt) {
  const bool now = pedal_.pressed_at(x);
  if (now) {
    pressed_ = true;
    // Exact discretisation of the first-order lag, from the demand of the period before.
    const double a = pp_.time_constant > 0.0 ? std::exp(-dt / pp_.time_constant) : 0.0;
    tt_ = a * tt_ + (1.0 - a) * pedal_torque();
    return tt_;
  }
  if (pressed_ && !released_) {
    // Released: hold the speed reached, starting from the pedal's last demand.
    released_ = true;
    v_hold_ = v;
    speed_.take_over(tt_, v, grade);
  }
  tt_ = speed_.update(released_ ? v_hold_ : v_ref, v, grade, dt);
  return tt_;
}

}  // namespace tva
