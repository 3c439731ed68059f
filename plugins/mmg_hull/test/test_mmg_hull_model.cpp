// Tests of the MMG hull model (plugins/mmg_hull), KVLCC2 L7 data of
// ../shared/data/mmg-kvlcc2.md. Reference numbers ("python") were computed independently
// with python3 (plain float64 arithmetic on the digest's formulas) and are written here as
// literals; each step below repeats the arithmetic so that it can be checked by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "mmg_hull_model.hpp"

namespace mmg = helmsman::mmg;

namespace {

// Relative tolerance for hand-vs-function comparisons: both sides are float64 evaluations
// of the same formulas in a different order, so they agree to ~1e-15 relative; the python
// literals carry 16-17 significant digits. 1e-12 leaves three orders of margin for the
// different summation order and pow() vs repeated multiplication.
constexpr double kRel = 1e-12;
void ExpectRel(double got, double want, const char* what) {
  EXPECT_NEAR(got, want, kRel * std::fabs(want) + 1e-300) << what;
}

// The stated state of all hand calculations.
constexpr double kU = 1.1, kV = -0.05, kR = 0.02;  // u [m/s], v_m [m/s], r [rad/s]

}  // namespace

TEST(MmgHull, MassesAndMassMatrixByHand) {
  const mmg::HullParams p;
  const mmg::HullMasses h = mmg::Masses(p);
  // m = rho nabla = 1025 * 3.27 = 3351.75 kg
  ExpectRel(h.m, 3351.75, "m");
  // (1/2) rho L^2 d = 0.5 * 1025 * 49 * 0.46 = 11551.75 kg
  const double s = 0.5 * 1025.0 * 49.0 * 0.46;
  ExpectRel(s, 11551.75, "mass scale");
  ExpectRel(h.m_x, 0.022 * 11551.75, "m_x");         // = 254.1385 kg
  ExpectRel(h.m_y, 0.223 * 11551.75, "m_y");         // = 2576.04025 kg
  ExpectRel(h.J_z, 0.011 * 11551.75 * 49.0, "J_z");  // = 6226.39325 kg m^2
  ExpectRel(h.I_zG, 3351.75 * 1.75 * 1.75, "I_zG");  // m (0.25 L)^2 = 10264.734375 kg m^2
  // m' = m / ((1/2) rho L^2 d) = 0.29015 (the paper's m' = 0.29)
  EXPECT_NEAR(h.m / s, 0.2902, 1e-4);

  const Eigen::Matrix3d M = mmg::MassMatrix(p);
  ExpectRel(M(0, 0), 3351.75 + 254.1385, "M00");    // m + m_x = 3605.8885
  ExpectRel(M(1, 1), 3351.75 + 2576.04025, "M11");  // m + m_y = 5927.79025
  ExpectRel(M(1, 2), 0.25 * 3351.75, "M12");        // x_G m = 837.9375
  ExpectRel(M(2, 1), 0.25 * 3351.75, "M21");
  // I_zG + x_G^2 m + J_z = 10264.734375 + 209.484375 + 6226.39325 = 16700.612
  ExpectRel(M(2, 2), 10264.734375 + 0.0625 * 3351.75 + 6226.39325, "M22");
  EXPECT_EQ(M(0, 1), 0.0);
  EXPECT_EQ(M(0, 2), 0.0);
  EXPECT_EQ(M(1, 0), 0.0);
  EXPECT_EQ(M(2, 0), 0.0);

  mmg::HullParams q;
  q.I_zG = 12345.0;  // settable
  EXPECT_EQ(mmg::Masses(q).I_zG, 12345.0);
}

