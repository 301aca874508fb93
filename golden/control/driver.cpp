#include "control/driver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "control/reference_model.hpp"

namespace tva {

double PreviewDriver::preview_distance(double v) const {
  return std::max(v * dp_.preview_time, dp_.preview_min);
}

double PreviewDriver::update(const Path& path, double x, double y, double psi, double v,
                             double dt) {
  const double vv = std::max(v, 1.0);  // steering gain is meaningless when stopped
  const double d = preview_distance(vv);
  const double xp = x + d * std::cos(psi);
  const double yp = y + d * std::sin(psi);
  // Lateral error of the preview point to the path, projected on the body's left axis.
  e_ = (path.y(xp) - yp) * std::cos(psi);
  const double curvature = 2.0 * e_ / (d * d);
  const double g = linear_yaw_model(vp_, vv).g_gamma;
  const double target = std::clamp(dp_.gain * vv * curvature / g, -dp_.steer_max, dp_.steer_max);
  const double step = dp_.steer_rate_max * dt;
  delta_ += std::clamp(target - delta_, -step, step);
  return delta_;
}

double SpeedController::feed_forward(double v, double grade) const {
  const double th = std::atan(grade);
  const double f = vp_.mass * kGravity * (vp_.f_roll * std::cos(th) + std::sin(th)) +
                   0.5 * vp_.rho_air * vp_.cd_a * v * v;
  return vp_.r_e * f;
}

void SpeedController::take_over(double tt, double v, double grade) {
  grade_ = grade;
  const double ff = sp_.feed_forward ? feed_forward(v, grade_) : 0.0;
  const double k = vp_.r_e * vp_.mass * sp_.ki;
  integral_ = k > 0.0 ? std::clamp((tt - ff) / k, -sp_.integral_max, sp_.integral_max) : 0.0;
}

double SpeedController::update(double v_ref, double v, double grade, double dt) {
  const double e = v_ref - v;
  // Exact discretisation of the first-order lag on the grade.
  const double a = sp_.grade_time_constant > 0.0 ? std::exp(-dt / sp_.grade_time_constant) : 0.0;
  grade_ = a * grade_ + (1.0 - a) * grade;
  const double ff = sp_.feed_forward ? feed_forward(v, grade_) : 0.0;
  const double i_new = std::clamp(integral_ + e * dt, -sp_.integral_max, sp_.integral_max);
  auto law = [&](double integ) {
    return ff + vp_.r_e * vp_.mass * (sp_.kp * e + sp_.ki * integ);
  };
  double tt = law(i_new);
  if (std::abs(tt) > tt_max() && (i_new - integral_) * tt > 0.0) {
    tt = law(integral_);
  } else {
    integral_ = i_new;
  }
  return std::clamp(tt, -tt_max(), tt_max());
}

}  // namespace tva
