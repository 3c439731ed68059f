// Tests of the MMG rudder model and steering machine (plugins/mmg_rudder), KVLCC2 L7 data
// of ../shared/data/mmg-kvlcc2.md, and the straight-run balance of hull + propeller +
// rudder (so this test also compiles plugins/mmg_hull and plugins/mmg_propeller).
// Literals marked "python" were computed independently with python3 (float64) from the
// digest's formulas.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "mmg_hull_model.hpp"
#include "mmg_propeller_model.hpp"
#include "mmg_rudder_model.hpp"

namespace mmg = helmsman::mmg;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// Same formulas in float64, different evaluation order: ~1e-15 relative; 1e-12 with margin.
constexpr double kRel = 1e-12;
void ExpectRel(double got, double want, const char* what) {
  EXPECT_NEAR(got, want, kRel * std::fabs(want) + 1e-300) << what;
}

}  // namespace

// State: u = 1.1 m/s, v_m = -0.05 m/s, r = 0.02 rad/s, delta = 10 deg, n_P = 10 rps.
// Propeller values from test_mmg_propeller_model.cpp: w_P = 1 - 0.6690353796992208,
// J_P = 0.3407124618838624, K_T = 0.18322408928028242.
TEST(MmgRudder, ForcesByHand) {
  const double omw = 0.6690353796992208, J = 0.3407124618838624, KT = 0.18322408928028242;
  // eta = D_P / H_R = 0.216 / 0.345 = 0.6260869565217392
  const double eta = 0.216 / 0.345;
  ExpectRel(eta, 0.6260869565217392, "eta");
  // sqrt(1 + 8 K_T / (pi J^2)) = sqrt(1 + 1.4657927 / 0.3646913) = 2.240371636600137
  const double s = std::sqrt(1.0 + 8.0 * KT / (kPi * J * J));
  ExpectRel(s, 2.240371636600137, "race sqrt");
  // eta {1 + 0.5 (s - 1)}^2 + (1 - eta) = 0.62608696 * 1.62018582^2 + 0.37391304
  //   = 2.0173926102529367
  const double inner = eta * std::pow(1.0 + 0.5 * (2.240371636600137 - 1.0), 2) + (1.0 - eta);
  ExpectRel(inner, 2.0173926102529367, "inner");
  // u_R = epsilon u (1 - w_P) sqrt(inner) = 1.09 * 1.1 * 0.66903538 * 1.42034947
  //     = 1.139366590428172 m/s
  const double uR = 1.09 * 1.1 * omw * std::sqrt(2.0173926102529367);
  ExpectRel(uR, 1.139366590428172, "u_R");
  // beta_R = beta - l_R' r' = 0.04542327942157701 + 0.71 * 0.12714145057221996
  //        = 0.13569370932785318 rad  (> 0, so gamma_R = 0.640)
  const double betaR = 0.04542327942157701 + 0.71 * 0.12714145057221996;
  ExpectRel(betaR, 0.13569370932785318, "beta_R");
  // v_R = U gamma_R beta_R = 1.101135777277262 * 0.640 * 0.13569370932785318
  //     = 0.09562700677911072 m/s
  const double vR = 1.101135777277262 * 0.640 * 0.13569370932785318;
  ExpectRel(vR, 0.09562700677911072, "v_R");
  // U_R = sqrt(u_R^2 + v_R^2) = 1.1433725341328826 m/s
  const double UR = std::sqrt(uR * uR + vR * vR);
  ExpectRel(UR, 1.1433725341328826, "U_R");
  // alpha_R = delta - atan(v_R / u_R) = 0.17453293 - 0.08373373 = 0.09079919806787319 rad
  const double aR = 10.0 * kDeg - std::atan(vR / uR);
  ExpectRel(aR, 0.09079919806787319, "alpha_R");
  // F_N = 0.5 * 1025 * 0.0539 * U_R^2 * 2.747 * sin(alpha_R) = 8.995015119244231 N
  const double FN = 0.5 * 1025.0 * 0.0539 * UR * UR * 2.747 * std::sin(aR);
  ExpectRel(FN, 8.995015119244231, "F_N");
  // X_R = -(1 - 0.387) F_N sin(10 deg) = -0.613 * 8.995 * 0.173648 = -0.9574863739120102 N
  ExpectRel(-0.613 * FN * std::sin(10.0 * kDeg), -0.9574863739120102, "X_R hand");
  // Y_R = -(1 + 0.312) F_N cos(10 deg) = -1.312 * 8.995 * 0.984808 = -11.6221691437966 N
  ExpectRel(-1.312 * FN * std::cos(10.0 * kDeg), -11.6221691437966, "Y_R hand");
  // x_R + a_H x_H = -0.5 * 7 + 0.312 * (-0.464 * 7) = -3.5 - 1.013376 = -4.513376 m
  // N_R = +4.513376 F_N cos(10 deg) = 39.98111225728058 N m
  ExpectRel(4.513376 * FN * std::cos(10.0 * kDeg), 39.98111225728058, "N_R hand");

  const mmg::RudderForcesResult f =
      mmg::RudderForces(mmg::RudderParams{}, 1.1, -0.05, 0.02, 10.0 * kDeg, 1.0 - omw, J, KT);
  ExpectRel(f.u_R, uR, "u_R fn");
  ExpectRel(f.beta_R, betaR, "beta_R fn");
  ExpectRel(f.v_R, vR, "v_R fn");
  ExpectRel(f.U_R, UR, "U_R fn");
  ExpectRel(f.alpha_R, aR, "alpha_R fn");
  ExpectRel(f.F_N, FN, "F_N fn");
  ExpectRel(f.X_R, -0.9574863739120102, "X_R fn");
  ExpectRel(f.Y_R, -11.6221691437966, "Y_R fn");
  ExpectRel(f.N_R, 39.98111225728058, "N_R fn");

  // The J-free form gives the same numbers (n_P = 10 rps).
  const mmg::RudderForcesResult g =
      mmg::RudderForcesFromRps(mmg::RudderParams{}, 1.1, -0.05, 0.02, 10.0 * kDeg, 1.0 - omw, 10.0, KT);
  ExpectRel(g.u_R, uR, "u_R rps form");
  ExpectRel(g.N_R, f.N_R, "N_R rps form");
}

