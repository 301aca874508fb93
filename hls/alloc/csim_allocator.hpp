// csim_allocator.hpp - C-simulation adapter: the fixed-point allocator behind tva::Allocator
// (name "mpc_csim"), so the closed loop, the report and the quality tools run it unchanged.
// Not synthesizable (doubles, exceptions): it only validates, quantises and converts.
#pragma once

#include <string_view>

#include "alloc/allocator.hpp"
#include "alloc/pso_mpc.hpp"

namespace tva::hls {

// Quantises an (already validated) request into the fixed-point payload: every field rounded to
// nearest and saturated to its type (config.hpp lists the types and ranges). The slip is then
// saturated to the serial protocol's slip field, [-kRequestKappaSat, kRequestKappaSat - 1 LSB]
// (kappa_sat_raw), so a spinning wheel reaches the C simulation, the RTL top and the board over
// the wire as the same pattern.
template <class Cfg>
FxRequestT<Cfg> quantise_request(const AllocRequest& r) {
  FxRequestT<Cfg> q;
  const auto hi = from_raw<typename Cfg::KappaT>(Cfg::kappa_sat_raw);
  const auto lo = from_raw<typename Cfg::KappaT>(-Cfg::kappa_sat_raw - 1);
  for (int i = 0; i < kWheels; ++i) {
    const typename Cfg::KappaT kq(r.kappa[i]);
    q.kappa[i] = kq > hi ? hi : (kq < lo ? lo : kq);
    q.fz[i] = typename Cfg::FzT(r.fz[i]);
    q.t_prev[i] = typename Cfg::TorqueT(r.t_prev[i]);
  }
  q.mu = typename Cfg::MuT(r.mu);
  q.v = typename Cfg::SpeedT(r.v);
  q.mz_ref = typename Cfg::MzRefT(r.mz_ref);
  q.tt = typename Cfg::TotalT(r.tt);
  return q;
}

template <class Cfg>
AllocResponse to_response(const FxResponseT<Cfg>& f) {
  AllocResponse out;
  for (int i = 0; i < kWheels; ++i) out.tc[i] = f.tc[i].to_double();
  out.status = f.status == 0 ? AllocStatus::kOk : AllocStatus::kTotalClamped;
  return out;
}

// Any configuration (the word-length sweep instantiates others).
template <class Cfg>
class CsimAllocatorT final : public Allocator {
 public:
  std::string_view name() const override { return "mpc_csim"; }
  // validate() (BadRequest), quantise, run the fixed-point top, convert to Nm.
  AllocResponse allocate(const AllocRequest& r) override {
    validate(r, kVp);
    return to_response<Cfg>(core_.run(quantise_request<Cfg>(r)));
  }
  void reset() override { core_.reset(); }
  const PsoMpcT<Cfg>& core() const { return core_; }

 private:
  PsoMpcT<Cfg> core_;
};

// The chosen configuration. Its parameters are those of config.hpp (the defaults of
// VehicleParams, MpcConfig and PsoConfig): the hardware has no others.
class CsimAllocator final : public Allocator {
 public:
  std::string_view name() const override { return "mpc_csim"; }
  AllocResponse allocate(const AllocRequest& r) override;
  void reset() override;
  const PsoMpc& core() const;

 private:
  CsimAllocatorT<FxConfig> impl_;
};

}  // namespace tva::hls
