// Tests of the Son & Nomoto (1982) 4-DOF container ship core (plugins/container_4dof),
// a transcription of MSS CRAFT/SHIP/models/container.m.
//
// Reference numbers written as literals below come from an independent Python transcription
// of container.m (test/container_m_reference.py, run with /usr/bin/python3), not from this
// C++ code. Build without CMake (one command, from the repository root):
//   g++ -std=c++17 -O1 -I/usr/include/eigen3 -Iplugins/container_4dof
//     plugins/container_4dof/test/test_container_4dof_model.cpp
//     plugins/container_4dof/container_4dof_model.cpp -lgtest -lgtest_main -pthread -o /tmp/tc
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "container_4dof_model.hpp"

using namespace helmsman::container4dof;

namespace {
const double kPi = 3.14159265358979323846;
const double kDeg = kPi / 180;

// |a - b| <= rel |b|
#define EXPECT_REL(a, b, rel) EXPECT_NEAR((a), (b), (rel)*std::abs(b))

// The point of test (a): u = 7 m/s, v = 0.3 m/s, r = 0.005 rad/s, p = 0.01 rad/s,
// phi = 0.05 rad, delta = 5 deg, n = 70 rpm, x = y = psi = 0; delta_c = 10 deg, n_c = 80 rpm.
State PointState() {
  State s;
  s.u = 7.0;
  s.v = 0.3;
  s.r = 0.005;
  s.p = 0.01;
  s.phi = 0.05;
  s.delta = 5 * kDeg;
  s.n = 70;
  return s;
}
Input PointInput() {
  Input in;
  in.delta_c = 10 * kDeg;
  in.n_c = 80;
  return in;
}

Vector10 Rk4Step(const Params& P, const Vector10& x, const Input& in, double h) {
  const Vector10 k1 = Derivatives(P, FromVector(x), in);
  const Vector10 k2 = Derivatives(P, FromVector(x + h / 2 * k1), in);
  const Vector10 k3 = Derivatives(P, FromVector(x + h / 2 * k2), in);
  const Vector10 k4 = Derivatives(P, FromVector(x + h * k3), in);
  return x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
}
}  // namespace

