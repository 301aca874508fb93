#include "closed_loop.hpp"

#include <cmath>

namespace tva {

namespace {
// Below this speed the run ends: the allocators and the reference model need V > 0, and a
// stopped car has nothing left to test.
constexpr double kStopSpeed = 0.5;  // [m/s]
}  // namespace

ClosedLoop::ClosedLoop(const Scenario& sc, Allocator& alloc, const VehicleParams& vp,
                       const ControlParams& cp, const LoopOptions& opt)
    : sc_(sc),
      alloc_(alloc),
      vp_(vp),
      cp_(cp),
      opt_(opt),
      course_(vp, sc.dlc_entry_x),
      plant_(vp, sc.road()),
      driver_(vp, cp.driver),
      drive_(vp, cp.speed, cp.pedal, sc.pedal),
      ref_(vp, cp.ref),
      upper_(vp, cp.upper) {
  sc_.validate();
  plant_.reset(sc_.v0());
  alloc_.reset();
  tc_prev_ = plant_.state().te;
  tc_initial_ = tc_prev_;
  trace_.reserve(static_cast<std::size_t>(sc_.steps()));
}

bool ClosedLoop::done() const { return stopped_ || !aborted_.empty() || k_ >= sc_.steps(); }

bool ClosedLoop::step() {
  if (done()) return false;
  const double ts = sc_.ts;
  const PlantOutput out = plant_.output();
  if (!(out.speed > kStopSpeed)) {
    stopped_ = true;
    return false;
  }
  TraceRow r;
  r.t = plant_.time();
  r.x = out.x;
  r.y = out.y;
  r.psi = out.psi;
  r.v = out.speed;
  r.vx = out.vx;
  r.vy = out.vy;
  r.ax = out.ax;
  r.ay = out.ay;
  r.beta = out.beta;
  r.gamma = out.r;
  r.y_ref = course_.y(out.x);
  r.heading_ref = course_.heading(out.x);
  r.grade = plant_.road().grade_at(out.x);

  // Driver, and the drive demand (pedal or speed controller).
  r.delta_d = driver_.update(course_, out.x, out.y, out.psi, out.speed, ts);
  r.tt = drive_.update(out.x, out.speed, r.grade, sc_.v0(), ts);

  // Reference at time t, then advanced with the driver's steering over the period.
  r.gamma_r = ref_.gamma_r();
  r.beta_r = ReferenceModel::beta_r();
  const double gamma_r_dot = ref_.gamma_r_dot();
  ref_.step(r.delta_d, out.speed, sc_.mu, ts);

  // Upper controller. DECISION: the axle force estimate uses the steering the wheels will have
  // over this period apart from the still unknown new compensation: the driver's new angle plus
  // the previous delta_f.
  UpperInput ui;
  ui.gamma_r = r.gamma_r;
  ui.gamma_r_dot = gamma_r_dot;
  ui.beta_r = r.beta_r;
  ui.beta = out.beta;
  ui.gamma = out.r;
  ui.v = out.speed;
  ui.delta = r.delta_d + delta_f_prev_;
  ui.fz = out.fz;
  ui.mu = sc_.mu;
  const UpperOutput uo = upper_.update(ui, ts);
  r.mz_ref = uo.mz;
  r.delta_f = opt_.steering_compensation ? uo.delta_f : 0.0;
  r.delta = r.delta_d + r.delta_f;
  delta_f_prev_ = r.delta_f;

  // Allocation. The loads and the friction are the plant's own ("estimates" that are exact, as
  // the paper assumes every state accessible in simulation).
  AllocRequest req;
  req.kappa = out.kappa;
  req.fz = out.fz;
  req.mu = sc_.mu;
  req.v = out.speed;
  req.mz_ref = r.mz_ref;
  req.tt = r.tt;
  req.t_prev = tc_prev_;
  if (opt_.record_requests) requests_.push_back(req);
  AllocResponse resp;
  try {
    resp = alloc_.allocate(req);
  } catch (const BadRequest& e) {
    // The run cannot go on (the request is outside what any allocator accepts); it ends here and
    // the metrics cover what was driven.
    aborted_ = e.what();
    if (opt_.record_requests) requests_.pop_back();
    return false;
  }
  r.tc = resp.tc;
  r.status = static_cast<int>(resp.status);
  tc_prev_ = resp.tc;

  r.te = out.te;
  r.kappa = out.kappa;
  r.fz = out.fz;
  r.omega = out.omega;
  r.fx = out.fx;
  r.alpha = out.alpha;
  r.mz_x = 0.0;
  for (int i = 0; i < kWheels; ++i) r.mz_x += 0.5 * vp_.track * kWheelSide[i] * out.fx[i];
  trace_.push_back(r);

  plant_.step(PlantInput{resp.tc, r.delta}, ts);
  ++k_;
  return true;
}

void ClosedLoop::run(const std::function<void(int, int)>& progress) {
  const int n = sc_.steps();
  while (step()) {
    if (progress && (k_ % 100 == 0 || k_ == n)) progress(k_, n);
  }
}

}  // namespace tva
