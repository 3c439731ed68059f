// Helmsman — Uhrin (1976) wave model, framework-independent physics kernel.
//
// Re-implements the sea-state generator of J. J. Uhrin III, "Sampled Data Adaptive Digital
// Computer Control of Surface Ship Maneuvers", NPS thesis 1976, chapter II.D.2 and DSL
// programs #4, #7 and #10. "seed line N" refers to the OCR text
// shared/seed/000_735e46ebc51399fd.txt. See README.md in this folder for the equations,
// every decision on the ambiguous points, and how a plugin wrapper applies the outputs.
//
// Units (thesis nondimensional system, L = 527.8 ft, u1 = 15 kt, LUC = L/u1 = 20.84765 s):
//   T       nondimensional time, t/LUC
//   CDOT2   surge speed of the control ship (ship B), in units of u1 (1.0 = 15 kt)
//   angles  degrees where the name ends in _deg, radians otherwise
//   WF, WX, WY, WN  "rudder-equivalent" wave inputs in radians (seed lines 599-605)
//
// Usage per run (one State per vessel and run; Params is read-only):
//   State s = MakeState(p, T0);
//   for each integration step [T, T+dT]:
//     BeginStep(p, s, T);                      // draws the held gaussian WRV for this step
//     for each RK stage: c = Evaluate(p, s, Ts, CDOT2s, yaw_deg_s);  // pure, const State
//     EndStep(p, s, dT, WEF_end);              // advances the integrated phase (kIntegrated)
#pragma once
#include "helmsman/random.hpp"

#include <cstdint>
#include <limits>
#include <random>
#include <string>

