#include "rtl_allocator.hpp"

#include <algorithm>
#include <stdexcept>
#include <type_traits>

#include "Vtva_pso_mpc.h"
#include "alloc/csim_allocator.hpp"
#include "alloc/cycle_model.hpp"
#include "rtl_sim.hpp"

namespace tva::rtl {

namespace {

using C = hls::FxConfig;


// No solve may take longer than this many clocks without a response (a hang, not a slow solve:
// the cycle model fixes the count).
constexpr std::uint64_t kHangCycles = 4 * hls::solve_cycles() + 100;

}  // namespace

struct RtlAllocator::Impl {
  explicit Impl(const std::string& fst) : sim("tva_pso_mpc", fst) {}
  Sim<Vtva_pso_mpc> sim;
};

RtlAllocator::RtlAllocator(const std::string& fst_path) : impl_(std::make_unique<Impl>(fst_path)) {
  auto& s = impl_->sim;
  s->clear_i = 0;
  s->req_valid_i = 0;
  s.reset();
}

RtlAllocator::~RtlAllocator() = default;

std::uint64_t RtlAllocator::total_cycles() const { return impl_->sim.cycle(); }

void RtlAllocator::reset() {
  auto& s = impl_->sim;
  s->clear_i = 1;
  s.tick();
  s->clear_i = 0;
}

hls::FxResponse RtlAllocator::solve(const hls::FxRequest& q) {
  auto& s = impl_->sim;
  for (int i = 0; i < kWheels; ++i) {
    set_bits(s->kappa_i, i * C::KappaT::width, C::KappaT::width, hls::to_raw(q.kappa[i]));
    set_bits(s->fz_i, i * C::FzT::width, C::FzT::width, hls::to_raw(q.fz[i]));
    set_bits(s->tprev_i, i * C::TorqueT::width, C::TorqueT::width, hls::to_raw(q.t_prev[i]));
  }
  s->mu_i = static_cast<std::remove_reference_t<decltype(s->mu_i)>>(hls::to_raw(q.mu));
  s->v_i = static_cast<std::remove_reference_t<decltype(s->v_i)>>(hls::to_raw(q.v));
  s->mzref_i = static_cast<std::remove_reference_t<decltype(s->mzref_i)>>(hls::to_raw(q.mz_ref));
  s->tt_i = static_cast<std::remove_reference_t<decltype(s->tt_i)>>(hls::to_raw(q.tt));
  if (!s->req_ready_o) throw std::logic_error("mpc_rtl_core: the top is busy between solves");
  s->req_valid_i = 1;
  trace_.clear();
  std::uint64_t n = 0;
  bool done = false;
  while (!done) {
    s.tick();
    s->req_valid_i = 0;
    ++n;
    if (s->iter_valid_o) {
      trace_.push_back({static_cast<int>(s->iter_gbest_o), bits_of(s->iter_cost_o, 0, C::CostT::width), s.cycle()});
    }
    done = s->resp_valid_o;
    if (n > kHangCycles) throw std::runtime_error("mpc_rtl_core: no response within " + std::to_string(kHangCycles) + " cycles");
  }
  last_cycles_ = n;
  min_cycles_ = solves_ == 0 ? n : std::min(min_cycles_, n);
  max_cycles_ = solves_ == 0 ? n : std::max(max_cycles_, n);
  ++solves_;
  hls::FxResponse out;
  for (int i = 0; i < kWheels; ++i)
    out.tc[i] = hls::from_raw<C::TorqueT>(static_cast<long long>(bits_of(s->tc_o, i * C::TorqueT::width, C::TorqueT::width)));
  out.status = static_cast<unsigned>(s->status_o);
  return out;
}

AllocResponse RtlAllocator::allocate(const AllocRequest& r) {
  validate(r, hls::kVp);
  return hls::to_response<C>(solve(hls::quantise_request<C>(r)));
}

}  // namespace tva::rtl