// The digest's sign check: delta = +10 deg at straight run gives N_R > 0 (starboard turn)
// and Y_R < 0. With these formulas it does: x_R + a_H x_H = -4.513376 m < 0 and
// F_N > 0 (alpha_R = delta), so N_R = +4.513376 F_N cos(delta) > 0. No sign flip needed.
TEST(MmgRudder, PositiveRudderTurnsToStarboard) {
  const mmg::PropellerParams pp;
  const mmg::PropellerStateResult ps = mmg::PropellerState(pp, 1.1, 0.0, 0.0, 10.0);
  // Straight run, n = 10: J = 0.66 / 2.16 = 0.3055555555555555, K_T = 0.19604961419753092,
  // u_R = 1.0940034062999633, F_N = 15.77062382903532 N, N_R = 70.09738986730939 N m (python)
  const mmg::RudderForcesResult f =
      mmg::RudderForces(mmg::RudderParams{}, 1.1, 0.0, 0.0, 10.0 * kDeg, ps.w_P, ps.J_P, ps.K_T);
  ExpectRel(ps.K_T, 0.19604961419753092, "K_T");
  ExpectRel(f.u_R, 1.0940034062999633, "u_R");
  EXPECT_EQ(f.v_R, 0.0);
  ExpectRel(f.alpha_R, 10.0 * kDeg, "alpha_R = delta");
  ExpectRel(f.F_N, 15.77062382903532, "F_N");
  ExpectRel(f.N_R, 70.09738986730939, "N_R");
  EXPECT_GT(f.N_R, 0.0);
  EXPECT_LT(f.Y_R, 0.0);
  EXPECT_LT(f.X_R, 0.0);
  // Mirror: -10 deg gives exactly the opposite Y_R, N_R at straight run.
  const mmg::RudderForcesResult m =
      mmg::RudderForces(mmg::RudderParams{}, 1.1, 0.0, 0.0, -10.0 * kDeg, ps.w_P, ps.J_P, ps.K_T);
  EXPECT_DOUBLE_EQ(m.N_R, -f.N_R);
  EXPECT_DOUBLE_EQ(m.Y_R, -f.Y_R);
  EXPECT_DOUBLE_EQ(m.X_R, f.X_R);
}

// Negative branch: beta_R <= 0 uses gamma_R = 0.395 (u = 1.1, v_m = +0.1, r = 0:
// beta_R = beta = -0.09065988720074511, U = sqrt(1.22) -> v_R = 0.395 U beta_R).
TEST(MmgRudder, NegativeBetaRBranch) {
  const mmg::RudderForcesResult f =
      mmg::RudderForces(mmg::RudderParams{}, 1.1, 0.1, 0.0, 0.0, 0.39, 0.3, 0.19);
  ExpectRel(f.beta_R, -0.09065988720074511, "beta_R");
  ExpectRel(f.v_R, 0.395 * std::sqrt(1.22) * -0.09065988720074511, "v_R");
}

