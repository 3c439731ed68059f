// container_4dof: framework-independent numerical core of the Son and Nomoto (1982)
// nonlinear 4-DOF (surge, sway, roll, yaw) container ship, L = 175 m, reproduced from the
// Marine Systems Simulator file CRAFT/SHIP/models/container.m (cybergalactic/MSS,
// commit 23c307eb; T. Lauvdal 1994, T. I. Fossen 2001-2024). See README.md.
//
// Everything (units, state order, sign conventions) is exactly that of container.m:
//   state x = [u v r x y psi p phi delta n]  (m/s, m/s, rad/s, m, m, rad, rad/s, rad, rad, rpm)
//   input   = [delta_c n_c]                   (rad, rpm)
//   delta > 0 turns the ship to STARBOARD (r > 0, psi increasing) -- the MSS convention.
// Depends on the C++17 standard library and Eigen only.
#pragma once
#include <Eigen/Dense>

namespace helmsman::container4dof {

// All constants of container.m, with the published (MSS) values as defaults. The names are
// the .m variable names. Nondimensional ("prime") quantities use the .m normalisation:
// forces / (1/2 rho U^2 L^2), moments / (1/2 rho U^2 L^3), masses / (1/2 rho L^3),
// inertias / (1/2 rho L^5), lengths / L, velocities u/U, v/U, angular rates r L/U, p L/U.
struct Params {
  // Normalisation and limits
  double L = 175.0;         // ship length (m)
  double delta_max = 10.0;  // rudder stops (deg)
  double Ddelta_max = 5.0;  // rudder rate limit (deg/s)
  double n_max = 160.0;     // max shaft speed (rpm)

  // Masses and inertias (prime)
  double m = 0.00792;     // ship mass
  double mx = 0.000238;   // surge added mass
  double my = 0.007049;   // sway added mass (MSS 2001-07-20: was 0.000238)
  double Ix = 0.0000176;  // roll inertia (declared twice in the .m, same value)
  double alphay = 0.05;   // x-position of the sway added mass centre (prime)
  double lx = 0.0313;     // z-position of the surge added mass centre (prime)
  double ly = 0.0313;     // z-position of the sway added mass centre (prime)
  double Iz = 0.000456;   // yaw inertia
  double Jx = 0.0000034;  // roll added inertia
  double Jz = 0.000419;   // yaw added inertia
  double xG = 0.0;        // centre of gravity x (prime); declared, unused in the .m

  // Main dimensions and physical constants
  double B = 25.40;        // beam (m); unused in the equations
  double dF = 8.00;        // draft fore (m); unused
  double g = 9.81;         // gravity (m/s^2), mssConstants().g
  double dA = 9.00;        // draft aft (m); unused
  double d = 8.50;         // mean draft (m); unused
  double nabla = 21222.0;  // displaced volume (m^3)
  double KM = 10.39;       // keel to metacentre (m); unused
  double KB = 4.6154;      // keel to centre of buoyancy (m); unused
  double AR = 33.0376;     // rudder area (m^2)
  double Delta = 1.8219;   // rudder aspect ratio (-)
  double D = 6.533;        // propeller diameter (m)
  double GM_m = 0.3;       // metacentric height (m); the .m uses GM = 0.3/L (prime)
  double rho = 1025.0;     // water density (kg/m^3), mssConstants().rho_water; cancels
  double t = 0.175;        // thrust deduction factor (-)

  // Surge
  double Xuu = -0.0004226, Xvr = -0.00311, Xrr = 0.00020, Xphiphi = -0.00020, Xvv = -0.00386;
  // Roll
  double Kv = 0.0003026, Kr = -0.000063, Kp = -0.0000075, Kphi = -0.000021, Kvvv = 0.002843,
         Krrr = -0.0000462, Kvvr = -0.000588, Kvrr = 0.0010565, Kvvphi = -0.0012012, Kvphiphi = -0.0000793,
         Krrphi = -0.000243, Krphiphi = 0.00003569;
  // Sway
  double Yv = -0.0116, Yr = 0.00242, Yp = 0.0, Yphi = -0.000063, Yvvv = -0.109, Yrrr = 0.00177, Yvvr = 0.0214,
         Yvrr = -0.0405, Yvvphi = 0.04605, Yvphiphi = 0.00304, Yrrphi = 0.009325, Yrphiphi = -0.001368;
  // Yaw
  double Nv = -0.0038545, Nr = -0.00222, Np = 0.000213, Nphi = -0.0001424, Nvvv = 0.001492, Nrrr = -0.00229,
         Nvvr = -0.0424, Nvrr = 0.00156, Nvvphi = -0.019058, Nvphiphi = -0.0053766, Nrrphi = -0.0038592,
         Nrphiphi = 0.0024195;

