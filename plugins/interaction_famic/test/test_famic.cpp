// Unit tests of the FAMIC kernel (plugins/interaction_famic), including the comparison
// with the SLOPES tables (plugins/interaction_slopes) that supports the reconstruction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "famic_model.hpp"
#include "slopes_model.hpp"

#ifndef HELMSMAN_FAMIC_DATA_DIR
#define HELMSMAN_FAMIC_DATA_DIR "plugins/interaction_famic/data"
#endif
#ifndef HELMSMAN_SLOPES_DATA_DIR
#define HELMSMAN_SLOPES_DATA_DIR "plugins/interaction_slopes/data"
#endif

namespace hf = helmsman::famic;
namespace hs = helmsman::slopes;

namespace {

const std::string kCsv = std::string(HELMSMAN_FAMIC_DATA_DIR) + "/famic_coefficients.csv";
const std::string kSl = HELMSMAN_SLOPES_DATA_DIR;
constexpr double kL = 527.8;
constexpr double kPi = 3.14159265358979323846;

const hf::Coeffs& C() {
  static const hf::Coeffs c = hf::LoadCoefficients(kCsv);
  return c;
}

double SteadyRudderDeg(double YY2, double YN2) {
  const double B11 = 0.01243, B12 = 0.00351, KA1 = 0.0027, KB1 = -0.00126;
  return (B11 * YN2 - B12 * YY2) / (B12 * KA1 - B11 * KB1) * 180.0 / kPi;
}

std::vector<std::string> ReadLines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> v;
  std::string s;
  while (std::getline(in, s)) {
    if (!s.empty() && s.back() == '\r') s.pop_back();
    v.push_back(s);
  }
  return v;
}
std::string WriteTemp(const std::string& name, const std::vector<std::string>& lines) {
  const std::string path = ::testing::TempDir() + "helmsman_famic_" + name + ".csv";
  std::ofstream out(path);
  for (const auto& l : lines) out << l << '\n';
  return path;
}
std::string ErrorOf(const std::string& path) {
  try {
    hf::LoadCoefficients(path);
  } catch (const hf::DataError& e) {
    return e.what();
  }
  return "(no error)";
}

// RMS (units of 1e-5) of FAMIC - SLOPES over trusted SLOPES cells, J <= jmax, on the
// physical 50-ft grid, evaluated end to end through both Evaluate() functions.
struct Rms {
  double z = 0, w = 0;
  int nz = 0, nw = 0;
};
Rms CompareWithSlopes(const hf::Params& p, int jmax, bool ship_b, bool keep_suspect) {
  const hs::Table t =
      hs::LoadTables(kSl + "/slopes_Y_force.csv", kSl + "/slopes_N_moment.csv", hs::Grid::kPhysical);
  std::set<std::tuple<char, int, int>> listed;
  for (const auto& u : hs::LoadUncertainCells(kSl + "/slopes_uncertain_cells.csv"))
    if (!(keep_suspect && u.category == "suspect-kept")) listed.insert({u.table, u.I, u.J});
  Rms r;
  double sz = 0, sw = 0;
  // End rows I = 1, 23 (+-550 ft) excluded: the table is zero-tapered there by
  // convention (digest 5.4), the fitted curves are not (Y50(-550 ft) = -23).
  for (int I = 2; I <= 22; ++I) {
    for (int J = 1; J <= jmax; ++J) {
      // Cell (I,J) holds the force on a ship whose partner is X(I) ahead. For ship A
      // that is ADX = X(I); for ship B (partner at -ADX) it is ADX = -X(I).
      const double adx = ship_b ? -t.x[I - 1] : t.x[I - 1];
      const double ady = t.y[J - 1];
      const hf::Forces f = hf::Evaluate(C(), p, adx, ady, 1.0, 1.0);
      const hs::Forces s = hs::Evaluate(t, hs::Interp::kBilinear, adx, ady);
      const double fy = ship_b ? f.YY2 : f.YY1, sy = ship_b ? s.YY2 : s.YY1;
      const double fn = ship_b ? f.YN2 : f.YN1, sn = ship_b ? s.YN2 : s.YN1;
      if (!listed.count({'Z', I, J})) {
        sz += std::pow((fy - sy) * 1e5, 2);
        ++r.nz;
      }
      if (!listed.count({'W', I, J})) {
        sw += std::pow((fn - sn) * 1e5, 2);
        ++r.nw;
      }
    }
  }
  r.z = std::sqrt(sz / r.nz);
  r.w = std::sqrt(sw / r.nw);
  return r;
}

}  // namespace

