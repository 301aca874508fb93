// cycle_model.hpp - clock cycles of one solve on the intended hardware schedule of pso_mpc.hpp.
// The RTL is held to this number exactly (same schedule, same latencies).
//
// Operator latencies (registered outputs): multiplier 1 cycle; reciprocal 7 (normalise, seed ROM,
// two Newton steps of two products each, denormalise); exp 6 (x log2 e, ROM + remainder, three
// polynomial products, ROM x polynomial and shift). Each unit is pipelined with II = 1.
//
// SET-UP (per solve, rtl/setup/tva_setup.sv): the four wheels stream through one pipeline
// kSetupWheelSpacing = S clocks apart; 1/V, 1/h and 1/y share one reciprocal core (issued once
// at edge 2, then h and y in slots that differ modulo S), exp_small and exp_neg one 2^f core,
// each response-form chain one multiplier. Stage s of wheel
// i is written at edge 1 + s + S i (edge 1 = the request register); a product stage is one
// register (product and its AC_RND/AC_SAT narrowing, kMulLatency = 1). E = kExpLatency,
// R = kRecipLatency, G = max(E, R), H = kHorizon:
//   1                dfz = Fz / Fz0 - 1
//   2                pkx3 dfz (exp_small issues);  lin = pkx1 + pkx2 dfz
//   2 + E            exp(pkx3 dfz) out of the unit (lin delayed to meet it)
//   3 + E            h = lin exp;  1/h issues
//   4 + E            Ck = Fz h;  coef = c1 + c2 (kappa + 1)
//   5 + E            coef Ck (exact);  gain = (d/2) side Ck
//   6 + E            y = coef Ck / V (1/V issued at edge 2, held from 2 + R);  exp_neg, 1/y issue
//   7 + 2E           Phi = PhiT(exp(-y)) (the PhiT register)
//   7 + 2E + j       X_j = Phi X_{j-1}, j = 1..H (X_0 = x0 = kappa)
//   8 + 2E + j       g_i X_{j,i} added to the running sum of MzX_j (exact; wheel 0 starts it);
//                    wheel 3's pass rounds it into MzX_j
//   4 + E + R        klim = min(kappa_max, mu / h) (kappa_max for Fz = 0)
//   6 + E + G        y^2, y^3 of the series, exp(-y) and 1/y aligned
//   7 + E + G        g = series (y < 2^small_y_log2) or (1 - exp(-y)) / y
//   8 + E + G        Gamma = b Ts g (b Ts = BTsCoef / V registered at 2 + R)
//   8 + E + G + k    G_k = Phi G_{k-1}, k = 1..H-1 (G_0 = Gamma)
//   9 + E + G + m    M_m = g G_m, m = 0..H-1
//   beside the wheels: Tt and t_prev clamps, x0, Mz_ref [kNm] at edge 2; SCA warm start (one
//   product, then compares and adds) at edge 3.
//   => setup_cycles() = 9 + E + G + H + S (kWheels - 1) = 37: wheel 3's M_{H-1} is written at
//   edge 37, with done_o (MzX_H at edge 9 + 2E + H + S (kWheels - 1) = 36).
// SWARM (rtl/swarm/tva_swarm.sv): the edge that samples the start is the start register (1).
// Iteration 0 (initial swarm) and iterations 1..I each feed the P particles into the evaluator
// pipeline, half a horizon step of a particle per clock, T = FxConfig::eval_interval = 2 kHorizon
// clocks per particle (slots T p .. T p + T - 1; slice s = 2 j + h is half h of step j);
// particle p's compare and pbest write (stage L of its last slice) is at slot T p + T + L - 2;
// the synchronous gbest waits for the last particle to leave (slot T P + L - 2), and slot T P +
// L - 1 hands the iteration's gbest position to the next iteration's moves (double buffer) while
// particle 0's x, v, pbest are read (registered memory reads); so an iteration takes T P + L
// cycles. Pipeline stages, counted from the second slice (h = 1) of a step (L =
// FxConfig::eval_latency = 14): stages 1..L-1 are the evaluator rtl/swarm/tva_pso_eval.sv (one
// register each: tva_eval_move 1-2, tva_eval_c2t 3, repair 4-6, the wheel-pair register 7,
// tva_eval_cost 8-13), stage L is tva_swarm's compare:
//   1  lane words -> r1, r2; c1 r1, c2 r2; w V; pbest - X, gbest - X of the step's coordinate c
//      (two move units; a and b one clock earlier, at h = 0; iteration 0: lo + R u, or the
//      warm-start coordinates as given)
//   2  V = w V + c1 r1 (pbest - X) + c2 r2 (gbest - X), clamp to +-vmax; X + V, clamp to the box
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
// DECISION: in the set-up, wheel i enters a stage kSetupWheelSpacing clocks after wheel i - 1
// (was 1). With 4 (>= kHorizon, a power of two), the stages of each response-form chain (X, MzX,
// G, M) never hold a wheel at the same clock, so each chain runs on one multiplier instead of
// kHorizon (15 of the set-up's 18x18 multipliers), and 1/h and 1/y take distinct slots of one
// reciprocal core without waiting; the set-up takes 9 clocks more (37).
inline constexpr int kSetupWheelSpacing = 4;