// ---------------------------------------------------------------------------------------
// (a) One state worked by hand.
// Tolerances: the literals are the Python (IEEE double) values printed to 17 digits; the
// hand arithmetic here and the model repeat the same operations in slightly different order,
// so they agree to a few ulp. 1e-13 (relative) is used for single expressions, 1e-11 for the
// sums X, Y, K, N (terms of up to 4x the result cancel) and the derivatives after the 3x3
// solve (detM loses about one digit to cancellation). Any wrong coefficient digit moves these
// numbers by far more (the smallest term kept, Kvphiphi v phi^2 = -8.5e-9, is 7e-4 of K).
// ---------------------------------------------------------------------------------------
TEST(Container4Dof, PointCheckByHand) {
  const Params P;
  const Terms t = ComputeTerms(P, PointState(), PointInput());
  const Vector10 xd = Derivatives(P, PointState(), PointInput());

  // Step 1: speed and prime variables (L = 175 m, U = sqrt(u^2 + v^2)).
  const double U = std::sqrt(7.0 * 7.0 + 0.3 * 0.3);  // sqrt(49.09)
  EXPECT_REL(U, 7.0064256222413439, 1e-15);
  const double u = 7.0 / U;                   // u' = 0.99908289581766963
  const double v = 0.3 / U;                   // v' = 0.042817838392185843
  const double r = 0.005 * 175 / U;           // r' = r L/U = 0.1248853619772087
  const double p = 0.01 * 175 / U;            // p' = p L/U = 0.24977072395441741
  const double phi = 0.05, delta = 5 * kDeg;  // delta = 0.087266462599716474 rad
  EXPECT_REL(u, 0.99908289581766963, 1e-15);
  EXPECT_REL(v, 0.042817838392185843, 1e-15);
  EXPECT_REL(r, 0.1248853619772087, 1e-15);
  EXPECT_REL(p, 0.24977072395441741, 1e-15);
  EXPECT_REL(t.U, U, 1e-15);
  EXPECT_REL(t.u, u, 1e-15);
  EXPECT_REL(t.v, v, 1e-15);
  EXPECT_REL(t.r, r, 1e-15);
  EXPECT_REL(t.p, p, 1e-15);

  // Step 2: actuators. Rudder: |delta_c| = 10 deg is at the stop (unchanged); delta_c - delta
  // = 5 deg/s reaches the 5 deg/s rate limit, so delta_dot = 5 deg/s = 0.087266462599716474.
  EXPECT_REL(t.delta_c, 10 * kDeg, 1e-15);
  EXPECT_REL(t.delta_dot, 0.087266462599716474, 1e-15);
  // Shaft: n = 70/60 = 1.1666667 rps > 0.3, so Tm = 5.65/1.1666667 = 4.8428571428571425 s;
  // n_c = 80/60 = 1.3333333 rps (< 160/60); n_dot = (1.3333333 - 1.1666667)/Tm * 60
  // = 2.0648967551622373 rpm/s.
  EXPECT_REL(t.n_rps, 70.0 / 60, 1e-15);
  EXPECT_REL(t.n_c_rps, 80.0 / 60, 1e-14);
  EXPECT_REL(t.Tm, 5.65 / (70.0 / 60), 1e-15);
  EXPECT_REL(t.Tm, 4.8428571428571425, 1e-15);
  EXPECT_REL(t.n_dot, (80.0 / 60 - 70.0 / 60) / 4.8428571428571425 * 60, 1e-13);
  EXPECT_REL(t.n_dot, 2.0648967551622373, 1e-13);

  // Step 3: propeller and rudder.
  // vR = 0.088 v' - 0.156 r' - 0.275 r'^3 + 1.96 r'^2 v'            = -0.014940887450988857
  const double vR = 0.088 * v - 0.156 * r - 0.275 * r * r * r + 1.96 * r * r * v;
  EXPECT_REL(vR, -0.014940887450988857, 1e-13);
  // uP = u' ((1 - 0.184) + 1.09 (v' - 0.526 r')^2)   (cpv = cpr = 0)  = 0.81582132310976752
  const double uP = u * ((1 - 0.184) + 1.09 * (v - 0.526 * r) * (v - 0.526 * r));
  EXPECT_REL(uP, 0.81582132310976752, 1e-13);
  // J = uP U/(n D) with n in rps, D = 6.533 m                       = 0.74994967371023269
  const double J = uP * U / ((70.0 / 60) * 6.533);
  EXPECT_REL(J, 0.74994967371023269, 1e-13);
  // KT = 0.527 - 0.455 J                                             = 0.18577289846184414
  const double KT = 0.527 - 0.455 * J;
  EXPECT_REL(KT, 0.18577289846184414, 1e-13);
  // uR = uP 0.921 sqrt(1 + 8 0.631 KT/(pi J^2))                      = 0.92962201110649301
  const double uR = uP * 0.921 * std::sqrt(1 + 8 * 0.631 * KT / (kPi * J * J));
  EXPECT_REL(uR, 0.92962201110649301, 1e-13);
  // alphaR = delta + atan(vR/uR)                                     = 0.071195843557493976
  const double alphaR = delta + std::atan(vR / uR);
  EXPECT_REL(alphaR, 0.071195843557493976, 1e-13);
  // FN = -(6.13 1.8219/(1.8219 + 2.25)) (33.0376/175^2) (uR^2 + vR^2) sin(alphaR)
  //                                                                  = -1.819419925535003e-4
  const double FN = -((6.13 * 1.8219) / (1.8219 + 2.25)) * (33.0376 / (175.0 * 175.0)) * (uR * uR + vR * vR) *
                    std::sin(alphaR);
  EXPECT_REL(FN, -0.0001819419925535003, 1e-13);
  // T = 2 D^4/(U^2 L^2) KT n|n|  (rho cancels)                        = 6.1275580645199436e-4
  const double T = 2 * std::pow(6.533, 4) / (U * U * 175.0 * 175.0) * KT * (70.0 / 60) * (70.0 / 60);
  EXPECT_REL(T, 0.00061275580645199436, 1e-13);
  EXPECT_REL(t.vR, vR, 1e-13);
  EXPECT_REL(t.uP, uP, 1e-13);
  EXPECT_REL(t.J, J, 1e-13);
  EXPECT_REL(t.KT, KT, 1e-13);
  EXPECT_REL(t.uR, uR, 1e-13);
  EXPECT_REL(t.alphaR, alphaR, 1e-13);
  EXPECT_REL(t.FN, FN, 1e-13);
  EXPECT_REL(t.T, T, 1e-13);

  // Step 4: restoring weight W = g nabla/(L^2 U^2/2) = 0.27695944724599963, GM' = 0.3/175.
  const double W = 9.81 * 21222 / (175.0 * 175.0 * U * U / 2);
  EXPECT_REL(W, 0.27695944724599963, 1e-13);
  EXPECT_REL(t.W, W, 1e-13);
  const double GM = 0.3 / 175;

  // Step 5: the force sums, term by term (values of the terms in the comments).
  const double cd = std::cos(delta), sd = std::sin(delta);
  const double X = -0.0004226 * u * u               // Xuu u^2         -4.218252e-4
                   + (1 - 0.175) * T                // (1-t) T          5.055235e-4
                   - 0.00311 * v * r                // Xvr v r         -1.663017e-5
                   - 0.00386 * v * v                // Xvv v^2         -7.076798e-6
                   + 0.00020 * r * r                // Xrr r^2          3.119271e-6
                   - 0.00020 * phi * phi            // Xphiphi phi^2   -5.0e-7
                   + 0.71 * FN * sd                 // cRX FN sin d    -1.125868e-5
                   + (0.00792 + 0.007049) * v * r;  // (m+my) v r       8.004405e-5
  EXPECT_REL(X, 0.00013139600146703945, 1e-11);
  const double Y = -0.0116 * v                      // -4.966869e-4
                   + 0.00242 * r                    //  3.022226e-4
                   + 0 * p                          //  Yp = 0
                   - 0.000063 * phi                 // -3.15e-6
                   - 0.109 * v * v * v              // -8.556590e-6
                   + 0.00177 * r * r * r            //  3.447529e-6
                   + 0.0214 * v * v * r             //  4.899760e-6
                   - 0.0405 * v * r * r             // -2.704599e-5
                   + 0.04605 * v * v * phi          //  4.221328e-6
                   + 0.00304 * v * phi * phi        //  3.254156e-7
                   + 0.009325 * r * r * phi         //  7.271800e-6
                   - 0.001368 * r * phi * phi       // -4.271079e-7
                   + (1 + 0.237) * FN * cd          // (1+aH) FN cos d  -2.242058e-4
                   - (0.00792 + 0.000238) * u * r;  // -(m+mx) u r      -1.017880e-3
  EXPECT_REL(Y, -0.0014555644408999484, 1e-11);
  const double K = 0.0003026 * v                    //  1.295668e-5
                   - 0.000063 * r                   // -7.867778e-6
                   - 0.0000075 * p                  // -1.873280e-6
                   - 0.000021 * phi                 // -1.05e-6
                   + 0.002843 * v * v * v           //  2.231778e-7
                   - 0.0000462 * r * r * r          // -8.998634e-8
                   - 0.000588 * v * v * r           // -1.346289e-7
                   + 0.0010565 * v * r * r          //  7.055330e-7
                   - 0.0012012 * v * v * phi        // -1.101120e-7
                   - 0.0000793 * v * phi * phi      // -8.488636e-9
                   - 0.000243 * r * r * phi         // -1.894957e-7
                   + 0.00003569 * r * phi * phi     //  1.114290e-8
                   - (1 + 0.237) * 0.033 * FN * cd  // -(1+aH) zR FN cos d  7.398792e-6
                   + 0.000238 * 0.0313 * u * r      // mx lx u r            9.294678e-7
                   - W * GM * phi;                  // -W GM phi           -2.373938e-5
  EXPECT_REL(K, -1.2838359735009113e-05, 1e-11);
  const double N = -0.0038545 * v                       // -1.650414e-4
                   - 0.00222 * r                        // -2.772455e-4
                   + 0.000213 * p                       //  5.320116e-5
                   - 0.0001424 * phi                    // -7.12e-6
                   + 0.001492 * v * v * v               //  1.171232e-7
                   - 0.00229 * r * r * r                // -4.460362e-6
                   - 0.0424 * v * v * r                 // -9.707935e-6
                   + 0.00156 * v * r * r                //  1.041771e-6
                   - 0.019058 * v * v * phi             // -1.747016e-6
                   - 0.0053766 * v * phi * phi          // -5.755360e-7
                   - 0.0038592 * r * r * phi            // -3.009472e-6
                   + 0.0024195 * r * phi * phi          //  7.554003e-7
                   + (-0.5 + 0.237 * -0.48) * FN * cd;  // (xR + aH xH) FN cos d  1.112438e-4
  EXPECT_REL(N, -0.00030254793954967907, 1e-11);
  EXPECT_REL(t.X, X, 1e-11);
  EXPECT_REL(t.Y, Y, 1e-11);
  EXPECT_REL(t.K, K, 1e-11);
  EXPECT_REL(t.N, N, 1e-11);

  // Step 6: the mass matrix of (sway, roll, yaw), solved numerically here (the model uses the
  // closed form of container.m):
  //   m22 = m + my = 0.014969, m32 = -my ly = -2.206337e-4, m42 = my alphay = 3.5245e-4,
  //   m33 = Ix + Jx = 2.1e-5,  m44 = Iz + Jz = 8.75e-4,     m11 = m + mx = 0.008158.
  Eigen::Matrix3d M;
  M << 0.00792 + 0.007049, -0.007049 * 0.0313, 0.007049 * 0.05, -0.007049 * 0.0313, 0.0000176 + 0.0000034, 0,
      0.007049 * 0.05, 0, 0.000456 + 0.000419;
  EXPECT_REL(M.determinant(), 2.2985240806877131e-10, 1e-12);
  EXPECT_REL(t.detM, M.determinant(), 1e-12);
  const Eigen::Vector3d a = M.partialPivLu().solve(Eigen::Vector3d(Y, K, N));  // (v', p', r')_dot
  EXPECT_REL(a(0), -0.11740232064597511, 1e-11);
  EXPECT_REL(a(1), -1.8448222917960471, 1e-11);
  EXPECT_REL(a(2), -0.29847941901486302, 1e-11);

  // Step 7: back to dimensional rates: udot = X U^2/L/m11, vdot = v'_dot U^2/L,
  // pdot = p'_dot U^2/L^2, rdot = r'_dot U^2/L^2; kinematics at psi = 0.
  Vector10 hand;
  hand << X * (U * U / 175) / (0.00792 + 0.000238),  //  0.0045180749567589867 m/s^2
      a(0) * U * U / 175,                            // -0.032933028117205235 m/s^2
      a(2) * U * U / (175.0 * 175.0),                // -0.00047844423443068159 rad/s^2
      u * U,                                         //  7 m/s
      std::cos(phi) * v * U,                         //  0.29962507811848987 m/s
      std::cos(phi) * r * U / 175,                   //  0.0049937513019748308 rad/s
      a(1) * U * U / (175.0 * 175.0),                // -0.0029571371854454835 rad/s^2
      p * U / 175,                                   //  0.01 rad/s
      5 * kDeg,                                      //  0.087266462599716474 rad/s
      (80.0 - 70.0) / 4.8428571428571425;            //  2.0648967551622373 rpm/s
  const double python[10] = {
      0.0045180749567589867, -0.032933028117205235, -0.00047844423443068159, 7.0,
      0.29962507811848987,   0.0049937513019748308, -0.0029571371854454835,  0.0099999999999999985,
      0.087266462599716474,  2.0648967551622373};
  for (int i = 0; i < 10; ++i) {
    EXPECT_REL(hand(i), python[i], 1e-11) << "hand, element " << i;
    EXPECT_REL(xd(i), python[i], 1e-11) << "model, element " << i;
  }
}