// ------------------------------------------------------------------ coefficients
TEST(FamicLoad, OrdersAndResolvedConflicts) {
  const hf::Coeffs& c = C();
  // Table C-2 "Best Fit (Modified)" orders (seed lines 5716-5737).
  const int y_order[11] = {8, 14, 12, 18, 14, 16, 13, 13, 18, 16, 13};
  const int n_order[11] = {16, 14, 14, 14, 12, 12, 14, 13, 14, 10, 12};
  for (int k = 0; k < 11; ++k) {
    EXPECT_EQ(static_cast<int>(c.Y[k].size()) - 1, y_order[k]) << hf::CurveName('Y', k + 1);
    EXPECT_EQ(static_cast<int>(c.N[k].size()) - 1, n_order[k]) << hf::CurveName('N', k + 1);
  }
  EXPECT_DOUBLE_EQ(c.Y[0][0], 84.324);      // Y50 c0 (seed 5625)
  EXPECT_DOUBLE_EQ(c.N[10][0], -6.955);     // N150 c0 (seed 5695)
  EXPECT_DOUBLE_EQ(c.Y[3][18], 0.0189875);  // Y80 c18: code value (seed 5882), F9
  EXPECT_DOUBLE_EQ(c.Y[3][2], -94.477);     // Y80 c2: table value (seed 5627)
  EXPECT_DOUBLE_EQ(c.N[7][6], 3.57415);     // N120 c6: code sign (seed 5956), F9
  EXPECT_DOUBLE_EQ(c.N[10][1], 5.02563);    // N150 c1: table value (seed 5696)
}

TEST(FamicCurves, ValuesAtZeroAndFamilyOrderAtEnds) {
  const hf::Curves z = hf::EvaluateCurves(C(), 0.0);
  EXPECT_DOUBLE_EQ(z.YY[0], 84.324);
  EXPECT_DOUBLE_EQ(z.YY[10], 22.876);
  EXPECT_DOUBLE_EQ(z.YN[0], -37.329);
  EXPECT_DOUBLE_EQ(z.YN[10], -6.955);
  // The two conflicts resolved from the code (F9) keep their curve in the family at the
  // ends of the fit domain X = +-2.2 (+-550 ft). N120 lies between N110 and N130 at both
  // ends. Y80 lies between Y70 and Y90 at -2.2 but 0.8 above both at +2.2 (-3.6 vs
  // -5.0/-4.4: digest 6.2 says "between", which is not quite so); the table's c18 would
  // put it about 19 below the family at both ends.
  for (double X : {-2.2, 2.2}) {
    const hf::Curves c = hf::EvaluateCurves(C(), X);
    const double n110 = c.YN[6], n120 = c.YN[7], n130 = c.YN[8];
    EXPECT_TRUE((n120 - n110) * (n120 - n130) <= 0) << X << ": " << n110 << " " << n120;
    const double y70 = c.YY[2], y80 = c.YY[3], y90 = c.YY[4];
    EXPECT_GE(y80, std::min(y70, y90) - 1.0) << X;
    EXPECT_LE(y80, std::max(y70, y90) + 1.0) << X;
    hf::Coeffs table = C();
    table.Y[3][18] = 0.0189745;  // Table C-1 value (seed line 5643)
    const double y80t = hf::EvaluateCurves(table, X).YY[3];
    EXPECT_LT(y80t, std::min(y70, y90) - 10.0) << X;
    table.N[7][6] = -3.57415;  // Table C-1 sign (seed line 5701): the curve explodes
    EXPECT_LT(hf::EvaluateCurves(table, X).YN[7], -500.0) << X;
  }
  const hf::Curves e = hf::EvaluateCurves(C(), -2.2);
  EXPECT_NEAR(e.YY[3], -16.2, 0.05);  // digest 6.2: Y80(-2.2) = -16.2
}