// J_P -> 0 handling (documented in the header): J_P == 0 means "propeller stopped",
// race factor 1, so u_R = epsilon u (1 - w_P); the rps form agrees at n_P = 0 and stays
// meaningful at u = 0 (bollard); nothing is NaN.
TEST(MmgRudder, StoppedPropellerAndZeroSpeed) {
  const mmg::RudderParams p;
  const mmg::PropellerParams pp;
  const mmg::PropellerStateResult s0 = mmg::PropellerState(pp, 1.0, 0.0, 0.0, 0.0);
  const mmg::RudderForcesResult a = mmg::RudderForces(p, 1.0, 0.0, 0.0, 20.0 * kDeg, s0.w_P, s0.J_P, s0.K_T);
  ExpectRel(a.u_R, 1.09 * 1.0 * 0.6, "u_R stopped");
  const mmg::RudderForcesResult b =
      mmg::RudderForcesFromRps(p, 1.0, 0.0, 0.0, 20.0 * kDeg, s0.w_P, 0.0, s0.K_T);
  ExpectRel(b.u_R, a.u_R, "rps form stopped");
  // Bollard: u = 0, n = 10: u_R = 1.09 sqrt(eta) * 0.5 * sqrt(8 * 0.2931 / pi) * 2.16
  const mmg::PropellerStateResult sb = mmg::PropellerState(pp, 0.0, 0.0, 0.0, 10.0);
  const mmg::RudderForcesResult c =
      mmg::RudderForcesFromRps(p, 0.0, 0.0, 0.0, 20.0 * kDeg, sb.w_P, 10.0, sb.K_T);
  ExpectRel(c.u_R, 1.09 * std::sqrt(0.216 / 0.345) * 0.5 * std::sqrt(8 * 0.2931 / kPi) * 2.16, "bollard u_R");
  EXPECT_GT(c.N_R, 0.0);
  // Approach to J -> 0 at fixed u (n -> infinity): u_R grows like n, never NaN.
  double prev = 0.0;
  for (double n : {10.0, 100.0, 1e4, 1e8}) {
    const mmg::PropellerStateResult s = mmg::PropellerState(pp, 1.0, 0.0, 0.0, n);
    const mmg::RudderForcesResult f = mmg::RudderForces(p, 1.0, 0.0, 0.0, 0.1, s.w_P, s.J_P, s.K_T);
    const mmg::RudderForcesResult g = mmg::RudderForcesFromRps(p, 1.0, 0.0, 0.0, 0.1, s.w_P, n, s.K_T);
    EXPECT_TRUE(std::isfinite(f.N_R) && std::isfinite(g.N_R));
    EXPECT_NEAR(f.u_R, g.u_R, 1e-12 * g.u_R);
    EXPECT_GT(f.u_R, prev);
    prev = f.u_R;
  }
  // All-zero and odd states: finite everywhere.
  for (const mmg::RudderForcesResult& f :
       {mmg::RudderForces(p, 0.0, 0.0, 0.0, 0.0, 0.4, 0.0, 0.0),
        mmg::RudderForces(p, 0.0, 0.0, 0.3, 0.5, 0.4, 0.0, 0.0),
        mmg::RudderForces(p, -0.5, 0.2, -0.1, -0.6, 0.4, -0.2, 0.34),
        mmg::RudderForcesFromRps(p, 0.0, 0.0, 0.3, 0.5, 0.4, 0.0, 0.0),
        mmg::RudderForcesFromRps(p, -0.5, 0.2, -0.1, -0.6, 0.4, 3.0, 0.34)}) {
    EXPECT_TRUE(std::isfinite(f.u_R) && std::isfinite(f.v_R) && std::isfinite(f.alpha_R) &&
                std::isfinite(f.F_N) && std::isfinite(f.X_R) && std::isfinite(f.Y_R) && std::isfinite(f.N_R));
  }
}

