// The closed loop, one call per control period:
//   plant output -> driver (delta_d) and drive demand (Tt: pedal or speed controller,
//   golden/control/drive_demand.hpp) -> reference model (gamma_r)
//   -> upper controller (Mz_ref, delta_f) -> AllocRequest -> allocator (any tva::Allocator)
//   -> plant.step({tc, delta_d + delta_f}, Ts).
// The allocator is only seen through its interface, so the fixed-point model, the RTL or a
// serial link slot in without touching this code.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "alloc/allocator.hpp"
#include "control/control_params.hpp"
#include "control/drive_demand.hpp"
#include "control/driver.hpp"
#include "control/reference_model.hpp"
#include "control/upper_controller.hpp"
#include "dlc.hpp"
#include "plant/plant.hpp"
#include "scenario.hpp"

namespace tva {

// One control period. Plant quantities are those at time t (before the step); commands are
// those computed from them and applied over [t, t + Ts).
struct TraceRow {
  double t = 0;
  double x = 0, y = 0, psi = 0, v = 0, vx = 0, vy = 0, ax = 0, ay = 0;
  double beta = 0, gamma = 0, gamma_r = 0, beta_r = 0;
  double y_ref = 0, heading_ref = 0;  // path centre-line at x
  double delta_d = 0, delta_f = 0, delta = 0;  // driver, compensation, applied [rad]
  double mz_ref = 0;   // desired yaw moment [Nm]
  double mz_x = 0;     // yaw moment of the longitudinal tyre forces, d/2 sum(side_i Fx_i) [Nm]
  double tt = 0;       // total drive torque demand [Nm]
  double grade = 0;    // road grade under the vehicle
  int status = 0;      // AllocStatus of the response
  Wheels tc{}, te{}, kappa{}, fz{}, omega{}, fx{}, alpha{};
};

struct LoopOptions {
  // Front steering compensation delta_f. DECISION: off for the allocator "none", which stands for
  // the vehicle without any control (Section 5.2's "without control"): the driver alone steers.
  bool steering_compensation = true;
  bool record_requests = false;  // keep every AllocRequest (for CSV dumps and quality checks)
};

class ClosedLoop {
 public:
  ClosedLoop(const Scenario& sc, Allocator& alloc, const VehicleParams& vp = {},
             const ControlParams& cp = {}, const LoopOptions& opt = {});

  // One control period. Returns false (and does nothing) once the scenario is over or the
  // vehicle has come to rest.
  bool step();
  void run(const std::function<void(int, int)>& progress = {});
  bool done() const;
  bool stopped() const { return stopped_; }  // the vehicle came to rest before the end
  // Non-empty if the run ended early because the allocator refused a request (BadRequest: e.g.
  // a wheel spinning beyond |kappa| = 5 after the car has lost all grip); holds the message.
  const std::string& aborted() const { return aborted_; }

  const Scenario& scenario() const { return sc_; }
  const DlcCourse& course() const { return course_; }
  const Plant& plant() const { return plant_; }
  const std::vector<TraceRow>& trace() const { return trace_; }
  const std::vector<AllocRequest>& requests() const { return requests_; }
  // Torque command before the first period (the plant's initial motor torques).
  const Wheels& tc_initial() const { return tc_initial_; }

 private:
  Scenario sc_;
  Allocator& alloc_;
  VehicleParams vp_;
  ControlParams cp_;
  LoopOptions opt_;
  DlcCourse course_;
  Plant plant_;
  PreviewDriver driver_;
  DriveDemand drive_;
  ReferenceModel ref_;
  UpperController upper_;
  Wheels tc_prev_{}, tc_initial_{};
  double delta_f_prev_ = 0.0;
  int k_ = 0;
  bool stopped_ = false;
  std::string aborted_;
  std::vector<TraceRow> trace_;
  std::vector<AllocRequest> requests_;
};

}  // namespace tva