// ------------------------------------------------------------------ algorithm rules
TEST(FamicFamily, LateralRules) {
  const hf::Params p;
  const double off = 0.1;  // partner 52.78 ft ahead
  const hf::Curves cv = hf::EvaluateCurves(C(), off * kL / 250.0);
  auto fam = [&](double dy_ft) { return hf::FamilyValue(C(), p, off, dy_ft / kL); };
  EXPECT_NEAR(fam(50).Y, cv.YY[0], 1e-9);  // on the 50-ft curve
  EXPECT_NEAR(fam(20).Y, cv.YY[0], 1e-9);  // < 50 ft -> 50-ft curve
  EXPECT_NEAR(fam(0).N, cv.YN[0], 1e-9);
  EXPECT_NEAR(fam(100).Y, cv.YY[5], 1e-9);                     // on the 100-ft curve
  EXPECT_NEAR(fam(105).Y, 0.5 * (cv.YY[5] + cv.YY[6]), 1e-9);  // between curves
  EXPECT_NEAR(fam(127).N, cv.YN[7] + 0.7 * (cv.YN[8] - cv.YN[7]), 1e-9);
  EXPECT_NEAR(fam(150).Y, cv.YY[10], 1e-9);        // 150-ft curve
  EXPECT_NEAR(fam(175).Y, 0.5 * cv.YY[10], 1e-9);  // taper 150 -> 200 ft
  EXPECT_NEAR(fam(175).N, 0.5 * cv.YN[10], 1e-9);
  EXPECT_NEAR(fam(200).Y, 0.0, 1e-9);
  EXPECT_EQ(fam(200.5).Y, 0.0);  // > 200 ft: zero
  EXPECT_EQ(fam(1e6).N, 0.0);
}

TEST(FamicFamily, Truncation550ft) {
  const hf::Params p;
  const double dy = 80.0 / kL;
  const hf::Curves end = hf::EvaluateCurves(C(), 2.2);
  EXPECT_NEAR(hf::FamilyValue(C(), p, 550.0 / kL, dy).Y, end.YY[3], 1e-9);
  EXPECT_EQ(hf::FamilyValue(C(), p, 551.0 / kL, dy).Y, 0.0);
  EXPECT_EQ(hf::FamilyValue(C(), p, -551.0 / kL, dy).N, 0.0);
}

TEST(Famic, ShipMappingSignsAndMirror) {
  const hf::Params p;
  for (double ady : {0.1, 0.2, 0.33}) {
    for (double adx = -1.2; adx <= 1.2; adx += 0.0173) {
      const hf::Forces f = hf::Evaluate(C(), p, adx, ady, 1.0, 1.0);
      const hf::Family a = hf::FamilyValue(C(), p, adx, ady);   // ship A: partner +ADX
      const hf::Family b = hf::FamilyValue(C(), p, -adx, ady);  // ship B: partner -ADX
      EXPECT_DOUBLE_EQ(f.YY1, a.Y * 1e-5);
      EXPECT_DOUBLE_EQ(f.YN1, a.N * 1e-5);
      EXPECT_DOUBLE_EQ(f.YY2, -b.Y * 1e-5);
      EXPECT_DOUBLE_EQ(f.YN2, -b.N * 1e-5);
      const hf::Forces m = hf::Evaluate(C(), p, -adx, ady, 1.0, 1.0);
      EXPECT_DOUBLE_EQ(f.YY2, -m.YY1);  // mirror
      EXPECT_DOUBLE_EQ(f.YN2, -m.YN1);
      const hf::Forces n = hf::Evaluate(C(), p, adx, -ady, 1.0, 1.0);
      EXPECT_EQ(f.YY1, -n.YY1);  // antisymmetry in ADY
      EXPECT_EQ(f.YY2, -n.YY2);
      EXPECT_EQ(f.YN1, -n.YN1);
      EXPECT_EQ(f.YN2, -n.YN2);
    }
  }
}