// Derivatives. At straight run with fixed propeller state, v_R = 0, alpha_R = delta and
//   N_R = -(x_R + a_H x_H) (1/2) rho A_R u_R^2 f_alpha sin(delta) cos(delta)
//   dN_R/d delta = -(x_R + a_H x_H) (1/2) rho A_R u_R^2 f_alpha cos(2 delta),
// similarly dY_R/d delta = -(1 + a_H) (1/2) rho A_R u_R^2 f_alpha cos(2 delta).
// Central difference h = 1e-6 rad: truncation h^2/6 * 4 |N_R'| ~ 3e-11, rounding
// eps |N_R| / h ~ 2e-8; tolerance 1e-6.
TEST(MmgRudder, DerivativesWrtDeltaAtStraightRun) {
  const mmg::RudderParams p;
  const double w = 0.4, J = 0.3055555555555555, KT = 0.19604961419753092;
  const double uR = 1.0940034062999633, d = 10.0 * kDeg, h = 1e-6;
  const double q = 0.5 * 1025.0 * 0.0539 * uR * uR * 2.747;
  auto F = [&](double dd) { return mmg::RudderForces(p, 1.1, 0.0, 0.0, dd, w, J, KT); };
  EXPECT_NEAR((F(d + h).N_R - F(d - h).N_R) / (2 * h), 4.513376 * q * std::cos(2 * d), 1e-6);
  EXPECT_NEAR((F(d + h).Y_R - F(d - h).Y_R) / (2 * h), -1.312 * q * std::cos(2 * d), 1e-6);
  // dX_R/d delta = -(1 - t_R) q d(sin^2 delta)/d delta = -0.613 q sin(2 delta)
  EXPECT_NEAR((F(d + h).X_R - F(d - h).X_R) / (2 * h), -0.613 * q * std::sin(2 * d), 1e-6);
}

// Derivatives w.r.t. (u, v_m, r, delta) at the general state through the full chain
// propeller -> rudder: no analytic reference, so we check that central differences with
// h and h/2 agree to their O(h^2) truncation (a kink or a discontinuity, e.g. a wrong
// branch choice, would break this). h = 1e-4: truncation ~ h^2 |f'''| ~ 1e-8 * 1e3,
// rounding ~ eps * 40 / 1e-4 ~ 1e-10; tolerance 1e-4 (1 + |d|).
TEST(MmgRudder, ChainDerivativesAreSmoothAtGeneralState) {
  const mmg::RudderParams p;
  const mmg::PropellerParams pp;
  auto forces = [&](const double x[4]) {
    const mmg::PropellerStateResult s = mmg::PropellerState(pp, x[0], x[1], x[2], 10.0);
    const mmg::RudderForcesResult f = mmg::RudderForces(p, x[0], x[1], x[2], x[3], s.w_P, s.J_P, s.K_T);
    return Eigen::Vector3d(f.X_R, f.Y_R, f.N_R);
  };
  const double x0[4] = {1.1, -0.05, 0.02, 10.0 * kDeg};
  for (int j = 0; j < 4; ++j) {
    auto cd = [&](double h) {
      double xp[4], xm[4];
      for (int k = 0; k < 4; ++k) xp[k] = xm[k] = x0[k];
      xp[j] += h;
      xm[j] -= h;
      return Eigen::Vector3d((forces(xp) - forces(xm)) / (2 * h));
    };
    const Eigen::Vector3d d1 = cd(1e-4), d2 = cd(5e-5);
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(d1(i), d2(i), 1e-4 * (1.0 + std::fabs(d2(i)))) << "dF" << i << "/dx" << j;
  }
}

TEST(MmgRudder, SteeringMachine) {
  const double rate = 15.68, stop = 35.0;  // deg/s, deg (model scale)
  // Far from the command: full rate, toward the command.
  EXPECT_DOUBLE_EQ(mmg::SteeringRate(0.0, 35.0, rate, stop), 15.68);
  EXPECT_DOUBLE_EQ(mmg::SteeringRate(10.0, -35.0, rate, stop), -15.68);
  // Command beyond the stop is clamped: at 35 deg with a 40 deg command the rate is 0.
  EXPECT_DOUBLE_EQ(mmg::SteeringRate(35.0, 40.0, rate, stop), 0.0);
  // Near the command: first-order, (cmd - delta) / T_R = 0.2 / 0.05 = 4 deg/s.
  EXPECT_NEAR(mmg::SteeringRate(9.8, 10.0, rate, stop), 4.0, 1e-12);
  // Integrating 0 -> 35 deg with Euler, dt = 0.01 s: reaches 35 deg (to 0.01 deg) after
  // about 35 / 15.68 = 2.232 s plus a few T_R.
  double d = 0.0, t = 0.0;
  while (t < 2.232 - 1e-9) {
    d += 0.01 * mmg::SteeringRate(d, 35.0, rate, stop);
    t += 0.01;
  }
  EXPECT_GT(d, 35.0 - 15.68 * 0.05 - 0.2);  // still in the last rate_max * T_R band
  for (int i = 0; i < 50; ++i) d += 0.01 * mmg::SteeringRate(d, 35.0, rate, stop);
  EXPECT_NEAR(d, 35.0, 0.01);
}

