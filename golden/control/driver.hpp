// The driver: a single-point preview steering model on a reference path and a speed controller
// for the total drive torque Tt.
#pragma once

#include <memory>

#include "control/control_params.hpp"
#include "model/vehicle_params.hpp"

namespace tva {

// A reference centre-line given as the lateral position y(x) over the ground X axis (every
// path of the project is a graph over X: straight roads, lane changes).
class Path {
 public:
  virtual ~Path() = default;
  virtual double y(double x) const = 0;
  // Tangent heading atan(dy/dx) [rad].
  virtual double heading(double x) const = 0;
};

// y = 0.
class StraightPath final : public Path {
 public:
  double y(double) const override { return 0.0; }
  double heading(double) const override { return 0.0; }
};

// Single-point preview driver.
// The driver looks at the point a distance D = max(V t_p, D_min) ahead along the body heading psi
// and measures the lateral error e between the path and that point (in the body frame). The arc
// tangent to the heading that passes through the path there has curvature c = 2 e / D^2; the
// yaw rate for it is V c, and the steady-state steering that makes it on the linear single-track
// model is delta = V c / G_gamma(0) (eq. (2)). So the gain is the vehicle's own steady gain,
// scheduled with speed: no tuning by trial, only the preview time.
// DECISION: the body heading, not the course angle psi + beta, is what the driver aims with:
// a human sees where the car points. Delay-free, with a steering-rate and an angle limit.
class PreviewDriver {
 public:
  PreviewDriver(const VehicleParams& vp, const DriverParams& dp) : vp_(vp), dp_(dp) {}
  void reset(double delta0 = 0.0) { delta_ = delta0; }
  // One control period: vehicle pose (x, y, psi) and speed v; returns the road-wheel angle.
  double update(const Path& path, double x, double y, double psi, double v, double dt);
  double preview_distance(double v) const;
  double last_error() const { return e_; }
  double delta() const { return delta_; }

 private:
  VehicleParams vp_;
  DriverParams dp_;
  double delta_ = 0.0;
  double e_ = 0.0;
};

// Total drive torque: PI on the speed error (anti-windup by clamping the integral and freezing
// it while Tt is saturated), plus the feed-forward of the running resistances and the grade the
// driver sees, Tt = Re [M g (f_r cos th + sin th) + rho CdA V^2 / 2 + M (kp e + ki int e)],
// |Tt| <= 4 Te_max.
class SpeedController {
 public:
  SpeedController(const VehicleParams& vp, const SpeedParams& sp) : vp_(vp), sp_(sp) {}
  void reset() { integral_ = 0.0; grade_ = 0.0; }
  // grade = tan(theta) of the road under the vehicle (filtered, see SpeedParams).
  double update(double v_ref, double v, double grade, double dt);
  double feed_forward(double v, double grade) const;
  double tt_max() const { return 4.0 * vp_.te_max; }
  // Bumpless take-over at speed v (the speed error is zero there): the grade filter set to the
  // grade and the integral to the value that makes the next output tt (within the clamp).
  void take_over(double tt, double v, double grade);

 private:
  VehicleParams vp_;
  SpeedParams sp_;
  double integral_ = 0.0;
  double grade_ = 0.0;  // filtered grade
};

}  // namespace tva