// The closed-form (v, p, r) rows of container.m equal a numerical solve of M a = [Y K N]
// at a second, unrelated state (so the closed form is not only right at the point above).
TEST(Container4Dof, ClosedFormMassSolveMatchesEigen) {
  const Params P;
  State s;
  s.u = 5.0;
  s.v = -0.8;
  s.r = -0.01;
  s.p = -0.02;
  s.phi = -0.1;
  s.psi = 1.0;
  s.delta = -7 * kDeg;
  s.n = 100;
  Input in;
  in.delta_c = -10 * kDeg;
  in.n_c = 100;
  const Terms t = ComputeTerms(P, s, in);
  const Vector10 xd = Derivatives(P, s, in);
  Eigen::Matrix3d M;
  M << t.m22, t.m32, t.m42, t.m32, t.m33, 0, t.m42, 0, t.m44;
  const Eigen::Vector3d a = M.partialPivLu().solve(Eigen::Vector3d(t.Y, t.K, t.N));
  const double U = t.U, L = P.L;
  EXPECT_REL(xd(1), a(0) * U * U / L, 1e-11);
  EXPECT_REL(xd(6), a(1) * U * U / (L * L), 1e-11);
  EXPECT_REL(xd(2), a(2) * U * U / (L * L), 1e-11);
  EXPECT_REL(xd(0), t.X * U * U / L / t.m11, 1e-13);
  // kinematics with psi = 1 rad, phi = -0.1 rad
  EXPECT_REL(xd(3), std::cos(1.0) * 5.0 - std::sin(1.0) * std::cos(-0.1) * -0.8, 1e-13);
  EXPECT_REL(xd(4), std::sin(1.0) * 5.0 + std::cos(1.0) * std::cos(-0.1) * -0.8, 1e-13);
  EXPECT_REL(xd(5), std::cos(-0.1) * -0.01, 1e-13);
  EXPECT_REL(xd(7), -0.02, 1e-13);
}

