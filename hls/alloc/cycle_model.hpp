// cycle_model.hpp - clock cycles of one solve on the intended hardware schedule of pso_mpc.hpp.
// The RTL is held to this number exactly (same schedule, same latencies).
//
// Operator latency (registered output): a product and its narrowing, 1 cycle (kMulLatency); the
// reciprocal and the exps are sequences of such steps on the set-up's product engine.
//
// SET-UP (per solve, rtl/setup/tva_setup.sv): one product engine (one exact product per clock,
// 36 x 54 bits on six 18x18 multipliers) under a step sequencer; every product of the set-up,
// the reciprocal's Newton steps (1/V, 1/|kappa|, 1/h, 1/y) and the 2^f polynomial (exp_small,
// exp_neg) included, is one step of one clock, its narrowing (AC_RND/AC_SAT of the C++ type)
// selected by the step. Edge 1 = the request register; the prologue's step p is written at edge
// 2 + p, then wheel i's step s at edge 2 + P + W i + s (P = kSetupPrologueSteps.size(), W =
// setup_wheel_steps(), H = kHorizon). The steps are the tables kSetupPrologueSteps and
// kSetupWheelBodySteps below (rtl/gen writes their indices into tva_cfg_pkg, SetupP* and SetupW*),
// then the response form, four steps per horizon step after the body (B = its size):
//   B + 2k, B + 1 + 2m    G_k = Phi G_{k-1} (k = 1..H-1; B itself is Gamma = G_0),
//                         M_m = g G_m (m = 0..H-1)
//   B + 2H + 2j, + 1      X_{j+1} = Phi X_j (X_0 = x0), g_i X_{j+1,i} into the exact sum of
//                         MzX_{j+1} (wheel 0 starts it, wheel 3 rounds it)
//   The polynomial is summed in the step after t^3/6 and the shift of 2^f has a step of its own
//   (or shares one with a product of another chain): one carry chain after each product.
//   => setup_cycles() = 1 + P + kWheels W = 1 + 8 + 4 x (45 + 4 x 3) = 237: wheel 3's MzX_H is
//   written at edge 237, with done_o.
// SWARM (rtl/swarm/tva_swarm.sv): the edge that samples the start is the start register (1).
// Iteration 0 (initial swarm) and iterations 1..I+N (FxConfig::iterations: I swarm moves, then N
// pattern-search iterations, golden/alloc/pso.hpp) feed the P particles into the evaluator
// pipeline, half a horizon step of a particle per clock, T = FxConfig::eval_interval = 2 kHorizon
// clocks per particle, without a gap between particles or iterations: evaluation e = it P + p
// takes slots T e .. T e + T - 1 (slice s = 2 j + h is half h of step j); its compare and pbest
// write (stage L of its last slice) is at slot T e + T + L - 2. Its move takes the running gbest
// at the edge that ends slot T e - 1, so it sees the results of e - G and earlier
// (FxConfig::gbest_delay G = ceil((T + L) / T), golden PsoConfig::gbest_delay); x, v, pbest of
// particle p are read at that edge too (registered memory reads). After the last evaluation E =
// (I + N + 1) P - 1 the pipeline drains once: its write is at slot T E + T + L - 2, the next slot
// reads the gbest plan, so the swarm takes T (E + 1) + L slots. Pipeline stages, counted from
// the second slice (h = 1) of a step (L =
// FxConfig::eval_latency = 14): stages 1..L-1 are the evaluator rtl/swarm/tva_pso_eval.sv (one
// register each: tva_eval_move 1-2, tva_eval_c2t 3, repair 4-6, the wheel-pair register 7,
// tva_eval_cost 8-13), stage L is tva_swarm's compare:
//   1  lane words -> r1, r2; c1 r1, c2 r2; w V; pbest - X, gbest - X of the step's coordinate c
//      (two move units; a and b one clock earlier, at h = 0; iteration 0: lo + R u, or the
//      warm-start coordinates as given)
//   2  V = w V + c1 r1 (pbest - X) + c2 r2 (gbest - X), clamp to +-vmax; X + V, clamp to the box
//      (pattern search: V = the candidate's offsets, gbest + V, clamp to the box)
//   3  coords -> torques of the step (FL FR RL rounded, RR by subtraction), box clamp
//   4  repair pass 1 (residual, free wheels, r (1/n), move; repair unit A)
//   5  repair pass 2 (unit A again: a step takes it on two consecutive clocks)
//   6  repair pass 3 (unit B); torques -> coords of the repaired step (the position written back)
//   7  the repaired step held for its wheel pair RL RR (FL FR go on from stage 6 one clock
//      earlier, as the step's first slice); the cost below is counted for RL RR
//   8  the pair's G_0 u_j and one more G_m u_l, M_0 u_j and one more M_m u_l (18x18;
//      rtl/swarm/tva_eval_cost.sv); u^2, du^2 of the pair
//   9  x(k+j+1) of the pair and Mz(k+j+1) (complete with RL RR), exact (carried over the
//      steps); running sums of u^2, du^2
//   10 dead zone d = SlipT(x -+ klim); x(k+3) into XTermT; err = ErrT(Mz_ref - Mz)
//   11 err^2, d^2 and their running sums; x(k+3)^2 on two shared squarers (FL FR one clock
//      earlier, RR one clock later)
//   12 weight products on two shared lanes (energy, rate two clocks earlier, front one clock
//      earlier); track, slip; rear term RL^2 + RR^2
//   13 the rear weight, the adder tree into CostT (last step)
//   14 compare with pbest_p (write of x, v, pbest) and the running gbest (last step)
// Final response: the last iteration's hand-over slot reads the gbest plan from the pbest memory;
// output register (1). kFinalCycles = 2: the start register and the output register.
#ifndef TVA_HLS_ALLOC_CYCLE_MODEL_HPP
#define TVA_HLS_ALLOC_CYCLE_MODEL_HPP

