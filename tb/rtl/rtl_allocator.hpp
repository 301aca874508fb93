// rtl_allocator.hpp - the Verilated RTL allocator (rtl/top/tva_pso_mpc) behind tva::Allocator,
// called directly (no serial link): name "mpc_rtl_core". The request is validated and quantised
// exactly as mpc_csim does (hls/alloc/csim_allocator.hpp), driven onto the top's ports, and the
// model is clocked until the response pulse. Cycles are counted per solve.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "alloc/allocator.hpp"
#include "alloc/pso_mpc.hpp"

namespace tva::rtl {

// One iteration's global best as the top's trace port gives it.
struct IterTrace {
  int gbest = 0;
  std::uint64_t cost_raw = 0;  // CostT pattern
  std::uint64_t cycle = 0;     // the edge after which iter_valid_o was seen (since construction)
};

class RtlAllocator final : public Allocator {
 public:
  // fst_path: write an FST trace of every clock there (empty: no trace).
  explicit RtlAllocator(const std::string& fst_path = {});
  ~RtlAllocator() override;
  RtlAllocator(const RtlAllocator&) = delete;
  RtlAllocator& operator=(const RtlAllocator&) = delete;

  std::string_view name() const override { return "mpc_rtl_core"; }
  AllocResponse allocate(const AllocRequest& r) override;
  // clear_i for one clock: reseeds the lanes and forgets the warm start (PsoMpcT::reset()).
  void reset() override;

  // The fixed-point top on an already quantised request (what allocate() calls).
  hls::FxResponse solve(const hls::FxRequest& q);

  // Clock cycles of the last solve, request edge to response pulse (inclusive).
  std::uint64_t last_cycles() const { return last_cycles_; }
  std::uint64_t total_cycles() const;
  std::uint64_t solves() const { return solves_; }
  // Fewest and most cycles of any solve so far (equal when the schedule is fixed, as designed).
  std::uint64_t min_cycles() const { return min_cycles_; }
  std::uint64_t max_cycles() const { return max_cycles_; }
  // Global best after each iteration of the last solve (Iterations + 1 entries).
  const std::vector<IterTrace>& last_trace() const { return trace_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::uint64_t last_cycles_ = 0;
  std::uint64_t solves_ = 0;
  std::uint64_t min_cycles_ = 0, max_cycles_ = 0;
  std::vector<IterTrace> trace_;
};

}  // namespace tva::rtl
