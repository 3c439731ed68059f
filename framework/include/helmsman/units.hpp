// Unit conversions and the thesis's small helper functions (DEGRAD, XLIMIT).
#pragma once
#include <cmath>

namespace helmsman {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kRadToDeg = 180.0 / kPi;
constexpr double kFtPerM = 1.0 / 0.3048;
constexpr double kMPerFt = 0.3048;             // international foot
constexpr double kMpsPerKt = 1852.0 / 3600.0;  // international knot, 0.514444 m/s
constexpr double kKgPerLongTon = 1016.0469088;

// Helmsman's unit convention, stated once. Inside a run every vessel is nondimensional in
// its own hull's reference length L and speed u1 (the hull file's `normalisation`):
// positions in L (of the scenario's first vessel), speeds in u1, time T = t u1 / L, rates per
// T, angles in rad (deg where a name ends in _deg). Hull data may give L and u1 in SI
// (length_m, speed_m_s) or in the thesis's units (length_ft, speed_kt); the loader converts
// them with the constants above, so hulls of both kinds run side by side. Models that compute
// in SI (e.g. the MMG plugins) convert with Hull::length_m() and speed_m_s().

// XLIMIT(XLL, UL, F) / DSL LIMIT: saturation with unit gain (seed lines 5426-5439).
inline double Limit(double lo, double hi, double x) { return x < lo ? lo : (x > hi ? hi : x); }

// DEGRAD(0,0,x): radians to degrees wrapped into [0, 360) (digest 8.2, RECONSTRUCTED).
inline double RadToDegWrapped(double rad) {
  double d = std::fmod(rad * kRadToDeg, 360.0);
  return d < 0 ? d + 360.0 : d;
}

}  // namespace helmsman