// Straight run at U_0 = 1.179 m/s (v = r = 0, delta = 0): find n_P with
// X_H + X_P + X_R = 0 by bisection. X_R = 0 here (alpha_R = 0, F_N = 0), so this is
// X_P(n) = R_0' (1/2) rho L d U_0^2 = 0.022 * 1650.25 * 1.179^2 = 50.4661335255 N.
// Closed form (the quadratic in n, python): n = 11.85159031587916 rps, J_P = 0.27633.
// The 17.95 rps of open codes leaves a surplus of +83.1 N (python) and would accelerate.
TEST(MmgStraightRun, ApproachRpsBalancesSurge) {
  const mmg::HullParams hp;
  const mmg::PropellerParams pp;
  const mmg::RudderParams rp;
  const double u = 1.179;
  auto X = [&](double n) {
    const mmg::HullForcesResult h = mmg::HullForces(hp, u, 0.0, 0.0);
    const mmg::PropellerStateResult s = mmg::PropellerState(pp, u, 0.0, 0.0, n);
    const mmg::RudderForcesResult r = mmg::RudderForces(rp, u, 0.0, 0.0, 0.0, s.w_P, s.J_P, s.K_T);
    return h.X_H + s.X_P + r.X_R;
  };
  double lo = 1.0, hi = 40.0;  // X(1) < 0 < X(40)
  ASSERT_LT(X(lo), 0.0);
  ASSERT_GT(X(hi), 0.0);
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (X(mid) > 0.0 ? hi : lo) = mid;
  }
  const double n = 0.5 * (lo + hi);
  std::printf(
      "approach (self-propulsion) rps at U0 = 1.179 m/s: n_P = %.10f rps "
      "(J_P = %.6f); X at 17.95 rps = %+.4f N\n",
      n, mmg::PropellerState(pp, u, 0.0, 0.0, n).J_P, X(17.95));
  EXPECT_NEAR(n, 11.85159031587916, 1e-9);  // bisection converged to ~4e-14; closed form
  EXPECT_GT(n, 8.0);                        // plausible model-scale range: J_P between ~0.2 and ~0.4
  EXPECT_LT(n, 16.0);
  EXPECT_NEAR(X(17.95), 83.13644039328253, 1e-9);
  // And the accelerations vanish there.
  const Eigen::Vector3d a = mmg::Accelerations(hp, u, 0.0, 0.0, X(n), 0.0, 0.0);
  EXPECT_NEAR(a(0), 0.0, 1e-12);
}

// Whole-model smoke test: +35 deg rudder from the steady approach turns to starboard.
TEST(MmgStraightRun, TurningToStarboard) {
  const mmg::HullParams hp;
  const mmg::PropellerParams pp;
  const mmg::RudderParams rp;
  const double n = 11.85159031587916, dt = 0.01;
  double u = 1.179, v = 0.0, r = 0.0, d = 0.0, psi = 0.0;
  for (int i = 0; i < 3000; ++i) {  // 30 s, Euler (a smoke test, not an accuracy test)
    const mmg::HullForcesResult h = mmg::HullForces(hp, u, v, r);
    const mmg::PropellerStateResult s = mmg::PropellerState(pp, u, v, r, n);
    const mmg::RudderForcesResult f = mmg::RudderForces(rp, u, v, r, d, s.w_P, s.J_P, s.K_T);
    const Eigen::Vector3d a =
        mmg::Accelerations(hp, u, v, r, h.X_H + s.X_P + f.X_R, h.Y_H + f.Y_R, h.N_H + f.N_R);
    d += dt * mmg::SteeringRate(d, 35.0 * kDeg, 15.68 * kDeg, 35.0 * kDeg);
    u += dt * a(0);
    v += dt * a(1);
    r += dt * a(2);
    psi += dt * r;
  }
  EXPECT_GT(r, 0.0);
  EXPECT_GT(psi, 0.0);
  EXPECT_LT(u, 1.179);  // speed loss in the turn
  EXPECT_TRUE(std::isfinite(u) && std::isfinite(v) && std::isfinite(r));
}
