// FAMIC: ship-ship interaction forces from polynomial fits of the ref. 1 curve families
// (Uhrin 1976, Appendix C, seed lines 5612-6020; digest dynamics-and-environment.md 6).
//
// Physics kernel independent of the framework library (it includes only the header-only
// helmsman/csv.hpp); the plugin wrapper adds the scenario context to DataError messages
// and reads the YAML parameters (x_scale_ft, speed_factor,
// length_correction: {xlp1, xlp2}, apply_to; see README.md).
//
// Conventions are those of SLOPES (plugins/interaction_slopes/slopes_model.hpp):
//  * ADX, ADY: ship B (control, 2) relative to ship A (reference, 1) in A's heading
//    axes (TRANS), in ship lengths; ADX > 0 when B is ahead, ADY > 0 when B is on A's
//    starboard side.
//  * curve Y<d>(X), N<d>(X): force / moment on a ship whose partner is DX_ft ahead at
//    lateral distance d ft, X = DX_ft / x_scale_ft, in units of 1e-5 (prime system).
//  * Outputs in prime units; YY2/YN2 on ship B, YY1/YN1 on ship A.
#pragma once
#include <array>
#include <stdexcept>

#include "helmsman/csv.hpp"
#include <string>
#include <vector>

namespace helmsman {
namespace famic {

// Bad data file. what() = "FILE:LINE: COLUMN: what is wrong; what is allowed".
using DataError = helmsman::CsvError;

constexpr int kNumCurves = 11;  // DY = 50, 60, ..., 150 ft -> YY(1..11), YN(1..11)

// Polynomial coefficients: Y[k-1][p] multiplies X^p in YY(k) (curve Y(40+10k)),
// N[k-1][p] likewise for YN(k). Orders: Table C-2 "Best Fit (Modified)", seed 5714-5738.
struct Coeffs {
  std::array<std::vector<double>, kNumCurves> Y, N;
};

// Reads famic_coefficients.csv (columns curve, famic_array, dy_ft, power, coefficient;
// others are documentation). Throws DataError for a bad file.
Coeffs LoadCoefficients(const std::string& csv);

struct Params {
  double x_scale_ft = 250.0;  // X = DX_ft / x_scale_ft (RECONSTRUCTED, README F1) [ft]
  double length_ft = 527.8;   // XL2: converts ADX, ADY (ship lengths) to feet [ft]
  enum SpeedFactor {
    kNone,                   // SPDP1 = SPDP2 = 1 (the thesis body, seed line 506)
    kReferenceSpeedSquared,  // SPDP1 = SPDP2 = CDOT1^2 (recommended, seed 5769-5771)
    kControlSpeedSquared,    // SPDP2 = CDOT2^2, SPDP1 = CDOT1^2 (worst case, seed 5767)
  } speed = kNone;
  double xlp1 = 1.0, xlp2 = 1.0;  // length correction factors XLP1, XLP2 [-] (README F7)
};

// All 22 curves at polynomial variable X (no truncation), units of 1e-5.
struct Curves {
  std::array<double, kNumCurves> YY{}, YN{};  // YY[k-1] = YY(k), YN[k-1] = YN(k)
};
Curves EvaluateCurves(const Coeffs& c, double X);

// The family value YYI, YNI (units of 1e-5, before speed/length factors and signs) for
// a ship whose partner is `partner_offset` ship lengths ahead, at lateral |ADY| ship
// lengths: +-550 ft truncation, the interpolation between DY curves, < 50 ft -> 50-ft
// curve, 150-200 ft linear taper, > 200 ft zero (seed lines 5747, 5975-5996).
struct Family {
  double Y = 0, N = 0;
};
Family FamilyValue(const Coeffs& c, const Params& p, double partner_offset, double ADY);

// FAMIC forces (prime units) on both ships. CDOT1, CDOT2: surge speeds of ships A, B in
// units of u1 (used by the speed factor only).
struct Forces {
  double YY1 = 0, YY2 = 0;  // lateral force on ship A / ship B
  double YN1 = 0, YN2 = 0;  // yaw moment on ship A / ship B
};
Forces Evaluate(const Coeffs& c, const Params& p, double ADX, double ADY, double CDOT1, double CDOT2);

// Curve name for index k = 1..11: "Y50".."Y150" / "N50".."N150".
std::string CurveName(char family, int k);

}  // namespace famic
}  // namespace helmsman
