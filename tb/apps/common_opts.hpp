// Options shared by tva_sim and tva_report.
#pragma once

#include <cstdio>
#include <string>

#include "alloc/mpc_config.hpp"
#include "control/control_params.hpp"
#include "cli.hpp"

namespace tva::cli {

inline void add_pso_options(Parser& p) {
  p.option("particles", "N", "PSO swarm size of mpc_golden (default from mpc_config.hpp)");
  p.option("iterations", "N", "PSO iterations of mpc_golden (default from mpc_config.hpp)");
  p.option("seed", "N", "PSO random seed of mpc_golden");
  p.option("inertia", "W", "PSO inertia w of mpc_golden");
  p.option("c1", "C", "PSO cognitive acceleration c1 of mpc_golden");
  p.option("c2", "C", "PSO social acceleration c2 of mpc_golden");
  p.option("vmax-frac", "F", "PSO velocity clamp of mpc_golden, fraction of the range 4 Te_max");
  p.option("pattern", "N", "pattern-search iterations of mpc_golden after the swarm's");
  p.option("pattern-step", "NM", "first pattern-search step of mpc_golden [Nm]");
  p.option("pattern-level", "K", "pattern-search iterations per step size of mpc_golden");
}

inline PsoConfig pso_from(const Parser& p) {
  PsoConfig c{};
  if (auto v = p.integer("particles", 1, 4096)) c.particles = static_cast<int>(*v);
  if (auto v = p.integer("iterations", 0, 100000)) c.iterations = static_cast<int>(*v);
  if (auto v = p.integer("seed", 0, (1LL << 62))) c.seed = static_cast<std::uint64_t>(*v);
  if (auto v = p.num("inertia", 0.0, 1.5)) c.inertia = *v;
  if (auto v = p.num("c1", 0.0, 4.0)) c.c1 = *v;
  if (auto v = p.num("c2", 0.0, 4.0)) c.c2 = *v;
  if (auto v = p.num("vmax-frac", 1e-4, 1.0)) c.vmax_frac = *v;
  if (auto v = p.integer("pattern", 0, 100000)) c.pattern_iterations = static_cast<int>(*v);
  if (auto v = p.num("pattern-step", 1e-3, 1000.0)) c.pattern_step = *v;
  if (auto v = p.integer("pattern-level", 1, 100000)) c.pattern_level_iterations = static_cast<int>(*v);
  return c;
}

// The MPC cost's weights of mpc_golden and mpc_exact (defaults: eq. (25), mpc_config.hpp).
inline void add_weight_options(Parser& p) {
  p.option("q", "Q", "MPC weight q of the Mz tracking, eq. (17) (mpc_golden, mpc_exact)");
  p.option("r0", "R", "MPC weight r0 of the torque energy, eq. (19)");
  p.option("s0", "S", "MPC weight s0 of the torque rate, eq. (20)");
  p.option("p-scale", "F", "scale on the terminal weights P_front, P_rear of eq. (21)");
  p.option("w-slip", "W", "MPC weight of the slip penalty, eq. (18)");
}

inline bool has_weight_options(const Parser& p) {
  return p.has("q") || p.has("r0") || p.has("s0") || p.has("p-scale") || p.has("w-slip");
}

inline MpcConfig mpc_from(const Parser& p) {
  MpcConfig c{};
  if (auto v = p.num("q", 0.0, 1e12)) c.w.q = *v;
  if (auto v = p.num("r0", 1e-9, 1e12)) c.w.r0 = *v;  // r0 > 0 keeps the cost strictly convex
  if (auto v = p.num("s0", 0.0, 1e12)) c.w.s0 = *v;
  if (auto v = p.num("p-scale", 0.0, 1e6)) {
    c.w.p_front *= *v;
    c.w.p_rear *= *v;
  }
  if (auto v = p.num("w-slip", 0.0, 1e12)) c.w.w_slip = *v;
  return c;
}

// Overrides of the controller gains (defaults in golden/control/control_params.hpp).
inline void add_control_options(Parser& p) {
  p.option("preview-time", "S", "driver preview time t_p [s]");
  p.option("k1", "G", "upper controller yaw-rate error gain k1 [1/s]");
  p.option("k0", "G", "upper controller integral gain k0 [1/s^2]");
  p.option("k-beta", "G", "sideslip steering compensation gain k_beta [-]");
  p.option("delta-f-max", "RAD", "steering compensation limit [rad]");
}

inline ControlParams control_from(const Parser& p) {
  ControlParams c{};
  if (auto v = p.num("preview-time", 0.05, 5.0)) c.driver.preview_time = *v;
  if (auto v = p.num("k1", 0.0, 1000.0)) c.upper.k1 = *v;
  if (auto v = p.num("k0", 0.0, 100000.0)) c.upper.k0 = *v;
  if (auto v = p.num("k-beta", 0.0, 100.0)) c.upper.k_beta = *v;
  if (auto v = p.num("delta-f-max", 0.0, 0.5)) c.upper.delta_f_max = *v;
  return c;
}

// "\r[label] k/n" on stderr, a newline at the end.
inline void progress_line(const std::string& label, int k, int n) {
  std::fprintf(stderr, "\r[%s] %d/%d", label.c_str(), k, n);
  if (k >= n) std::fputc('\n', stderr);
  std::fflush(stderr);
}

}  // namespace tva::cli
