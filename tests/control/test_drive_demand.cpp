// The driver's drive demand (golden/control/drive_demand.hpp): the pedal through its lag inside
// its X range, the speed controller outside it, bumpless take-over at the release.
#include <gtest/gtest.h>

#include <cmath>

#include "control/drive_demand.hpp"

namespace tva {
namespace {

constexpr double kDt = 0.01;

TEST(DriveDemand, WithoutAPedalItIsTheSpeedController) {
  const VehicleParams vp{};
  const ControlParams cp{};
  DriveDemand d(vp, cp.speed, cp.pedal, PedalProfile{});
  SpeedController s(vp, cp.speed);
  for (int k = 0; k < 300; ++k) {
    const double x = 0.2 * k, v = 16.0 + 0.001 * k, g = k > 150 ? 0.08 : 0.0;
    EXPECT_EQ(d.update(x, v, g, 16.7, kDt), s.update(16.7, v, g, kDt)) << k;
  }
  EXPECT_FALSE(d.pedal_pressed());
}

TEST(DriveDemand, PedalRampsThroughItsLagThenHandsOverBumplessly) {
  const VehicleParams vp{};
  ControlParams cp{};
  PedalProfile pedal;
  pedal.position = 0.5;
  pedal.from_x = 10.0;
  pedal.to_x = 50.0;
  DriveDemand d(vp, cp.speed, cp.pedal, pedal);
  EXPECT_DOUBLE_EQ(d.pedal_torque(), 0.5 * 4.0 * vp.te_max);
  double x = 0.0, prev = 0.0, at_press = 0.0;
  bool seen_press = false;
  for (int k = 0; x < 80.0; ++k) {
    const double tt = d.update(x, 20.0, 0.0, 20.0, kDt);
    if (x >= 10.0 && x < 50.0) {
      if (!seen_press) {
        seen_press = true;
        at_press = prev;
        // First period of the pedal: one step of the lag from the demand before.
        const double a = std::exp(-kDt / cp.pedal.time_constant);
        EXPECT_NEAR(tt, a * at_press + (1.0 - a) * d.pedal_torque(), 1e-9);
      }
      EXPECT_GE(tt, prev - 1e-9);  // rises monotonically towards the pedal's torque
      EXPECT_LE(tt, d.pedal_torque() + 1e-9);
    }
    if (x >= 50.0 && x < 50.2) {
      // Released at the speed error zero: the speed controller starts where the pedal was.
      EXPECT_NEAR(tt, prev, 1e-6 * d.pedal_torque());
    }
    prev = tt;
    x += 20.0 * kDt;
  }
  EXPECT_TRUE(seen_press);
  EXPECT_TRUE(d.pedal_pressed());
  // After 40 m at 20 m/s (2 s = 10 time constants) the pedal's demand is reached.
  DriveDemand d2(vp, cp.speed, cp.pedal, pedal);
  double t2 = 0.0;
  for (double xx = 10.0; xx < 50.0; xx += 0.2) t2 = d2.update(xx, 20.0, 0.0, 20.0, kDt);
  EXPECT_NEAR(t2, d.pedal_torque(), 1e-3 * d.pedal_torque());
}

TEST(DriveDemand, RejectsABadPedal) {
  const VehicleParams vp{};
  const ControlParams cp{};
  PedalProfile p;
  p.position = 1.5;
  EXPECT_THROW(DriveDemand(vp, cp.speed, cp.pedal, p), std::invalid_argument);
  p.position = -0.1;
  EXPECT_THROW(DriveDemand(vp, cp.speed, cp.pedal, p), std::invalid_argument);
}

}  // namespace
}  // namespace tva
