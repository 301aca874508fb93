// Gains of the plant-side controllers: reference model (eq. (3)), upper controller (desired yaw
// moment and front steering compensation), preview driver and speed controller. The single
// source of these numbers; every default is the paper's value where the paper gives one, and a
// documented choice otherwise.
#pragma once

namespace tva {

// Reference model, eq. (3) with the factors of eq. (25).
struct RefModelParams {
  double k_wn = 1.9;   // omega_d = k_wn * omega_n       (eq. (25))
  double k_xi = 1.3;   // xi_d    = k_xi * xi            (eq. (25))
  double k_g = 0.83;   // steady gain k_g * G_gamma(0)   (eq. (25))
  // RK4 substeps per control period. The fastest pole of the reference is omega_d ~ 9-12 rad/s,
  // so h = Ts/4 = 2.5 ms gives omega_d h < 0.03: RK4 is exact to ~1e-9 per step there.
  int rk4_substeps = 4;
  // Below this speed eq. (2) is ill-conditioned (terms in 1/V, 1/V^2); the model uses this speed
  // instead. The scenarios never go near it; it only keeps a stopped vehicle finite.
  double v_min = 1.0;  // [m/s]
};

// Upper controller: triple-step yaw moment (steady state + reference feed-forward + error
// feedback), Zhao, Gao, Ren, J. Franklin Inst. 352 (2015), and sideslip steering compensation.
struct UpperParams {
  // Error dynamics e'' + k1 e' + k0 e = 0 on the integral of e = gamma_r - gamma:
  // s^2 + k1 s + k0 with k1 = 2 zeta w, k0 = w^2. See README.md for the tuning.
  double k1 = 12.0;          // [1/s]
  double k0 = 36.0;          // [1/s^2]
  // Anti-windup: |integral(e)| is held below this [rad] (a 0.05 rad/s error for 1 s), and the
  // integral stops while Mz is saturated in the direction the integral would push it.
  double integral_max = 0.05;
  // Sideslip compensation delta_f = sat(-k_beta (beta - beta_r), +-delta_f_max).
  double k_beta = 0.5;       // [rad/rad] 1 deg of counter-steer per 2 deg of sideslip
  double delta_f_max = 0.0524;  // [rad] = 3 deg
  // Use the cubic tyre model (6) estimate of the axle forces ("steady-state" step). Disabling it
  // leaves the pure feed-forward + feedback law (used by tests to isolate the feedback).
  bool tyre_force_compensation = true;
};

// Single-point preview driver.
struct DriverParams {
  // t_p [s]: preview distance V t_p. Tuned on the paper's mu = 0.3 run (tb/README.md): shorter
  // previews follow the lanes more tightly and ask for more lateral acceleration than mu = 0.3
  // gives (at 0.64 s and below the controlled vehicle leaves lane 5); longer ones cut the corners
  // so much that even the uncontrolled vehicle stays inside the sideslip bound (0.70 s and up).
  double preview_time = 0.68;
  double preview_min = 5.0;       // [m] lower bound of the preview distance
  double gain = 1.0;              // multiplies the steady-state (linear model) steering for the
                                  // curvature that reaches the preview point
  double steer_rate_max = 0.70;   // [rad/s] at the road wheels (~640 deg/s at the wheel, 16:1)
  double steer_max = 0.50;        // [rad] at the road wheels
};

// Speed controller (PI on the speed error with anti-windup + resistance/grade feed-forward).
struct SpeedParams {
  double kp = 1.0;          // [1/s]   acceleration demand per m/s of speed error
  double ki = 0.3;          // [1/s^2]
  double integral_max = 10.0;  // [m] |integral of the speed error| bound (anti-windup): ki x 10 m
                              // = 3 m/s^2, enough for a 30 % grade without feed-forward
  bool feed_forward = true;   // the driver sees the slope and knows the running resistances
  // The driver's foot does not step: the grade feed-forward follows the road grade through a
  // first-order lag. Without it the grade step at the slope start (a 310 Nm step in Tt on the
  // 8 % slope) would be the largest torque rate of the whole run and dominate J3e, eq. (28),
  // for every allocator alike (the sum constraint (24) passes Tt through unchanged).
  double grade_time_constant = 0.5;  // [s]
};

// Driver's pedal (golden/control/drive_demand.hpp).
struct PedalParams {
  // First-order lag from the pedal position to the demand Tt [s]. DECISION: 0.2 s, a quick
  // foot: the paper gives none; the motors' own lag (eq. (12)) is the plant's and comes after.
  double time_constant = 0.2;
};

struct ControlParams {
  RefModelParams ref{};
  UpperParams upper{};
  DriverParams driver{};
  SpeedParams speed{};
  PedalParams pedal{};
};

}  // namespace tva