#include <array>
#include <string_view>

#include "alloc/config.hpp"

namespace tva::hls {

inline constexpr int kMulLatency = 1;
inline constexpr int kFinalCycles = 2;
// DECISION: the set-up runs on one product engine, one product per clock, instead of a pipeline
// with a multiplier per product (93.5 18x18 multipliers, 11,668 LUT6 in 37 cycles without the
// secant stiffness's seven steps, which would add to both): the
// resource budget of target.hpp (core <= 20,000 LUT6, <= 64 multipliers) leaves the set-up 12
// multipliers and 4,000 LUT6, and it runs once per solve, so it may take more clocks (237).
// The steps are listed here (the RTL takes its step indices from them): the prologue once per
// request, the wheel body and the response form (four steps per horizon step:
// G, M, X, MzX) once per wheel. The secant stiffness (pso_mpc.hpp prediction_stiffness()) adds
// seven steps per wheel: 1/|kappa| (four Newton products, the denormalisation), |kappa| h and
// the secant; mu Fz takes exp_small's product-free shift step, the normalisation of |kappa| the
// dfz step.
// One engine step of the set-up: its name (rtl/gen turns it into the RTL's step index, e.g.
// v_normalise -> tva_cfg_pkg::SetupPVNormalise) and what it computes.
struct SetupStep {
  std::string_view name;
  std::string_view what;
};
inline constexpr std::array<SetupStep, 8> kSetupPrologueSteps{{
    {"v_normalise", "V = max(v, v_min) normalised (leading one, seed ROM); Mz_ref [kNm]; Tt, t_prev clamps, x0"},
    {"v_newton1_my", "1/V Newton 1: m y"},
    {"v_newton1_y", "1/V Newton 1: y (2 - m y)"},
    {"v_newton2_my", "1/V Newton 2: m y"},
    {"v_newton2_y", "1/V Newton 2: y (2 - m y)"},
    {"v_denormalise", "1/V = y 2^q (the engine shifts), rounded into InvSpeedT"},
    {"sca_d", "D = Mz_ref ScaGain (SCA warm start, compares and adds one edge later)"},
    {"bts", "b Ts = BTsCoef / V"},
}};
inline constexpr std::array<SetupStep, 45> kSetupWheelBodySteps{{
    {"dfz_k_normalise", "dfz = Fz / Fz0 - 1; t_prev clamp; |kappa| normalised for 1/|kappa|"},
    {"k_newton1_my", "1/|kappa| Newton 1: m y"},
    {"k_newton1_y", "1/|kappa| Newton 1: y (2 - m y)"},
    {"k_newton2_my", "1/|kappa| Newton 2: m y"},
    {"k_newton2_y", "1/|kappa| Newton 2: y (2 - m y)"},
    {"k_denormalise", "1/|kappa| = y 2^q, rounded into InvKappaT"},
    {"arg", "arg = pkx3 dfz"},
    {"lin", "lin = pkx1 + pkx2 dfz"},
    {"es_z", "exp_small: z = arg log2 e -> f, m"},
    {"es_t", "exp_small: t = (f - k/64) ln 2"},
    {"es_t2", "exp_small: t^2"},
    {"es_t6", "exp_small: t / 6 (exact)"},
    {"es_t3", "exp_small: t^3 / 6"},
    {"coef_es_poly", "coef = c1 + c2 (kappa + 1); exp_small's polynomial 1 + t + t^2/2 + t^3/6 (no product)"},
    {"es_rom_poly", "exp_small: ROM x polynomial"},
    {"es_shift_mufz", "exp(arg) = 2^f << m (no product); mu Fz (exact)"},
    {"h", "h = lin exp(arg)"},
    {"kx_h_normalise", "Kx = Fz h; h normalised for 1/h"},
    {"h_newton1_my", "1/h Newton 1: m y"},
    {"h_newton1_y", "1/h Newton 1: y (2 - m y)"},
    {"h_newton2_my", "1/h Newton 2: m y"},
    {"h_newton2_y", "1/h Newton 2: y (2 - m y)"},
    {"h_denormalise", "1/h = y 2^q, rounded into InvHT"},
    {"kappa_h", "|kappa| h (exact) compared with mu: past the friction limit?"},
    {"ck_secant", "secant mu Fz (1/|kappa|) into CkT; Ck = secant or Kx"},
    {"coef_ck", "coef Ck (exact)"},
    {"klim", "klim = min(kappa_max, mu / h) (kappa_max for Fz = 0)"},
    {"gain", "gain = (d/2) side Ck"},
    {"y", "y = coef Ck / V"},
    {"en_z_y_normalise", "exp_neg: -z = -y log2 e -> f, s; y normalised for 1/y"},
    {"y_newton1_my", "1/y Newton 1: m y"},
    {"en_t", "exp_neg: t"},
    {"y_newton1_y", "1/y Newton 1: y (2 - m y)"},
    {"en_t2", "exp_neg: t^2"},
    {"y_newton2_my", "1/y Newton 2: m y"},
    {"en_t6", "exp_neg: t / 6"},
    {"y_newton2_y", "1/y Newton 2: y (2 - m y)"},
    {"en_t3", "exp_neg: t^3 / 6"},
    {"y_denormalise_en_poly", "1/y = y 2^q, rounded into InvYT; exp_neg's polynomial"},
    {"en_rom_poly", "exp_neg: ROM x polynomial"},
    {"ser_y2_en_shift", "y^2 of the series; exp(-y) = 2^f >> s (no product)"},
    {"ser_y3_phi", "y^3 of the series; Phi = PhiT(exp(-y))"},
    {"ser_y2_6", "y^2 / 6 of the series (exact)"},
    {"ser_y3_24", "y^3 / 24 of the series (exact)"},
    {"g", "g = series (y < 2^small_y_log2) or (1 - exp(-y)) / y"},
}};
constexpr int setup_wheel_steps() { return static_cast<int>(kSetupWheelBodySteps.size()) + 4 * kHorizon; }

// Set-up latency (see the SET-UP table above).
constexpr int setup_cycles() {
  static_assert(kMulLatency == 1, "the set-up engine's product and its narrowing take one clock");
  const int request = 1;  // edge 1: the request register
  return request + static_cast<int>(kSetupPrologueSteps.size()) + kWheels * setup_wheel_steps();
}

// Clocks of one iteration's feed (the pipeline does not drain between iterations).
template <class Cfg = FxConfig>
constexpr int iteration_cycles() {
  return Cfg::particles * Cfg::eval_interval;
}

// Clocks of the swarm: every iteration's feed, then one drain of the pipeline.
template <class Cfg = FxConfig>
constexpr int swarm_cycles() {
  return (Cfg::iterations + 1) * iteration_cycles<Cfg>() + Cfg::eval_latency;
}

// Clock cycles of one solve.
template <class Cfg = FxConfig>
constexpr int solve_cycles() {
  return setup_cycles() + swarm_cycles<Cfg>() + kFinalCycles;
}

// Names of the evaluator's pipeline stages; their number is the latency L.
inline constexpr std::array<std::string_view, 14> kEvalStages{
    "move_products", "move_update", "coords_to_torques", "repair_1", "repair_2", "repair_3",
    "wheel_pair", "response_products", "x_mz_sums", "dead_zone_err", "squares", "weights",
    "rear_weight_tree", "compare"};
static_assert(kEvalStages.size() == FxConfig::eval_latency, "the stage list defines L");

// DECISION: the budget of a solve is 8,000 cycles (160 us at 50 MHz, 43 times fewer than the
// paper's 344,741). The resource budget of target.hpp (20,000 LUT6, 64 multipliers for the core)
// needs the set-up on one product engine and the evaluator at two clocks per horizon step
// (config.hpp eval_interval = 6); the swarm's 1,040 evaluations (golden mpc_config.hpp: fewer
// lose the torque-rate index to sca) then take 6,240 clocks of evaluator. README.md, "Synthesis
// and the report against the paper", says what a solve of 2,500 cycles needs.
inline constexpr int kCycleBudget = 8000;
static_assert(solve_cycles() <= kCycleBudget, "one solve must fit the cycle budget");

}  // namespace tva::hls

#endif  // TVA_HLS_ALLOC_CYCLE_MODEL_HPP
