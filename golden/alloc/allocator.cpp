// validate(), clamp_total() and the allocator factory.
#include "alloc/allocator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "alloc/basic_allocators.hpp"
#include "alloc/mpc_allocators.hpp"

namespace tva {

namespace {

std::string fmt(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string wheel_field(const char* name, int i) {
  return std::string(name) + "[" + kWheelNames[static_cast<std::size_t>(i)] + "]";
}

void require_finite(const std::string& field, double x) {
  if (!std::isfinite(x)) {
    throw BadRequest("AllocRequest." + field + " = " + fmt(x) + " is not finite");
  }
}

[[noreturn]] void out_of_range(const std::string& field, double x, const std::string& range) {
  throw BadRequest("AllocRequest." + field + " = " + fmt(x) + " is out of range " + range);
}

}  // namespace

void validate(const AllocRequest& r, const VehicleParams& p) {
  // Finiteness first, field by field in declaration order, so the message names the first bad
  // field.
  for (int i = 0; i < kWheels; ++i) require_finite(wheel_field("kappa", i), r.kappa[i]);
  for (int i = 0; i < kWheels; ++i) require_finite(wheel_field("fz", i), r.fz[i]);
  require_finite("mu", r.mu);
  require_finite("v", r.v);
  require_finite("mz_ref", r.mz_ref);
  require_finite("tt", r.tt);
  for (int i = 0; i < kWheels; ++i) require_finite(wheel_field("t_prev", i), r.t_prev[i]);

  const double fz_max = kRequestMaxLoadFactor * p.heaviest_static_load();
  for (int i = 0; i < kWheels; ++i) {
    if (r.fz[i] < 0.0 || r.fz[i] > fz_max) {
      out_of_range(wheel_field("fz", i), r.fz[i], "[0, " + fmt(fz_max) + "] N");
    }
  }
  if (!(r.mu > 0.0) || r.mu > kRequestMuMax) {
    out_of_range("mu", r.mu, "(0, " + fmt(kRequestMuMax) + "]");
  }
  if (!(r.v > 0.0)) out_of_range("v", r.v, "(0, inf) m/s");
}

ClampedTotal clamp_total(double tt, const VehicleParams& p) {
  const double lim = max_total_torque(p);
  if (tt > lim) return {lim, AllocStatus::kTotalClamped};
  if (tt < -lim) return {-lim, AllocStatus::kTotalClamped};
  return {tt, AllocStatus::kOk};
}

std::unique_ptr<Allocator> make_allocator(std::string_view name, const VehicleParams& p) {
  if (name == "none") return std::make_unique<NoneAllocator>(p);
  if (name == "sca") return std::make_unique<ScaAllocator>(p);
  if (name == "mpc_golden") return std::make_unique<MpcGoldenAllocator>(p);
  if (name == "mpc_exact") return std::make_unique<MpcExactAllocator>(p);
  throw std::invalid_argument("unknown allocator '" + std::string(name) +
                              "'; known: none, sca, mpc_golden, mpc_exact");
}

}  // namespace tva
