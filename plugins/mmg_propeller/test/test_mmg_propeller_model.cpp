// Tests of the MMG propeller model (plugins/mmg_propeller), KVLCC2 L7 data of
// ../shared/data/mmg-kvlcc2.md. Literals marked "python" were computed independently with
// python3 (float64) from the digest's formulas.
#include <gtest/gtest.h>

#include <cmath>

#include "mmg_propeller_model.hpp"

namespace mmg = helmsman::mmg;

namespace {

// Same formulas in float64, different evaluation order (and T via rho D^2 [...]): agreement
// ~1e-15 relative; 1e-12 leaves margin.
constexpr double kRel = 1e-12;
void ExpectRel(double got, double want, const char* what) {
  EXPECT_NEAR(got, want, kRel * std::fabs(want) + 1e-300) << what;
}

}  // namespace

// State: u = 1.1 m/s, v_m = -0.05 m/s, r = 0.02 rad/s, n_P = 10 rps.
TEST(MmgPropeller, StateByHand) {
  // U = sqrt(1.2125) = 1.101135777277262; r' = r L / U = 0.14 / U = 0.12714145057221996
  const double rp = 0.12714145057221996;
  // beta = atan2(0.05, 1.1) = 0.04542327942157701 rad
  const double beta = std::atan2(0.05, 1.1);
  ExpectRel(beta, 0.04542327942157701, "beta");
  // beta_P = beta - x_P' r' = 0.04542327942157701 + 0.48 * 0.12714145057221996
  //        = 0.10645117569624259 rad  (> 0, so C_2 = 1.6)
  const double betaP = 0.04542327942157701 + 0.48 * rp;
  ExpectRel(betaP, 0.10645117569624259, "beta_P");
  // exp(-C_1 |beta_P|) = exp(-0.21290235139248518) = 0.8082350563910532
  const double e = std::exp(-2.0 * 0.10645117569624259);
  ExpectRel(e, 0.8082350563910532, "exp");
  // 1 - w_P = 0.6 * [1 + (1 - 0.8082350563910532) * 0.6] = 0.6690353796992208
  const double omw = 0.6 * (1.0 + (1.0 - 0.8082350563910532) * 0.6);
  ExpectRel(omw, 0.6690353796992208, "1-w_P");
  // J_P = u (1 - w_P) / (n D) = 1.1 * 0.6690353796992208 / 2.16 = 0.3407124618838624
  const double J = 1.1 * 0.6690353796992208 / 2.16;
  ExpectRel(J, 0.3407124618838624, "J_P");
  // K_T = 0.2931 - 0.2753 J - 0.1385 J^2 = 0.18322408928028242
  const double KT = 0.2931 - 0.2753 * J - 0.1385 * J * J;
  ExpectRel(KT, 0.18322408928028242, "K_T");
  // T = rho n^2 D^4 K_T = 1025 * 100 * 0.216^4 * K_T = 223.1176... * K_T = 40.880993510188084 N
  const double T = 1025.0 * 100.0 * std::pow(0.216, 4) * KT;
  ExpectRel(T, 40.880993510188084, "T");
  // X_P = (1 - t_P) T = 0.78 * T = 31.887174937946707 N
  const double XP = 0.78 * T;

  const mmg::PropellerStateResult s = mmg::PropellerState(mmg::PropellerParams{}, 1.1, -0.05, 0.02, 10.0);
  ExpectRel(s.beta_P, betaP, "beta_P fn");
  ExpectRel(s.w_P, 1.0 - omw, "w_P fn");
  ExpectRel(s.J_P, J, "J_P fn");
  ExpectRel(s.K_T, KT, "K_T fn");
  ExpectRel(s.T, T, "T fn");
  ExpectRel(s.X_P, XP, "X_P fn");
  ExpectRel(s.X_P, 31.887174937946707, "X_P python");
}

// The wake is asymmetric: beta_P <= 0 uses C_2 = 1.1 (the digest; open codes that use one
// C_2 for both signs are wrong here).
TEST(MmgPropeller, NegativeBetaPBranch) {
  // u = 1.1, v_m = +0.1, r = 0: beta = atan2(-0.1, 1.1) = -0.09065988720074511 = beta_P
  // 1 - w_P = 0.6 [1 + (1 - exp(-2 * 0.09065988720074511)) * 0.1] = 0.6099498857827976
  const mmg::PropellerStateResult s = mmg::PropellerState(mmg::PropellerParams{}, 1.1, 0.1, 0.0, 10.0);
  ExpectRel(s.beta_P, -0.09065988720074511, "beta_P");
  ExpectRel(1.0 - s.w_P, 0.6099498857827976, "1-w_P");
  // Straight run: w_P = w_P0 exactly.
  EXPECT_EQ(mmg::PropellerState(mmg::PropellerParams{}, 1.179, 0.0, 0.0, 12.0).w_P, 1.0 - (1.0 - 0.40));
}

