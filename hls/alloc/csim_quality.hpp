// csim_quality.hpp - the fixed-point allocator against the golden PSO over a request sequence:
// the report's "fixed_point" section. Not synthesizable (doubles): a C-simulation tool.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "alloc/allocator.hpp"

namespace tva::hls {

// Accuracy targets of the fixed-point allocator against the golden PSO (cost gap, percent), and
// the margin the chosen word lengths (config.hpp FxConfig) keep below them: the word-length sweep
// picks the smallest configuration whose median and p99 are both at least kWordLengthMargin times
// below the targets, so that request sets other than the sweep's still meet them.
inline constexpr double kFxTargetMedianPct = 1.0;
inline constexpr double kFxTargetP99Pct = 3.0;
inline constexpr double kWordLengthMargin = 10.0;

struct FixedPointQuality {
  std::size_t instances = 0;
  double gap_median_pct = 0.0, gap_p99_pct = 0.0, gap_max_pct = 0.0, gap_min_pct = 0.0;
  double max_abs_torque = 0.0;        // [Nm], <= Te_max
  double max_sum_error = 0.0;         // max |sum tc - clamped Tt| [Nm]
  int cycles_per_solve_model = 0;     // cycle_model.hpp
};

// Replays each sequence of requests in order (as in the closed loop: warm starts carried) through
// a fresh golden PSO (mpc_golden) and a fresh mpc_csim, and compares the fixed-point plan's cost,
// evaluated in double by the golden MpcModel, with the golden PSO's:
// gap = 100 (J_fx - J_golden) / J_golden, pooled over all sequences. progress(done, total).
FixedPointQuality evaluate_fixed_point(
    const std::vector<std::vector<AllocRequest>>& sequences,
    const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace tva::hls
