// Vehicle, tyre and motor parameters: the single source of every physical constant.
//
// Values marked [T1] are Table 1 of Zhao et al., IET CTA 9(18) 2015. Values the paper leaves out
// are chosen here, each with its source or reason. Everything else in the project (plant, upper
// controller, allocators, the fixed-point configuration and the RTL package) reads
// these numbers from here; nothing retypes them.
//
// Conventions (ISO 8855, vehicle axes): x forward, y left, z up; yaw rate positive to the left;
// a positive yaw moment Mz turns the vehicle left. Wheels are indexed FL, FR, RL, RR (the paper's
// order in eqs. (15)).
#pragma once

#include <array>

namespace tva {

inline constexpr int kWheels = 4;
enum Wheel : int { FL = 0, FR = 1, RL = 2, RR = 3 };
inline constexpr std::array<const char*, kWheels> kWheelNames{"fl", "fr", "rl", "rr"};
// Side of each wheel in eq. (15b): -1 left, +1 right.
inline constexpr std::array<double, kWheels> kWheelSide{-1.0, 1.0, -1.0, 1.0};
inline constexpr bool is_front(int i) { return i < 2; }

inline constexpr double kGravity = 9.81;  // [m/s^2]

struct VehicleParams {
  // --- Table 1 ---------------------------------------------------------------------------
  double mass = 1359.8;      // M   [kg]            [T1]
  double iz = 1992.54;       // Iz  [kg m^2]        [T1]
  double lf = 1.0628;        // Lf  [m]             [T1]
  double lr = 1.4852;        // Lr  [m]             [T1]
  double track = 1.418;      // d   [m] (tread)     [T1]; same for front and rear axle.
  double h_cg = 0.512;       // h   [m]             [T1]
  double r_e = 0.29;         // Re  [m]             [T1]
  // Cf, Cr: per-tyre cornering stiffness [N/rad] [T1]. Eq. (1) uses 2Cf per axle; with these
  // values eq. (2) gives omega_d = 8.47 rad/s and xi_d = 0.96 at 80 km/h, exactly the numbers of
  // eq. (25), which confirms the per-tyre reading. The plant's Magic Formula is scaled so that
  // its cornering stiffness at the static load equals these (see TyreParams::pky1 and make_tyre()).
  double c_f = 23540.0;      // [T1]
  double c_r = 23101.0;      // [T1]
  double te_max = 500.0;     // Te_max [Nm]         [T1]
  double kappa_max = 0.08;   // kappa_max [-]       [T1]

  // --- chosen (not in the paper) ---------------------------------------------------------
  // J: wheel + tyre + in-wheel motor rotor. Public parameter sets use 1.2-2.0 kg m^2; the
  // lower end keeps the paper's slip dynamics as stiff as the paper's own numbers imply
  // (a*Ts = 2.4-3.7 at the front wheels).
  double j_wheel = 1.2;      // [kg m^2]
  // tau: closed-loop torque response of the in-wheel motor, eq. (12). Permanent-magnet hub
  // motors with a current loop reach 63 % in 5-20 ms; 10 ms sits in the middle.
  double tau_motor = 0.010;  // [s]
  // Vehicle width for the ISO 3888-1 lane widths (tread + tyre width + body overhang).
  double width = 1.70;       // [m]
  // Running resistances, so that the speed controller has work to do on the flat
  // (C-class hatchback values): rolling resistance coefficient and drag area.
  double f_roll = 0.010;     // [-]
  double cd_a = 0.62;        // Cd * A [m^2]
  double rho_air = 1.204;    // [kg/m^3] at 20 C

  constexpr double wheelbase() const { return lf + lr; }
  // Static load of one wheel on level ground [N].
  constexpr double static_load(int i) const {
    const double axle = is_front(i) ? lr : lf;
    return 0.5 * mass * kGravity * axle / wheelbase();
  }
  constexpr double heaviest_static_load() const {
    double m = 0.0;
    for (int i = 0; i < kWheels; ++i) m = static_load(i) > m ? static_load(i) : m;
    return m;
  }
};

// Magic Formula (Pacejka, Tyre and Vehicle Dynamics, 2nd ed., 2006) subset for the plant.
// Source of the coefficients: the book's Table A3.1, the 205/60R15 91V tyre at 2.2 bar, nominal
// load Fz0 = 4000 N (ISO signs). The longitudinal stiffness of that tyre is exactly the paper's
// eq. (10): Ck = Fz (pk1 + pk2 dfz) exp(pk3 dfz), dfz = (Fz - Fz0) / Fz0, with the book's pKx1..3.
// Only the leading coefficient of each factor is kept: no load, camber or asymmetry terms
// (pDx2, pEx2..4, pEy2..4, pKy3), no shifts (pHx, pVx, pHy, pVy, rHx, rHy, rVy), so a free-rolling,
// straight-running tyre gives exactly zero force and the curves are odd in their slip. The peak
// factor is D = mu Fz with the road friction mu, in place of the book's drum friction pDx1 = 1.21
// and pDy1 = 0.99: the road sets the grip, the tyre the shape.
struct TyreParams {
  double fz0 = 4000.0;   // nominal load Fz0 [N] (Table A3.1; paper eq. (10))
  // Longitudinal (pure slip): Kx = Fz (pkx1 + pkx2 dfz) exp(pkx3 dfz), Bx = Kx / (Cx Dx).
  double pkx1 = 21.51;   // Kx/Fz at Fz0 [-]                           (Table A3.1)
  double pkx2 = -0.163;  // linear load dependence of Kx/Fz [-]         (Table A3.1)
  double pkx3 = 0.245;   // exponential load dependence of Kx [-]       (Table A3.1)
  double pcx1 = 1.685;   // shape factor Cx [-]                         (Table A3.1)
  double pex1 = 0.344;   // curvature factor Ex [-] (must be <= 1)      (Table A3.1)
  // Lateral (pure slip). Cornering stiffness Ky = pky1 * Fz0 * sin(2 atan(Fz / (pky2 Fz0)))
  // (book eq. 4.E25 with pKy4 = 2, no camber). pky2 is the book's load-degression value; pky1
  // is NOT the book's (|pKy1| = 14.95 would give Ky = 46 kN/rad at Fz0, twice Table 1's Cf):
  // the plant is scaled to the paper's Cf and Cr at the static wheel loads (see
  // VehicleParams::c_f), so make_tyre() below sets pky1 per axle.
  double pky1 = 0.0;     // set per axle by make_tyre()
  double pky2 = 2.130;   // [-]                                         (Table A3.1)
  double pcy1 = 1.193;   // shape factor Cy [-]                         (Table A3.1)
  double pey1 = -1.003;  // curvature factor Ey [-] (must be <= 1)      (Table A3.1)
  // Combined slip weighting functions (book eqs. 4.E50-4.E67 without shifts and camber), equal
  // to 1 at zero slip:
  //   Gx_alpha = cos(rcx1 atan(Bxa alpha)), Bxa = rbx1 cos(atan(rbx2 kappa))
  //   Gy_kappa = cos(rcy1 atan(Byk kappa)), Byk = rby1 cos(atan(rby2 alpha))   (Table A3.1)
  double rbx1 = 12.35, rbx2 = -10.77, rcx1 = 1.092;
  double rby1 = 6.461, rby2 = 4.196, rcy1 = 1.081;
};

// Per-axle tyre set whose cornering stiffness at the static load equals Cf (front) / Cr (rear).
TyreParams make_tyre(const VehicleParams& v, bool front);

}  // namespace tva
