// Helmsman — Uhrin (1976) wave model kernel. See wave_model.hpp and README.md.
#include "wave_model.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace helmsman::waves {

// ---------------------------------------------------------------------------------------
double Gauss(Randu& rng, double mean, double sd) { return random::Gauss12(rng, mean, sd); }

namespace {

using random::StdNormal;  // helmsman/random.hpp

void Require(bool ok, const std::string& key, const std::string& what) {
  if (!ok) throw std::invalid_argument(key + ": " + what);
}

}  // namespace

// ---------------------------------------------------------------------------------------
void Validate(const Params& p) {
  Require(std::isfinite(p.WL) && p.WL > 0.0, "WL",
          "wave length must be set and > 0 (ship lengths; Table II-5 uses 0.5, 1.0, 1.5)");
  Require(std::isfinite(p.WD_deg), "WD_deg",
          "wave direction must be set (deg true, direction the waves come from)");
  Require(std::isfinite(p.WS_kt), "WS_kt", "wave speed must be finite (kt; thesis 5.0)");
  Require(std::isfinite(p.WFMA) && p.WFMA >= 0.0, "WFMA",
          "maximum wave amplitude must be set and >= 0 (rad-equivalent; 0.1137 or 0.05685; "
          "0 = calm)");
  Require(std::isfinite(p.ramp_T) && p.ramp_T > 0.0, "ramp_T",
          "ramp time must be > 0 (T; thesis 4.548 = 0.1137*40)");
  Require(std::isfinite(p.speed_kt_unit) && p.speed_kt_unit > 0.0, "speed_kt_unit",
          "speed unit must be > 0 (kt; thesis 15.0)");
  if (p.noise == Params::Noise::kRanduFaithful) {
    Require(p.seed % 2u == 1u && p.seed < 2147483648u, "seed",
            "RANDU needs an odd seed below 2^31 (thesis 1975; BOXPLX makes seeds odd, "
            "seed lines 2268-2270)");
  }
}

Params::Noise ParseNoise(const std::string& name) {
  if (name == "randu") return Params::Noise::kRanduFaithful;
  if (name == "mt19937") return Params::Noise::kMt19937;
  if (name == "off") return Params::Noise::kOff;
  throw std::invalid_argument("noise: unknown value '" + name + "'; allowed: randu, mt19937, off");
}

Params::Phase ParsePhase(const std::string& name) {
  if (name == "faithful") return Params::Phase::kFaithful;
  if (name == "integrated") return Params::Phase::kIntegrated;
  throw std::invalid_argument("phase: unknown value '" + name + "'; allowed: faithful, integrated");
}

Coupling::Mode ParseSurgeCoupling(const std::string& name) {
  if (name == "rudder_path") return Coupling::kRudderPath;
  if (name == "after_speed_integrator") return Coupling::kAfterSpeedIntegrator;
  throw std::invalid_argument("surge_coupling: unknown value '" + name +
                              "'; allowed: rudder_path, after_speed_integrator");
}

// ---------------------------------------------------------------------------------------
State MakeState(const Params& p, double T0) {
  Validate(p);
  State s;
  s.randu = Randu(p.seed);
  s.mt.seed(p.seed);
  s.WRV = 0.0;
  s.draws = 0;
  s.T_step = T0;
  s.WE_step = 0.0;
  s.WEF_step = 0.0;
  s.have_WEF_step = false;
  return s;
}

void BeginStep(const Params& p, State& s, double T) {
  if (p.phase == Params::Phase::kIntegrated && std::abs(T - s.T_step) > 1e-9 * (1.0 + std::abs(T))) {
    std::ostringstream os;
    os << "waves_uhrin1976: BeginStep at T=" << T << " but the integrated phase is at T=" << s.T_step
       << "; call EndStep(dT, WEF_end) after every accepted step";
    throw std::logic_error(os.str());
  }
  if (p.phase == Params::Phase::kFaithful) s.T_step = T;

  // WRV = NORMAL(1975, 0.0, WFMA/10.0)  (seed lines 6918, 7586): one draw per step.
  const double sd = p.WFMA / 10.0;
  switch (p.noise) {
    case Params::Noise::kRanduFaithful:
      s.WRV = Gauss(s.randu, 0.0, sd);
      break;
    case Params::Noise::kMt19937:
      s.WRV = sd * StdNormal(s.mt);
      break;
    case Params::Noise::kOff:
      s.WRV = 0.0;
      break;
  }
  ++s.draws;
}

// WFI = (WFMA/(0.1137*40.0))*RAMP(0.0) ; WF = LIMIT(-WFMA, WFMA, WFI)  (seed lines 6916-6917)
// RAMP(0.0) = max(0, T). The slope WFMA/ramp_T makes WF reach WFMA at T = ramp_T = 4.548
// (94.815 s) for any WFMA (seed line 581).
double RampedAmplitude(const Params& p, double T) {
  const double WFI = (p.WFMA / p.ramp_T) * std::max(0.0, T);
  return std::clamp(WFI, -p.WFMA, p.WFMA);
}

