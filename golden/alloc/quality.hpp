// Allocator quality: how far the PSO's cost is from the optimum, over a set of requests.
// This is the report's "allocator_quality" (tb/bench/tva_alloc_quality writes it as JSON).
//
// The requests are processed in order as in the closed loop: one MpcGoldenAllocator, reset once
// at the start, each solve warm-started from the previous one. Each request is also solved by
// the exact solver (ExactSolver, given the PSO plan as an extra start, so J* <= J_pso).
//   gap      = 100 (J_pso - J*) / J*                        [%]
//   gap_ctrl = 100 (J_pso - J*) / (J* - J_floor)            [%], stricter
// where J_floor = MpcModel::unavoidable_cost() (common-mode energy, which no feasible plan can
// avoid). Denominators below kQualityMinDenominator are replaced by it (a request with nothing to
// do: Tt = Mz_ref = t_prev = 0 and no slip), so the figures stay finite.
// Median: mean of the two middle values for an even count. p99: nearest rank,
// the ceil(0.99 n)-th smallest value.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "alloc/allocator.hpp"
#include "alloc/mpc_config.hpp"

namespace tva {

inline constexpr double kQualityMinDenominator = 1e-9;

struct QualityInstance {
  double j_pso = 0.0, j_exact = 0.0, j_floor = 0.0;
  double gap_pct = 0.0, gap_ctrl_pct = 0.0;
};

struct QualityReport {
  std::size_t instances = 0;
  int particles = 0, iterations = 0, pattern_iterations = 0, gbest_delay = 0, evaluations_per_solve = 0;
  double gap_median_pct = 0.0, gap_p99_pct = 0.0;
  double gap_ctrl_median_pct = 0.0, gap_ctrl_p99_pct = 0.0;
  double gap_max_pct = 0.0, gap_ctrl_max_pct = 0.0;
  std::vector<QualityInstance> per_instance;
};

// progress(done, total) is called after every request when given.
QualityReport evaluate_quality(const std::vector<AllocRequest>& requests, const VehicleParams& p,
                               const MpcConfig& mc, const PsoConfig& pc,
                               const ExactConfig& ec = {},
                               const std::function<void(std::size_t, std::size_t)>& progress = {});

// The fields of the report's allocator_quality object, in order: the one list of its keys
// (tb/bench/README.md). quality_json() and tva_report's JSON tree are both written from it.
struct QualityField {
  const char* key;
  double value;
  bool integer;  // written without a fraction
};
std::vector<QualityField> quality_fields(const QualityReport& q);

// The JSON object of the report, as one line.
std::string quality_json(const QualityReport& q);

double median(std::vector<double> v);
double percentile_nearest_rank(std::vector<double> v, double pct);

// Realistic requests for tuning and tests (deterministic from `seed`): Tt uniform in 0-1200 Nm,
// Mz_ref uniform in +-3 kNm, mu 0.3 or 0.8 with equal chance, v uniform in 15-25 m/s, loads
// within +-15 % of static, t_prev = SCA allocation + uniform +-50 Nm (clamped), kappa = the
// steady-state slip of t_prev in the prediction model + uniform +-0.005.
std::vector<AllocRequest> realistic_requests(std::size_t n, std::uint64_t seed,
                                             const VehicleParams& p);

}  // namespace tva
