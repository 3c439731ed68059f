// RAS heading control of Uhrin (1976), header-only kernels with no framework dependency:
//   Hdgras()     SUBROUTINE HDGRAS, desired heading (RECONSTRUCTED; seed lines 3682-3708,
//                prose 721-772)
//   Autopilot()  the heading autopilot of the DSL programs (seed lines 776-800, 3195-3200,
//                6514-6519, 7015-7020)
//   Schedule()   SUBROUTINE SWTCH / SWTCHF, adaptive gain schedule (seed lines 5236-5346)
// See README.md beside this file for every decision (H*, A*, S* numbers below).
#pragma once
#include <cmath>

namespace helmsman::ras {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadToDeg = 180.0 / kPi;
constexpr double kTwoPiListing = 6.283185307;  // A1 = 6.283185307+AA1 (seed line 3703)

// DEGRAD(0,0,x): rad -> deg wrapped into [0, 360) (dynamics digest 8.2, RECONSTRUCTED).
inline double Degrad00(double rad) {
  double d = std::fmod(rad * kRadToDeg, 360.0);
  if (d < 0) d += 360.0;
  if (d >= 360.0) d -= 360.0;  // fmod of a tiny negative number + 360 can round to 360
  return d;
}
// DEGRAD(0,1,x): rad -> deg, no wrap.
inline double Degrad01(double rad) { return rad * kRadToDeg; }

struct Gains {
  double RSENS = 0, WTSENS = 0, RGN = 0, VFBG = 0;
};

// The six RBMEAS channels.
struct Measurements {
  double R1 = 0, B1 = 0, BB1 = 0, R2 = 0, B2 = 0, BB2 = 0;
};

// Centre bearing AA1 from the signed fwd/aft bearings: the faithful arithmetic mean
// (BB1+BB2)/2 (seed lines 6782, 7041, 7273, 7497, 7698), or a circular mean (option).
inline double CentreBearing(double BB1, double BB2, bool circular) {
  if (!circular) return (BB1 + BB2) / 2.0;
  return std::atan2(std::sin(BB1) + std::sin(BB2), std::cos(BB1) + std::cos(BB2));
}

enum class ArcsinGuard { kClamp, kShrink };

// The "loop to avoid computer precision problems in the ARSIN function" (seed line 3686):
// clamp to [-1, 1] (reconstruction, default) or shrink by `factor` until |WT| <= 1.
inline double GuardArcsinArgument(double WT, ArcsinGuard guard, double factor) {
  if (guard == ArcsinGuard::kClamp) {
    if (std::fabs(WT) > 1.0) WT = WT > 0 ? 1.0 : -1.0;  // WT = SIGN(1.0,WT)
    return WT;
  }
  while (std::fabs(WT) > 1.0) WT *= factor;
  return WT;
}

struct HdgrasInput {
  Measurements m;
  int IS = 1;       // 1: port side to (B on A's starboard side); 0: starboard side to
  double DD = 0.2;  // desired distance, L (always positive; negative mirrors the side)
  double RD = 1.0;  // distance between the reflectors on A (= between sensors on B), L
  double RSENS = 0, WTSENS = 0;
  double PSIB = 0;  // own heading, rad
  bool circular_mean = false;
  ArcsinGuard guard = ArcsinGuard::kClamp;
  double shrink_factor = 0.99;
};

struct HdgrasOutput {
  double DA = 0;      // centre range, L
  double AA1 = 0;     // centre bearing, signed, rad
  double DDC = 0;     // desired distance corrected for side, L
  double PSIADC = 0;  // additional heading due to distance correction, rad
  double WT = 0;      // guarded arcsin argument, sin(psiA - psiB)
  double PSIDIF = 0;  // additional heading due to heading difference, rad (= psiA - psiB)
  double PSIDES = 0;  // desired heading, rad (absolute, not wrapped)
  double PSIDED = 0;  // DEGRAD(0,0,PSIDES), deg in [0, 360)
  double PSIDFD = 0, PSIADD = 0, A1D = 0, B1D = 0, B2D = 0;  // printed outputs, deg in [0, 360)
};

// SUBROUTINE HDGRAS, reconstructed (guidance digest section 2; README H1-H7).
inline HdgrasOutput Hdgras(const HdgrasInput& in) {
  HdgrasOutput o;
  const Measurements& m = in.m;
  o.DA = (m.R1 + m.R2) / 2.0;                             // centre range (seed 721)
  o.AA1 = CentreBearing(m.BB1, m.BB2, in.circular_mean);  // centre bearing (H1)
  o.DDC = in.DD;
  if (in.IS == 0) o.DDC = -in.DD;                                               // IF (IS.EQ.0) DDC = -DD
  o.PSIADC = in.RSENS * (o.DDC + o.DA * std::sin(o.AA1));                       // seed 733
  const double wt = (m.R1 * std::sin(m.BB1) - m.R2 * std::sin(m.BB2)) / in.RD;  // H3
  o.WT = GuardArcsinArgument(wt, in.guard, in.shrink_factor);                   // H6
  o.PSIDIF = std::asin(o.WT);                                                   // = psiA - psiB
  o.PSIDES = o.PSIADC + in.WTSENS * o.PSIDIF + in.PSIB;                         // seed 749, PSIE = PSIB (H4)
  o.PSIDFD = Degrad00(o.PSIDIF);                                                // seed 3700
  o.PSIADD = Degrad00(o.PSIADC);                                                // seed 3701
  o.PSIDED = Degrad00(o.PSIDES);                                                // seed 3702
  o.A1D = Degrad00(kTwoPiListing + o.AA1);                                      // seed 3703-3704
  o.B1D = Degrad00(m.B1);                                                       // seed 3705
  o.B2D = Degrad00(m.B2);                                                       // seed 3706
  return o;
}

struct AutopilotOutput {
  double YAWD2 = 0;   // DEGRAD(0,0,YAW2), deg
  double BDOT2D = 0;  // DEGRAD(0,1,BDOT2), deg per unit T
  double DDUMB = 0;   // heading error + rate feedback, deg, after the +-180 wrap
  double DLTS = 0;    // rudder command, deg, LIMIT(+-limit, DDUMB*RGN)
};

// The autopilot (seed lines 6514-6519): r is dpsi/dT in rad per unit T.
inline AutopilotOutput Autopilot(double psiB, double r, double PSIDED, double VFBG, double RGN,
                                 double limit_deg) {
  AutopilotOutput o;
  o.YAWD2 = Degrad00(psiB);
  o.BDOT2D = Degrad01(r);                     // BDOT2D = DEGRAD(0,1,BDOT2) (A2)
  const double BDOTFB = VFBG * o.BDOT2D;      // BDOTFB = VFBG*BDOT2D
  double DDUMB = o.YAWD2 - PSIDED + BDOTFB;   // DDUMB = YAWD2-PSIDED+BDOTFB
  if (DDUMB > 180.0) DDUMB = DDUMB - 360.0;   // IF (DDUMB.GT.180.0) DDUMB=DDUMB-360.0
  if (DDUMB < -180.0) DDUMB = 360.0 + DDUMB;  // IF (DDUMB.LT.-180.0) DDUMB=360.0+DDUMB
  o.DDUMB = DDUMB;
  const double d = DDUMB * RGN;
  o.DLTS = d < -limit_deg ? -limit_deg : (d > limit_deg ? limit_deg : d);  // LIMIT(-30,30,DDUMB*RGN)
  return o;
}

// ---------------------------------------------------------------------------------------
// SWTCH / SWTCHF.

enum GainSet { kApproach = 0, kSettling = 1, kTurn = 2 };

struct ScheduleParams {
  bool final_form = false;  // false: SWTCH (seed 5245-5274); true: SWTCHF (seed 5317-5346)
  Gains approach{1.86642, 2.38692, 23.41847, 4.35162};  // seed 5255-5258
  Gains settling{4.0, 2.38692, 23.41847, 4.35162};      // seed 5267-5270
  Gains turn{1.99765, 0.7357, 49.97757, 0.084028};      // seed 5260-5263 (SWTCHF VFBG 0.1, seed 5335)
  double station_dy = 0.005;                            // |AMDY| < station_dy (and alongside) -> turn set
  double settling_dy = 0.05;                            // |AMDY| < settling_dy -> settling set
  double alongside_dx = 0.5;                            // |AMDX(-XOFS)| < alongside_dx
  double reset_dx = 1.0;                                // |AMDX(-XOFS)| > reset_dx -> N = 1
  int latch_count = 150;                                // N > latch_count latches the turn set
  double damping_rate = 2.0;     // |BDOT2D| > damping_rate (deg/T, or deg/s, see rate_scale)
  double damping_vfbg = 1.0;     // VFBG during the damping override
  double rate_scale = 1.0;       // multiplies |BDOT2D| before the test (1/LUC for deg/s)
  bool xofs_consistent = false;  // SWTCHF: AMDX + XOFS instead of the literal AMDX - XOFS
};

struct ScheduleState {
  int N = 1;  // SWTCH's local counter (SAVE semantics), initialised to 1
  GainSet set = kApproach;
  Gains gains{1.86642, 2.38692, 23.41847, 4.35162};
};

struct ScheduleOutput {
  double AMDX = 0, AMDY = 0;
};

// One call of SWTCH (final_form = false) or SWTCHF (true), with the listing's order of tests.
inline ScheduleOutput Schedule(const ScheduleParams& p, double DD, double DA, double AA1, int IS,
                               double BDOT2D, double XOFS, ScheduleState& s) {
  ScheduleOutput o;
  double DDC = DD;                    // DDC = DD
  if (IS == 0) DDC = -DD;             // IF (IS.EQ.0) DDC = -DD
  o.AMDY = DDC + DA * std::sin(AA1);  // AMDY = DDC+DA*SIN(AA1)
  o.AMDX = DA * std::cos(AA1);        // AMDX = DA*COS(AA1)
  const double ex = !p.final_form ? o.AMDX : (p.xofs_consistent ? o.AMDX + XOFS : o.AMDX - XOFS);
  const bool damping = std::fabs(BDOT2D) * p.rate_scale > p.damping_rate;
  auto turn = [&] {  // label 1
    s.set = kTurn;
    s.gains = p.turn;
    if (!p.final_form) {
      s.N = s.N + 1;                                                      // N = N+1
      if (damping && s.N < p.latch_count) s.gains.VFBG = p.damping_vfbg;  // N.LT.150
    } else {
      if (damping && s.N <= p.latch_count) s.gains.VFBG = p.damping_vfbg;  // N.LE.150, before N+1
      s.N = s.N + 1;
    }
  };
  if (std::fabs(ex) > p.reset_dx) s.N = 1;  // IF (ABS(AMDX).GT.1.0) N=1
  if (std::fabs(ex) < p.alongside_dx && std::fabs(o.AMDY) < p.station_dy) {
    turn();  // GO TO 1
    return o;
  }
  if (std::fabs(o.AMDY) < p.settling_dy) {  // GO TO 2
    s.set = kSettling;
    s.gains = p.settling;
    if (s.N > p.latch_count) {  // IF (N.GT.150) GO TO 1
      turn();
      return o;
    }
    s.N = 1;
    return o;
  }
  s.N = 1;  // approach set
  s.set = kApproach;
  s.gains = p.approach;
  return o;
}

}  // namespace helmsman::ras