// Set-up latency from the operator latencies (see the SET-UP table above).
constexpr int setup_cycles() {
  static_assert(kMulLatency == 1, "the set-up RTL registers each product stage once");
  const int request = 1;  // edge 1: the request register
  // One register each: the product stages, and the PhiT narrowing of exp(-y).
  const int dfz = kMulLatency, arg = kMulLatency, h = kMulLatency, ck = kMulLatency;
  const int coef_ck = kMulLatency, y = kMulLatency, g = kMulLatency, gamma = kMulLatency;
  const int inv_h_mu = kMulLatency, phi_reg = 1;
  const int y_stage = dfz + arg + kExpLatency + h + ck + coef_ck + y;
  // exp(-y) and 1/y side by side, then g and Gamma.
  const int g_inputs = kExpLatency > kRecipLatency ? kExpLatency : kRecipLatency;
  const int gamma_stage = y_stage + g_inputs + g + gamma;
  // klim chain: dfz, arg, exp_small, h, 1/h, mu / h. 1/h and 1/y issue on one reciprocal core,
  // exp_small and exp_neg on one 2^f core: their stages must differ modulo the wheel spacing.
  const int h_stage = dfz + arg + kExpLatency + h;
  const int klim_stage = h_stage + kRecipLatency + inv_h_mu;
  static_assert(kSetupWheelSpacing >= kHorizon && (kSetupWheelSpacing & (kSetupWheelSpacing - 1)) == 0,
                "one multiplier per response-form chain needs a power-of-two spacing >= kHorizon");
  static_assert((y_stage - h_stage) % kSetupWheelSpacing != 0, "1/h and 1/y slots must differ");
  static_assert((y_stage - dfz - arg) % kSetupWheelSpacing != 0, "exp_small and exp_neg slots must differ");
  // Response form: G_1 .. G_{H-1} after Gamma (one product each), then M_{H-1} = g G_{H-1}.
  const int g_chain = (kHorizon - 1) * kMulLatency, m_product = kMulLatency;
  const int m_stage = gamma_stage + g_chain + m_product;
  // X_1 .. X_H after Phi (one product each), then the last g_i X_{H,i} into MzX_H.
  const int phi_stage = y_stage + kExpLatency + phi_reg;
  const int x_chain = kHorizon * kMulLatency, mzx_product = kMulLatency;
  const int mzx_stage = phi_stage + x_chain + mzx_product;
  // The once-per-request 1/V (issued at edge 2, ready after edge 1 + R) is there for wheel 0's
  // y stage. M_{H-1} is always the last output (its stage minus MzX_H's is G - E >= 0, minus
  // Gamma's H, minus klim's 4 + G - R + H), so the RTL's done_o is timed on it.
  static_assert(request + kRecipLatency + 1 <= y_stage, "1/V must be held for wheel 0's y");
  static_assert(m_stage >= mzx_stage && m_stage > gamma_stage && m_stage > klim_stage,
                "M_{H-1} is the last output");
  const int wheels_stagger = kSetupWheelSpacing * (kWheels - 1);
  return request + m_stage + wheels_stagger;
}

template <class Cfg = FxConfig>
constexpr int iteration_cycles() {
  return Cfg::particles * Cfg::eval_interval + Cfg::eval_latency;
}

// Clock cycles of one solve.
template <class Cfg = FxConfig>
constexpr int solve_cycles() {
  return setup_cycles() + (Cfg::iterations + 1) * iteration_cycles<Cfg>() + kFinalCycles;
}

// Names of the evaluator's pipeline stages; their number is the latency L.
inline constexpr std::array<std::string_view, 14> kEvalStages{
    "move_products", "move_update", "coords_to_torques", "repair_1", "repair_2", "repair_3",
    "wheel_pair", "response_products", "x_mz_sums", "dead_zone_err", "squares", "weights",
    "rear_weight_tree", "compare"};
static_assert(kEvalStages.size() == FxConfig::eval_latency, "the stage list defines L");

// DECISION: the budget of a solve is 8,000 cycles (160 us at 50 MHz, 43 times fewer than the
// paper's 344,741). It was 4,000 with one horizon step per clock (3,939 cycles); the resource
// budget of target.hpp needs fewer multipliers in the evaluator and the set-up, so the evaluator
// takes two clocks per step (config.hpp eval_interval = 6).
inline constexpr int kCycleBudget = 8000;
static_assert(solve_cycles() <= kCycleBudget, "one solve must fit the cycle budget");

}  // namespace tva::hls

#endif  // TVA_HLS_ALLOC_CYCLE_MODEL_HPP
