// Torque space of one horizon step: the orthonormal Hadamard basis the PSO searches in, and the
// box repair that makes any point feasible. Shared by the PSO, the exact solver and the tests.
//
// Basis (wheel order FL FR RL RR):
//   e0     = ( 1,  1,  1,  1) / 2   common mode; coordinate Tt/2 makes sum T = Tt
//   e_yaw  = (-1,  1, -1,  1) / 2   yaw moment (same signs as kWheelSide, eq. (15b))
//   e_fr   = ( 1,  1, -1, -1) / 2   front/rear split
//   e_diag = (-1,  1,  1, -1) / 2   diagonal (no force, no moment in the linear model)
// T = (Tt/2) e0 + a e_yaw + b e_fr + c e_diag, i.e.
//   T_FL = Tt/4 + (-a + b - c)/2    T_FR = Tt/4 + ( a + b + c)/2
//   T_RL = Tt/4 + (-a - b + c)/2    T_RR = Tt/4 + ( a - b - c)/2
// and back a = (-T_FL + T_FR - T_RL + T_RR)/2 etc.: additions, subtractions and a shift. Since
// every |T_i| <= Te_max, every coordinate lies in [-2 Te_max, 2 Te_max].
//
// Repair (clamp, then kRepairPasses redistribution passes):
//   1. T_i = clamp(T_i, -Te_max, Te_max) for every wheel.
//   2. Repeat kRepairPasses times: r = tt_c - ((T_FL + T_FR) + (T_RL + T_RR)); the wheels with
//      room in the direction of r (T_i < Te_max if r > 0, T_i > -Te_max if r < 0) are "free";
//      n = their number; if n > 0, every free wheel gets T_i = clamp(T_i + r * (1/n)).
//      (1/n from a 4-entry table in hardware.)
// Three passes suffice for four wheels whenever |tt_c| <= 4 Te_max (proof; the test suite checks
// it on random points too). Say r > 0 after step 1 (r < 0 is symmetric). Before step 1 the sum
// was tt_c, so r > 0 means step 1 lowered at least one wheel: that wheel sits at +Te_max, so pass
// 1 has at most 3 free wheels. During a pass each free wheel gets at most r/n, so the sum rises
// by at most r: r never changes sign and a wheel at +Te_max stays there. A pass either absorbs
// all of r (no free wheel hits the limit: done) or saturates at least one more wheel. So pass 2
// has at most 2 free wheels and pass 3 at most 1. The free wheels together have room
// 4 Te_max - sum T = (4 Te_max - tt_c) + r >= r, so a single free wheel takes all of r: after
// pass 3 the sum is tt_c (to rounding).
#pragma once

#include <array>

#include "alloc/allocator.hpp"

namespace tva {

inline constexpr int kRepairPasses = 3;

// Single-pair transfers (the pattern search of pso.hpp): +-delta on two of the three
// coordinates (a, b, c) of a step moves delta from one wheel to another and keeps the sum; the
// 12 moves kPatternPairs[k / 4] with kPatternSigns[k % 4], k = 0..11, are the 6 wheel pairs in
// both directions. E.g. (+a, +b): T_FR + delta, T_RL - delta; (+a, +c): T_FR + delta, T_FL - delta.
inline constexpr int kPatternMovesPerStep = 12;
inline constexpr int kPatternPairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
inline constexpr int kPatternSigns[4][2] = {{1, 1}, {1, -1}, {-1, 1}, {-1, -1}};

// (a, b, c) of one step.
using StepCoords = std::array<double, 3>;

Wheels coords_to_torques(double tt_c, const StepCoords& abc);
StepCoords torques_to_coords(const Wheels& t);
// In place; see the header comment. Meets the sum when |tt_c| <= 4 te_max and the input already
// sums to tt_c (as every point built by coords_to_torques does). `passes` exists for the test
// that shows fewer than kRepairPasses are not enough.
void repair_torques(Wheels& t, double tt_c, double te_max, int passes = kRepairPasses);
// Any four torques: first moved onto the plane sum = tt_c (coords_to_torques(torques_to_coords)),
// then repaired.
void project_and_repair(Wheels& t, double tt_c, double te_max);

}  // namespace tva
