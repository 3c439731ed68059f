// Unit tests of the SLOPES kernel and TRANS (plugins/interaction_slopes).
// Build (scratch): see ../CMakeLists.fragment.txt or ../README.md "Building the tests".
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "slopes_model.hpp"
#include "trans.hpp"

#ifndef HELMSMAN_SLOPES_DATA_DIR
#define HELMSMAN_SLOPES_DATA_DIR "plugins/interaction_slopes/data"
#endif

namespace hs = helmsman::slopes;

namespace {

const std::string kDir = HELMSMAN_SLOPES_DATA_DIR;
const std::string kY = kDir + "/slopes_Y_force.csv";
const std::string kN = kDir + "/slopes_N_moment.csv";
const std::string kU = kDir + "/slopes_uncertain_cells.csv";
constexpr double kPi = 3.14159265358979323846;

hs::Table Coded() { return hs::LoadTables(kY, kN, hs::Grid::kCoded); }
hs::Table Physical() { return hs::LoadTables(kY, kN, hs::Grid::kPhysical); }

// Steady rudder to hold B alongside with r = 0 (digest 5.4, V48), degrees.
double SteadyRudderDeg(const hs::Forces& f) {
  const double B11 = 0.01243, B12 = 0.00351, KA1 = 0.0027, KB1 = -0.00126;
  return (B11 * f.YN2 - B12 * f.YY2) / (B12 * KA1 - B11 * KB1) * 180.0 / kPi;
}

// ---- temp files for the bad-data tests ----
std::vector<std::string> ReadLines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> v;
  std::string s;
  while (std::getline(in, s)) {
    if (!s.empty() && s.back() == '\r') s.pop_back();  // the data files are CRLF
    v.push_back(s);
  }
  return v;
}
std::string WriteTemp(const std::string& name, const std::vector<std::string>& lines) {
  const std::string path = ::testing::TempDir() + "helmsman_slopes_" + name + ".csv";
  std::ofstream out(path);
  for (const auto& l : lines) out << l << '\n';
  return path;
}
std::vector<std::string> Split(const std::string& s) {
  std::vector<std::string> v;
  std::stringstream ss(s);
  std::string x;
  while (std::getline(ss, x, ',')) v.push_back(x);
  return v;
}
std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + v[i];
  return s;
}
std::string ErrorOf(const std::string& y_csv) {
  try {
    hs::LoadTables(y_csv, kN, hs::Grid::kCoded);
  } catch (const hs::DataError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

// ------------------------------------------------------------------ loading
TEST(SlopesLoad, TablesAndGrids) {
  const hs::Table t = Coded();
  ASSERT_EQ(t.Z.size(), 23u);
  ASSERT_EQ(t.Z[0].size(), 16u);
  ASSERT_EQ(t.W.size(), 23u);
  // CSV values (1-based Z(I,J) -> [I-1][J-1]).
  EXPECT_EQ(t.Z[11][0], 86);   // Z(12,1) alongside, 50 ft
  EXPECT_EQ(t.Z[12][0], 89);   // Z(13,1) peak suction
  EXPECT_EQ(t.Z[11][5], 48);   // Z(12,6)
  EXPECT_EQ(t.W[11][5], -20);  // W(12,6)
  EXPECT_EQ(t.W[9][0], -44);   // W(10,1) bow-out peak
  EXPECT_EQ(t.Z[21][1], -5);   // Z(22,2) sign restored (digest 5.4)
  EXPECT_DOUBLE_EQ(t.x[11], 0.0);
  EXPECT_NEAR(t.x[0], -1.1, 1e-15);
  EXPECT_NEAR(t.y[5], 0.20, 1e-15);
  EXPECT_NEAR(t.y[15], 0.40, 1e-15);
  EXPECT_DOUBLE_EQ(t.dy_cutoff, 0.4734);
  EXPECT_DOUBLE_EQ(t.dx_cutoff, 1.15);

  const hs::Table p = Physical();
  EXPECT_NEAR(p.x[0], -550.0 / 527.8, 1e-15);
  EXPECT_NEAR(p.y[15], 200.0 / 527.8, 1e-15);
  EXPECT_DOUBLE_EQ(p.dy_cutoff, 0.4734);  // L = 527.8: the thesis values
  EXPECT_DOUBLE_EQ(p.dx_cutoff, 1.15);
  const hs::Table p400 = hs::LoadTables(kY, kN, hs::Grid::kPhysical, 400.0);
  EXPECT_NEAR(p400.y[0], 50.0 / 400.0, 1e-15);
  EXPECT_NEAR(p400.dy_cutoff * 400.0, 0.4734 * 527.8, 1e-9);  // kept in feet
  EXPECT_THROW(hs::LoadTables(kY, kN, hs::Grid::kPhysical, -1.0), std::invalid_argument);
}

TEST(SlopesLoad, UncertainCellsMatchTables) {
  const hs::Table t = Coded();
  const auto cells = hs::LoadUncertainCells(kU);
  ASSERT_EQ(cells.size(), 340u);  // 292 missing + 44 replaced + 4 suspect-kept
  int nz = 0, nw = 0;
  for (const auto& c : cells) {
    const double v = (c.table == 'Z' ? t.Z : t.W)[c.I - 1][c.J - 1];
    EXPECT_EQ(v, c.value_used) << c.table << "(" << c.I << "," << c.J << ")";
    (c.table == 'Z' ? nz : nw)++;
  }
  EXPECT_EQ(nz, 152);
  EXPECT_EQ(nw, 188);
}

// ------------------------------------------------------------------ grid points
TEST(SlopesBilinear, GridPointsReturnCsvValues) {
  for (const hs::Table& t : {Coded(), Physical()}) {
    for (int I = 1; I <= 23; ++I) {
      for (int J = 1; J <= 16; ++J) {
        const hs::Forces f = hs::Evaluate(t, hs::Interp::kBilinear, t.x[I - 1], t.y[J - 1]);
        EXPECT_NEAR(f.YY1 * 1e5, t.Z[I - 1][J - 1], 1e-9) << I << "," << J;
        EXPECT_NEAR(f.YN1 * 1e5, t.W[I - 1][J - 1], 1e-9) << I << "," << J;
        EXPECT_NEAR(f.YY2 * 1e5, -t.Z[23 - I][J - 1], 1e-9) << I << "," << J;  // K = 24-I
        EXPECT_NEAR(f.YN2 * 1e5, -t.W[23 - I][J - 1], 1e-9) << I << "," << J;
      }
    }
  }
  // Hand values: alongside at 0.2 L (node (12,6)).
  const hs::Forces f = hs::Evaluate(Coded(), hs::Interp::kBilinear, 0.0, 0.2);
  EXPECT_NEAR(f.YY2, -48e-5, 1e-15);
  EXPECT_NEAR(f.YN2, 20e-5, 1e-15);
}

// The listing computes I = FIX((DX+1.1)/.1)+1 in single precision. At a grid point the
// quotient is an integer only in exact arithmetic: on the IBM 360 (truncating hex
// arithmetic, constants truncated) it lands just below for most I, so FIX picks the
// cell one low and the undivided increment adds only 10 % of the cell difference.
TEST(SlopesLegacy, FixTruncationAtGridPoints) {
  const hs::Table t = Coded();
  // Alongside, 0.2 L: the FEB initial condition (seed lines 3255-3256).
  EXPECT_EQ(hs::LegacyCell(t, 0.0, 0.2, hs::FixArithmetic::kIbm360).I, 11);
  EXPECT_EQ(hs::LegacyCell(t, 0.0, 0.2, hs::FixArithmetic::kIbm360).J, 6);
  EXPECT_EQ(hs::LegacyCell(t, 0.0, 0.2, hs::FixArithmetic::kIeeeSingle).I, 12);
  EXPECT_EQ(hs::LegacyCell(t, 0.0, 0.2, hs::FixArithmetic::kIeeeSingle).J, 6);
  // Quotients: IBM (0+1.1)/.1 = 10.99999 -> 10; IEEE 11.0 -> 11.
  EXPECT_EQ(hs::FixQuotient(0.0, -1.1, 0.1, hs::FixArithmetic::kIbm360), 10);
  EXPECT_EQ(hs::FixQuotient(0.0, -1.1, 0.1, hs::FixArithmetic::kIeeeSingle), 11);

  // IBM 360: I = 11, K = 13, DELX = 0.1, DELK = -0.1, DELY = 0 (hand values from the CSV).
  hs::Forces f = hs::Evaluate(t, hs::Interp::kLegacy, 0.0, 0.2, hs::FixArithmetic::kIbm360);
  EXPECT_NEAR(f.YY1 * 1e5, 43 + 0.1 * (48 - 43), 1e-12);       // Z(11,6)+0.1(Z(12,6)-Z(11,6))
  EXPECT_NEAR(f.YN1 * 1e5, -22 + 0.1 * (-20 + 22), 1e-12);     // W(11,6)+0.1(W(12,6)-W(11,6))
  EXPECT_NEAR(f.YY2 * 1e5, -(48 - 0.1 * (45 - 48)), 1e-12);    // -(Z(13,6)-0.1(Z(14,6)-Z(13,6)))
  EXPECT_NEAR(f.YN2 * 1e5, -(-16 - 0.1 * (-10 + 16)), 1e-12);  // -(W(13,6)-0.1(W(14,6)-W(13,6)))
  // IEEE single: the exact node.
  f = hs::Evaluate(t, hs::Interp::kLegacy, 0.0, 0.2, hs::FixArithmetic::kIeeeSingle);
  EXPECT_NEAR(f.YY1 * 1e5, 48, 1e-12);
  EXPECT_NEAR(f.YY2 * 1e5, -48, 1e-12);
  EXPECT_NEAR(f.YN1 * 1e5, -20, 1e-12);
  EXPECT_NEAR(f.YN2 * 1e5, 20, 1e-12);

  // Over all 368 nodes: where FIX lands on the node the legacy output is the CSV value.
  std::map<hs::FixArithmetic, int> exact;
  for (auto fix : {hs::FixArithmetic::kIbm360, hs::FixArithmetic::kIeeeSingle}) {
    for (int I = 1; I <= 23; ++I) {
      for (int J = 1; J <= 16; ++J) {
        const double x = t.x[I - 1], y = t.y[J - 1];
        const hs::LegacyIndex c = hs::LegacyCell(t, x, y, fix);
        EXPECT_TRUE(c.I == I || c.I == I - 1) << I;
        EXPECT_TRUE(c.J == J || c.J == J - 1) << J;
        if (c.I != I || c.J != J) continue;
        ++exact[fix];
        const hs::Forces g = hs::Evaluate(t, hs::Interp::kLegacy, x, y, fix);
        EXPECT_NEAR(g.YY1 * 1e5, t.Z[I - 1][J - 1], 1e-9);
        EXPECT_NEAR(g.YN1 * 1e5, t.W[I - 1][J - 1], 1e-9);
        EXPECT_NEAR(g.YY2 * 1e5, -t.Z[23 - I][J - 1], 1e-9);
        EXPECT_NEAR(g.YN2 * 1e5, -t.W[23 - I][J - 1], 1e-9);
      }
    }
  }
  // IBM: I lands on the node only for I = 1, 17, 22 and J for 11 of 16 -> 33 nodes.
  // IEEE: I misses only I = 22, J misses J = 2, 4, 8 -> 22 x 13 = 286 nodes.
  EXPECT_EQ(exact[hs::FixArithmetic::kIbm360], 33);
  EXPECT_EQ(exact[hs::FixArithmetic::kIeeeSingle], 286);
  std::printf("[ legacy ] nodes where FIX lands on the node: IBM 360 %d/368, IEEE %d/368\n",
              exact[hs::FixArithmetic::kIbm360], exact[hs::FixArithmetic::kIeeeSingle]);
}

// ------------------------------------------------------------------ interior points
TEST(SlopesLegacy, InteriorPointUndividedIncrements) {
  const hs::Table t = Coded();
  // ADX = 0.125, ADY = 0.205: I = 13, J = 6, K = 11, DELX = 0.025, DELY = 0.005,
  // DELK = -0.125 - X(11) = -0.025 (both arithmetics agree away from nodes).
  for (auto fix : {hs::FixArithmetic::kIbm360, hs::FixArithmetic::kIeeeSingle}) {
    EXPECT_EQ(hs::LegacyCell(t, 0.125, 0.205, fix).I, 13);
    EXPECT_EQ(hs::LegacyCell(t, 0.125, 0.205, fix).J, 6);
    const hs::Forces f = hs::Evaluate(t, hs::Interp::kLegacy, 0.125, 0.205, fix);
    EXPECT_NEAR(f.YY1 * 1e5, 48 + 0.025 * (45 - 48) + 0.005 * (43 - 48), 1e-9);        // 47.9
    EXPECT_NEAR(f.YY2 * 1e5, -(43 - 0.025 * (48 - 43) + 0.005 * (40 - 43)), 1e-9);     // -42.86
    EXPECT_NEAR(f.YN1 * 1e5, -16 + 0.025 * (-10 + 16) + 0.005 * (-14 + 16), 1e-9);     // -15.84
    EXPECT_NEAR(f.YN2 * 1e5, -(-22 - 0.025 * (-20 + 22) + 0.005 * (-19 + 22)), 1e-9);  // 22.035
  }
}

TEST(SlopesBilinear, InteriorPoint) {
  const hs::Table t = Coded();
  const hs::Forces f = hs::Evaluate(t, hs::Interp::kBilinear, 0.125, 0.205);
  // x = 0.125: cell (13,14) weight 0.25; y = 0.205: cell (6,7) weight 0.25.
  EXPECT_NEAR(f.YY1 * 1e5, 0.5625 * 48 + 0.1875 * 45 + 0.1875 * 43 + 0.0625 * 40, 1e-9);
  // ship B: x = -0.125 between X(10) = -0.2 and X(11) = -0.1, weight 0.75 on X(11).
  EXPECT_NEAR(f.YY2 * 1e5, -(0.1875 * 34 + 0.5625 * 43 + 0.0625 * 32 + 0.1875 * 40), 1e-9);
  // Ends: x beyond +-1.1 (inside the 1.15 cut-off) and |y| below 0.10 are clamped.
  const hs::Forces g = hs::Evaluate(t, hs::Interp::kBilinear, 0.0, 0.05);
  EXPECT_NEAR(g.YY1 * 1e5, 86, 1e-9);  // Z(12,1)
}

// ------------------------------------------------------------------ symmetries
TEST(SlopesBilinear, MirrorProperty) {
  for (const hs::Table& t : {Coded(), Physical()}) {
    for (double ady : {0.13, 0.2, 0.31, -0.17}) {
      for (double adx = -1.2; adx <= 1.2; adx += 0.0137) {
        const hs::Forces a = hs::Evaluate(t, hs::Interp::kBilinear, adx, ady);
        const hs::Forces b = hs::Evaluate(t, hs::Interp::kBilinear, -adx, ady);
        EXPECT_NEAR(a.YY2, -b.YY1, 1e-15) << adx;
        EXPECT_NEAR(a.YN2, -b.YN1, 1e-15) << adx;
      }
    }
  }
}

// The listing does NOT have the mirror property: ship A is looked up at the node below
// +DX (I, forward increment), ship B at the node K = 24-I ABOVE -DX, with the forward
// difference Z(K+1)-Z(K) times a negative DELK (digest 5.3). With the undivided
// increments each is close to its node value, so the two differ by about a cell.
TEST(SlopesLegacy, NoMirrorProperty) {
  const hs::Table t = Coded();
  const hs::Forces a = hs::Evaluate(t, hs::Interp::kLegacy, 0.125, 0.205);
  const hs::Forces b = hs::Evaluate(t, hs::Interp::kLegacy, -0.125, 0.205);
  EXPECT_NEAR(a.YY2 * 1e5, -42.86, 1e-9);  // ~ -Z(11,6) = -43
  // -0.125: I = 10, DELX = 0.075: Z(10,6) + 0.075 (Z(11,6)-Z(10,6)) + 0.005 (Z(10,7)-Z(10,6))
  EXPECT_NEAR(-b.YY1 * 1e5, -(34 + 0.075 * (43 - 34) + 0.005 * (32 - 34)), 1e-9);  // -34.665
}

TEST(Slopes, SignAntisymmetryInADY) {
  for (const hs::Table& t : {Coded(), Physical()}) {
    for (auto mode : {hs::Interp::kLegacy, hs::Interp::kBilinear}) {
      for (double ady : {0.05, 0.11, 0.2, 0.2345, 0.39, 0.45}) {
        for (double adx = -1.2; adx <= 1.2; adx += 0.0173) {
          const hs::Forces p = hs::Evaluate(t, mode, adx, ady);
          const hs::Forces m = hs::Evaluate(t, mode, adx, -ady);
          EXPECT_EQ(p.YY1, -m.YY1);
          EXPECT_EQ(p.YY2, -m.YY2);
          EXPECT_EQ(p.YN1, -m.YN1);
          EXPECT_EQ(p.YN2, -m.YN2);
        }
      }
    }
  }
}

// ------------------------------------------------------------------ cut-offs
TEST(Slopes, CutOffs) {
  const hs::Table t = Coded();
  for (auto mode : {hs::Interp::kLegacy, hs::Interp::kBilinear}) {
    // |DY| >= 0.4734 -> 0 (seed line 5015); just inside, J = 16 (0.40 L) is used.
    hs::Forces f = hs::Evaluate(t, mode, 0.0, 0.4734);
    EXPECT_EQ(f.YY1, 0.0);
    EXPECT_EQ(f.YY2, 0.0);
    EXPECT_EQ(f.YN1, 0.0);
    EXPECT_EQ(f.YN2, 0.0);
    f = hs::Evaluate(t, mode, 0.0, -0.5);
    EXPECT_EQ(f.YY2, 0.0);
    f = hs::Evaluate(t, mode, 0.0, 0.4733);
    EXPECT_GT(f.YY1, 14e-5);  // Z(11..12,16) = 15..16: the abrupt drop at 250 ft
  }
  // |DX| > 1.15 -> 0 (seed line 5016). The end rows of the data are zero, so use a
  // table of ones to see the cut-off itself.
  hs::Table ones = t;
  for (auto& r : ones.Z) r.assign(16, 1.0);
  for (auto& r : ones.W) r.assign(16, 1.0);
  for (auto mode : {hs::Interp::kLegacy, hs::Interp::kBilinear}) {
    EXPECT_NEAR(hs::Evaluate(ones, mode, 1.15, 0.2).YY1, 1e-5, 1e-17);
    EXPECT_NEAR(hs::Evaluate(ones, mode, -1.15, 0.2).YY2, -1e-5, 1e-17);
    EXPECT_EQ(hs::Evaluate(ones, mode, 1.1501, 0.2).YY1, 0.0);
    EXPECT_EQ(hs::Evaluate(ones, mode, -1.1501, 0.2).YN2, 0.0);
    EXPECT_NEAR(hs::Evaluate(ones, mode, 0.3, 0.47339).YN1, 1e-5, 1e-17);
  }
}

// ------------------------------------------------------------------ V48
// Steady rudder alongside at ADX = 0, ADY = 0.2: thesis 8.7 deg (FEB IC, seed 3255);
// digest 8.4-9.7 deg from the reconstructed tables.
TEST(SlopesValidation, V48SteadyAlongsideRudder) {
  const hs::Table c = Coded(), p = Physical();
  const double leg = SteadyRudderDeg(hs::Evaluate(c, hs::Interp::kLegacy, 0.0, 0.2));
  const double bil = SteadyRudderDeg(hs::Evaluate(c, hs::Interp::kBilinear, 0.0, 0.2));
  const double leg_ieee =
      SteadyRudderDeg(hs::Evaluate(c, hs::Interp::kLegacy, 0.0, 0.2, hs::FixArithmetic::kIeeeSingle));
  const double leg_p = SteadyRudderDeg(hs::Evaluate(p, hs::Interp::kLegacy, 0.0, 0.2));
  const double bil_p = SteadyRudderDeg(hs::Evaluate(p, hs::Interp::kBilinear, 0.0, 0.2));
  std::printf(
      "[ V48 ] steady alongside rudder (thesis 8.7 deg):\n"
      "        coded grid:    legacy (IBM 360) %.3f deg, legacy (IEEE) %.3f deg,"
      " bilinear %.3f deg\n"
      "        physical grid: legacy (IBM 360) %.3f deg, bilinear %.3f deg\n",
      leg, leg_ieee, bil, leg_p, bil_p);
  for (double d : {leg, bil, leg_ieee, leg_p, bil_p}) {
    EXPECT_GE(d, 8.0);
    EXPECT_LE(d, 10.0);
  }
  // The IEEE-single legacy path finds X(12) = 0 exactly, so it reads node (12,6) as the
  // bilinear mode does (1e-6 deg: float rounding of the interpolation weights).
  EXPECT_NEAR(leg_ieee, bil, 1e-6);
  // Physical grid: pure functions of the tables, pinned to the printed 3 decimals (+-6e-4 deg,
  // a little over half a unit of the last printed digit).
  EXPECT_NEAR(leg_p, 8.546, 6e-4);
  EXPECT_NEAR(bil_p, 8.811, 6e-4);
  // Hand values: legacy IBM uses cells (13,6)/(14,6) with DELK = -0.1:
  // YY2 = -48.3e-5, YN2 = +16.6e-5; bilinear uses node (12,6): -48e-5, +20e-5.
  const double den = 0.00351 * 0.0027 + 0.01243 * 0.00126;
  EXPECT_NEAR(leg, (0.01243 * 16.6 + 0.00351 * 48.3) * 1e-5 / den * 180 / kPi, 1e-9);
  EXPECT_NEAR(bil, (0.01243 * 20.0 + 0.00351 * 48.0) * 1e-5 / den * 180 / kPi, 1e-9);
}

// ------------------------------------------------------------------ TRANS
TEST(Trans, RotationIntoShipAAxes) {
  double adx = 0, ady = 0;
  hs::Trans(0.0, -5.0, 0.4, adx, ady);  // approach start: 5 L astern, 0.4 L to starboard
  EXPECT_NEAR(adx, -5.0, 1e-15);
  EXPECT_NEAR(ady, 0.4, 1e-15);
  hs::Trans(kPi / 2, 1.0, 0.0, adx, ady);  // A heads east, B due north of A: port side
  EXPECT_NEAR(adx, 0.0, 1e-15);
  EXPECT_NEAR(ady, -1.0, 1e-15);
  hs::Trans(kPi / 2, 0.0, 1.0, adx, ady);  // B due east: ahead
  EXPECT_NEAR(adx, 1.0, 1e-15);
  EXPECT_NEAR(ady, 0.0, 1e-15);
  hs::Trans(0.3, 0.0, 0.0, adx, ady);  // coincident: no division by DXY = 0
  EXPECT_EQ(adx, 0.0);
  EXPECT_EQ(ady, 0.0);
}

// The reconstruction is the listing with its two outputs swapped (digest 8.1).
TEST(Trans, EqualsListingWithOutputsSwapped) {
  for (double psi : {0.0, 0.4, -1.3, 2.9, 5.5}) {
    for (double dx : {-5.0, -0.3, 0.0, 0.7, 2.0}) {
      for (double dy : {-0.4, 0.0, 0.2, 1.1}) {
        if (dx == 0 && dy == 0) continue;
        double adx, ady, ldx, ldy;
        hs::Trans(psi, dx, dy, adx, ady);
        hs::TransAsListed(psi, dx, dy, ldx, ldy);
        EXPECT_NEAR(adx, ldy, 1e-8);  // listing constant pi = 3.141592654
        EXPECT_NEAR(ady, ldx, 1e-8);
      }
    }
  }
}

// ------------------------------------------------------------------ bad data files
TEST(SlopesData, MissingColumn) {
  std::vector<std::string> lines = ReadLines(kY);
  for (auto& l : lines) {  // drop column J07_Y0.22 (index 8) from header and rows
    auto v = Split(l);
    v.erase(v.begin() + 8);
    l = Join(v);
  }
  const std::string path = WriteTemp("missing_column", lines);
  EXPECT_EQ(ErrorOf(path), path +
                               ":1: J07_Y0.22: missing column; the header must be "
                               "I,X_norm,J01_Y0.10,...,J16_Y0.40 (23 rows x 16 DY columns)");
}

TEST(SlopesData, RaggedRow) {
  std::vector<std::string> lines = ReadLines(kY);
  auto v = Split(lines[5]);  // line 6 = I = 5
  v.pop_back();
  lines[5] = Join(v);
  const std::string path = WriteTemp("ragged", lines);
  EXPECT_EQ(ErrorOf(path),
            path +
                ":6: J16_Y0.40: ragged row: 17 fields, the header has 18; "
                "every row needs exactly one field per header column (quote fields that contain commas)");
}

TEST(SlopesData, NaNAndNonNumericCells) {
  std::vector<std::string> lines = ReadLines(kY);
  auto v = Split(lines[5]);
  v[4] = "nan";  // J03_Y0.14
  lines[5] = Join(v);
  std::string path = WriteTemp("nan", lines);
  EXPECT_EQ(ErrorOf(path), path +
                               ":6: J03_Y0.14: 'nan' is not finite (NaN or infinity); "
                               "a cell must be a finite decimal number");
  lines = ReadLines(kY);
  v = Split(lines[10]);
  v[17] = "1O";  // letter O in J16_Y0.40, line 11
  lines[10] = Join(v);
  path = WriteTemp("nonnumeric", lines);
  EXPECT_EQ(ErrorOf(path), path +
                               ":11: J16_Y0.40: '1O' is not a number; "
                               "a cell must be a finite decimal number");
}

TEST(SlopesData, WrongRowAndColumnCounts) {
  std::vector<std::string> lines = ReadLines(kY);
  lines.pop_back();  // 22 rows
  std::string path = WriteTemp("rows22", lines);
  EXPECT_EQ(ErrorOf(path), path +
                               ":23: I: only 22 data rows; "
                               "a SLOPES table has exactly 23 rows (I = 1..23)");
  lines = ReadLines(kY);
  lines.push_back("24,1.2,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0");
  path = WriteTemp("rows24", lines);
  EXPECT_EQ(ErrorOf(path), path +
                               ":25: I: more than 23 data rows; "
                               "a SLOPES table has exactly 23 rows (I = 1..23)");
  lines = ReadLines(kY);
  for (std::size_t i = 0; i < lines.size(); ++i) lines[i] += i == 0 ? ",J17_Y0.42" : ",0";
  path = WriteTemp("cols17", lines);
  EXPECT_EQ(ErrorOf(path), path +
                               ":1: J17_Y0.42: unexpected column; the header must be "
                               "I,X_norm,J01_Y0.10,...,J16_Y0.40 (23 rows x 16 DY columns)");
  lines = ReadLines(kY);
  auto v = Split(lines[3]);
  v[0] = "4";  // line 4 should be I = 3
  lines[3] = Join(v);
  path = WriteTemp("order", lines);
  EXPECT_EQ(ErrorOf(path), path +
                               ":4: I: row index 4 out of order; "
                               "rows must be I = 1..23 in order; expected 3");
}

TEST(SlopesData, UnreadableFile) {
  const std::string path = ::testing::TempDir() + "helmsman_slopes_does_not_exist.csv";
  EXPECT_EQ(ErrorOf(path), path +
                               ": cannot be opened for reading; "
                               "give a readable CSV file");
}
