// cycle_model.hpp - clock cycles of one solve on the intended hardware schedule of pso_mpc.hpp.
// The RTL is held to this number exactly (same schedule, same latencies).
//
// Operator latencies (registered outputs): multiplier 1 cycle; reciprocal 7 (normalise, seed ROM,
// two Newton steps of two products each, denormalise); exp 6 (x log2 e, ROM + remainder, three
// polynomial products, ROM x polynomial and shift). Each unit is pipelined with II = 1.
//
// SET-UP (per solve, rtl/setup/tva_setup.sv): the four wheels stream through one pipeline one
// clock apart; 1/V, exp_small, 1/h, exp_neg and 1/y each have their own unit. Stage s of wheel
// i is written at edge 1 + s + i (edge 1 = the request register); a product stage is one
// register (product and its AC_RND/AC_SAT narrowing, kMulLatency = 1). E = kExpLatency,
// R = kRecipLatency, G = max(E, R):
//   1                dfz = Fz / Fz0 - 1
//   2                pkx3 dfz (exp_small issues);  lin = pkx1 + pkx2 dfz
//   2 + E            exp(pkx3 dfz) out of the unit (lin delayed to meet it)
//   3 + E            h = lin exp;  1/h issues
//   4 + E            Ck = Fz h;  coef = c1 + c2 (kappa + 1)
//   5 + E            coef Ck (exact);  gain = (d/2) side Ck
//   6 + E            y = coef Ck / V (1/V issued at edge 2, ready at 1 + R);  exp_neg, 1/y issue
//   7 + 2E           Phi = PhiT(exp(-y))
//   4 + E + R        klim = min(kappa_max, mu / h) (kappa_max for Fz = 0)
//   6 + E + G        y^2, y^3 of the series, exp(-y) and 1/y aligned
//   7 + E + G        g = series (y < 2^small_y_log2) or (1 - exp(-y)) / y
//   8 + E + G        Gamma = b Ts g (b Ts = BTsCoef / V registered at 2 + R)
//   beside the wheels: Tt and t_prev clamps, x0, Mz_ref [kNm] at edge 2; SCA warm start (one
//   product, then compares and adds) at edge 3.
//   => setup_cycles() = 8 + E + G + kWheels = 25: wheel 3's Gamma is written at edge 25, with
//   done_o.
// SWARM (rtl/swarm/tva_swarm.sv): the edge that samples the start is the start register (1).
// Iteration 0 (initial swarm) and iterations 1..I each feed the P particles into the evaluator
// pipeline one per clock (slots 0..P-1); particle p's compare and pbest write (stage L) is at slot
// p + L - 1; the synchronous gbest waits for the last particle to leave (slot P + L - 2), and slot
// P + L - 1 hands the iteration's gbest position to the next iteration's moves (double buffer)
// while particle 0's x, v, pbest are read (registered memory reads); so an iteration takes P + L
// cycles. Pipeline stages (L = FxConfig::eval_latency = 12):
//   1  lane words, r1 r2, c1 r1 and c2 r2 (iteration 0: u, lo + R u, or the warm-start coordinates)
//   2  w V, c1 r1 (pbest - X), c2 r2 (gbest - X)
//   3  V sum and clamp, X + V and clamp
//   4  coords -> torques (FL FR RL rounded, RR by subtraction), box clamp
//   5  repair pass 1 (residual, free wheels, r (1/n), move)
//   6  repair pass 2
//   7  repair pass 3
//   8  torques -> coords write-back; u^2, du^2; x1 = Phi x0 + Gamma u0
//   9  x2 = Phi x1 + Gamma u1; Mz1 = sum g x1; dead zone d1
//   10 x3; Mz2, d2; err1^2
//   11 Mz3, d3, err2^2, err3^2, x3^2; sums of squares
//   12 weight products, adder tree into CostT, compare with pbest_p (write) and the running gbest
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

// Set-up latency from the operator latencies (see the SET-UP table above).
constexpr int setup_cycles() {
  static_assert(kMulLatency == 1, "the set-up RTL registers each product stage once");
  const int request = 1;  // edge 1: the request register
  // Stage of y: dfz, arg, exp_small, h, Ck, coef Ck, y.
  const int y_stage = 2 * kMulLatency + kExpLatency + 4 * kMulLatency;
  // exp(-y) and 1/y side by side, then g and Gamma.
  const int g_inputs = kExpLatency > kRecipLatency ? kExpLatency : kRecipLatency;
  const int gamma_stage = y_stage + g_inputs + 2 * kMulLatency;
  // klim chain: dfz, arg, exp_small, h, 1/h, mu / h.
  const int klim_stage = 2 * kMulLatency + kExpLatency + kMulLatency + kRecipLatency + kMulLatency;
  const int last_stage = gamma_stage > klim_stage ? gamma_stage : klim_stage;
  const int wheels_stagger = kWheels - 1;
  return request + last_stage + wheels_stagger;
}
// The once-per-request 1/V (issued at edge 2, ready after edge 1 + R) is there for wheel 0's y
// stage. Gamma is always the last output (gamma_stage - klim_stage = 4 + G - R > 0), so the
// RTL's done_o is timed on it.
static_assert(1 + kRecipLatency <= 2 * kMulLatency + kExpLatency + 4 * kMulLatency,
              "1/V must be ready for wheel 0's y");

template <class Cfg = FxConfig>
constexpr int iteration_cycles() {
  return Cfg::particles + Cfg::eval_latency;
}

// Clock cycles of one solve.
template <class Cfg = FxConfig>
constexpr int solve_cycles() {
  return setup_cycles() + (Cfg::iterations + 1) * iteration_cycles<Cfg>() + kFinalCycles;
}

// Names of the evaluator's pipeline stages; their number is the latency L.
inline constexpr std::array<std::string_view, 12> kEvalStages{
    "rng_cr", "vel_products", "vel_pos_update", "coords_to_torques", "repair_1", "repair_2",
    "repair_3", "coords_writeback_x1", "x2_mz1", "x3_mz2", "mz3_squares", "cost_compare"};
static_assert(kEvalStages.size() == FxConfig::eval_latency, "the stage list defines L");

inline constexpr int kCycleBudget = 2000;
static_assert(solve_cycles() <= kCycleBudget, "one solve must fit the cycle budget");

}  // namespace tva::hls

#endif  // TVA_HLS_ALLOC_CYCLE_MODEL_HPP
