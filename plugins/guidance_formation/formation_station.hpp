// Formation station keeping from own-ship sensing only: header-only kernel with no
// framework dependency (the GuidanceLaw `formation_station` wraps it; see README.md).
//
// Inputs are what the thesis's control ship has (Uhrin 1976, RBMEAS/HDGRAS, seed lines
// 3682-3708, 3821-3928): the fore/aft ranges R1, R2 (L) and signed relative bearings
// BB1, BB2 (rad) from the own ship's fore/aft sensors to the guide's fore/aft reflectors,
// plus the own heading psi (rad), yaw rate r (rad/T) and speed u (units of u1).
// Nothing of the guide's true state is used.
//
// Frames: earth x north, y east, psi clockwise from north; guide axes: along = ahead of
// the guide, across = to the guide's starboard. Rudder > 0 turns the ship to port
// (Mariner convention, hulls/mariner), as the thesis's autopilot (seed lines 6514-6519).
#pragma once
#include <algorithm>
#include <cmath>

namespace helmsman::formation {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kRadToDeg = 180.0 / kPi;

inline double WrapPi(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a < 0) a += 2.0 * kPi;
  return a - kPi;
}
inline double Clamp(double v, double lo, double hi) { return std::min(hi, std::max(lo, v)); }

struct Rb {  // one range_bearing sample
  double R1 = 0, BB1 = 0, R2 = 0, BB2 = 0;
};

// What the own ship reconstructs from one range_bearing sample.
struct Estimate {
  double rel_x = 0, rel_y = 0;   // guide centre minus own centre, earth axes (L)
  double psi_guide = 0;          // guide heading (rad, wrapped to (-pi, pi])
  double psi_dif = 0;            // guide heading minus own heading, wrapped (rad) = PSIDIF
  double along = 0, across = 0;  // own position in the guide's axes (L)
};

// d1 = R1 (cos(psi+BB1), sin(psi+BB1)) runs from the own fore sensor to the guide's fore
// reflector, d2 likewise aft. With reflector spacing DA on the guide and sensor spacing DB
// on the own ship (both in L, both on the centrelines, symmetric about the centres, as
// RBMEAS assumes):
//   (d1 + d2)/2 = p_guide - p_own           (exact, any spacings)
//   d1 - d2     = DA e_guide - DB e_own     ->  e_guide = (d1 - d2 + DB e_own) / DA
// In own-ship axes e_guide = ((R1 cos BB1 - R2 cos BB2 + DB)/DA, (R1 sin BB1 - R2 sin BB2)/DA):
// its lateral part is HDGRAS's WT = sin(psiA - psiB) (seed 3690, for DA = DB = RD); the
// atan2 of both parts equals HDGRAS's arcsin for |psiA - psiB| < 90 deg and needs no guard.
inline Estimate EstimateFromRb(const Rb& m, double psi_own, double DA, double DB) {
  Estimate e;
  const double lon = (m.R1 * std::cos(m.BB1) - m.R2 * std::cos(m.BB2) + DB) / DA;
  const double lat = (m.R1 * std::sin(m.BB1) - m.R2 * std::sin(m.BB2)) / DA;
  e.psi_dif = std::atan2(lat, lon);
  e.psi_guide = WrapPi(psi_own + e.psi_dif);
  const double d1x = m.R1 * std::cos(psi_own + m.BB1), d1y = m.R1 * std::sin(psi_own + m.BB1);
  const double d2x = m.R2 * std::cos(psi_own + m.BB2), d2y = m.R2 * std::sin(psi_own + m.BB2);
  e.rel_x = 0.5 * (d1x + d2x);
  e.rel_y = 0.5 * (d1y + d2y);
  // own minus guide, resolved in the guide's heading axes (TRANS form, trans.hpp)
  const double px = -e.rel_x, py = -e.rel_y;
  const double c = std::cos(e.psi_guide), s = std::sin(e.psi_guide);
  e.along = px * c + py * s;
  e.across = -px * s + py * c;
  return e;
}

