// The speed laws of Uhrin (1976), ch. III.B and Appendix A, as free functions.
//   SPDCTR (seed lines 5093-5109)  the "non-optimum" law of Fig. III-74, threshold fixed at 1.0 L
//   SPDREC (seed lines 5170-5187)  the switching law of Fig. III-75, threshold SW*(SPD02-SPD01)
//   SPDOFC (seed lines 5128-5147)  SPDREC about a longitudinal offset XOFS
//   SWCL   (seed lines 5207-5219)  the 5th-order switching curve of Table III-5
// See README.md beside this file for the reconstruction of the OCR-damaged RETURN structure.
//
// Units: ADX, XOFS and the dead zone in ship lengths L (ADX > 0 when the controlled ship is
// ahead of the reference ship); speeds in units of u1 (1.0 = 15 kt); SW dimensionless.
#pragma once

namespace helmsman::ras_speed {

// The branch taken for e > +s (digest 5.1, AMBIGUOUS): all three listings print
// "SPD02-SPD01" there (seed lines 5107, 5144, 5185).
enum class UpperBranch {
  kSymmetric,  // SPD01 - (SPD02 - SPD01) = 2*SPD01 - SPD02: "symmetric continuation" (seed 1405)
  kLiteral,    // SPD02 - SPD01, the listing read literally (a speed equal to the difference)
};

// The dead zone of Fig. III-75: +-0.001 L = +-0.53 ft (seed lines 1391, 5095).
constexpr double kDeadZoneL = 0.001;
// SPDCTR's fixed switching distance (seed lines 5095, 5101-5102).
constexpr double kSpdctrThresholdL = 1.0;

// The speed of the upper branch (e > +s).
double UpperBranchSpeed(double spd01, double spd02, UpperBranch upper);

// SPDCTR(ADX, U01, U02). Tests in the listing's order, first match wins:
//   ADX < -1.0          -> U02
//   ADX > +1.0          -> upper branch (2*U01 - U02, or literal U02 - U01)
//   |ADX| < dead_zone   -> U01
//   otherwise           -> -ADX*(U02 - U01) + U01
double Spdctr(double adx, double u01, double u02, double dead_zone = kDeadZoneL,
              UpperBranch upper = UpperBranch::kSymmetric);

// SPDREC(ADX, SPD01, SPD02, SW); SWITCH = -SW*(SPD02 - SPD01):
//   ADX < SWITCH        -> SPD02
//   |ADX| > -SWITCH     -> upper branch            (the listing's ABS test, seed line 5180)
//   |ADX| < dead_zone   -> SPD01
//   otherwise           -> -ADX*(SPD02 - SPD01) + SPD01
// Deliberately discontinuous at ADX = SWITCH: the linear part gives SPD01 + SW*dS^2 there.
double Spdrec(double adx, double spd01, double spd02, double sw, double dead_zone = kDeadZoneL,
              UpperBranch upper = UpperBranch::kSymmetric);
// The brief's spelling of the same function.
inline double Sprec(double adx, double spd01, double spd02, double sw, double dead_zone = kDeadZoneL,
                    UpperBranch upper = UpperBranch::kSymmetric) {
  return Spdrec(adx, spd01, spd02, sw, dead_zone, upper);
}

// SPDOFC(ADX, SPD01, SPD02, SW, XOFS); SWTCH = -SW*(SPD02 - SPD01), e = ADX - XOFS:
//   e < SWTCH           -> SPD02
//   e > -SWTCH          -> upper branch            (no ABS here, seed line 5139)
//   |e| < dead_zone     -> SPD01
//   otherwise           -> -e*(SPD02 - SPD01) + SPD01
double Spdofc(double adx, double spd01, double spd02, double sw, double xofs, double dead_zone = kDeadZoneL,
              UpperBranch upper = UpperBranch::kSymmetric);

// Table III-5 (seed lines 1468-1477): least-squares fits SW(dS), dS = SPD02 - SPD01, of
// degree 1..5. kTableIII5[d-1] holds the coefficients of powers 5, 4, 3, 2, 1, 0 (zero where
// the table is blank), exactly as printed.
constexpr double kTableIII5[5][6] = {
    {0, 0, 0, 0, 0.367928, 0.524},
    {0, 0, 0, -0.194621, 0.582011, 0.481},
    {0, 0, -0.174164, 0.0927511, 0.449472, 0.496},
    {0, 0.748543, -1.82096, 1.29791, 0.120113, 0.521},
    {-2.24869, 6.93243, -8.04233, 4.08065, -0.409977, 0.554},
};
// The printed sums of squares of deviation of Table III-5, degree 1..5.
constexpr double kTableIII5Sse[5] = {2.2911e-3, 2.9117e-4, 1.9748e-4, 1.0517e-4, 6.5732e-5};
// The range over which SWCL is valid (seed line 5209).
constexpr double kSwclMinDs = 0.1, kSwclMaxDs = 1.0;

// Table III-5's polynomial of the given degree (1..5) at dS.
double SwitchingCurve(int degree, double ds);
// SWCL(SPD01, SPD02): the 5th-order row, written as the listing writes it (seed 5214-5217):
//   SWCL = -2.24869 dS^5 + 6.93243 dS^4 - 8.04233 dS^3 + 4.08065 dS^2 - 0.409977 dS + 0.554
// SWCL(1.0, 1.5) = 0.72689 (V36).
double Swcl(double spd01, double spd02);

}  // namespace helmsman::ras_speed
