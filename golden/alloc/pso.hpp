// Particle swarm optimiser for the MPC allocation cost (mpc_model.hpp): the golden model that the
// fixed-point HLS C++ and the RTL reproduce, iteration by iteration.
//
// ======================================= SPECIFICATION =======================================
// Sizes. P = PsoConfig::particles, I = PsoConfig::iterations, N = PsoConfig::pattern_iterations,
// K = PsoConfig::pattern_level_iterations, G = PsoConfig::gbest_delay (all fixed per build), D = 9
// coordinates (kPsoDims): lanes d = 3j + {0, 1, 2} are (a, b, c) of horizon step j = 0..2 in the
// Hadamard basis of torque_space.hpp. Te = VehicleParams::te_max. Every loop bound below is a
// constant; nothing depends on the data except comparisons and clamps.
//
// Search box. Every coordinate lies in [lo, hi] = [-2 Te, 2 Te], range R = 4 Te. Velocity clamp
// vmax = PsoConfig::vmax_frac * R.
//
// Random numbers. Nine xoshiro128++ generators (rng.hpp), one per lane d. Seeding (construction
// and reset()): sm = PsoConfig::seed; for d = 0..8 in order: lane[d] = state from two consecutive
// splitmix64(sm) outputs (Xoshiro128pp::from_splitmix). A lane's generator only ever serves its
// own coordinate, so only the order within a lane matters; every lane draws exactly one 32-bit
// word w per (solve, iteration, particle), in the order
//     for solve (in call order; the streams continue across solves until reset())
//       for it = 0..I+N          (it = 0 is the initialisation, I+1..I+N the pattern search)
//         for p = 0..P-1
//           for d = 0..8:  w = lane[d].next()
// i.e. P (I + N + 1) words per lane per solve, whatever the data (the pattern search draws and
// discards its words, so every iteration advances the lanes alike). From a word:
//     u  = (w >> 16) / 65536            (initial position)
//     r1 = (w >> 16) / 65536, r2 = (w & 0xffff) / 65536   (moves)
//
// Feasible set and repair. A position X (9 coordinates) stands for the plan
// T_j = coords_to_torques(Tt_c, X[3j..3j+2]) for j = 0..2 (Tt_c = clamped total). After any
// change of X each step is repaired: T_j = repair_torques(T_j) (clamp and three redistribution
// passes, torque_space.hpp), then X[3j..3j+2] = torques_to_coords(T_j). The repaired plan T is
// what the cost sees and what a particle stores: every stored position is feasible.
//
// Iteration 0 (initialisation), for p = 0..P-1:
//     X_p[d] = lo + R u (the word of lane d), for all d  (drawn for every particle, also for
//              particles 0..2 whose random position the warm start then replaces)
//     warm start (when p < P):
//       p = 0: the previous solve's best plan shifted by one step, (u1, u2, u2), when there is
//              one (not after construction or reset(): then particle 0 stays random)
//       p = 1: t_prev (clamped) held for the 3 steps
//       p = 2: the SCA allocation of this request (basic_allocators.hpp) held for the 3 steps
//       a warm-start plan enters through X = torques_to_coords(plan) per step, then the repair
//       (which also moves its sum to this request's Tt_c).
//     repair X_p; V_p = 0; f_p = J(T_p).
//   commit (below) with pbest_p = X_p, fbest_p = f_p unconditionally.
//   trace(0, gbest).
// Evaluations are numbered e = it P + p (it = 0 .. I+N, p = 0..P-1) and commit in that order,
// each before the next evaluation: if f_p < fbest_p (iteration 0: always), pbest_p = X_p,
// fbest_p = f_p, and then if e = 0 or fbest_p < f_gbest, gbest = pbest_p (the running global
// best; ties keep the earlier). The gbest position a move of evaluation e sees, xg(e), is, with
// G = PsoConfig::gbest_delay:
//   G >= 1: the running gbest right after the commit of evaluation e - G (delayed: the
//           hardware's pipeline returns a cost G particles after the particle entered, and the
//           next particles do not wait for it);
//   G = 0:  the running gbest at the end of iteration it - 1 (synchronous).
//   (0 <= G <= P, so a particle's own previous result is always committed before its move.)
// Iterations it = 1..I:
//   for p = 0..P-1:
//     for d = 0..8 (word of lane d -> r1, r2):
//       V = w V + c1 r1 (pbest_p[d] - X) + c2 r2 (xg(e)[d] - X)     (evaluated left to right)
//       V = clamp(V, -vmax, vmax);  X = clamp(X + V, lo, hi)
//     repair X_p (V is not changed by the repair); f_p = J(T_p); commit
//   trace(it, gbest).
// Pattern search, iterations it = I+1..I+N (n = it - I - 1 = 0..N-1), around the global best:
//   step size delta = pattern_step 2^-floor(n / K) [Nm]
//   a candidate counter c = 0..35 (0 at the start of every solve, +1 per particle, wrapping
//   from 35 to 0, continuing across iterations) names a move of one horizon step:
//     j = c / 12 (the step), k = c mod 12,
//     (d1, d2) = kPatternPairs[k / 4], (s1, s2) = kPatternSigns[k % 4]
//   for p = 0..P-1: every lane draws its word (unused); X_p = xg(e); X_p[3j + d1] += s1 delta;
//     X_p[3j + d2] += s2 delta; X_p = clamp(X_p, lo, hi); V_p[d] = the offset added to
//     coordinate d (s delta or 0; no later move reads it); c = (c + 1) mod 36;
//     repair X_p; f_p = J(T_p); commit
//   trace(it, gbest).
//   Each of the 12 moves of a step is the transfer of delta between two wheels, the sum kept:
//   (+a, +b) moves delta from RL to FR (torque_space.hpp). A better candidate becomes the base
//   of the candidates G evaluations later (G = 0: the best of an iteration's P candidates
//   becomes the next iteration's base, a Jacobi step of a compass search over the 36 transfers).
// Result: the repaired plan of gbest, its cost, and evaluations = P (I + N + 1) (one per
// particle per iteration, the initial swarm included).
// ==============================================================================================
#pragma once