  // Propeller, rudder and hull-rudder interaction
  double kk = 0.631;                                  // kappa in the rudder inflow speed (-)
  double epsilon = 0.921;                             // wake ratio rudder/propeller (-)
  double xR = -0.5;                                   // rudder x-position (prime)
  double wp = 0.184;                                  // propeller wake fraction (-)
  double tau = 1.09;                                  // wake increase in turns (-)
  double xp = -0.526;                                 // propeller x-position (prime)
  double cpv = 0.0, cpr = 0.0;                        // wake coefficients in v', r' (-)
  double ga = 0.088;                                  // gamma, flow straightening in v' (-)
  double cRr = -0.156, cRrrr = -0.275, cRrrv = 1.96;  // rudder inflow vR coefficients (-)
  double cRX = 0.71;                                  // rudder drag factor in X (-)
  double aH = 0.237;                                  // rudder-to-hull force interaction (-)
  double zR = 0.033;                                  // rudder force z-position (prime)
  double xH = -0.48;                                  // x-position of the hull-induced force (prime)

  // Numbers written inline in the .m
  double KT0 = 0.527, KT1 = -0.455;     // KT = 0.527 - 0.455 J
  double CN_num = 6.13, CN_den = 2.25;  // rudder normal force slope 6.13 Delta/(Delta + 2.25)
  double Tm_coeff = 5.65;               // Tm = 5.65/n (s, n in rev/s) ...
  double Tm_n_switch = 0.3;             // ... if n > 0.3 rev/s ...
  double Tm_low = 18.83;                // ... else Tm = 18.83 s
};

// container.m state, in its units and order.
struct State {
  double u = 0;      // surge velocity (m/s)
  double v = 0;      // sway velocity (m/s)
  double r = 0;      // yaw rate (rad/s)
  double x = 0;      // north position (m)
  double y = 0;      // east position (m)
  double psi = 0;    // heading (rad)
  double p = 0;      // roll rate (rad/s)
  double phi = 0;    // roll angle (rad)
  double delta = 0;  // actual rudder angle (rad)
  double n = 0;      // actual shaft speed (rpm)
};

struct Input {
  double delta_c = 0;  // commanded rudder angle (rad)
  double n_c = 0;      // commanded shaft speed (rpm)
};

using Vector10 = Eigen::Matrix<double, 10, 1>;

Vector10 ToVector(const State& s);  // [u v r x y psi p phi delta n]
State FromVector(const Vector10& x);

// Every intermediate quantity of container.m, named as in the .m (prime unless stated).
struct Terms {
  double U = 0;                       // speed sqrt(u^2 + v^2) (m/s)
  double u = 0, v = 0, r = 0, p = 0;  // prime velocities
  double n_rps = 0, n_c_rps = 0;      // shaft speed and saturated command (rev/s)
  double delta_c = 0;                 // saturated rudder command (rad)
  double delta_dot = 0;               // rate-limited rudder rate (rad/s)
  double Tm = 0;                      // shaft time constant (s)
  double n_dot = 0;                   // shaft acceleration (rpm/s)
  double W = 0;                       // weight rho g nabla / (1/2 rho L^2 U^2)
  double vR = 0, uP = 0, J = 0, KT = 0, uR = 0, alphaR = 0, FN = 0, T = 0;
  double X = 0, Y = 0, K = 0, N = 0;  // prime forces and moments
  double m11 = 0, m22 = 0, m32 = 0, m42 = 0, m33 = 0, m44 = 0, detM = 0;
};

// All intermediates and the forces (X, Y, K, N) for one state and input. Throws
// std::domain_error as container.m errors: speed U <= 0 or shaft speed n <= 0.
Terms ComputeTerms(const Params& P, const State& s, const Input& in);

// xdot = container(x, ui): the 10-element time derivative, order [u v r x y psi p phi delta n],
// units m/s^2, m/s^2, rad/s^2, m/s, m/s, rad/s, rad/s^2, rad/s, rad/s, rpm/s.
Vector10 Derivatives(const Params& P, const State& s, const Input& in);

// Convenience (not in container.m): the surge speed u (m/s) of the straight run at constant
// shaft speed n_rpm (v = r = p = phi = delta = 0), i.e. the root of udot(u) = 0, by bisection
// on [u_lo, u_hi].
double SteadySurgeSpeed(const Params& P, double n_rpm, double u_lo = 0.5, double u_hi = 20.0);

}  // namespace helmsman::container4dof