namespace helmsman::waves {

// PI as coded in the wave statements and stated in the text (seed lines 551, 6922, 6927).
constexpr double kPiCoded = 3.1415926;
// Time scale L/u1 in seconds (seed lines 6910, 7573).
constexpr double kLUC_s = 20.84765;
// Thesis integration step DELT in T (seed lines 6195, 6550, 6785); informational.
constexpr double kDELT = 0.04;
// Marks a required parameter that has not been set.
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---------------------------------------------------------------------------------------
// IBM SSP RANDU, exactly as listed in BOXPLX (seed lines 2346-2351):
//   IQR = IQR*65539 ; IF (IQR.LT.0) IQR = IQR+2147483647+1 ; RQX = IQR*.4656613E-9
// With 32-bit two's-complement wrap-around this is x_{k+1} = 65539*x_k mod 2^31.
// The seed must be odd (seed lines 2268-2270 force it odd); an even seed is rejected by
// Validate() for the kRanduFaithful noise option.
using Randu = random::Lcg65539;  // helmsman/random.hpp, the one random-number facility

// IBM SSP GAUSS convention: V = (sum of 12 RANDU uniforms - 6) * sd + mean.
// AMBIGUOUS: the thesis uses DSL NORMAL(1975, 0.0, WFMA/10.0) (seed line 6918), whose
// generator is not in the seed; this is the documented faithful substitute (README).
double Gauss(Randu& rng, double mean, double sd);

// ---------------------------------------------------------------------------------------
struct Params {
  // Required (NaN = "not set"; Validate() rejects it).
  double WL = kNaN;       // wave length, ship lengths (Table II-5: 0.5, 1.0, 1.5)
  double WD_deg = kNaN;   // direction the waves come FROM, deg true (P#7: -15)
  double WS_kt = 5.0;     // unnormalized wave speed, kt (seed lines 591, 6874)
  double WFMA = kNaN;     // maximum wave "force" amplitude, rad-equivalent (0.1137 / 0.05685)
  double ramp_T = 4.548;  // ramp time to reach WFMA, T; = 0.1137*40 as coded (seed line 6916)
  enum class Noise { kRanduFaithful, kMt19937, kOff } noise = Noise::kRanduFaithful;
  unsigned seed = 1975;  // NORMAL(1975, ...) (seed line 6918)
  enum class Phase {
    kFaithful,   // WE = WEF*T as coded (seed lines 561, 6923)
    kIntegrated  // WE = integral of WEF dT (removes the chirp artefact)
  } phase = Phase::kFaithful;
  double speed_kt_unit = 15.0;  // WV = WS/15 (seed line 597)
};

// Throws std::invalid_argument naming the parameter and what is allowed.
void Validate(const Params& p);

// Names used by the plugin YAML keys (README). Throw std::invalid_argument listing the
// allowed names on an unknown one.
Params::Noise ParseNoise(const std::string& name);  // randu | mt19937 | off
Params::Phase ParsePhase(const std::string& name);  // faithful | integrated

// ---------------------------------------------------------------------------------------
// Per-run, per-vessel mutable state.
struct State {
  Randu randu{1975};
  std::mt19937 mt{1975u};
  double WRV = 0.0;         // gaussian drawn by BeginStep, held for all RK stages of the step
  std::uint64_t draws = 0;  // number of BeginStep draws so far (diagnostic)
  // Integrated phase (Phase::kIntegrated only).
  double T_step = 0.0;    // start time of the current step
  double WE_step = 0.0;   // integral of WEF from T0 to T_step
  double WEF_step = 0.0;  // WEF at T_step (valid if have_WEF_step)
  bool have_WEF_step = false;
};

// Seeds the generator from p.seed and sets the phase origin: WE(T0) = 0 in kIntegrated
// (the thesis runs start at TIME = 0, where the faithful WE = WEF*T is also 0).
State MakeState(const Params& p, double T0 = 0.0);

// Start of an integration step at time T: draws ONE gaussian WRV (mean 0, sd WFMA/10) and
// holds it for every RK stage of the step (AMBIGUOUS in DSL; digest section 7).
// In kIntegrated mode T must equal the end of the previous step (throws std::logic_error
// if EndStep was not called).
void BeginStep(const Params& p, State& s, double T);

// Everything the thesis computes in the wave block (seed lines 6916-6932).
struct Components {
  double WF;             // ramped, limited amplitude (rad)
  double WRV;            // held gaussian used (rad-equivalent factor; sd WFMA/10)
  double EWD;            // encounter direction WD - YAWDP2 (rad)
  double WEF;            // encounter radian frequency (rad per unit T)
  double WE;             // encounter phase (rad)
  double WFX, WFY, WFN;  // component amplitudes WF*cos(EWD), WF*sin(EWD), WF*sin(2*EWD)
  double WXF, WYF, WNF;  // fundamental + second harmonic, without the random term
  double WX, WY, WN;     // outputs: rudder-equivalent inputs (rad)
};

// Pure function of (Params, State, T, CDOT2, yaw). CDOT2 = ship-B surge speed (units of u1);
// yaw_deg_unwrapped = YAWDP2 = DEGRAD(0,1,YAW2), ship-B heading in degrees, not wrapped
// (seed lines 6510, 7000); a whole turn changes the result only by ~1e-7 relative
// (the coded PI 3.1415926 is used for deg -> rad).
Components Evaluate(const Params& p, const State& s, double T, double CDOT2, double yaw_deg_unwrapped);

// End of the accepted step of length dT. WEF_end = Evaluate(...).WEF at the step's end
// state. kIntegrated: WE_step += 0.5*(WEF_step + WEF_end)*dT (trapezoid; WEF_end*dT on the
// first step if no start value is known), T_step += dT. kFaithful: only T_step advances.
// Calling EndStep(p, s, 0.0, WEF0) once before the first step primes WEF at T0.
void EndStep(const Params& p, State& s, double dT, double WEF_end);

// Helpers used by Evaluate (exposed for tests and for the wrapper's diagnostics).
double RampedAmplitude(const Params& p, double T);  // WF = LIMIT(-WFMA, WFMA, WFI)
double EncounterFrequency(const Params& p, double CDOT2, double yaw_deg_unwrapped);

// ---------------------------------------------------------------------------------------
// How the waves enter ship B (the control ship; ship A is never perturbed, seed line 1310).
//   kRudderPath (P#7, seed lines 601-605, 6970-6972):
//     Y += KA1*WY, N += KB1*WN, X += KC1*WX   (KA1, KB1, KC1 = the hull's rudder
//     coefficients, i.e. the waves are extra rudder angles seen by one equation each)
//   kAfterSpeedIntegrator (P#10, seed lines 1690-1696, 7634-7650):
//     Y += KA1*WY, N += KB1*WN, no X term; CDOT2 = s + KS2*WX with KS2 = -1.0
struct Coupling {
  enum Mode { kRudderPath, kAfterSpeedIntegrator } surge = kRudderPath;
  double KS2 = -1.0;  // seed line 1696
};
Coupling::Mode ParseSurgeCoupling(const std::string& name);  // rudder_path | after_speed_integrator

// The per-vessel channels the framework offers the plugin.
struct ShipInputs {
  double wy_rad = 0.0;        // rudder-equivalent angle for the Y (sway) equation
  double wn_rad = 0.0;        // rudder-equivalent angle for the N (yaw) equation
  double wx_rad = 0.0;        // rudder-equivalent angle for the X (surge) equation
  double speed_offset = 0.0;  // additive to the surge speed after the speed integrator (u1)
};
ShipInputs ApplyCoupling(const Coupling& c, const Components& w);

}  // namespace helmsman::waves
