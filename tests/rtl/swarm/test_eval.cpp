// test_eval.cpp - tva_pso_eval against hls/alloc/pso_mpc.hpp (placeholder).
#include <gtest/gtest.h>

#include "Vtva_pso_eval.h"
#include "rtl_sim.hpp"

TEST(RtlEval, Builds) {
  tva::rtl::Sim<Vtva_pso_eval> sim("eval");
  sim.reset();
  sim.tick();
  EXPECT_EQ(sim->out_valid_o, 0);
}