// WV = WS/15.0 (seed line 597) ; EWDD = WD - YAWDP2 ; EWD = DEGRAD(1,1,EWDD) (deg -> rad,
// no wrap) ; WEF = 2*PI*(CDOT2 + WV*COS(EWD))/WL  (seed lines 555-559, 6919-6922)
double EncounterFrequency(const Params& p, double CDOT2, double yaw_deg_unwrapped) {
  const double WV = p.WS_kt / p.speed_kt_unit;
  const double EWD = (p.WD_deg - yaw_deg_unwrapped) * (kPiCoded / 180.0);
  return 2.0 * kPiCoded * (CDOT2 + WV * std::cos(EWD)) / p.WL;
}

Components Evaluate(const Params& p, const State& s, double T, double CDOT2, double yaw_deg_unwrapped) {
  Components c{};
  c.WF = RampedAmplitude(p, T);
  c.WRV = s.WRV;
  // OCR repair: "EWD=WD-YAWDP2" (seed line 6920) is EWDD=..., as the next card reads EWDD.
  c.EWD = (p.WD_deg - yaw_deg_unwrapped) * (kPiCoded / 180.0);
  c.WEF = EncounterFrequency(p, CDOT2, yaw_deg_unwrapped);

  // WE = WEF*TIME (seed lines 561, 6923), or the integral of WEF dT.
  if (p.phase == Params::Phase::kFaithful) {
    c.WE = c.WEF * T;
  } else {
    const double wef0 = s.have_WEF_step ? s.WEF_step : c.WEF;
    c.WE = s.WE_step + 0.5 * (wef0 + c.WEF) * (T - s.T_step);
  }

  // Component amplitudes (seed lines 565-573, 6924-6926; OCR repair "WY=" -> "WFY=").
  c.WFX = c.WF * std::cos(c.EWD);
  c.WFY = c.WF * std::sin(c.EWD);
  c.WFN = c.WF * std::sin(2.0 * c.EWD);

  // W = WF*sin(WE) + (PI*WF^2/WL)*sin(2*WE) + WF*WRV*sin(WE)  per component (seed line 537,
  // 6927-6932; OCR repairs "3.1415926**WFY**2" -> PI*WFY**2, "WXF=WFY*" -> WFX*,
  // "WYF=WFY*WRV*WFY*SIN(WE)" -> WY=WYF+WRV*WFY*SIN(WE)).
  const double s1 = std::sin(c.WE);
  const double s2 = std::sin(2.0 * c.WE);
  c.WXF = c.WFX * s1 + (kPiCoded * c.WFX * c.WFX / p.WL) * s2;
  c.WYF = c.WFY * s1 + (kPiCoded * c.WFY * c.WFY / p.WL) * s2;
  c.WNF = c.WFN * s1 + (kPiCoded * c.WFN * c.WFN / p.WL) * s2;
  c.WX = c.WXF + c.WRV * c.WFX * s1;
  c.WY = c.WYF + c.WRV * c.WFY * s1;
  c.WN = c.WNF + c.WRV * c.WFN * s1;
  return c;
}

void EndStep(const Params& p, State& s, double dT, double WEF_end) {
  if (p.phase == Params::Phase::kIntegrated) {
    const double wef0 = s.have_WEF_step ? s.WEF_step : WEF_end;
    s.WE_step += 0.5 * (wef0 + WEF_end) * dT;
    s.WEF_step = WEF_end;
    s.have_WEF_step = true;
  }
  s.T_step += dT;
}

// ---------------------------------------------------------------------------------------
ShipInputs ApplyCoupling(const Coupling& c, const Components& w) {
  ShipInputs in;
  in.wy_rad = w.WY;  // IF12 = KA1*D2 + YY2 + KA1*WY  (seed lines 601, 6970, 7634)
  in.wn_rad = w.WN;  // IF22 = KB1*D2 + YN2 + KB1*WN  (seed lines 603, 6971, 7635)
  if (c.surge == Coupling::kRudderPath) {
    in.wx_rad = w.WX;  // IF32 = KC1*D2 + NC2 + KC1*WX  (seed lines 605, 6972)
    in.speed_offset = 0.0;
  } else {
    in.wx_rad = 0.0;                 // P#10: IF32 = KC1*ABS(D2) + NC2, no WX (seed line 7636)
    in.speed_offset = c.KS2 * w.WX;  // CDOT2 = INTGRL(...) + KS2*WX (seed lines 1694, 7650)
  }
  return in;
}

}  // namespace helmsman::waves