struct Params {
  // station, guide lengths (L of the scenario = positions' unit)
  double along_L = -3.0, across_L = 0.0;
  double target_spacing_L = 1.0;  // DA: reflector spacing on the guide (L)
  double sensor_spacing_L = 1.0;  // DB: sensor spacing on the own ship (L)
  // heading law: psi_des = psi_guide_est - clamp(cross_gain * e_cross, +-max_correction)
  double cross_gain = 0.6;           // rad of heading per L of cross error
  double max_correction_deg = 25.0;  // limit of the cross-track correction
  double guide_rate_ff = 1.0;        // feed-forward of the estimated guide yaw rate (-)
  double guide_rate_tau_T = 0.5;     // low-pass of the guide heading-rate estimate (T)
  // autopilot: rudder = heading_gain * (psi - psi_des)[deg] + rate_gain * r[deg/T]
  double heading_gain = 3.0;  // deg rudder per deg heading error
  double rate_gain = 2.5;     // deg rudder per deg/T of yaw rate
  double rudder_limit_deg = 30.0;
  // speed law: u_cmd = nominal - along_gain * e_along - along_rate_gain * de_along/dT
  double nominal_speed = 1.0;               // the guide's ordered speed (units of u1), SPD01
  double along_gain = 0.5;                  // u1 per L of along error
  double along_rate_gain = 1.0;             // u1 per (L/T) of along-error rate
  double along_rate_tau_T = 0.3;            // low-pass of the along-error rate (T)
  double dead_zone_L = 0.001;               // |e_along| below this: no proportional action (Fig. III-75)
  double min_speed = 0.5, max_speed = 1.5;  // command limits (units of u1)
};

struct State {
  bool initialised = false;
  double T_prev = 0;
  double psi_guide_prev = 0, guide_rate = 0;  // rad, rad/T (filtered)
  double e_along_prev = 0, e_along_rate = 0;  // L, L/T (filtered)
  // last outputs (recorded)
  double e_along = 0, e_cross = 0, psi_guide = 0, psi_des = 0, rudder_cmd = 0, speed_cmd = 0;
  double along = 0, across = 0;
};

struct Own {
  double psi = 0, r = 0, u = 1.0;  // rad, rad/T, u1
};

// One sample at time T: updates the filters and the outputs in `s`.
inline void Step(const Params& p, double T, const Rb& m, const Own& own, State& s) {
  const Estimate e = EstimateFromRb(m, own.psi, p.target_spacing_L, p.sensor_spacing_L);
  s.along = e.along;
  s.across = e.across;
  s.e_along = e.along - p.along_L;    // > 0: ahead of the station
  s.e_cross = e.across - p.across_L;  // > 0: to starboard of the station
  s.psi_guide = e.psi_guide;
  const double dT = T - s.T_prev;
  if (!s.initialised || !(dT > 0)) {
    s.initialised = true;
    s.guide_rate = 0;
    s.e_along_rate = 0;
  } else {
    const double rate_raw = WrapPi(e.psi_guide - s.psi_guide_prev) / dT;
    const double a1 = dT / (p.guide_rate_tau_T + dT);
    s.guide_rate += a1 * (rate_raw - s.guide_rate);
    const double erate_raw = (s.e_along - s.e_along_prev) / dT;
    const double a2 = dT / (p.along_rate_tau_T + dT);
    s.e_along_rate += a2 * (erate_raw - s.e_along_rate);
  }
  s.T_prev = T;
  s.psi_guide_prev = e.psi_guide;
  s.e_along_prev = s.e_along;
  // heading law (HDGRAS-like: PSIDES = PSIADC + PSIDIF + PSIB, seed 749)
  const double maxc = p.max_correction_deg * kDegToRad;
  const double corr = -Clamp(p.cross_gain * s.e_cross, -maxc, maxc);
  s.psi_des = WrapPi(e.psi_guide + corr);
  // autopilot (seed 6514-6519 form), with the guide-rate feed-forward as a rate reference
  const double err_deg = WrapPi(own.psi - s.psi_des) * kRadToDeg;
  const double rate_err_deg = (own.r - p.guide_rate_ff * s.guide_rate) * kRadToDeg;
  s.rudder_cmd =
      Clamp(p.heading_gain * err_deg + p.rate_gain * rate_err_deg, -p.rudder_limit_deg, p.rudder_limit_deg);
  // speed law
  const double ep = std::fabs(s.e_along) < p.dead_zone_L ? 0.0 : s.e_along;
  s.speed_cmd = Clamp(p.nominal_speed - p.along_gain * ep - p.along_rate_gain * s.e_along_rate, p.min_speed,
                      p.max_speed);
}

}  // namespace helmsman::formation