TEST(MmgHull, ForcesByHand) {
  // U = sqrt(1.1^2 + 0.05^2) = sqrt(1.2125) = 1.101135777277262 m/s
  const double U = std::sqrt(1.1 * 1.1 + 0.05 * 0.05);
  ExpectRel(U, 1.101135777277262, "U");
  // v' = v_m / U = -0.05 / 1.101135777277262 = -0.04540766091864998
  const double vp = -0.04540766091864998;
  ExpectRel(kV / U, vp, "v'");
  // r' = r L / U = 0.14 / 1.101135777277262 = 0.12714145057221996
  const double rp = 0.12714145057221996;
  ExpectRel(kR * 7.0 / U, rp, "r'");
  // Monomials (python): v'^2 = 0.0020618556701030924, v'r' = -0.00577319587628866,
  // r'^2 = 0.01616494845360825, v'^3 = -9.362404313123706e-05, v'^4 = 4.2512488043362726e-06,
  // v'^2 r' = 0.00026214732076746376, v' r'^2 = -0.0007340124981488987,
  // r'^3 = 0.0020552349948169167.
  // X_H' = -0.022 - 0.040 v'^2 + 0.002 v'r' + 0.011 r'^2 + 0.771 v'^4
  //      = -0.022 - 8.24742268041237e-05 - 1.154639175257732e-05
  //        + 0.00017781443298969075 + 3.2777128281432662e-06
  const double XHp =
      -0.022 - 8.24742268041237e-05 - 1.154639175257732e-05 + 0.00017781443298969075 + 3.2777128281432662e-06;
  ExpectRel(XHp, -0.021912928472738864, "X_H'");
  // Y_H' = -0.315 v' + 0.083 r' - 1.607 v'^3 + 0.379 v'^2 r' - 0.391 v' r'^2 + 0.008 r'^3
  const double YHp = 0.014303413189374743 + 0.010552740397494258 + 0.00015045383731189795 +
                     9.935383457086876e-05 + 0.0002869988867762194 + 1.6441879958535333e-05;
  ExpectRel(YHp, 0.02540940202548652, "Y_H'");
  // N_H' = -0.137 v' - 0.049 r' - 0.030 v'^3 - 0.294 v'^2 r' + 0.055 v' r'^2 - 0.013 r'^3
  const double NHp = 0.0062208495458550474 - 0.006229931078038778 + 2.808721293937112e-06 -
                     7.707131230563435e-05 - 4.037068739818943e-05 - 2.6718054932619916e-05;
  ExpectRel(NHp, -0.000150432865526237, "N_H'");
  // (1/2) rho L d U^2 = 0.5 * 1025 * 7 * 0.46 * 1.2125 = 2000.928125 N
  const double qF = 0.5 * 1025.0 * 7.0 * 0.46 * 1.2125;
  ExpectRel(qF, 2000.928125, "qF");
  // (1/2) rho L^2 d U^2 = 7 * 2000.928125 = 14006.496875 N m
  const double qN = 7.0 * qF;
  // X_H = -43.846194882216494 N, Y_H = 50.84238715222795 N, N_H = -2.1070374608905342 N m
  const mmg::HullForcesResult f = mmg::HullForces(mmg::HullParams{}, kU, kV, kR);
  ExpectRel(f.X_H, qF * XHp, "X_H");
  ExpectRel(f.Y_H, qF * YHp, "Y_H");
  ExpectRel(f.N_H, qN * NHp, "N_H");
  ExpectRel(f.X_H, -43.846194882216494, "X_H python");
  ExpectRel(f.Y_H, 50.84238715222795, "Y_H python");
  ExpectRel(f.N_H, -2.1070374608905342, "N_H python");
}

TEST(MmgHull, ZeroSpeedGivesZeros) {
  const mmg::HullForcesResult f = mmg::HullForces(mmg::HullParams{}, 0.0, 0.0, 0.3);
  EXPECT_EQ(f.X_H, 0.0);
  EXPECT_EQ(f.Y_H, 0.0);
  EXPECT_EQ(f.N_H, 0.0);
  EXPECT_TRUE(mmg::HullForcesJacobian(mmg::HullParams{}, 0.0, 0.0, 0.3).isZero());
  // Straight run: only the resistance, X_H = -R_0' (1/2) rho L d U^2.
  const mmg::HullForcesResult s = mmg::HullForces(mmg::HullParams{}, 1.179, 0.0, 0.0);
  ExpectRel(s.X_H, -0.022 * 0.5 * 1025.0 * 7.0 * 0.46 * 1.179 * 1.179, "X_H straight");
  EXPECT_EQ(s.Y_H, 0.0);
  EXPECT_EQ(s.N_H, 0.0);
}

