// Magic Formula tyre (Pacejka 2006 subset, coefficients in TyreParams): steady-state forces of
// one tyre from its vertical load, the road friction and its slips, plus the two stiffnesses the
// controllers need (eq. (10) and the cornering stiffness).
//
// Signs (ISO 8855, wheel frame): kappa > 0 drives (wheel faster than the ground), Fx > 0 pushes
// forward; alpha = atan(vy_w / |vx_w|) > 0 when the contact patch slides to the left, and the
// lateral force opposes it (paper eq. (5): Fy = -D sin(...)), so Fy < 0 for alpha > 0.
#pragma once

#include "model/vehicle_params.hpp"

namespace tva {

struct TyreForce {
  double fx = 0.0;  // longitudinal, wheel frame [N]
  double fy = 0.0;  // lateral, wheel frame [N]
};

// Longitudinal slip stiffness dFx/dkappa at zero slip, paper eq. (10) [N]. Zero for fz <= 0.
double tyre_kx(const TyreParams& p, double fz);
// Cornering stiffness dFy0/dalpha at zero slip (magnitude) [N/rad]. Zero for fz <= 0.
double tyre_ky(const TyreParams& p, double fz);

// Pure-slip forces (no combined-slip weighting), for tests and for fitting.
double tyre_fx0(const TyreParams& p, double mu, double fz, double kappa);
double tyre_fy0(const TyreParams& p, double mu, double fz, double alpha);  // already signed -D sin

// Slip of the pure-slip longitudinal force peak, argmax over kappa in (0, 1] of tyre_fx0: the
// edge of the tyre's stable range (past it more slip gives less force).
double tyre_peak_slip(const TyreParams& p, double mu, double fz);

// The greatest driving force the tyre gives at slip angle alpha: max over kappa in (0, 1] of the
// combined-slip tyre_force(...).fx [N] (0 for a lifted wheel or no friction). With alpha = 0 it
// is the pure-slip peak mu Fz.
double tyre_peak_fx(const TyreParams& p, double mu, double fz, double alpha);

// Combined-slip weighting functions (1 at zero slip, in (0, 1] otherwise within the book's range).
double tyre_gx_alpha(const TyreParams& p, double kappa, double alpha);
double tyre_gy_kappa(const TyreParams& p, double kappa, double alpha);

// Combined-slip forces: Fx = Fx0(kappa) Gx_alpha, Fy = Fy0(alpha) Gy_kappa. A lifted wheel
// (fz <= 0) or a road without friction (mu <= 0) gives zero force.
TyreForce tyre_force(const TyreParams& p, double mu, double fz, double kappa, double alpha);

}  // namespace tva