#include <array>
#include <functional>
#include <optional>

#include "alloc/basic_allocators.hpp"
#include "alloc/mpc_config.hpp"
#include "alloc/mpc_model.hpp"
#include "alloc/rng.hpp"
#include "alloc/torque_space.hpp"

namespace tva {

inline constexpr int kPsoDims = 3 * kHorizon;
inline constexpr int kPsoWarmParticles = 3;
// The pattern search's moves: kPatternPairs, kPatternSigns of torque_space.hpp.
inline constexpr int kPatternMoves = kPatternMovesPerStep * kHorizon;
using PsoPosition = std::array<double, kPsoDims>;

Plan position_to_plan(const PsoPosition& x, double tt_c);
PsoPosition plan_to_position(const Plan& u);
// Repairs every step of x in place (see SPECIFICATION) and returns the repaired plan.
Plan repair_position(PsoPosition& x, double tt_c, double te_max);

struct PsoResult {
  Plan plan{};           // best plan found (feasible)
  PsoPosition x{};       // its coordinates
  double cost = 0.0;
  int evaluations = 0;   // P (I + N + 1)
};

// Called after every iteration it = 0..I+N with the global best of that iteration.
using PsoTrace = std::function<void(int it, double cost, const PsoPosition& x, const Plan& plan)>;

class Pso {
 public:
  // Throws std::invalid_argument for particles < 1, iterations < 0, pattern_iterations < 0,
  // pattern_level_iterations < 1, a pattern step not positive, gbest_delay outside 0..particles,
  // or non-finite coefficients.
  Pso(const VehicleParams& p, const PsoConfig& c);
  // Reseeds the nine lanes from PsoConfig::seed.
  void reseed();
  // One solve. `previous`: the previous solve's plan (warm start of particle 0), if any.
  PsoResult solve(const MpcModel& m, const std::optional<Plan>& previous,
                  const PsoTrace& trace = {});

  const PsoConfig& config() const { return c_; }
  const std::array<Xoshiro128pp, kPsoDims>& lanes() const { return lanes_; }

 private:
  VehicleParams p_;
  PsoConfig c_;
  ScaAllocator sca_;
  std::array<Xoshiro128pp, kPsoDims> lanes_{};
};

}  // namespace tva
