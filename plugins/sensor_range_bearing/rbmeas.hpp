// SUBROUTINE RBMEAS of Uhrin (1976), range and bearing measurement (seed lines 3821-3928,
// prose 709-719), as a header-only kernel with no framework dependency.
//
// Reconstructed control flow (see README.md, decisions R1-R4):
//
//   SDF1=(DA/2)sin PSIA  SDF2=(DB/2)sin PSIB  SDF3=(DA/2)cos PSIA  SDF4=(DB/2)cos PSIB
//   ADFX =  SDF3+X1-SDF4-X2     ADFY =  SDF1+Y1-SDF2-Y2     R1 = SQRT(ADFX**2+ADFY**2)
//   ADAX = -SDF3+X1+SDF4-X2     ADAY = -SDF1+Y1+SDF2-Y2     R2 = SQRT(ADAX**2+ADAY**2)
//         IF (ADFX.EQ.0.0) GO TO 2
//         BB1 = ATAN2(ADFY,ADFX)
//       1 BB1 = BB1-PSIB
//         B1  = BB1+6.283185307
//         GO TO 3
//       2 BB1 = 1.570796327
//         IF (ADFY.LE.0.0) BB1 = -BB1
//         GO TO 1
//       3 (the same for ADAX, ADAY -> BB2, B2 with labels 3, 4, 5, 6)
//
// The listing has one D for both ships (DA = DB = D). DA is the spacing of the reflectors
// on ship A (the target), DB the spacing of the sensors on ship B (the measuring ship).
#pragma once
#include <cmath>

namespace helmsman::rbmeas {

// The listing's literal constants (seed lines 3861, 3863, 3869, 3870).
constexpr double kTwoPiListing = 6.283185307;
constexpr double kHalfPiListing = 1.570796327;

struct Result {
  double R1 = 0, B1 = 0, BB1 = 0;  // fwd: range (L), bearing made positive, signed bearing (rad)
  double R2 = 0, B2 = 0, BB2 = 0;  // aft
  // Intermediate vectors (earth axes), for tests and diagnostics.
  double ADFX = 0, ADFY = 0, ADAX = 0, ADAY = 0;
};

// The signed relative bearing of the vector (x, y) from a ship heading psi: the ATAN2 of
// the listing with its guard at x = 0 (labels 2/5), minus the own heading (labels 1/4).
// Not wrapped: the result lies in (-pi - psi, pi - psi].
inline double SignedRelativeBearing(double x, double y, double psi) {
  double bb;
  if (x == 0.0) {            // IF (ADFX.EQ.0.0) GO TO 2   (OCR: "ANGLE.EQ.0.0")
    bb = kHalfPiListing;     // 2 BB1 = 1.570796327
    if (y <= 0.0) bb = -bb;  //   IF (ADFY.LE.0.0) BB1 = -BB1
  } else {
    bb = std::atan2(y, x);  // BB1 = ATAN2(ADFY,ADFX): true bearing, clockwise from north
  }
  return bb - psi;  // 1 BB1 = BB1-PSIB
}

// RBMEAS for ship A (reference, reflectors) at (x1, y1, psiA) and ship B (measuring, sensors)
// at (x2, y2, psiB). dA: reflector spacing on A; dB: sensor spacing on B (both in L).
inline Result Measure(double psiA, double x1, double y1, double psiB, double x2, double y2, double dA,
                      double dB) {
  Result o;
  const double SDF1 = (dA / 2.0) * std::sin(psiA);
  const double SDF2 = (dB / 2.0) * std::sin(psiB);
  const double SDF3 = (dA / 2.0) * std::cos(psiA);
  const double SDF4 = (dB / 2.0) * std::cos(psiB);
  // FWD distance: B's fwd sensor -> A's fwd reflector
  o.ADFX = SDF3 + x1 - SDF4 - x2;
  o.ADFY = SDF1 + y1 - SDF2 - y2;
  o.R1 = std::sqrt(o.ADFX * o.ADFX + o.ADFY * o.ADFY);
  // AFT distance: B's aft sensor -> A's aft reflector
  o.ADAX = -SDF3 + x1 + SDF4 - x2;
  o.ADAY = -SDF1 + y1 + SDF2 - y2;
  o.R2 = std::sqrt(o.ADAX * o.ADAX + o.ADAY * o.ADAY);
  o.BB1 = SignedRelativeBearing(o.ADFX, o.ADFY, psiB);
  o.B1 = o.BB1 + kTwoPiListing;  // B1 = BB1+6.283185307 (not wrapped)
  o.BB2 = SignedRelativeBearing(o.ADAX, o.ADAY, psiB);
  o.B2 = o.BB2 + kTwoPiListing;
  return o;
}

}  // namespace helmsman::rbmeas
