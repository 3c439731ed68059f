// FAMIC kernel: coefficient loading, polynomial curves and the reconstructed algorithm
// of digest 6.3 (OCR'd tail: seed lines 5975-6020). See README.md for every decision
// on a reconstructed or ambiguous point (F1..F13).
#include "famic_model.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace helmsman {
namespace famic {
namespace {

// CSV reading: helmsman/csv.hpp (CsvTable; errors FILE:LINE: COLUMN: what; allowed).
using helmsman::CsvRow;
using helmsman::CsvTable;

[[noreturn]] void Fail(const std::string& path, int line, const std::string& column, const std::string& what,
                       const std::string& allowed) {
  CsvTable::Fail(path, line, column, what, allowed);
}

constexpr int kMaxPower = 18;  // the highest order in Table C-2 (seed lines 5714-5738)

void CheckParams(const Params& p) {
  if (!(std::isfinite(p.x_scale_ft) && p.x_scale_ft > 0))
    throw std::invalid_argument("famic: x_scale_ft must be a positive number of feet");
  if (!(std::isfinite(p.length_ft) && p.length_ft > 0))
    throw std::invalid_argument("famic: length_ft must be a positive number of feet");
  if (!(std::isfinite(p.xlp1) && std::isfinite(p.xlp2)))
    throw std::invalid_argument("famic: length_correction xlp1, xlp2 must be finite");
}

double Horner(const std::vector<double>& c, double X) {
  double s = 0;
  for (auto it = c.rbegin(); it != c.rend(); ++it) s = s * X + *it;
  return s;
}

}  // namespace

std::string CurveName(char family, int k) { return std::string(1, family) + std::to_string(40 + 10 * k); }

Coeffs LoadCoefficients(const std::string& csv) {
  const CsvTable f = CsvTable::Read(csv);
  const std::string layout =
      "required columns: curve, famic_array, dy_ft, power, coefficient (others are "
      "documentation)";
  const std::size_t cCurve = f.Column("curve", layout);
  const std::size_t cArray = f.Column("famic_array", layout);
  const std::size_t cDy = f.Column("dy_ft", layout);
  const std::size_t cPow = f.Column("power", layout);
  const std::size_t cCoef = f.Column("coefficient", layout);

  // (family, k) -> power -> (coefficient, line)
  std::map<std::pair<char, int>, std::map<int, std::pair<double, int>>> seen;
  for (const CsvRow& row : f.rows) {
    const std::string& name = row.fields[cCurve];
    char fam = 0;
    int k = 0;
    for (char F : {'Y', 'N'})
      for (int kk = 1; kk <= kNumCurves; ++kk)
        if (name == CurveName(F, kk)) fam = F, k = kk;
    if (fam == 0)
      Fail(csv, row.line, "curve", "'" + name + "' is not a FAMIC curve",
           "allowed: Y50, Y60, ..., Y150 and N50, N60, ..., N150");
    const std::string want_array = std::string(fam == 'Y' ? "YY(" : "YN(") + std::to_string(k) + ")";
    if (row.fields[cArray] != want_array)
      Fail(csv, row.line, "famic_array", "'" + row.fields[cArray] + "' does not match curve " + name,
           "curve " + name + " is " + want_array);
    const double dy = f.Number(row, cDy);
    if (dy != 40.0 + 10.0 * k)
      Fail(csv, row.line, "dy_ft", "'" + row.fields[cDy] + "' does not match curve " + name,
           "curve " + name + " has dy_ft = " + std::to_string(40 + 10 * k));
    const double pw = f.Number(row, cPow);
    if (pw != std::floor(pw) || pw < 0 || pw > kMaxPower)
      Fail(csv, row.line, "power", "'" + row.fields[cPow] + "' is not a valid power",
           "an integer 0.." + std::to_string(kMaxPower) + " is required");
    const double coef = f.Number(row, cCoef);
    auto& powers = seen[{fam, k}];
    const int ip = static_cast<int>(pw);
    if (powers.count(ip))
      Fail(csv, row.line, "power",
           "power " + std::to_string(ip) + " of curve " + name + " given twice (first on line " +
               std::to_string(powers[ip].second) + ")",
           "one row per curve and power");
    powers[ip] = {coef, row.line};
  }

  Coeffs c;
  const int end_line = f.rows.empty() ? f.header_line : f.rows.back().line;
  for (char F : {'Y', 'N'}) {
    for (int k = 1; k <= kNumCurves; ++k) {
      const auto it = seen.find({F, k});
      if (it == seen.end())
        Fail(csv, end_line, "curve", "curve " + CurveName(F, k) + " is missing",
             "all 22 curves Y50..Y150 and N50..N150 are required");
      const auto& powers = it->second;
      const int order = powers.rbegin()->first;
      std::vector<double> v(order + 1, 0.0);
      for (int p = 0; p <= order; ++p) {
        const auto pit = powers.find(p);
        if (pit == powers.end())
          Fail(csv, powers.rbegin()->second.second, "power",
               "curve " + CurveName(F, k) + " has no power " + std::to_string(p),
               "powers must run 0..order without gaps");
        v[p] = pit->second.first;
      }
      (F == 'Y' ? c.Y : c.N)[k - 1] = std::move(v);
    }
  }
  return c;
}

Curves EvaluateCurves(const Coeffs& c, double X) {
  // YY(k) = sum_p c_p X^p (the listing forms X1..X18 = X**p, seed lines 5871-5969;
  // Horner in double precision gives the same polynomial, decision F12).
  Curves r;
  for (int k = 0; k < kNumCurves; ++k) {
    r.YY[k] = Horner(c.Y[k], X);
    r.YN[k] = Horner(c.N[k], X);
  }
  return r;
}

Family FamilyValue(const Coeffs& c, const Params& p, double partner_offset, double ADY) {
  CheckParams(p);
  Family f;
  // +-550 ft truncation (seed line 5747: "forced to 0.0" outside the curve families'
  // limits). 1e-9 ft keeps a point meant to be exactly 550 ft inside (decision F8).
  const double dx_ft = partner_offset * p.length_ft;
  if (std::fabs(dx_ft) > 550.0 + 1e-9) return f;
  const Curves cv = EvaluateCurves(c, dx_ft / p.x_scale_ft);  // X = DX_ft/250 (F1)
  // Lateral interpolation, seed lines 5975-5996 (OCR merges YY/YN lines, decision F4).
  const double ADYL = p.length_ft * std::fabs(ADY);  // seed line 5976, feet
  const double XII = (ADYL - 40.0) / 10.0;           // seed line 5977
  if (XII < 1.0) {                                   // < 50 ft: the 50-ft curve (seed line 5979 -> label 4)
    f.Y = cv.YY[0];
    f.N = cv.YN[0];
  } else if (XII > 11.0) {                             // > 150 ft (seed line 5980 shows "1.0": decision F3)
    if (ADYL > 200.0) return Family{};                 // seed line 5991: nothing beyond 200 ft
    const double taper = 1.0 + (150.0 - ADYL) / 50.0;  // seed lines 5992-5994
    f.Y = cv.YY[10] * taper;
    f.N = cv.YN[10] * taper;
  } else {
    const int I = static_cast<int>(XII);  // seed line 5978: I = XII (truncation), 1..11
    const double XI = I;
    if (XI == XII) {  // on curve I (seed lines 5983, 5989)
      f.Y = cv.YY[I - 1];
      f.N = cv.YN[I - 1];
    } else {  // between curves I and I+1 (seed line 5985; XI > XII is dead code, F5)
      f.Y = cv.YY[I - 1] + (cv.YY[I] - cv.YY[I - 1]) * (XII - XI);
      f.N = cv.YN[I - 1] + (cv.YN[I] - cv.YN[I - 1]) * (XII - XI);
    }
  }
  return f;
}

Forces Evaluate(const Coeffs& c, const Params& p, double ADX, double ADY, double CDOT1, double CDOT2) {
  // Speed factors (seed lines 497-506, 5616-5618, 5765-5775; decision F6).
  double SPDP1 = 1.0, SPDP2 = 1.0;
  if (p.speed == Params::kReferenceSpeedSquared) {
    SPDP1 = SPDP2 = CDOT1 * CDOT1;
  } else if (p.speed == Params::kControlSpeedSquared) {
    SPDP1 = CDOT1 * CDOT1;
    SPDP2 = CDOT2 * CDOT2;
  }
  Forces out;
  // Pass 1, ship 2 (control ship B): its partner A is -ADX ahead (decision F2).
  const Family b = FamilyValue(c, p, -ADX, ADY);
  out.YY2 = -b.Y * SPDP2 * p.xlp2 * 1.0e-05;  // seed lines 6007-6008 (OCR "SPDPI*XLPI", F10)
  out.YN2 = -b.N * SPDP2 * p.xlp2 * 1.0e-05;
  // Pass 2, ship 1 (reference ship A): its partner B is +ADX ahead (seed line 6010).
  const Family a = FamilyValue(c, p, ADX, ADY);
  out.YY1 = a.Y * SPDP1 * p.xlp1 * 1.0e-05;  // seed lines 6012-6013
  out.YN1 = a.N * SPDP1 * p.xlp1 * 1.0e-05;
  if (ADY < 0.0) {  // seed lines 6014-6018
    out.YY1 = -out.YY1;
    out.YY2 = -out.YY2;
    out.YN1 = -out.YN1;
    out.YN2 = -out.YN2;
  }
  return out;
}

}  // namespace famic
}  // namespace helmsman