// ---------------------------------------------------------------------------------------
// Actuator logic of container.m.
// ---------------------------------------------------------------------------------------
TEST(Container4Dof, RudderSaturationAndRate) {
  const Params P;
  State s = PointState();
  Input in = PointInput();
  // Command beyond the 10 deg stop is clipped to 10 deg: same result as commanding 10 deg.
  s.delta = 8 * kDeg;
  in.delta_c = 30 * kDeg;
  EXPECT_REL(Derivatives(P, s, in)(8), 2 * kDeg, 1e-13);  // 10 - 8 = 2 deg/s (< rate limit)
  in.delta_c = -30 * kDeg;                                // clipped to -10: -18 -> -5 deg/s
  EXPECT_REL(Derivatives(P, s, in)(8), -5 * kDeg, 1e-15);
  s.delta = 0;
  in.delta_c = 3 * kDeg;  // inside both limits: 3 deg/s
  EXPECT_REL(Derivatives(P, s, in)(8), 3 * kDeg, 1e-15);
  in.delta_c = 9 * kDeg;  // rate limited: 5 deg/s
  EXPECT_REL(Derivatives(P, s, in)(8), 5 * kDeg, 1e-15);
}

TEST(Container4Dof, ShaftSaturationAndTimeConstant) {
  const Params P;
  State s = PointState();
  Input in = PointInput();
  // n = 70 rpm (1.1667 rps > 0.3): Tm = 5.65/1.1667 s. Command 200 rpm is clipped to 160.
  in.n_c = 200;
  EXPECT_REL(Derivatives(P, s, in)(9), (160.0 - 70.0) / (5.65 / (70.0 / 60)), 1e-12);
  // n = 12 rpm = 0.2 rps <= 0.3: Tm = 18.83 s.
  s.n = 12;
  in.n_c = 80;
  const Terms t = ComputeTerms(P, s, in);
  EXPECT_DOUBLE_EQ(t.Tm, 18.83);
  EXPECT_REL(Derivatives(P, s, in)(9), (80.0 - 12.0) / 18.83, 1e-12);
  // n_dot is unaffected by the speed U (n_c and n are scaled by L/U and back).
  s.u = 3.0;
  EXPECT_REL(Derivatives(P, s, in)(9), (80.0 - 12.0) / 18.83, 1e-12);
}

