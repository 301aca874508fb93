// cycle_model.hpp - clock cycles of one solve on the intended hardware schedule of pso_mpc.hpp.
// The RTL is held to this number exactly (same schedule, same latencies).
//
// Operator latencies (registered outputs): multiplier 1 cycle; reciprocal 7 (normalise, seed ROM,
// two Newton steps of two products each, denormalise); exp 6 (x log2 e, ROM + remainder, three
// polynomial products, ROM x polynomial and shift). Each unit is pipelined with II = 1.
//
// SET-UP (per solve, rtl/setup/tva_setup.sv): one product engine (one exact product per clock,
// 36 x 54 bits on six 18x18 multipliers) under a step sequencer; every product of the set-up,
// the reciprocal's Newton steps (1/V, 1/h, 1/y) and the 2^f polynomial (exp_small, exp_neg)
// included, is one step of one clock, its narrowing (AC_RND/AC_SAT of the C++ type) selected by
// the step. Edge 1 = the request register; the prologue's step p is written at edge 2 + p, then
// wheel i's step s at edge 2 + P + W i + s (P = kSetupPrologueSteps.size(), W =
// setup_wheel_steps(), H = kHorizon):
//   prologue  0      V normalised (leading one, seed ROM);  Mz_ref [kNm];  Tt, t_prev clamps, x0
//             1..4   1/V: two Newton steps (m y;  y (2 - m y))
//             5      1/V = y 2^q (the engine shifts), rounded into InvSpeedT
//             6      D = Mz_ref ScaGain (SCA warm start, compares and adds one edge later)
//             7      b Ts = BTsCoef / V
//   wheel     0      dfz = Fz / Fz0 - 1;  t_prev clamp;  |kappa| normalised for 1/|kappa|
//             1..4   1/|kappa|: two Newton steps
//             5      1/|kappa| = y 2^q, rounded into InvKappaT
//             6, 7   pkx3 dfz;  lin = pkx1 + pkx2 dfz
//             8..12  exp_small: z = x log2 e, t, t^2, t/6, t^3/6
//             13     coef = c1 + c2 (kappa + 1);  polynomial 1 + t + t^2/2 + t^3/6 (no product)
//             14     ROM x polynomial
//             15     exp = 2^f << m (no product);  mu Fz (exact)
//             16     h = lin exp
//             17     Kx = Fz h;  h normalised for 1/h
//             18..21 1/h: two Newton steps
//             22     1/h = y 2^q, rounded into InvHT
//             23     |kappa| h (exact) compared with mu: past the friction limit?
//             24     secant mu Fz (1/|kappa|) into CkT;  Ck = secant or Kx
//             25     coef Ck (exact)
//             26     klim = min(kappa_max, mu / h) (kappa_max for Fz = 0)
//             27     gain = (d/2) side Ck
//             28     y = coef Ck / V
//             29     exp_neg: -z = -y log2 e;  y normalised for 1/y
//             30..37 1/y's Newton steps (30, 32, 34, 36) between exp_neg's t, t^2, t/6, t^3/6
//             38     1/y = y 2^q, rounded into InvYT;  exp_neg's polynomial
//             39     exp_neg's ROM x polynomial
//             40     y^2 of the series;  exp(-y) = 2^f >> s (no product)
//             41     y^3 of the series;  Phi = PhiT(exp(-y))
//             42, 43 y^2 / 6, y^3 / 24 (exact)
//             44     g = series (y < 2^small_y_log2) or (1 - exp(-y)) / y
//             45     Gamma = b Ts g (= G_0)
//             45 + 2k, 46 + 2m     G_k = Phi G_{k-1} (k = 1..H-1), M_m = g G_m (m = 0..H-1)
//             45 + 2H + 2j, + 1    X_{j+1} = Phi X_j (X_0 = x0), g_i X_{j+1,i} into the exact
//                                  sum of MzX_{j+1} (wheel 0 starts it, wheel 3 rounds it)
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
inline constexpr int kRecipLatency = 7;
inline constexpr int kExpLatency = 6;
inline constexpr int kFinalCycles = 2;
// DECISION: the set-up runs on one product engine, one product per clock, instead of a pipeline
// with a multiplier per product (93.5 18x18 multipliers, 11,668 LUT6 in 37 cycles, measured
// before the secant stiffness's seven steps, which would add to it): the
// resource budget of target.hpp (core <= 20,000 LUT6, <= 64 multipliers) leaves the set-up 12
// multipliers and 4,000 LUT6, and it runs once per solve, so it may take more clocks (237).
// The steps are listed here (the RTL's step tables check their counts against these): the
// prologue once per request, the wheel body and the response form (four steps per horizon step:
// G, M, X, MzX) once per wheel. The secant stiffness (pso_mpc.hpp prediction_stiffness()) adds
// seven steps per wheel: 1/|kappa| (four Newton products, the denormalisation), |kappa| h and
// the secant; mu Fz takes exp_small's product-free shift step, the normalisation of |kappa| the
// dfz step.
inline constexpr std::array<std::string_view, 8> kSetupPrologueSteps{
    "v_normalise", "v_newton1_my", "v_newton1_y", "v_newton2_my", "v_newton2_y", "v_denormalise", "sca_d",
    "bts"};
inline constexpr std::array<std::string_view, 45> kSetupWheelBodySteps{
    "dfz_k_normalise", "k_newton1_my", "k_newton1_y", "k_newton2_my", "k_newton2_y", "k_denormalise",
    "arg", "lin", "es_z", "es_t", "es_t2", "es_t6", "es_t3", "coef_es_poly", "es_rom_poly", "es_shift_mufz",
    "h", "kx_h_normalise", "h_newton1_my", "h_newton1_y", "h_newton2_my", "h_newton2_y", "h_denormalise",
    "kappa_h", "ck_secant", "coef_ck", "klim", "gain", "y", "en_z_y_normalise", "y_newton1_my", "en_t",
    "y_newton1_y", "en_t2", "y_newton2_my", "en_t6", "y_newton2_y", "en_t3", "y_denormalise_en_poly",
    "en_rom_poly", "ser_y2_en_shift", "ser_y3_phi", "ser_y2_6", "ser_y3_24", "g"};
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
