// Tests of the nonlinear_3dof hull model (plugins/nonlinear_3dof).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "helmsman/channels.hpp"
#include "helmsman/config.hpp"
#include "helmsman/errors.hpp"
#include "helmsman/geometry.hpp"
#include "helmsman/plugin.hpp"
#include "nonlinear_3dof.hpp"

using namespace helmsman;
using namespace helmsman::nonlinear3dof;

namespace {
const double kPi = 3.14159265358979323846;
const std::string kSrc = HELMSMAN_SOURCE_DIR;
const std::string kMariner = kSrc + "/hulls/mariner_nonlinear/mariner_nonlinear.yaml";

// The signals a hull reads (the thesis hull signals, plugins/linear_3dof/hull_signals.hpp),
// laid out alone and connected, as the scenario loader connects them.
StandaloneChannels ConnectHull(Hull& h) {
  StandaloneChannels ch({}, h.SignalsRead());
  h.Connect(ch);
  return ch;
}

// Loads a hull file the way framework/src/scenario.cpp does, but builds the class directly.
struct Loaded {
  ConfigNode root;
  HullContext ctx;
  std::unique_ptr<Nonlinear3Dof> hull;
  StandaloneChannels ch{{}, {}};
  // Signals at their initial values (all 0), and the slot of a named one.
  VesselSignals Sig() const { return ch.MakeSignals(); }
  std::size_t Slot(const char* name) const { return ch.Signal(name); }
};
Loaded LoadNonlinear(const std::string& path) {
  Loaded l;
  l.root = ConfigNode::LoadFile(path);
  l.root.Optional<std::string>("name", "");
  l.root.Optional<std::string>("description", "");
  EXPECT_EQ(l.root.Require<std::string>("model"), "nonlinear_3dof");
  ConfigNode n = l.root.Child("normalisation");
  n.Optional<std::string>("convention", "");
  l.ctx = HullContext{&l.root, LoadHullGeometry(l.root.Path("geometry")), n.Number("length_ft"),
                      n.Number("speed_kt"), n.Number("time_scale_s")};
  EXPECT_NEAR(l.ctx.geometry.length_ft, l.ctx.length_ft, 1e-9 * l.ctx.length_ft);
  l.hull = std::make_unique<Nonlinear3Dof>(l.ctx);
  l.ch = ConnectHull(*l.hull);
  l.root.CheckAllKeysUsed();
  return l;
}

std::string ErrorOf(const std::string& yaml) {
  try {
    ConfigNode root = ConfigNode::LoadString(yaml, "bad.yaml");
    Expansion::Read(root);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

const char* kHeader =
    "conventions:\n"                            // line 1
    "  speed: instantaneous\n"                  // 2
    "  surge_variable: du\n"                    // 3
    "  u0: 1.0\n"                               // 4
    "  coefficient_scale: 1.0e-5\n"             // 5
    "  force_denominator: half_rho_U2\n"        // 6
    "  rigid_body_coriolis: in_coefficients\n"  // 7
    "mass: {m: 798, xG: -0.023, Iz: 39.2, Xudot: -42, Yvdot: -748, Yrdot: -9.354, Nvdot: 4.646, Nrdot: "
    "-43.8}\n"        // 8
    "terms:\n"        // 9
    "  Yv: -1160\n";  // 10

// mariner.m (cybergalactic/MSS VESSELS/mariner.m) transcribed in its own dimensional form:
// x = [du (m/s), v (m/s), r (rad/s)], delta (rad); returns d/dt of x. Independent of the plugin.
void MarinerM(const double* x, double delta, double* xdot) {
  const double U0 = 7.7175, L = 160.93;
  const double U = std::sqrt((U0 + x[0]) * (U0 + x[0]) + x[1] * x[1]);
  const double u = x[0] / U, v = x[1] / U, r = x[2] * L / U, d = delta;
  const double m = 798e-5, Iz = 39.2e-5, xG = -0.023;
  const double Xudot = -42e-5, Yvdot = -748e-5, Nvdot = 4.646e-5, Yrdot = -9.354e-5, Nrdot = -43.8e-5;
  const double Xu = -184e-5, Xuu = -110e-5, Xuuu = -215e-5, Xvv = -899e-5, Xrr = 18e-5, Xdd = -95e-5,
               Xudd = -190e-5, Xrv = 798e-5, Xvd = 93e-5, Xuvd = 93e-5;
  const double Yv = -1160e-5, Yr = -499e-5, Yvvv = -8078e-5, Yvvr = 15356e-5, Yvu = -1160e-5, Yru = -499e-5,
               Yd = 278e-5, Yddd = -90e-5, Yud = 556e-5, Yuud = 278e-5, Yvdd = -4e-5, Yvvd = 1190e-5,
               Y0 = -4e-5, Y0u = -8e-5, Y0uu = -4e-5;
  const double Nv = -264e-5, Nr = -166e-5, Nvvv = 1636e-5, Nvvr = -5483e-5, Nvu = -264e-5, Nru = -166e-5,
               Nd = -139e-5, Nddd = 45e-5, Nud = -278e-5, Nuud = -139e-5, Nvdd = 13e-5, Nvvd = -489e-5,
               N0 = 3e-5, N0u = 6e-5, N0uu = 3e-5;
  const double m11 = m - Xudot, m22 = m - Yvdot, m23 = m * xG - Yrdot, m32 = m * xG - Nvdot, m33 = Iz - Nrdot;
  const double X = Xu * u + Xuu * u * u + Xuuu * u * u * u + Xvv * v * v + Xrr * r * r + Xrv * r * v +
                   Xdd * d * d + Xudd * u * d * d + Xvd * v * d + Xuvd * u * v * d;
  const double Y = Yv * v + Yr * r + Yvvv * v * v * v + Yvvr * v * v * r + Yvu * v * u + Yru * r * u +
                   Yd * d + Yddd * d * d * d + Yud * u * d + Yuud * u * u * d + Yvdd * v * d * d +
                   Yvvd * v * v * d + (Y0 + Y0u * u + Y0uu * u * u);
  const double N = Nv * v + Nr * r + Nvvv * v * v * v + Nvvr * v * v * r + Nvu * v * u + Nru * r * u +
                   Nd * d + Nddd * d * d * d + Nud * u * d + Nuud * u * u * d + Nvdd * v * d * d +
                   Nvvd * v * v * d + (N0 + N0u * u + N0uu * u * u);
  const double det = m22 * m33 - m23 * m32;
  xdot[0] = X * (U * U / L) / m11;
  xdot[1] = -(-m33 * Y + m23 * N) * (U * U / L) / det;
  xdot[2] = (-m32 * Y + m22 * N) * (U * U / L / L) / det;
}

// Classic RK4 of the hull alone; the rudder is the prescribed ramp
// delta(T) = sign(delta_cmd) min(|delta_cmd|, rate T) (the servo's rate limit, no lag).
struct TurnResult {
  double diameter_L, tactical_L, advance_L, speed_ratio, r_ss;
};
TurnResult Turn(const Hull& h, const StandaloneChannels& ch, double delta_cmd, double rate, double dT,
                double T_end) {
  double x[6] = {0, 0, 0, 1, 0, 0};
  const std::size_t rudder = ch.Signal("rudder_rad");
  auto f = [&](double T, const double* s, double* ds) {
    VesselSignals sig = ch.MakeSignals();
    sig[rudder] = std::copysign(std::min(std::fabs(delta_cmd), rate * T), delta_cmd);
    h.Derivatives(T, s, sig, ds);
  };
  double k1[6], k2[6], k3[6], k4[6], t[6];
  double x_at_90 = NAN, y_at_180 = NAN;
  double psi_prev = 0, x_prev = 0, y_prev = 0;
  const int n = static_cast<int>(std::lround(T_end / dT));
  for (int i = 0; i < n; ++i) {
    const double T = i * dT;
    f(T, x, k1);
    for (int j = 0; j < 6; ++j) t[j] = x[j] + 0.5 * dT * k1[j];
    f(T + 0.5 * dT, t, k2);
    for (int j = 0; j < 6; ++j) t[j] = x[j] + 0.5 * dT * k2[j];
    f(T + 0.5 * dT, t, k3);
    for (int j = 0; j < 6; ++j) t[j] = x[j] + dT * k3[j];
    f(T + dT, t, k4);
    psi_prev = x[2];
    x_prev = x[0];
    y_prev = x[1];
    for (int j = 0; j < 6; ++j) x[j] += dT / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    const double a = std::fabs(x[2]), ap = std::fabs(psi_prev);
    if (ap < kPi / 2 && a >= kPi / 2) x_at_90 = x_prev + (x[0] - x_prev) * (kPi / 2 - ap) / (a - ap);
    if (ap < kPi && a >= kPi) y_at_180 = y_prev + (x[1] - y_prev) * (kPi - ap) / (a - ap);
  }
  TurnResult res;
  const double U = std::hypot(x[3], x[4]);
  res.r_ss = x[5];
  res.speed_ratio = U;
  res.diameter_L = 2 * U / std::fabs(x[5]);  // steady radius R = U/r (both nondimensional)
  res.tactical_L = std::fabs(y_at_180);
  res.advance_L = x_at_90;
  return res;
}
}  // namespace

// ---------------------------------------------------------------------------------------
TEST(NonlinearTermNames, ParsesMonomials) {
  Term t;
  std::string why;
  ASSERT_TRUE(ParseTermName("Yvvr", t, why));
  EXPECT_EQ(t.force, 1);
  EXPECT_EQ(t.pv, 2);
  EXPECT_EQ(t.pr, 1);
  EXPECT_EQ(t.pu, 0);
  EXPECT_EQ(t.pd, 0);
  ASSERT_TRUE(ParseTermName("Xuuu", t, why));
  EXPECT_EQ(t.force, 0);
  EXPECT_EQ(t.pu, 3);
  ASSERT_TRUE(ParseTermName("N0", t, why));
  EXPECT_EQ(t.force, 2);
  EXPECT_EQ(t.pu + t.pv + t.pr + t.pd, 0);
  ASSERT_TRUE(ParseTermName("Y0uu", t, why));
  EXPECT_EQ(t.pu, 2);
  ASSERT_TRUE(ParseTermName("Xuvd", t, why));
  EXPECT_EQ(t.pu, 1);
  EXPECT_EQ(t.pv, 1);
  EXPECT_EQ(t.pd, 1);
  ASSERT_TRUE(ParseTermName("Nrrv", t, why));  // order does not matter
  EXPECT_EQ(t.pr, 2);
  EXPECT_EQ(t.pv, 1);
  for (const char* bad : {"Zv", "X", "Xq", "Yu0", "Xudot", "Nvdot", "yv", "Y v"}) {
    EXPECT_FALSE(ParseTermName(bad, t, why)) << bad;
    EXPECT_FALSE(why.empty());
  }
}

TEST(NonlinearTermNames, UnknownTermIsConfigErrorAtFileLine) {
  const std::string msg = ErrorOf(std::string(kHeader) + "  Yvq: 12\n");
  EXPECT_NE(msg.find("bad.yaml:11:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("Yvq"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unexpected character 'q'"), std::string::npos) << msg;
  const std::string msg2 = ErrorOf(std::string(kHeader) + "  Yvdot: 12\n");
  EXPECT_NE(msg2.find("bad.yaml:11:"), std::string::npos) << msg2;
  EXPECT_NE(msg2.find("mass:"), std::string::npos) << msg2;
  const std::string msg3 = ErrorOf(std::string(kHeader) + "  Kv: 12\n");
  EXPECT_NE(msg3.find("bad.yaml:11:"), std::string::npos) << msg3;
  EXPECT_NE(msg3.find("X, Y or N"), std::string::npos) << msg3;
}

TEST(NonlinearTermNames, DuplicateMonomialIsError) {
  const std::string msg = ErrorOf(std::string(kHeader) + "  Xvr: 1\n  Xrv: 2\n");
  EXPECT_NE(msg.find("bad.yaml:12:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("same monomial as 'Xvr'"), std::string::npos) << msg;
}

TEST(NonlinearTermNames, ConventionsMustBeStated) {
  std::string y = kHeader;
  y.replace(y.find("  speed: instantaneous\n"), 23, "  speed: sometimes\n");
  const std::string msg = ErrorOf(y);
  EXPECT_NE(msg.find("bad.yaml:2:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("instantaneous, service"), std::string::npos) << msg;
  std::string y2 = kHeader;
  y2.replace(y2.find("  u0: 1.0\n"), 10, "");
  EXPECT_NE(ErrorOf(y2).find("u0"), std::string::npos) << ErrorOf(y2);
}

TEST(NonlinearTermNames, SingularOrWrongSignMassIsError) {
  std::string y = kHeader;
  y.replace(y.find("Yvdot: -748"), 11, "Yvdot: 1748");
  const std::string msg = ErrorOf(y);
  EXPECT_NE(msg.find("bad.yaml:8:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("sway-yaw mass matrix"), std::string::npos) << msg;
}

// ---------------------------------------------------------------------------------------
TEST(NonlinearMariner, LoadsAllTermsOfMarinerM) {
  Loaded l = LoadNonlinear(kMariner);
  const Expansion& e = l.hull->expansion();
  EXPECT_EQ(e.terms().size(), 10u + 15u + 15u);
  EXPECT_NEAR(e.M()[0], 840e-5, 1e-15);   // m - Xudot
  EXPECT_NEAR(e.M()[4], 1546e-5, 1e-15);  // m - Yvdot
  EXPECT_NEAR(e.M()[5], 798e-5 * -0.023 + 9.354e-5, 1e-15);
  EXPECT_NEAR(e.M()[7], 798e-5 * -0.023 - 4.646e-5, 1e-15);
  EXPECT_NEAR(e.M()[8], 83e-5, 1e-15);  // Iz - Nrdot
  ASSERT_NE(l.hull->geometry().Joint("rudder_joint"), nullptr);
  EXPECT_NEAR(l.hull->geometry().Joint("rudder_joint")->upper, 40 * kPi / 180, 1e-9);
  EXPECT_NEAR(l.hull->geometry().Joint("rudder_joint")->velocity, 5 * kPi / 180, 1e-9);
  EXPECT_NEAR(l.hull->geometry().FrameSpacingL("fore_sensor", "aft_sensor"), 1.0, 1e-9);
}

// The plugin's derivatives equal an independent transcription of mariner.m at many states.
TEST(NonlinearMariner, MatchesMarinerMTranscription) {
  Loaded l = LoadNonlinear(kMariner);
  const double U0 = 7.7175, L = 160.93;
  const double states[][4] = {{0, 0, 0, 0},
                              {0, 0, 0, 0.3},
                              {-1.2, 0.4, 0.004, -0.5},
                              {0.5, -0.8, -0.01, 0.6},
                              {-3.0, 1.5, 0.012, 0.1},
                              {0.2, 0.05, -0.002, -0.7}};
  for (const auto& s : states) {
    double ref[3];
    MarinerM(s, s[3], ref);
    double x[6] = {0.3, -0.2, 0.7, 1 + s[0] / U0, s[1] / U0, s[2] * L / U0};
    double dx[6];
    VesselSignals sig = l.Sig();
    sig[l.Slot("rudder_rad")] = s[3];
    l.hull->Derivatives(0, x, sig, dx);
    // du/dT = udot L/U0^2, dv/dT = vdot L/U0^2, dr/dT = rdot L^2/U0^2
    EXPECT_NEAR(dx[3], ref[0] * L / (U0 * U0), 1e-12 + 1e-10 * std::fabs(dx[3]));
    EXPECT_NEAR(dx[4], ref[1] * L / (U0 * U0), 1e-12 + 1e-10 * std::fabs(dx[4]));
    EXPECT_NEAR(dx[5], ref[2] * L * L / (U0 * U0), 1e-12 + 1e-10 * std::fabs(dx[5]));
    EXPECT_NEAR(dx[0], x[3] * std::cos(x[2]) - x[4] * std::sin(x[2]), 1e-14);
    EXPECT_NEAR(dx[1], x[3] * std::sin(x[2]) + x[4] * std::cos(x[2]), 1e-14);
    EXPECT_DOUBLE_EQ(dx[2], x[5]);
  }
}

// Hand-computed value at the operating point with 10 deg rudder (du' = v' = r' = 0, U' = 1):
//   Y = Yd d + Yddd d^3 + Y0 ;  N = Nd d + Nddd d^3 + N0 ; X = Xdd d^2
TEST(NonlinearMariner, HandComputedAtOperatingPoint) {
  Loaded l = LoadNonlinear(kMariner);
  const double d = 10 * kPi / 180;
  const double X = -95e-5 * d * d;
  const double Y = 278e-5 * d - 90e-5 * d * d * d - 4e-5;
  const double N = -139e-5 * d + 45e-5 * d * d * d + 3e-5;
  const double m22 = 1546e-5, m33 = 83e-5, m23 = 798e-5 * -0.023 + 9.354e-5, m32 = 798e-5 * -0.023 - 4.646e-5;
  const double det = m22 * m33 - m23 * m32;
  double x[6] = {0, 0, 0, 1, 0, 0}, dx[6];
  VesselSignals s = l.Sig();
  s[l.Slot("rudder_rad")] = d;
  l.hull->Derivatives(0, x, s, dx);
  EXPECT_NEAR(dx[3], X / 840e-5, 1e-14);
  EXPECT_NEAR(dx[4], (m33 * Y - m23 * N) / det, 1e-12);
  EXPECT_NEAR(dx[5], (m22 * N - m32 * Y) / det, 1e-12);
  EXPECT_LT(dx[5], 0);  // delta > 0 (left rudder) turns to port
}

// The analytic force Jacobian agrees with central finite differences of the expansion,
// and M * dnu/dT = U^2 f (the mass matrix is solved, not lagged).
TEST(NonlinearMariner, ForceJacobianMatchesFiniteDifferences) {
  Loaded l = LoadNonlinear(kMariner);
  const Expansion& e = l.hull->expansion();
  const double pts[][4] = {
      {0.05, 0.1, 0.2, 0.3}, {-0.2, -0.15, 0.4, -0.6}, {0, 0, 0, 0}, {-0.4, 0.3, -0.3, 0.7}};
  for (const auto& q : pts) {
    Expansion::Primes p{1.0, q[0], q[1], q[2], 1.0 + q[0]};
    const auto J = e.ForceJacobian(p, q[3]);
    const double h = 1e-6;
    for (int k = 0; k < 4; ++k) {
      Expansion::Primes pp = p, pm = p;
      double dp = q[3], dm = q[3];
      double* vp[3] = {&pp.u, &pp.v, &pp.r};
      double* vm[3] = {&pm.u, &pm.v, &pm.r};
      if (k < 3) {
        *vp[k] += h;
        *vm[k] -= h;
      } else {
        dp += h;
        dm -= h;
      }
      if (k == 0) {
        pp.u_total += h;
        pm.u_total -= h;
      }
      const auto fp = e.Forces(pp, dp), fm = e.Forces(pm, dm);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(J[i][k], (fp[i] - fm[i]) / (2 * h), 1e-9) << i << "," << k;
    }
  }
  // Mass-matrix consistency at a turning state.
  double x[6] = {0, 0, 0, 0.8, 0.1, -0.3}, dx[6];
  VesselSignals s = l.Sig();
  s[l.Slot("rudder_rad")] = 0.4;
  l.hull->Derivatives(0, x, s, dx);
  const auto p = e.ToPrime(0.8, 0.1, -0.3);
  const auto f = e.Forces(p, 0.4);
  const auto& M = e.M();
  const double U2 = p.U * p.U;
  EXPECT_NEAR(M[0] * dx[3], U2 * f[0], 1e-15);
  EXPECT_NEAR(M[4] * dx[4] + M[5] * dx[5], U2 * f[1], 1e-15);
  EXPECT_NEAR(M[7] * dx[4] + M[8] * dx[5], U2 * f[2], 1e-15);
}

// Same check with the rigid-body Coriolis option on (finite differences of the whole force).
TEST(NonlinearTermNames, ExplicitCoriolisJacobian) {
  std::string y = kHeader;
  y.replace(y.find("in_coefficients"), 15, "explicit");
  y += "  Yr: 300\n  Nr: -166\n  Xvv: -899\n";
  ConfigNode root = ConfigNode::LoadString(y, "c.yaml");
  Expansion e = Expansion::Read(root);
  auto p = e.ToPrime(0.9, 0.2, 0.3);
  const auto J = e.ForceJacobian(p, 0.1);
  const double h = 1e-6;
  Expansion::Primes pp = p, pm = p;
  pp.r += h;
  pm.r -= h;
  auto fp = e.Forces(pp, 0.1), fm = e.Forces(pm, 0.1);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(J[i][2], (fp[i] - fm[i]) / (2 * h), 1e-9);
  // Y = Yv v + Yr r - m u r
  const auto f = e.Forces(p, 0.1);
  EXPECT_NEAR(f[1], 1e-5 * (-1160 * p.v + 300 * p.r - 798 * p.u_total * p.r), 1e-15);
}

// ---------------------------------------------------------------------------------------
// Linear limit: with only the thesis's linear terms the model equals linear_3dof.
TEST(NonlinearLinearLimit, EqualsLinear3DofOnThesisCoefficients) {
  PluginHost host;
  host.LoadLibrary(LINEAR_3DOF_PLUGIN);
  ConfigNode lin_root = ConfigNode::LoadFile(kSrc + "/hulls/mariner/mariner.yaml");
  HullContext lctx{&lin_root, LoadHullGeometry(lin_root.Path("geometry")), 527.8, 15.0, 20.84765};
  auto lin = host.registry().GetHull("linear_3dof", lin_root.Child("model"))(lctx);
  Loaded nl = LoadNonlinear(std::string(NONLINEAR_TEST_DIR) + "/linear_limit.yaml");
  // One layout for both hulls: they read the same signals.
  StandaloneChannels ch = ConnectHull(*lin);
  ch.Add({}, nl.hull->SignalsRead());
  nl.hull->Connect(ch);
  auto slot = [&](const char* name) { return ch.Signal(name); };
  const double xs[][6] = {{0, 0, 0, 1, 0, 0}, {1, 2, 0.3, 0.9, 0.05, -0.02}, {-3, 4, -1, 1.2, -0.1, 0.3}};
  for (const auto& x : xs) {
    for (int variant = 0; variant < 4; ++variant) {
      VesselSignals s = ch.MakeSignals();
      s[slot("rudder_rad")] = 0.2 - 0.1 * variant;
      if (variant >= 1) {
        s.X = 1e-4;
        s.Y = -2e-4;
        s.N = 3e-5;
      }
      if (variant >= 2) {
        s[slot("rudder_equivalent_X")] = 0.01;
        s[slot("rudder_equivalent_Y")] = -0.03;
        s[slot("rudder_equivalent_N")] = 0.02;
        s[slot("surge_speed_offset")] = 0.05;
      }
      if (variant == 3) {
        s[slot("surge_speed_set")] = 1.0;
        s[slot("surge_speed_u")] = 0.7;
      }
      double a[6], b[6];
      lin->Derivatives(0, x, s, a);
      nl.hull->Derivatives(0, x, s, b);
      for (int i = 0; i < 6; ++i) {
        EXPECT_NEAR(a[i], b[i], 1e-12 * (1 + std::fabs(a[i]))) << "state " << i << " variant " << variant;
      }
    }
  }
}

// ---------------------------------------------------------------------------------------
// 35 deg turning circle of the nonlinear Mariner at 15 kt (the IMO 35 deg rudder execute that
// mariner.m's 40 deg stops are meant for), rudder rate 5 deg/s. Values are this
// implementation's, checked by step-size convergence; see hulls/mariner_nonlinear/README.md.
TEST(NonlinearMariner, TurningCircle35DegConverges) {
  Loaded l = LoadNonlinear(kMariner);
  const double LUC = l.hull->time_scale_s();
  const double rate = 5 * kPi / 180 * LUC;  // rad per T
  for (double sign : {-1.0, 1.0}) {
    const double d = sign * 35 * kPi / 180;
    TurnResult a = Turn(*l.hull, l.ch, d, rate, 0.05, 400);
    TurnResult b = Turn(*l.hull, l.ch, d, rate, 0.025, 400);
    std::printf(
        "delta %+.0f deg: steady D/L %.4f (dT/2: %.4f), tactical %.4f, advance %.4f, U/U0 %.4f, r' %.4f\n",
        d * 180 / kPi, a.diameter_L, b.diameter_L, b.tactical_L, b.advance_L, b.speed_ratio,
        b.r_ss / b.speed_ratio);
    // Step halving: the steady diameter is a property of the steady state and changes by
    // < 1e-5 relative (RK4 error); the tactical diameter is read off the sampled track at
    // the 180 deg crossing, whose interpolation error dominates: 2e-3 relative.
    EXPECT_NEAR(a.diameter_L, b.diameter_L, 1e-4 * b.diameter_L);
    EXPECT_NEAR(a.tactical_L, b.tactical_L, 2e-3 * b.tactical_L);
    // The -35 deg steady diameter against an independent Python RK4 (h = 0.5 s, rudder
    // step) of mariner.m, D/L = 2U/(r L) = 6.90637: the steady state does not depend on the
    // rudder's approach, so 5e-5 (the Python value's rounding and its own step error).
    if (sign < 0) {
      EXPECT_NEAR(b.diameter_L, 6.90637, 5e-5);
    }
    // Regression values of this implementation, to the printed 4 decimals (+-1e-4 L covers
    // the rounding; the transient values also carry the sampling error above, hence 5e-3
    // for tactical diameter and advance).
    EXPECT_NEAR(b.diameter_L, sign < 0 ? 6.9064 : 7.1542, 1e-4);
    EXPECT_NEAR(b.tactical_L, sign < 0 ? 6.3957 : 6.6512, 5e-3);
    EXPECT_NEAR(b.advance_L, sign < 0 ? 3.5413 : 3.7062, 5e-3);
    EXPECT_LT(b.speed_ratio, 1.0);  // speed loss in the turn
    EXPECT_EQ(sign<0, b.r_ss> 0);   // right rudder (delta < 0) turns to starboard
  }
}

// The plugin library registers `nonlinear_3dof` and builds the Mariner through the registry.
TEST(NonlinearPlugin, RegistersAndBuildsMariner) {
  PluginHost host;
  host.LoadLibrary(NONLINEAR_3DOF_PLUGIN);
  ASSERT_TRUE(host.registry().Has("Hull", "nonlinear_3dof"));
  Loaded direct = LoadNonlinear(kMariner);
  ConfigNode root = ConfigNode::LoadFile(kMariner);
  HullContext ctx{&root, direct.ctx.geometry, direct.ctx.length_ft, direct.ctx.speed_kt,
                  direct.ctx.time_scale_s};
  auto hull = host.registry().GetHull("nonlinear_3dof", root.Child("model"))(ctx);
  StandaloneChannels ch = ConnectHull(*hull);
  double x[6] = {0, 0, 0.1, 0.9, 0.05, 0.1}, a[6], b[6];
  VesselSignals s = ch.MakeSignals();
  s[ch.Signal("rudder_rad")] = -0.3;
  hull->Derivatives(0, x, s, a);
  direct.hull->Derivatives(0, x, s, b);
  for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(a[i], b[i]);
  EXPECT_EQ(hull->States()[3].name, "u");
}

// ---------------------------------------------------------------------------------------
// Forces() evaluates precompiled products from a table of powers (nonlinear_3dof.cpp). It must
// give the plain term loop's numbers bit for bit: terms in any order of X, Y and N, powers
// up to 5, constants, and the four variables mixed. Exact equality is the claim itself.
TEST(NonlinearTermNames, ForcesEqualThePlainTermLoopBitwise) {
  std::string y = kHeader;
  y += "  Nddd: 45\n  Xuuuuu: -3.5\n  Y0: -4\n  Xuvrd: 93\n  N0uu: 3\n  Yvvvvr: 150\n  Xu: -184\n"
       "  Nrrrrd: 7.25\n  Yd: 278\n  N0: 3\n  Xvv: -899\n  Yuuvd: 11\n  Nv: -264\n";
  const Expansion e = Expansion::Read(ConfigNode::LoadString(y, "p.yaml"));
  ASSERT_EQ(e.terms().size(), 14u);
  auto ipow = [](double x, int n) {
    double r = 1.0;
    for (int i = 0; i < n; ++i) r *= x;
    return r;
  };
  int compared = 0;
  for (int i = 0; i < 200; ++i) {
    const auto p = e.ToPrime(0.3 + 0.01 * i, 0.2 * std::sin(0.37 * i), 0.15 * std::cos(0.21 * i));
    const double d = 0.6 * std::sin(0.13 * i + 0.4) - (i % 7 == 0 ? 0.6 : 0.0);
    std::array<double, 3> ref{0, 0, 0};
    for (const Term& t : e.terms())
      ref[t.force] += t.coeff * ipow(p.u, t.pu) * ipow(p.v, t.pv) * ipow(p.r, t.pr) * ipow(d, t.pd);
    const std::array<double, 3> f = e.Forces(p, d);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(std::memcmp(&f[k], &ref[k], sizeof(double)), 0) << "force " << k << " at " << i;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 600);
}

// On a CPU with AVX-512F, Forces() of a hull whose powers are at most 3 evaluates eight
// products at a time (nonlinear_3dof.cpp, ForcesAvx512). It must give the plain term loop's
// numbers bit for bit, as the portable form does: the Mariner's 40 terms, and a file with the
// terms in mixed order, squares and cubes of all four variables, and a rigid-body part. Inputs
// include zeros of both signs, subnormals, huge values (products overflow to inf) and NaN (for
// NaN only NaN-ness is compared: which operand's payload survives a product is not fixed).
// Exact equality is the claim itself.
TEST(NonlinearTermNames, Avx512FormEqualsThePlainTermLoopBitwise) {
  std::string y = kHeader;
  y += "  Nddd: 45\n  Y0: -4\n  Xuvrd: 93\n  N0uu: 3\n  Yvvr: 150\n  Xu: -184\n  Nrrrd: 7.25\n"
       "  Yd: 278\n  N0: 3\n  Xvv: -899\n  Yuuvd: 11\n  Nv: -264\n  Xuuuvvvrrrddd: 0.5\n";
  std::string rigid = y;
  rigid.replace(rigid.find("in_coefficients"), std::string("in_coefficients").size(), "explicit");
  const Expansion files[3] = {Expansion::Read(ConfigNode::LoadFile(kMariner)),
                              Expansion::Read(ConfigNode::LoadString(y, "p.yaml")),
                              Expansion::Read(ConfigNode::LoadString(rigid, "r.yaml"))};
  if (!files[0].UsesAvx512()) GTEST_SKIP() << "this CPU has no AVX-512F: Forces() is the portable form only";
  auto ipow = [](double x, int n) {
    double r = 1.0;
    for (int i = 0; i < n; ++i) r *= x;
    return r;
  };
  const double special[] = {0.0, -0.0, 4.9e-324, -2.2e-308, 1e-160, 1e103, -1e200, 1e308, NAN};
  int compared = 0;
  for (const Expansion& e : files) {
    ASSERT_TRUE(e.UsesAvx512());
    for (int i = 0; i < 400; ++i) {
      auto p = e.ToPrime(0.3 + 0.01 * i, 0.2 * std::sin(0.37 * i), 0.15 * std::cos(0.21 * i));
      double d = 0.6 * std::sin(0.13 * i + 0.4) - (i % 7 == 0 ? 0.6 : 0.0);
      if (i >= 200) {  // one or two variables replaced by a special value
        const double sv = special[i % 9], sw = special[(i / 9) % 9];
        double* var[4] = {&p.u, &p.v, &p.r, &d};
        *var[i % 4] = sv;
        if (i % 3 == 0) *var[(i / 4) % 4] = sw;
      }
      std::array<double, 3> ref{0, 0, 0};
      for (const Term& t : e.terms())
        ref[t.force] += t.coeff * ipow(p.u, t.pu) * ipow(p.v, t.pv) * ipow(p.r, t.pr) * ipow(d, t.pd);
      if (e.conventions().rigid_body_coriolis) {
        const double m = e.mass().m, xG = e.mass().xG;
        ref[0] += m * (p.v * p.r + xG * p.r * p.r);
        ref[1] -= m * p.u_total * p.r;
        ref[2] -= m * xG * p.u_total * p.r;
      }
      const std::array<double, 3> f = e.Forces(p, d), g = e.ForcesPortable(p, d);
      for (int k = 0; k < 3; ++k) {
        if (std::isnan(ref[k])) {
          EXPECT_TRUE(std::isnan(f[k]) && std::isnan(g[k])) << "force " << k << " at " << i;
        } else {
          EXPECT_EQ(std::memcmp(&f[k], &ref[k], sizeof(double)), 0)
              << "file " << (&e - files) << " force " << k << " at " << i << ": " << f[k] << " vs " << ref[k];
          EXPECT_EQ(std::memcmp(&g[k], &ref[k], sizeof(double)), 0) << "force " << k << " at " << i;
        }
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 3 * 400 * 3);
}

// Powers above 3 do not fit the AVX-512 table: such a hull uses the portable form.
TEST(NonlinearTermNames, PowerAboveThreeUsesThePortableForm) {
  const Expansion e =
      Expansion::Read(ConfigNode::LoadString(std::string(kHeader) + "  Xuuuu: -3.5\n  Nr: -166\n", "q.yaml"));
  EXPECT_FALSE(e.UsesAvx512());
}

TEST(NonlinearTermNames, PowerAboveTheTableLimitIsError) {
  const std::string msg = ErrorOf(std::string(kHeader) + "  Xuuuuuuuuuuuuuuuu: 1\n");  // u^16
  EXPECT_NE(msg.find("bad.yaml:11:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("power above 15"), std::string::npos) << msg;
}