TEST(Container4Dof, ErrorsLikeContainerM) {
  const Params P;
  State s = PointState();
  s.u = 0;
  s.v = 0;
  EXPECT_THROW(Derivatives(P, s, PointInput()), std::domain_error);
  s = PointState();
  s.n = 0;
  EXPECT_THROW(Derivatives(P, s, PointInput()), std::domain_error);
}

// ---------------------------------------------------------------------------------------
// (b) Jacobian d xdot / d(u, v, r, p, phi) at the point state.
//  - p and phi columns: compared with the analytic derivative (phi and p do not enter U or
//    the rudder/propeller terms, so dX, dY, dK, dN/d(phi, p) are the polynomial derivatives,
//    mapped through the mass matrix). This can fail on any wrong sign/coefficient of a phi or
//    p term, the GM term or the mass solve.
//  - u, v, r columns: central difference D(h) against the Richardson estimate
//    (4 D(h/2) - D(h))/3; they agree to O(h^2) only if xdot is smooth there.
// ---------------------------------------------------------------------------------------
namespace {
Vector10 Column(const Params& P, const State& s0, const Input& in, int k, double h) {
  Vector10 xp = ToVector(s0), xm = ToVector(s0);
  xp(k) += h;
  xm(k) -= h;
  return (Derivatives(P, FromVector(xp), in) - Derivatives(P, FromVector(xm), in)) / (2 * h);
}
}  // namespace