// ------------------------------------------------------------------ V41 speed factor
TEST(FamicValidation, V41SpeedFactor) {
  hf::Params none, ctrl, ref;
  ctrl.speed = hf::Params::kControlSpeedSquared;
  ref.speed = hf::Params::kReferenceSpeedSquared;
  const double adx = -0.4, ady = 0.25;  // approach, control ship 0.4 L astern
  const hf::Forces f0 = hf::Evaluate(C(), none, adx, ady, 1.0, 1.5);
  const hf::Forces fc = hf::Evaluate(C(), ctrl, adx, ady, 1.0, 1.5);
  const hf::Forces fr = hf::Evaluate(C(), ref, adx, ady, 1.0, 1.5);
  ASSERT_NE(f0.YY2, 0.0);
  ASSERT_NE(f0.YN2, 0.0);
  EXPECT_NEAR(fc.YY2 / f0.YY2, 2.25, 1e-12);  // "2.25 times" (seed 504, 5775)
  EXPECT_NEAR(fc.YN2 / f0.YN2, 2.25, 1e-12);
  EXPECT_NEAR(fc.YY1 / f0.YY1, 1.0, 1e-12);  // SPDP1 = CDOT1^2 = 1
  EXPECT_NEAR(fr.YY2 / f0.YY2, 1.0, 1e-12);  // recommended: CDOT1^2 = 1 (seed 5773)
  const hf::Forces fr2 = hf::Evaluate(C(), ref, adx, ady, 1.2, 1.5);
  EXPECT_NEAR(fr2.YN2 / f0.YN2, 1.44, 1e-12);
  EXPECT_NEAR(fr2.YY1 / f0.YY1, 1.44, 1e-12);
  std::printf("[ V41 ] FAMIC worst-case speed factor at CDOT2 = 1.5: YY2 x%.4f, YN2 x%.4f\n", fc.YY2 / f0.YY2,
              fc.YN2 / f0.YN2);
  hf::Params len;
  len.xlp1 = 0.8;
  len.xlp2 = 1.3;
  const hf::Forces fl = hf::Evaluate(C(), len, adx, ady, 1.0, 1.0);
  EXPECT_NEAR(fl.YY2 / f0.YY2, 1.3, 1e-12);
  EXPECT_NEAR(fl.YN1 / f0.YN1, 0.8, 1e-12);
}

// ------------------------------------------------------------------ FAMIC vs SLOPES
// Trusted cells = OCR-read cells, i.e. not listed in slopes_uncertain_cells.csv.
// Tolerance 2.0e-5 for Z and W (DY <= 100 ft, physical 50-ft grid), because:
//  * the table holds integers (rounding alone: RMS 0.29) and the fits miss their own
//    digitized points by e-bar 0.05-0.31 (Table C-2, Y50: 1.75, seed 5716-5737);
//  * the digest reports 1.6 (Z) and 1.4 (W) on a set that also counts the 3 suspect-kept
//    cells; the small margin absorbs the set definition and the one-decimal rounding;
//  * the nearest wrong reconstructions are well above 2: X = 2 DX/L gives 3.4 / 2.8,
//    X = DX_ft/275 gives 5.0 / 4.0 (digest 6.2); the negative control below checks one.
TEST(FamicValidation, AgreesWithSlopesOnTrustedCells) {
  const hf::Params p;
  const Rms a = CompareWithSlopes(p, 6, /*ship_b=*/false, /*keep_suspect=*/false);
  const Rms b = CompareWithSlopes(p, 6, /*ship_b=*/true, /*keep_suspect=*/false);
  const Rms d = CompareWithSlopes(p, 6, false, /*keep_suspect=*/true);
  const Rms w11 = CompareWithSlopes(p, 11, false, false);
  std::printf(
      "[ FAMIC vs SLOPES ] DY <= 100 ft, trusted cells: Z RMS %.3f (n=%d), "
      "W RMS %.3f (n=%d)  [1e-5]\n",
      a.z, a.nz, a.w, a.nw);
  std::printf(
      "                    with suspect-kept cells (digest's set): Z %.3f (n=%d), "
      "W %.3f (n=%d); DY <= 150 ft: Z %.3f, W %.3f\n",
      d.z, d.nz, d.w, d.nw, w11.z, w11.w);
  EXPECT_LT(a.z, 2.0);
  EXPECT_LT(a.w, 2.0);
  EXPECT_NEAR(a.z, 1.6, 0.05);  // the digest's reported values, to its rounding
  EXPECT_NEAR(a.w, 1.4, 0.05);
  EXPECT_EQ(a.nz, 73);
  EXPECT_EQ(a.nw, 56);
  // Ship B through the -ADX mapping sees exactly the same comparison.
  EXPECT_NEAR(b.z, a.z, 1e-9);
  EXPECT_NEAR(b.w, a.w, 1e-9);
  // Negative control: X = 2 DX/L (x_scale = 263.9 ft) must fail the tolerance.
  hf::Params wrong;
  wrong.x_scale_ft = kL / 2;
  const Rms n = CompareWithSlopes(wrong, 6, false, false);
  std::printf("                    negative control x_scale_ft = 263.9: Z %.3f, W %.3f\n", n.z, n.w);
  EXPECT_GT(n.z, 2.5);
  EXPECT_GT(n.w, 2.5);
}

