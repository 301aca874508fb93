// The one interface every torque allocator implements.
//
// Plant side -> request -> allocator -> response -> plant side. The same request and response
// travel later as the serial protocol's payload and as the fixed-point top function's ports, so
// they carry only what a real vehicle can measure or estimate and nothing an allocator keeps by
// itself.
#pragma once

#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

#include "model/vehicle_params.hpp"

namespace tva {

using Wheels = std::array<double, kWheels>;

struct AllocRequest {
  Wheels kappa{};        // measured longitudinal slip of each wheel, eq. (7) [-]
  Wheels fz{};           // estimated vertical load of each wheel [N], in [0, 4 x heaviest static]
  double mu = 1.0;       // estimated road friction coefficient [-], in (0, 2]
  double v = 0.0;        // vehicle speed [m/s], > 0
  double mz_ref = 0.0;   // desired yaw moment from the upper controller [Nm]
  double tt = 0.0;       // total drive torque from the driver / speed controller [Nm]
  Wheels t_prev{};       // torque command applied in the previous period [Nm]
};

enum class AllocStatus : int {
  kOk = 0,
  kTotalClamped = 1,  // |Tt| > 4 Te_max: the sum is the nearest attainable, all wheels saturated
};

struct AllocResponse {
  Wheels tc{};  // torque command of each wheel [Nm], |tc| <= Te_max
  AllocStatus status = AllocStatus::kOk;
};

// Raised for a request that no allocator may answer (NaN, V <= 0, negative load, ...). The
// message names the field and its value.
class BadRequest : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Limits enforced by validate() (the single source of these numbers).
// A load of 0 is allowed (a wheel lifted off the ground); more than 4 times the heaviest static
// wheel load is no estimate a vehicle on four wheels can produce.
inline constexpr double kRequestMaxLoadFactor = 4.0;  // x max_i static_load(i)
inline constexpr double kRequestMuMax = 2.0;          // mu in (0, kRequestMuMax]
// A spinning wheel is a state of the car, not a bad request: any finite slip is valid. DECISION:
// the allocators see the measured slip saturated to +-kRequestKappaSat, the range of the serial
// protocol's slip field (hls/link/protocol.hpp, 15 bits of 2^-16): a wheel past +-0.25 is far
// beyond the force peak of any tyre (0.04-0.15), and the slip penalty of eq. (18) acts on it in
// full whatever the exact value.
inline constexpr double kRequestKappaSat = 0.25;

// Throws BadRequest unless every field of `r` is finite and within its physical range:
//   every field finite; v > 0 (below kModelMinSpeed in mpc_config.hpp the MPC model uses that
//   speed, because eq. (9) divides by V); 0 <= fz <= kRequestMaxLoadFactor x heaviest static
//   load; 0 < mu <= kRequestMuMax. kappa may be any finite value (saturated by the models).
// tt, mz_ref and t_prev may be any finite value: tt beyond +-4 Te_max is clamped (status
// kTotalClamped), t_prev beyond +-Te_max is clamped where an allocator uses it.
void validate(const AllocRequest& r, const VehicleParams& p);

// Total torque the four motors can deliver, and the request's total clamped to it.
inline double max_total_torque(const VehicleParams& p) { return kWheels * p.te_max; }
struct ClampedTotal {
  double tt;           // clamp(Tt, -4 Te_max, 4 Te_max) [Nm]
  AllocStatus status;  // kTotalClamped when the clamp acted
};
ClampedTotal clamp_total(double tt, const VehicleParams& p);

class Allocator {
 public:
  virtual ~Allocator() = default;
  virtual std::string_view name() const = 0;
  // Validates the request (throws BadRequest) and returns four commands that keep
  // |tc| <= Te_max and sum(tc) = clamp(Tt, -4 Te_max, 4 Te_max).
  virtual AllocResponse allocate(const AllocRequest& r) = 0;
  // Forget all state carried from one period to the next (random stream, warm start).
  virtual void reset() {}
};

// Factory for the allocators by name: "none", "sca", "mpc_golden" (PSO), "mpc_exact" (NLopt).
// Throws std::invalid_argument with the list of known names for anything else.
std::unique_ptr<Allocator> make_allocator(std::string_view name, const VehicleParams& p);

}  // namespace tva