TEST(Container4Dof, JacobianPhiAndPAnalytic) {
  const Params P;
  const State s = PointState();
  const Input in = PointInput();
  const Terms t = ComputeTerms(P, s, in);
  const double U = t.U, L = P.L, v = t.v, r = t.r, phi = s.phi;
  Eigen::Matrix3d M;
  M << t.m22, t.m32, t.m42, t.m32, t.m33, 0, t.m42, 0, t.m44;

  // d/dphi
  const double dX = 2 * P.Xphiphi * phi;
  const double dY =
      P.Yphi + P.Yvvphi * v * v + 2 * P.Yvphiphi * v * phi + P.Yrrphi * r * r + 2 * P.Yrphiphi * r * phi;
  const double dK = P.Kphi + P.Kvvphi * v * v + 2 * P.Kvphiphi * v * phi + P.Krrphi * r * r +
                    2 * P.Krphiphi * r * phi - t.W * P.GM_m / L;
  const double dN =
      P.Nphi + P.Nvvphi * v * v + 2 * P.Nvphiphi * v * phi + P.Nrrphi * r * r + 2 * P.Nrphiphi * r * phi;
  Eigen::Vector3d a = M.lu().solve(Eigen::Vector3d(dY, dK, dN));
  Vector10 Jphi;
  Jphi << dX * U * U / L / t.m11, a(0) * U * U / L, a(2) * U * U / (L * L),
      0,                           // xdot: cos(psi) u - sin(psi) cos(phi) v, psi = 0
      -std::sin(phi) * v * U,      // ydot = cos(phi) v U at psi = 0
      -std::sin(phi) * r * U / L,  // psidot = cos(phi) r U/L
      a(1) * U * U / (L * L), 0, 0, 0;
  // d/dp: p' = p L/U enters only Yp p', Kp p', Np p' and phidot = p.
  a = M.lu().solve(Eigen::Vector3d(P.Yp, P.Kp, P.Np) * L / U);
  Vector10 Jp;
  Jp << 0, a(0) * U * U / L, a(2) * U * U / (L * L), 0, 0, 0, a(1) * U * U / (L * L), 1, 0, 0;

  // Central differences: xdot is quadratic in phi in the forces (and cos(phi) in the
  // kinematics) and linear in p, so D(h) with h = 1e-5 is exact up to ~1e-10 truncation and
  // round-off of ~1e-16/h ~ 1e-11 relative; 1e-7 of the column's largest entry is the bound.
  const Vector10 Fphi = Column(P, s, in, 7, 1e-5);
  const Vector10 Fp = Column(P, s, in, 6, 1e-5);
  for (int i = 0; i < 10; ++i) {
    EXPECT_NEAR(Fphi(i), Jphi(i), 1e-7 * Jphi.cwiseAbs().maxCoeff()) << "d/dphi row " << i;
    EXPECT_NEAR(Fp(i), Jp(i), 1e-7 * Jp.cwiseAbs().maxCoeff()) << "d/dp row " << i;
  }
  // The roll restoring term dominates d(pdot)/dphi and is negative (stable in roll).
  EXPECT_LT(Jphi(6), 0);
}