// V48 with FAMIC (information; the thesis value 8.7 deg comes from SLOPES).
TEST(FamicValidation, V48SteadyAlongsideRudder) {
  const hf::Forces f = hf::Evaluate(C(), hf::Params{}, 0.0, 0.2, 1.0, 1.0);
  const double d = SteadyRudderDeg(f.YY2, f.YN2);
  std::printf("[ V48 ] FAMIC steady alongside rudder: %.3f deg (YY2 %.3f, YN2 %.3f e-5)\n", d, f.YY2 * 1e5,
              f.YN2 * 1e5);
  EXPECT_GE(d, 8.0);  // the digest's band for the reconstruction, 8.4-9.7 deg, widened to 8-10
  EXPECT_LE(d, 10.0);
  // Pinned (a pure function of the coefficient file) to the printed 3 decimals: +-6e-4 deg,
  // a little over half a unit of the last printed digit.
  EXPECT_NEAR(d, 8.620, 6e-4);
  EXPECT_NEAR(f.YY2 * 1e5, -43.539, 6e-4);
  EXPECT_NEAR(f.YN2 * 1e5, 18.131, 6e-4);
}

// ------------------------------------------------------------------ bad data files
TEST(FamicData, RaggedRowFromUnquotedComma) {
  // The digest's original file has the status "table only (code term lost, split ...)"
  // unquoted on 87 rows; such a row must be rejected, not mis-read (data/PROVENANCE.md).
  std::vector<std::string> lines = ReadLines(kCsv);
  lines[1] =
      "Y50,YY(1),50,0,84.324,84.324,5625,,,table only (code term lost, split across "
      "OCR lines or illegible),";
  const std::string path = WriteTemp("ragged", lines);
  EXPECT_EQ(ErrorOf(path), path +
                               ":2: field 12: ragged row: 12 fields, the header has 11; every row needs "
                               "exactly one field per header column (quote fields that contain commas)");
}

TEST(FamicData, MissingColumnNaNAndStructure) {
  std::vector<std::string> lines = ReadLines(kCsv);
  lines[0].replace(lines[0].find("coefficient"), 11, "coef");
  std::string path = WriteTemp("missing_column", lines);
  EXPECT_EQ(ErrorOf(path), path +
                               ":1: coefficient: missing column; required columns: curve, "
                               "famic_array, dy_ft, power, coefficient (others are "
                               "documentation)");
  lines = ReadLines(kCsv);
  lines[2] = "Y50,YY(1),50,1,NaN,.364580E 2,5626,+0.364580E+02,5871,agree,";
  path = WriteTemp("nan", lines);
  EXPECT_EQ(ErrorOf(path), path +
                               ":3: coefficient: 'NaN' is not finite (NaN or infinity); "
                               "a cell must be a finite decimal number");
  lines = ReadLines(kCsv);
  lines[2] = "Y55,YY(1),50,1,36.458,.364580E 2,5626,+0.364580E+02,5871,agree,";
  path = WriteTemp("curve", lines);
  EXPECT_EQ(ErrorOf(path), path +
                               ":3: curve: 'Y55' is not a FAMIC curve; allowed: Y50, Y60, "
                               "..., Y150 and N50, N60, ..., N150");
  lines = ReadLines(kCsv);
  lines.erase(lines.begin() + 5);  // Y50 power 4 (line 6)
  path = WriteTemp("gap", lines);
  EXPECT_EQ(ErrorOf(path), path +
                               ":9: power: curve Y50 has no power 4; powers must run "
                               "0..order without gaps");
  lines = ReadLines(kCsv);
  lines.push_back("Y50,YY(1),50,3,1.0,,,,,,");
  path = WriteTemp("dup", lines);
  EXPECT_EQ(ErrorOf(path), path +
                               ":324: power: power 3 of curve Y50 given twice (first on "
                               "line 5); one row per curve and power");
}
