// Quality evaluation helpers and the realistic request generator.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "alloc/mpc_model.hpp"
#include "alloc/quality.hpp"
#include "alloc_test_util.hpp"

namespace tva {
namespace {

TEST(Quality, MedianAndNearestRankPercentile) {
  EXPECT_EQ(median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_EQ(median({4.0, 1.0, 2.0, 3.0}), 2.5);
  std::vector<double> v;
  for (int k = 1; k <= 200; ++k) v.push_back(k);
  EXPECT_EQ(percentile_nearest_rank(v, 99.0), 198.0);  // ceil(0.99 * 200) = 198th
  EXPECT_EQ(percentile_nearest_rank({5.0}, 99.0), 5.0);
  EXPECT_EQ(percentile_nearest_rank({1.0, 2.0, 3.0}, 99.0), 3.0);
  EXPECT_THROW(median({}), std::invalid_argument);
}

TEST(Quality, RealisticRequestsAreValidAndInRange) {
  const VehicleParams p;
  const auto a = realistic_requests(500, 61, p), b = realistic_requests(500, 61, p);
  ASSERT_EQ(a.size(), 500u);
  int low_mu = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const auto& r = a[k];
    EXPECT_NO_THROW(validate(r, p));
    EXPECT_EQ(r.tt, b[k].tt);
    EXPECT_GE(r.tt, 0.0);
    EXPECT_LE(r.tt, 1200.0);
    EXPECT_LE(std::abs(r.mz_ref), 3000.0);
    EXPECT_TRUE(r.mu == 0.3 || r.mu == 0.8);
    low_mu += r.mu == 0.3;
    EXPECT_GE(r.v, 15.0);
    EXPECT_LE(r.v, 25.0);
    for (int i = 0; i < kWheels; ++i) {
      EXPECT_LE(std::abs(r.kappa[i]), 0.2);
      EXPECT_LE(std::abs(r.t_prev[i]), p.te_max);
      EXPECT_NEAR(r.fz[i], p.static_load(i), 0.15 * p.static_load(i));
    }
  }
  EXPECT_GT(low_mu, 200);
  EXPECT_LT(low_mu, 300);
  EXPECT_NE(realistic_requests(3, 62, p)[0].tt, a[0].tt);
}

TEST(Quality, ReportFieldsAndJson) {
  const VehicleParams p;
  const auto reqs = realistic_requests(25, 63, p);
  PsoConfig pc;
  pc.particles = 8;
  pc.iterations = 10;
  pc.pattern_iterations = 2;
  int calls = 0;
  const QualityReport q = evaluate_quality(reqs, p, MpcConfig{}, pc, ExactConfig{},
                                           [&](std::size_t done, std::size_t total) {
                                             EXPECT_EQ(total, 25u);
                                             EXPECT_EQ(done, static_cast<std::size_t>(++calls));
                                           });
  EXPECT_EQ(calls, 25);
  EXPECT_EQ(q.instances, 25u);
  EXPECT_EQ(q.particles, 8);
  EXPECT_EQ(q.iterations, 10);
  EXPECT_EQ(q.pattern_iterations, 2);
  EXPECT_EQ(q.evaluations_per_solve, 8 * 13);
  ASSERT_EQ(q.per_instance.size(), 25u);
  for (std::size_t k = 0; k < reqs.size(); ++k) {
    const auto& in = q.per_instance[k];
    EXPECT_GE(in.j_pso, in.j_exact);
    EXPECT_DOUBLE_EQ(in.j_floor, MpcModel(reqs[k], p).unavoidable_cost());
    EXPECT_LE(in.j_floor, in.j_exact * (1 + 1e-12));
    EXPECT_GE(in.gap_ctrl_pct, in.gap_pct);  // the stricter figure
  }
  EXPECT_LE(q.gap_median_pct, q.gap_p99_pct);
  // A weak swarm (104 evaluations) leaves a visible gap: the figure can fail.
  EXPECT_GT(q.gap_max_pct, 0.0);
  const std::string js = quality_json(q);
  for (const char* key : {"\"instances\": 25", "\"particles\": 8", "\"iterations\": 10",
                          "\"pattern_iterations\": 2", "\"evaluations_per_solve\": 104", "\"pso_gap_median_pct\"",
                          "\"pso_gap_p99_pct\"", "\"pso_gap_controllable_median_pct\"",
                          "\"pso_gap_controllable_p99_pct\""}) {
    EXPECT_NE(js.find(key), std::string::npos) << key << " in " << js;
  }
}

}  // namespace
}  // namespace tva