TEST(Container4Dof, JacobianUVRRichardson) {
  const Params P;
  const State s = PointState();
  const Input in = PointInput();
  struct Var {
    int k;
    double h;
    const char* name;
  };
  const Var vars[] = {{0, 1e-3, "u"}, {1, 1e-4, "v"}, {2, 1e-6, "r"}};
  for (const Var& w : vars) {
    const Vector10 D1 = Column(P, s, in, w.k, w.h);
    const Vector10 D2 = Column(P, s, in, w.k, w.h / 2);
    const Vector10 R = (4 * D2 - D1) / 3;
    const double scale = R.cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 0);
    for (int i = 0; i < 10; ++i) EXPECT_NEAR(D1(i), R(i), 1e-6 * scale) << "d/d" << w.name << " row " << i;
  }
  // Kinematic entries known exactly at psi = 0: d(xdot)/du = 1, d(ydot)/dv = cos(phi),
  // d(psidot)/dr = cos(phi).
  EXPECT_NEAR(Column(P, s, in, 0, 1e-3)(3), 1.0, 1e-9);
  EXPECT_NEAR(Column(P, s, in, 1, 1e-4)(4), std::cos(0.05), 1e-9);
  EXPECT_NEAR(Column(P, s, in, 2, 1e-6)(5), std::cos(0.05), 1e-9);
  // Straight-line damping: d(vdot)/dv < 0 and d(rdot)/dr < 0 at this state.
  EXPECT_LT(Column(P, s, in, 1, 1e-4)(1), 0);
  EXPECT_LT(Column(P, s, in, 2, 1e-6)(2), 0);
}

// ---------------------------------------------------------------------------------------
// (c) Turning circle: 10 deg (max) rudder, n_c = 80 rpm, from the steady straight run at
// n = 80 rpm. RK4, dt = 0.1 s, 600 s.
// ---------------------------------------------------------------------------------------
TEST(Container4Dof, SteadyStraightRun) {
  const Params P;
  // Python transcription: 7.32958834585 m/s at 70 rpm (MSS demos start at u0 = 7.3 m/s,
  // n = 70 rpm), 8.37667239526 m/s at 80 rpm.
  const double u70 = SteadySurgeSpeed(P, 70), u80 = SteadySurgeSpeed(P, 80);
  EXPECT_NEAR(u70, 7.32958834585, 1e-9);
  EXPECT_NEAR(u80, 8.37667239526, 1e-9);
  State s;
  s.u = u80;
  s.n = 80;
  Input in;
  in.n_c = 80;
  const Vector10 xd = Derivatives(P, s, in);
  EXPECT_NEAR(xd(0), 0, 1e-12);
  for (int i : {1, 2, 5, 6, 7, 8, 9}) EXPECT_NEAR(xd(i), 0, 1e-15) << i;
}

