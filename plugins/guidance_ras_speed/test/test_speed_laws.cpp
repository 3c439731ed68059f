// Unit tests of the free speed-law functions (speed_laws.hpp): every branch of SPDCTR,
// SPDREC and SPDOFC at hand-computed points, the exact dead-zone edges, the deliberate
// discontinuity at the switch, the symmetric vs literal upper branch, offsets; SWCL (V36),
// Table III-5 (V34) and the dead zone in feet (V31).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

#include "speed_laws.hpp"

using namespace helmsman::ras_speed;

namespace {

constexpr double kL = 527.8;  // ft, ship length (seed line 309)
double Below(double x) { return std::nextafter(x, -INFINITY); }
double Above(double x) { return std::nextafter(x, INFINITY); }

// ---------------------------------------------------------------------------------------
// SPDCTR(ADX, U01, U02): threshold fixed at 1.0 L (seed lines 5095, 5101-5102).

TEST(Spdctr, FarAsternIsApproachSpeed) {
  EXPECT_EQ(Spdctr(-5.0, 1.0, 1.5), 1.5);
  EXPECT_EQ(Spdctr(-1.1, 1.0, 1.5), 1.5);
  EXPECT_EQ(Spdctr(Below(-1.0), 1.0, 1.5), 1.5);
}

TEST(Spdctr, LinearPartHandValues) {
  // -ADX*(U02-U01)+U01 with dS = 0.5
  EXPECT_DOUBLE_EQ(Spdctr(-1.0, 1.0, 1.5), 1.5);  // ADX = -1.0 is not < -1.0: linear, = U02 (continuous)
  EXPECT_DOUBLE_EQ(Spdctr(-0.4, 1.0, 1.5), 1.2);
  EXPECT_DOUBLE_EQ(Spdctr(-0.1, 1.0, 1.5), 1.05);
  EXPECT_DOUBLE_EQ(Spdctr(0.3, 1.0, 1.5), 0.85);
  EXPECT_DOUBLE_EQ(Spdctr(1.0, 1.0, 1.5), 0.5);    // ADX = +1.0 is not > 1.0: linear
  EXPECT_DOUBLE_EQ(Spdctr(-0.5, 1.0, 1.3), 1.15);  // dS = 0.3
  EXPECT_DOUBLE_EQ(Spdctr(0.5, 1.0, 1.3), 0.85);
}

TEST(Spdctr, DeadZoneEdgesAreExact) {
  // |ADX| < 0.001 (strict): 0.001 itself is on the linear part.
  EXPECT_EQ(Spdctr(0.0, 1.0, 1.5), 1.0);
  EXPECT_EQ(Spdctr(0.0005, 1.0, 1.5), 1.0);
  EXPECT_EQ(Spdctr(Below(0.001), 1.0, 1.5), 1.0);
  EXPECT_EQ(Spdctr(Above(-0.001), 1.0, 1.5), 1.0);
  EXPECT_DOUBLE_EQ(Spdctr(0.001, 1.0, 1.5), 0.9995);
  EXPECT_DOUBLE_EQ(Spdctr(-0.001, 1.0, 1.5), 1.0005);
  // configurable width; zero disables it
  EXPECT_EQ(Spdctr(0.004, 1.0, 1.5, 0.005), 1.0);
  EXPECT_DOUBLE_EQ(Spdctr(0.0005, 1.0, 1.5, 0.0), 0.99975);
  EXPECT_EQ(Spdctr(0.0, 1.0, 1.5, 0.0), 1.0);  // linear part at 0 is U01 too
}

TEST(Spdctr, UpperBranchSymmetricVsLiteral) {
  // e > +1: symmetric 2*U01-U02 (continuous at +1), literal U02-U01 (seed line 5107).
  EXPECT_DOUBLE_EQ(Spdctr(Above(1.0), 1.0, 1.3), 0.7);
  EXPECT_DOUBLE_EQ(Spdctr(2.0, 1.0, 1.3, kDeadZoneL, UpperBranch::kSymmetric), 0.7);
  EXPECT_DOUBLE_EQ(Spdctr(2.0, 1.0, 1.3, kDeadZoneL, UpperBranch::kLiteral), 0.3);
  // continuity of the symmetric form at +1
  EXPECT_NEAR(Spdctr(Above(1.0), 1.0, 1.3), Spdctr(1.0, 1.0, 1.3), 1e-12);
  // the two readings coincide for SPD02 = 1.5 SPD01 (every full thesis run)
  EXPECT_DOUBLE_EQ(Spdctr(3.0, 1.0, 1.5, kDeadZoneL, UpperBranch::kSymmetric), 0.5);
  EXPECT_DOUBLE_EQ(Spdctr(3.0, 1.0, 1.5, kDeadZoneL, UpperBranch::kLiteral), 0.5);
}

// ---------------------------------------------------------------------------------------
// SPDREC(ADX, SPD01, SPD02, SW): SWITCH = -SW*(SPD02-SPD01) (seed lines 5177-5187).

TEST(Spdrec, BranchesWithExactSwitch) {
  // SW = 0.8, dS = 0.5: s = 0.4 exactly (0.8*0.5 is the double nearest 0.4).
  const double sw = 0.8, s = sw * 0.5;
  ASSERT_EQ(s, 0.4);
  EXPECT_EQ(Spdrec(-1.1, 1.0, 1.5, sw), 1.5);  // e < -s: SPD02
  EXPECT_EQ(Spdrec(Below(-0.4), 1.0, 1.5, sw), 1.5);
  EXPECT_DOUBLE_EQ(Spdrec(-0.4, 1.0, 1.5, sw), 1.2);  // e = -s: linear (test is strict <)
  EXPECT_DOUBLE_EQ(Spdrec(-0.2, 1.0, 1.5, sw), 1.1);
  EXPECT_DOUBLE_EQ(Spdrec(0.2, 1.0, 1.5, sw), 0.9);
  EXPECT_DOUBLE_EQ(Spdrec(0.4, 1.0, 1.5, sw), 0.8);         // e = +s: |e| > s false: linear
  EXPECT_DOUBLE_EQ(Spdrec(Above(0.4), 1.0, 1.5, sw), 0.5);  // e > +s: upper branch
  EXPECT_DOUBLE_EQ(Spdrec(0.9, 1.0, 1.5, sw), 0.5);
}

TEST(Spdrec, DiscontinuityAtTheSwitch) {
  // Just below -s the command is SPD02; at -s the linear part gives SPD01 + SW*dS^2.
  const double spd01 = 1.0, spd02 = 1.5, sw = Swcl(spd01, spd02), ds = spd02 - spd01;
  const double s = sw * ds;
  EXPECT_EQ(Spdrec(Below(-s), spd01, spd02, sw), 1.5);
  EXPECT_NEAR(Spdrec(-s, spd01, spd02, sw), spd01 + sw * ds * ds, 1e-15);
  EXPECT_NEAR(Spdrec(-s, spd01, spd02, sw), 1.181722015625, 1e-12);  // "1.5 drops to 1.18"
  // With SW = 0.727 (the digest's example) the drop is to 1.18 as well.
  EXPECT_NEAR(Spdrec(-0.727 * 0.5, 1.0, 1.5, 0.727), 1.18175, 1e-12);
}

TEST(Spdrec, DeadZoneEdgesAreExact) {
  const double sw = 0.8;
  EXPECT_EQ(Spdrec(0.0, 1.0, 1.5, sw), 1.0);
  EXPECT_EQ(Spdrec(Below(0.001), 1.0, 1.5, sw), 1.0);
  EXPECT_EQ(Spdrec(Above(-0.001), 1.0, 1.5, sw), 1.0);
  EXPECT_DOUBLE_EQ(Spdrec(0.001, 1.0, 1.5, sw), 0.9995);
  EXPECT_DOUBLE_EQ(Spdrec(-0.001, 1.0, 1.5, sw), 1.0005);
  EXPECT_DOUBLE_EQ(Spdrec(-0.0011, 1.0, 1.5, sw), 1.00055);
}

TEST(Spdrec, UpperBranchSymmetricVsLiteral) {
  const double sw = 0.8, ds = 1.3 - 1.0, s = sw * ds;  // SPD02 = 1.3, dS as the law computes it
  EXPECT_DOUBLE_EQ(Spdrec(Above(s), 1.0, 1.3, sw, kDeadZoneL, UpperBranch::kSymmetric), 0.7);
  EXPECT_DOUBLE_EQ(Spdrec(Above(s), 1.0, 1.3, sw, kDeadZoneL, UpperBranch::kLiteral), 0.3);
  EXPECT_DOUBLE_EQ(Spdrec(s, 1.0, 1.3, sw, kDeadZoneL, UpperBranch::kLiteral), 1.0 - s * ds);  // still linear
}

TEST(Spdrec, AbsTestEquivalentToSignedTestAfterTheFirst) {
  // IF (ABS(ADX).GT.-SWITCH) behind IF (ADX.LT.SWITCH) is ADX > -SWITCH (digest 5.1).
  const double sw = Swcl(1.0, 1.5), s = sw * 0.5;
  for (int i = -3000; i <= 3000; ++i) {
    const double adx = i * 0.0005;
    double ref;
    if (adx < -s)
      ref = 1.5;
    else if (adx > s)
      ref = 0.5;
    else if (std::fabs(adx) < 0.001)
      ref = 1.0;
    else
      ref = -adx * 0.5 + 1.0;
    ASSERT_EQ(Spdrec(adx, 1.0, 1.5, sw), ref) << "ADX = " << adx;
  }
  // and Sprec is the same function
  EXPECT_EQ(Sprec(-0.3, 1.0, 1.5, sw), Spdrec(-0.3, 1.0, 1.5, sw));
}

// ---------------------------------------------------------------------------------------
// SPDOFC(ADX, SPD01, SPD02, SW, XOFS): e = ADX - XOFS everywhere (seed lines 5136-5147).

TEST(Spdofc, ZeroOffsetIsSpdrec) {
  const double sw = Swcl(1.0, 1.5);
  for (int i = -3000; i <= 3000; ++i) {
    const double adx = i * 0.0005;
    ASSERT_EQ(Spdofc(adx, 1.0, 1.5, sw, 0.0), Spdrec(adx, 1.0, 1.5, sw)) << "ADX = " << adx;
  }
  EXPECT_EQ(Spdofc(-0.4, 1.0, 1.5, 0.8, 0.0), Spdrec(-0.4, 1.0, 1.5, 0.8));  // at -s exactly
}

TEST(Spdofc, OffsetShiftsEveryBranch) {
  const double sw = 0.8;  // s = 0.4
  // XOFS = +0.1 (station 0.1 L ahead of alongside, seed lines 7352-7353)
  EXPECT_EQ(Spdofc(-0.35, 1.0, 1.5, sw, 0.1), 1.5);         // e = -0.45 < -0.4
  EXPECT_DOUBLE_EQ(Spdofc(-0.2, 1.0, 1.5, sw, 0.1), 1.15);  // e = -0.3: linear
  EXPECT_DOUBLE_EQ(Spdofc(0.0, 1.0, 1.5, sw, 0.1), 1.05);   // alongside is now 0.1 L astern of station
  EXPECT_EQ(Spdofc(0.1, 1.0, 1.5, sw, 0.1), 1.0);           // on station: dead zone
  EXPECT_EQ(Spdofc(0.1009, 1.0, 1.5, sw, 0.1), 1.0);
  EXPECT_EQ(Spdofc(0.0991, 1.0, 1.5, sw, 0.1), 1.0);
  EXPECT_DOUBLE_EQ(Spdofc(0.1011, 1.0, 1.5, sw, 0.1), 1.0 - (0.1011 - 0.1) * 0.5);
  EXPECT_DOUBLE_EQ(Spdofc(0.3, 1.0, 1.5, sw, 0.1), 0.9);   // e = 0.2
  EXPECT_DOUBLE_EQ(Spdofc(0.55, 1.0, 1.5, sw, 0.1), 0.5);  // e = 0.45 > 0.4: upper
  // XOFS = -0.1 (station astern)
  EXPECT_EQ(Spdofc(-0.1, 1.0, 1.5, sw, -0.1), 1.0);
  EXPECT_DOUBLE_EQ(Spdofc(0.0, 1.0, 1.5, sw, -0.1), 0.95);
  EXPECT_EQ(Spdofc(-0.55, 1.0, 1.5, sw, -0.1), 1.5);  // e = -0.45
  // upper branch, literal vs symmetric, with dS = 0.3
  EXPECT_DOUBLE_EQ(Spdofc(0.6, 1.0, 1.3, sw, 0.1, kDeadZoneL, UpperBranch::kSymmetric), 0.7);
  EXPECT_DOUBLE_EQ(Spdofc(0.6, 1.0, 1.3, sw, 0.1, kDeadZoneL, UpperBranch::kLiteral), 0.3);
}

TEST(Spdofc, ExactEdgesWithOffset) {
  // Binary-exact numbers so that e = ADX - XOFS hits the edges exactly (every difference
  // below is representable, hence exact): dead zone 2^-10, SW = 0.5 with dS = 0.5 -> s = 0.25.
  const double dz = 0.0009765625, sw = 0.5;
  double x = 0.125;
  EXPECT_EQ(Spdofc(x + dz / 2, 1.0, 1.5, sw, x, dz), 1.0);
  EXPECT_EQ(Spdofc(x - dz / 2, 1.0, 1.5, sw, x, dz), 1.0);
  EXPECT_DOUBLE_EQ(Spdofc(x + dz, 1.0, 1.5, sw, x, dz), 1.0 - dz * 0.5);  // |e| = dz: linear
  EXPECT_DOUBLE_EQ(Spdofc(x - dz, 1.0, 1.5, sw, x, dz), 1.0 + dz * 0.5);
  EXPECT_DOUBLE_EQ(Spdofc(0.375, 1.0, 1.5, sw, x, dz), 0.875);       // e = +s: linear
  EXPECT_DOUBLE_EQ(Spdofc(Above(0.375), 1.0, 1.5, sw, x, dz), 0.5);  // e just above +s: upper
  x = -0.125;
  EXPECT_DOUBLE_EQ(Spdofc(-0.375, 1.0, 1.5, sw, x, dz), 1.125);  // e = -s: linear (the discontinuity)
  EXPECT_EQ(Spdofc(Below(-0.375), 1.0, 1.5, sw, x, dz), 1.5);    // e just below -s: SPD02
  EXPECT_EQ(Spdofc(-0.125, 1.0, 1.5, sw, x, dz), 1.0);           // on station
}

// ---------------------------------------------------------------------------------------
// SWCL and Table III-5

TEST(Swcl, ReplenishmentCaseV36) {
  // SWCL(1.0, 1.5) = 0.72689 (V36): dS = 0.5 gives 0.7268880625 exactly in decimal.
  EXPECT_NEAR(Swcl(1.0, 1.5), 0.72689, 5e-6);
  EXPECT_NEAR(Swcl(1.0, 1.5), 0.7268880625, 1e-14);
  // The switching distance of the thesis runs: SW*dS = 0.36344 L (191.8 ft) ahead of alongside.
  EXPECT_NEAR(Swcl(1.0, 1.5) * 0.5, 0.36344403125, 1e-14);
}

TEST(Swcl, TableIII5FifthOrderCoefficients) {
  // Table III-5, degree 5, powers 5..0 (seed line 1474) = the listing's constants (5216-5217).
  const double row[6] = {-2.24869, 6.93243, -8.04233, 4.08065, -0.409977, 0.554};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(kTableIII5[4][i], row[i]) << "power " << 5 - i;
  EXPECT_EQ(kTableIII5Sse[4], 6.5732e-5);
  // SWCL is that polynomial, and depends on dS only (Table III-4 check points, V33).
  for (int i = 0; i <= 90; ++i) {
    const double ds = 0.1 + 0.01 * i;
    EXPECT_NEAR(Swcl(1.0, 1.0 + ds), SwitchingCurve(5, ds), 1e-13) << "dS = " << ds;
  }
  EXPECT_NEAR(Swcl(1.1, 1.5), Swcl(1.0, 1.4), 1e-13);
  EXPECT_NEAR(Swcl(0.0, 0.0), 0.554, 1e-15);
  EXPECT_TRUE(std::isnan(SwitchingCurve(6, 0.5)));
}

TEST(Swcl, TableIII5IsTheLeastSquaresFitOfTableIII4) {
  // V34: fit SW (Table III-4 "initial curve points", seed lines 1429-1438) on dS = 0.1..1.0.
  const double sw[10] = {.545, .585, .626, .683, .729, .763, .7936, .82, .85, .865};
  for (int deg = 1; deg <= 5; ++deg) {
    Eigen::MatrixXd A(10, deg + 1);
    Eigen::VectorXd y(10);
    for (int i = 0; i < 10; ++i) {
      const double x = 0.1 * (i + 1);
      for (int j = 0; j <= deg; ++j) A(i, j) = std::pow(x, deg - j);  // powers deg..0
      y(i) = sw[i];
    }
    const Eigen::VectorXd c = A.colPivHouseholderQr().solve(y);
    const double sse = (A * c - y).squaredNorm();
    // Printed to 6 significant digits and the constant term to 3 decimals (digest 5.6). In
    // double precision the fit reproduces degrees 1-4 to the printed digits (the worst is
    // degree 4, power 1: 0.1201123 vs 0.120113, 6.0e-6 relative); the ill-conditioned
    // degree-5 fit agrees to 5 significant digits only (1.2e-5 to 2.1e-5 relative, e.g.
    // -2.248718 vs -2.24869), presumably the 1976 machine's shorter arithmetic. Hence 2.5e-5.
    for (int j = 0; j < deg; ++j) {
      const double printed = kTableIII5[deg - 1][5 - deg + j];
      EXPECT_NEAR(c(j), printed, 2.5e-5 * std::fabs(printed)) << "degree " << deg << " power " << deg - j;
    }
    EXPECT_NEAR(c(deg), kTableIII5[deg - 1][5], 5e-4) << "degree " << deg << " constant";
    std::ostringstream os;
    os.precision(7);
    for (int j = 0; j <= deg; ++j) os << (j ? " " : "") << c(j);
    ::testing::Test::RecordProperty("fit_degree_" + std::to_string(deg),
                                    os.str() + " sse " + std::to_string(sse));
    EXPECT_NEAR(sse, kTableIII5Sse[deg - 1], 6e-5 * kTableIII5Sse[deg - 1]) << "degree " << deg;
  }
}

// ---------------------------------------------------------------------------------------
// V31: the dead zone is +-0.001 L = +-0.53 ft (seed line 1391).

TEST(DeadZone, V31InFeet) {
  EXPECT_EQ(kDeadZoneL, 0.001);
  EXPECT_NEAR(kDeadZoneL * kL, 0.53, 0.005);  // 0.5278 ft, printed as 0.53
  EXPECT_EQ(kSpdctrThresholdL, 1.0);
}

}  // namespace