TEST(MmgHull, AccelerationsByHand) {
  const mmg::HullParams p;
  // Totals at the stated state (hull forces above, plus python propeller/rudder values):
  // X = X_H + X_P + X_R = -43.846194882216494 + 31.887174937946707 - 0.9574863739120102
  // Y = Y_H + Y_R = 50.84238715222795 - 11.6221691437966
  // N = N_H + N_R = -2.1070374608905342 + 39.98111225728058
  const double X = -43.846194882216494 + 31.887174937946707 - 0.9574863739120102;
  const double Y = 50.84238715222795 - 11.6221691437966;
  const double N = -2.1070374608905342 + 39.98111225728058;
  // Right-hand sides with the velocity terms moved over:
  // b_X = X + (m + m_y) v_m r + x_G m r^2 = X + 5927.79025 * (-0.001) + 837.9375 * 0.0004
  const double bX = X + 5927.79025 * (-0.05 * 0.02) + 837.9375 * 0.0004;
  ExpectRel(bX, -18.509121568181797, "b_X");
  // b_Y = Y - (m + m_x) u r = Y - 3605.8885 * 0.022
  const double bY = Y - 3605.8885 * 0.022;
  ExpectRel(bY, -40.109328991568674, "b_Y");
  // b_N = N - x_G m u r = N - 837.9375 * 0.022
  const double bN = N - 837.9375 * 0.022;
  ExpectRel(bN, 19.439449796390047, "b_N");
  // du/dt = b_X / (m + m_x) = -18.5091.. / 3605.8885 = -0.005133026594744069
  // 2x2 sway/yaw block [[5927.79025, 837.9375], [837.9375, 16700.612]]:
  // det = 5927.79025 * 16700.612 - 837.9375^2
  const double m22 = 10264.734375 + 209.484375 + 6226.39325;
  const double det = 5927.79025 * m22 - 837.9375 * 837.9375;
  const double dv = (m22 * bY - 837.9375 * bN) / det;         // = -0.006980368242841438
  const double dr = (5927.79025 * bN - 837.9375 * bY) / det;  // = 0.0015142296648096485
  ExpectRel(dv, -0.006980368242841438, "dv hand");
  ExpectRel(dr, 0.0015142296648096485, "dr hand");
  const Eigen::Vector3d a = mmg::Accelerations(p, kU, kV, kR, X, Y, N);
  // LDLT solve vs Cramer's rule: agreement ~1e-15 relative; 1e-12 as above.
  ExpectRel(a(0), bX / 3605.8885, "du/dt");
  ExpectRel(a(0), -0.005133026594744069, "du/dt python");
  ExpectRel(a(1), dv, "dv/dt");
  ExpectRel(a(2), dr, "dr/dt");
  // And the motion equations themselves hold (residuals, N and N m; scale ~ 50 N).
  const mmg::HullMasses h = mmg::Masses(p);
  EXPECT_NEAR((h.m + h.m_x) * a(0) - (h.m + h.m_y) * kV * kR - p.x_G * h.m * kR * kR, X, 1e-11);
  EXPECT_NEAR((h.m + h.m_y) * a(1) + (h.m + h.m_x) * kU * kR + p.x_G * h.m * a(2), Y, 1e-11);
  EXPECT_NEAR((h.I_zG + p.x_G * p.x_G * h.m + h.J_z) * a(2) + p.x_G * h.m * (a(1) + kU * kR), N, 1e-11);
}

// Analytic Jacobian vs central finite differences.
// Step h = 1e-5 (m/s or rad/s). Truncation error h^2/6 |f'''|: the third derivatives are at
// most ~1e4 in these units at the states below (v'^4/U^2-type terms at low U), giving
// < 2e-7; rounding error ~ eps |f| / h = 2.2e-16 * 1e2 / 1e-5 = 2e-9. Tolerance
// 1e-6 (1 + |J_ij|) covers both with margin, while a wrong term (e.g. a missed dU/dv) would
// be off by O(|J_ij|) ~ 10-1000.
TEST(MmgHull, JacobianMatchesCentralDifferences) {
  const mmg::HullParams p;
  const double states[][3] = {{1.1, -0.05, 0.02}, {1.179, 0.0, 0.0}, {0.8, 0.3, -0.1},
                              {0.5, -0.4, 0.15},  {1.0, 0.2, 0.05},  {0.2, 0.1, -0.03}};
  const double h = 1e-5;
  for (const auto& s : states) {
    const Eigen::Matrix3d J = mmg::HullForcesJacobian(p, s[0], s[1], s[2]);
    for (int j = 0; j < 3; ++j) {
      double xp[3] = {s[0], s[1], s[2]}, xm[3] = {s[0], s[1], s[2]};
      xp[j] += h;
      xm[j] -= h;
      const mmg::HullForcesResult fp = mmg::HullForces(p, xp[0], xp[1], xp[2]);
      const mmg::HullForcesResult fm = mmg::HullForces(p, xm[0], xm[1], xm[2]);
      const double fd[3] = {(fp.X_H - fm.X_H) / (2 * h), (fp.Y_H - fm.Y_H) / (2 * h),
                            (fp.N_H - fm.N_H) / (2 * h)};
      for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(J(i, j), fd[i], 1e-6 * (1.0 + std::fabs(J(i, j))))
            << "state (" << s[0] << ", " << s[1] << ", " << s[2] << ") d F" << i << " / d x" << j;
    }
  }
  // One entry by hand at straight run: dX_H/du = -2 R_0' (1/2) rho L d u
  // = -2 * 0.022 * 1650.25 * 1.179 = -85.6083690 N s/m (1650.25 = 0.5*1025*7*0.46).
  const Eigen::Matrix3d J0 = mmg::HullForcesJacobian(p, 1.179, 0.0, 0.0);
  ExpectRel(J0(0, 0), -2.0 * 0.022 * 1650.25 * 1.179, "dX/du straight");
  // dY_H/dv = Y_v' (1/2) rho L d U, dN_H/dr = N_r' (1/2) rho L^3 d U at straight run.
  ExpectRel(J0(1, 1), -0.315 * 1650.25 * 1.179, "dY/dv straight");
  ExpectRel(J0(2, 2), -0.049 * 1650.25 * 49.0 * 1.179, "dN/dr straight");
}