TEST(Container4Dof, TurningCircle10DegStarboard) {
  const Params P;
  const double h = 0.1;
  const int steps = 6000;
  const double u0 = SteadySurgeSpeed(P, 80);
  State s0;
  s0.u = u0;
  s0.n = 80;
  Vector10 x = ToVector(s0);
  Input in;
  in.delta_c = 10 * kDeg;  // +10 deg: MSS convention, turns to starboard
  in.n_c = 80;

  double advance = NAN, tactical = NAN, phi_max = 0, phi_min = 0, r_500 = NAN;
  Vector10 prev = x;
  for (int k = 1; k <= steps; ++k) {
    x = Rk4Step(P, x, in, h);
    ASSERT_TRUE(x.allFinite()) << "step " << k;
    if (std::isnan(advance) && prev(5) < kPi / 2 && x(5) >= kPi / 2)
      advance = prev(3) + (kPi / 2 - prev(5)) / (x(5) - prev(5)) * (x(3) - prev(3));
    if (std::isnan(tactical) && prev(5) < kPi && x(5) >= kPi)
      tactical = prev(4) + (kPi - prev(5)) / (x(5) - prev(5)) * (x(4) - prev(4));
    phi_max = std::max(phi_max, x(7));
    phi_min = std::min(phi_min, x(7));
    if (k == 5000) r_500 = x(2);
    prev = x;
  }
  const double U = std::hypot(x(0), x(1));
  const double r = x(2), phi = x(7);
  const double steady_diameter = 2 * U / r;
  std::printf(
      "[ turning ] u0 = %.6f m/s (n = 80 rpm); after 600 s: U = %.4f m/s, r = %.6f rad/s "
      "(%.4f deg/s), phi = %.4f deg, beta = %.3f deg, psi = %.2f deg\n"
      "[ turning ] advance = %.1f m (%.3f L), tactical diameter = %.1f m (%.3f L), "
      "steady diameter 2U/r = %.1f m (%.3f L); heel range %.3f..%.3f deg\n",
      u0, U, r, r / kDeg, phi / kDeg, std::atan2(-x(1), x(0)) / kDeg, x(5) / kDeg, advance, advance / P.L,
      tactical, tactical / P.L, steady_diameter, steady_diameter / P.L, phi_min / kDeg, phi_max / kDeg);

  // Signs (MSS convention, z down, psi clockwise seen from above): positive rudder gives
  // r > 0, psi increasing, the ship moves to starboard (y > 0 at 180 deg of heading change);
  // in the steady turn the ship heels outward, to port (phi < 0); the bow points inside the
  // circle (v < 0, drift angle > 0).
  EXPECT_GT(r, 0);
  EXPECT_GT(x(5), kPi);
  EXPECT_GT(tactical, 0);
  EXPECT_GT(advance, 0);
  EXPECT_LT(phi, 0);
  EXPECT_LT(x(1), 0);
  EXPECT_LT(U, u0);                     // speed loss in the turn
  EXPECT_NEAR(x(8), 10 * kDeg, 1e-12);  // delta_dot = delta_c - delta: exponential approach
  EXPECT_NEAR(x(9), 80, 1e-9);
  // Steady: the yaw rate changes by less than 0.1 % over the last 100 s.
  EXPECT_NEAR(r, r_500, 1e-3 * r);

  // Python transcription (same RK4, same dt): r = 0.009583997462 rad/s, phi = -5.038640368
  // deg, advance = 983.1119669 m, tactical diameter = 1434.763676 m, 2U/r = 1390.307297 m.
  // Both are IEEE double RK4 over 6000 steps of the same formulas; they differ by round-off
  // only, so 1e-8 relative is ample.
  EXPECT_REL(r, 0.009583997462, 1e-8);
  EXPECT_REL(phi, -5.038640368 * kDeg, 1e-8);
  EXPECT_REL(advance, 983.1119669, 1e-8);
  EXPECT_REL(tactical, 1434.763676, 1e-8);
  EXPECT_REL(steady_diameter, 1390.307297, 1e-8);
}
