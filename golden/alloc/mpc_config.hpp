// MPC allocation cost of eqs. (15)-(24) and the PSO that solves it: weights, horizon, scales and
// swarm settings. The single source for these numbers; the fixed-point configuration and the RTL
// package are derived from it.
#pragma once

#include <cstdint>

namespace tva {

struct MpcWeights {
  // Eq. (25).
  double q = 8550.0;    // Mz tracking, per horizon step
  double r0 = 7500.0;   // torque energy, per wheel and step
  double s0 = 1050.0;   // torque rate, per wheel and step
  // Terminal cost P of Section 5.1 on the slip state x(k+p): diag(P_front, P_front, P_rear, P_rear).
  double p_front = 0.2597e5;
  double p_rear = 2.2042e5;
  // Slip penalty of eq. (18), weight left open by the paper. The cost adds
  // w_slip * E_i(k+j)^2 for every wheel and predicted step. With w_slip = 1e6 a slip 10 % beyond
  // kappa_max (E = 0.1) costs 10,000, as much as a 1.08 kNm yaw-moment error or a 1.15 kNm torque
  // held on one wheel: large enough that the optimum stays at the slip limit on low friction,
  // small enough that the cost stays well scaled for the solver (same order as P).
  double w_slip = 1.0e6;
};

// Normalisation that makes the paper's weights meaningful. The weights of eq. (25) balance when
// Mz and the torques are in kNm and slip is dimensionless: a 100 Nm error in Mz costs 85.5, a
// 100 Nm torque 75, a 100 Nm step 10.5 and a slip of 0.02 on a rear wheel 88. In Nm the slip
// terms (P, eq. (18)) would be 1e6 times too small to act at all.
inline constexpr double kTorqueScale = 1000.0;  // [Nm] per cost unit (torques and Mz in kNm)

// Horizon p = m = 3 (eq. (25)). A compile-time constant: the decision vector, the PSO's
// dimension (3 per step) and the hardware's loop bounds are sized by it.
inline constexpr int kHorizon = 3;

// Lowest speed the prediction model uses [m/s]. Eq. (9) divides by V; requests with
// 0 < v < kModelMinSpeed are answered with the model at kModelMinSpeed (validate() rejects v <= 0).
inline constexpr double kModelMinSpeed = 1.0;

// Stiffness Ck of the prediction model (mpc_model.hpp, DECISION "secant stiffness").
enum class SlipStiffness {
  kZeroSlip,  // Ck = Kx of eq. (10), the tyre's slope at zero slip, whatever the measured slip
  kSecant,    // Ck = min(Kx, mu Fz / |kappa|): the secant of the saturating tyre at the measured slip
};

struct MpcConfig {
  int horizon = kHorizon;   // p = m = 3 (eq. (25)); the model rejects any other value
  double ts = 0.01;         // control period [s] (Section 5.1)
  MpcWeights w{};
  SlipStiffness stiffness = SlipStiffness::kSecant;
};

// Tuned with tb/bench/tva_alloc_quality on the realistic instances of golden/alloc/quality.hpp
// (tuning set: 2000 requests, seed 1; figures below: held-out set of 5000 requests, seed 7, with
// the secant stiffness: `tva_alloc_quality --count 5000 --seed 7 --particles P --iterations I
// --inertia W --vmax-frac V --c1 C1 --c2 C2 --pattern N --pattern-step S`). Gap = 100 (J_pso -
// J*) / J*; "ctrl" = relative to J* minus the unavoidable common-mode energy.
//   P x I    w     vmax  c1/c2          N  step   median    p99     max    | ctrl p99
//   16 x 64  0.7298 0.25 1.496/1.496    0  -      0.010 %   3.27 %  11.3 % | 6.95 %
//   32 x 32  0.7298 0.25 1.496/1.496    0  -      0.118 %   6.90 %  20.2 % | 22.1 %
//   16 x 64  0.60   0.05 1.2/1.8        0  -      0.0001 %  0.78 %  2.5 %  | 1.36 %
//   20 x 50  0.60   0.05 1.2/1.8        0  -      0.0008 %  1.01 %  5.2 %  | 1.63 %
//   32 x 32  0.55   0.05 1.2/1.8        0  -      0.0046 %  1.39 %  6.9 %  | 2.64 %
//   16 x 40  0.60   0.05 1.2/1.8        24 32 Nm  0.0001 %  0.17 %  1.40 % | 0.18 %
//   16 x 40  0.60   0.05 1.2/1.8        24 64 Nm  0.0003 %  0.014 % 0.28 % | 0.066 %
//   16 x 34  0.60   0.05 1.2/1.8        30 48 Nm  0.0000 %  0.091 % 1.20 % | 0.096 %  <- chosen
//   (N = pattern iterations, 3 per step size; every row has 1,040 evaluations except the
//   32 x 32 ones; every row with the delayed gbest, gbest_delay = 4. 16 x 40 + 24 from 64 Nm has
//   the smaller gap on these requests, but in the closed loop its J3e is 766,544 on
//   dlc_mu0.3_60kmh (above sca's 758,607) and 1.456e6 on dlc_mu0.3_60kmh_grip, against the
//   chosen setting's 746,526 and 1.414e6: `tva_sim --scenario S --allocator mpc_golden
//   --particles 16 --iterations 40 --pattern 24 --pattern-step 64`.)
// Low inertia and a tight velocity clamp suit this convex cost with good warm starts; c2 > c1
// pulls harder to the global best.
// CHOSEN 16 x (1 + 34 + 30): 34 swarm moves, then 30 pattern iterations from 48 Nm, 1,040
// evaluations. The swarm finds the basin; the pattern search (pso.hpp SPECIFICATION) then walks
// along the single-pair torque transfers, the directions in which the swarm's noise hides: where
// the slip penalty acts its dead zone makes the cost's valley narrow along one wheel's torque
// and flat along the others, and the torque-rate index J3e of eq. (28) integrates any noise left
// in the plan squared over 1,500 steps. That index decides the swarm's size: on dlc_mu0.3_60kmh
// the formulation's own optimum (mpc_exact) beats sca's J3e by only 1.7 % (745,494 against
// 758,607), so the PSO's plans must be that close to the optimum step after step. Measured J3e of
// mpc_golden there (G = 4): 16 x (1 + 34 + 30) 746,526 (chosen); 8 x (1 + 34 + 30) 758,355;
// 8 x (1 + 22 + 20) 836,019; 8 x (1 + 16 + 14) 1,040,700; 16 x (1 + 12 + 10) 1,043,550: below
// about 1,000 evaluations mpc_golden loses J3e to sca (tests/tb LowFriction.MpcGoldenBeatsScaOnAllThreeIndices).
// The cost gap to the exact optimum of each swarm (p99 over mpc_golden's closed-loop requests of
// dlc_mu0.3_60kmh and of the critical dlc_mu0.3_60kmh_traction, with G = 4 and G = 0) is in
// README.md's design-space block (report.json "design_space"). A solve of 1,040
// evaluations at 6 clocks each (hls/alloc/config.hpp eval_interval) is 6,240 clocks of
// evaluator: README.md's DECISION on the cycles. report.json "design_space" gives the current
// figures with the Yosys resources of each point; the step halves 9 times, from 48 Nm to
// 0.094 Nm, every size exactly on the fixed-point coordinate grid (hls/alloc/config.hpp asserts
// it).
// P is a power of two (addressing, reductions).
struct PsoConfig {
  int particles = 16;
  int iterations = 34;          // swarm moves after the initial swarm
  double inertia = 0.60;        // w
  double c1 = 1.2;              // cognitive acceleration
  double c2 = 1.8;              // social acceleration
  double vmax_frac = 0.05;      // velocity clamp as a fraction of each dimension's range (4 Te_max)
  std::uint64_t seed = 0x5eed2015;
  // Pattern search after the swarm (pso.hpp SPECIFICATION): P (I + N + 1) evaluations a solve.
  int pattern_iterations = 30;       // N
  double pattern_step = 48.0;        // first step delta_0 [Nm]
  int pattern_level_iterations = 3;  // K: iterations per step size, then the step halves
  // G: the global best an evaluation's move sees (pso.hpp SPECIFICATION). G >= 1: the best of
  // all evaluations committed G or more evaluations before it (a running gbest, no wait at the
  // end of an iteration); G = 0: the gbest of the end of the previous iteration (synchronous).
  // DECISION: G = 4, the hardware's: its evaluator (rtl/swarm/tva_pso_eval.sv) takes a particle
  // every T = 6 clocks and returns its cost L = 14 clocks after its last slice, so a result
  // reaches the gbest register before the move ceil((T + L) / T) = 4 particles later reads it
  // (hls/alloc/config.hpp asserts the two agree). The synchronous gbest would cost L clocks of
  // an empty pipeline per iteration (cycle_model.hpp); its PSO quality is reported beside this
  // one in report.json "design_space".
  int gbest_delay = 4;
};

// Reference solver (golden/alloc/exact.hpp): NLopt SLSQP with restarts.
struct ExactConfig {
  int random_starts = 2;        // random feasible starts on top of the structured ones
  double ftol_rel = 1e-15;      // relative cost tolerance
  double xtol_rel = 1e-12;      // relative step tolerance
  double eq_tol = 1e-12;        // equality tolerance in kNm
  int max_evals = 2000;         // per start
  std::uint64_t seed = 0xe8ac7;  // random starts; fixed per solve, so results keep no history
};

}  // namespace tva