TEST(MmgPropeller, ZeroRpsAndZeroSpeedAreFinite) {
  const mmg::PropellerParams p;
  // n_P = 0: documented values J_P = K_T = T = X_P = 0.
  const mmg::PropellerStateResult a = mmg::PropellerState(p, 1.179, 0.02, 0.01, 0.0);
  EXPECT_EQ(a.J_P, 0.0);
  EXPECT_EQ(a.K_T, 0.0);
  EXPECT_EQ(a.T, 0.0);
  EXPECT_EQ(a.X_P, 0.0);
  EXPECT_TRUE(std::isfinite(a.w_P));
  // u = v = 0 with rotation: beta_P = 0, bollard thrust rho n^2 D^4 k0.
  const mmg::PropellerStateResult b = mmg::PropellerState(p, 0.0, 0.0, 0.05, 10.0);
  EXPECT_EQ(b.beta_P, 0.0);
  EXPECT_EQ(b.J_P, 0.0);
  ExpectRel(b.T, 1025.0 * 100.0 * std::pow(0.216, 4) * 0.2931, "bollard T");
  // Everything zero, and a tiny n_P (J_P huge, T -> rho D^2 k2 u_P^2): finite.
  for (const mmg::PropellerStateResult& s :
       {mmg::PropellerState(p, 0.0, 0.0, 0.0, 0.0), mmg::PropellerState(p, 1.0, 0.0, 0.0, 1e-300),
        mmg::PropellerState(p, 1e-300, 0.0, 1.0, 5.0), mmg::PropellerState(p, -0.5, 0.3, -0.2, 3.0)}) {
    EXPECT_TRUE(std::isfinite(s.beta_P) && std::isfinite(s.w_P) && std::isfinite(s.T) &&
                std::isfinite(s.X_P));
  }
}

// dX_P/du and dX_P/dn_P. At straight run w_P = w_P0 is constant, so
//   X_P = (1 - t_P) rho D^4 [k0 n^2 + k1 n u (1-w_P0)/D + k2 u^2 (1-w_P0)^2 / D^2]
//   dX_P/du   = (1 - t_P) rho D^3 (1-w_P0) [k1 n + 2 k2 u (1-w_P0)/D]
//   dX_P/dn_P = (1 - t_P) rho D^4 [2 k0 n + k1 u (1-w_P0)/D]
// At u = 1.179, n = 11.85159031587916 (the approach point): python gives
// dX_P/du = -20.15851180634043 N s/m, dX_P/dn = 10.521723173606436 N s.
// Central differences with h = 1e-5: X_P is quadratic in (u, n) here, so the truncation
// error is zero; rounding ~ eps |X_P| / h = 2.2e-16 * 50 / 1e-5 ~ 1e-9. Tolerance 1e-7.
TEST(MmgPropeller, DerivativesAtStraightRun) {
  const mmg::PropellerParams p;
  const double u = 1.179, n = 11.85159031587916, h = 1e-5;
  const double c = 0.78 * 1025.0, D = 0.216, a = 0.6;
  const double dXdu = c * D * D * D * a * (-0.2753 * n + 2.0 * -0.1385 * u * a / D);
  const double dXdn = c * std::pow(D, 4) * (2.0 * 0.2931 * n + -0.2753 * u * a / D);
  ExpectRel(dXdu, -20.15851180634043, "dX_P/du hand");
  ExpectRel(dXdn, 10.521723173606436, "dX_P/dn hand");
  auto XP = [&](double uu, double nn) { return mmg::PropellerState(p, uu, 0.0, 0.0, nn).X_P; };
  EXPECT_NEAR((XP(u + h, n) - XP(u - h, n)) / (2 * h), dXdu, 1e-7);
  EXPECT_NEAR((XP(u, n + h) - XP(u, n - h)) / (2 * h), dXdn, 1e-7);
  // Off straight run (beta_P = 0.106 > 0, smooth branch) the u-derivative includes the wake
  // change through beta_P(u); check central differences converge (h and h/2 agree to the
  // O(h^2) truncation, here < 1e-6 N s/m).
  auto XPg = [&](double uu) { return mmg::PropellerState(p, uu, -0.05, 0.02, 10.0).X_P; };
  const double d1 = (XPg(1.1 + 1e-4) - XPg(1.1 - 1e-4)) / 2e-4;
  const double d2 = (XPg(1.1 + 5e-5) - XPg(1.1 - 5e-5)) / 1e-4;
  EXPECT_NEAR(d1, d2, 1e-6);
}
