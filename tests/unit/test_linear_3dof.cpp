// linear_3dof against hand-computed values (hulls/mariner/README.md §3 and §8; digest §2).
// plugins/linear_3dof/linear_3dof.cpp is compiled into this executable, so the model is
// constructed directly from a HullContext built from the hull YAML, as the loader does.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "helmsman/channels.hpp"
#include "helmsman/config.hpp"
#include "helmsman/geometry.hpp"
#include "linear_3dof.hpp"
#include "support/test_support.hpp"

using helmsman::ConfigNode;
using helmsman::StandaloneChannels;
using helmsman::VesselSignals;
using helmsman::linear3dof::Linear3Dof;
using namespace helmsman_test;

namespace {

// The Mariner hull, built the way ScenarioLoader::LoadHull builds it.
struct MarinerFixture : ::testing::Test {
  ConfigNode yaml = ConfigNode::LoadFile(MarinerHull());
  std::unique_ptr<Linear3Dof> hull;
  // The hull's signals (rudder_rad, surge_speed_*, rudder_equivalent_*) laid out alone.
  std::unique_ptr<StandaloneChannels> ch;
  void SetUp() override {
    ConfigNode norm = yaml.Child("normalisation");
    helmsman::HullContext ctx{&yaml, helmsman::LoadHullGeometry(yaml.Path("geometry")),
                              norm.Number("length_ft"), norm.Number("speed_kt"), norm.Number("time_scale_s")};
    hull = std::make_unique<Linear3Dof>(ctx);
    ch = std::make_unique<StandaloneChannels>(std::vector<helmsman::ChannelSpec>{}, hull->SignalsRead());
    hull->Connect(*ch);
  }
  // Signals at their initial values (every named signal 0, no force).
  VesselSignals Sig() const { return ch->MakeSignals(); }
  std::size_t Slot(const char* name) const { return ch->Signal(name); }
  // dx/dT at a state (x, y, psi, u, v, r) with signals s.
  std::array<double, 6> Deriv(const std::array<double, 6>& x, const VesselSignals& s) const {
    std::array<double, 6> dx{};
    hull->Derivatives(0.0, x.data(), s, dx.data());
    return dx;
  }
  // The sway-yaw system matrix J (d[v', r']/d[v, r]) and input vector b (d[v', r']/d delta)
  // measured from Derivatives() itself. The model is linear, so central differences are
  // exact up to round-off.
  void SwayYaw(Eigen::Matrix2d& J, Eigen::Vector2d& b) const {
    const double eps = 1e-3;
    VesselSignals s = Sig();
    for (int j = 0; j < 2; ++j) {
      std::array<double, 6> xp{0, 0, 0, 1, 0, 0}, xm = xp;
      xp[4 + j] += eps;
      xm[4 + j] -= eps;
      auto dp = Deriv(xp, s), dm = Deriv(xm, s);
      J(0, j) = (dp[4] - dm[4]) / (2 * eps);
      J(1, j) = (dp[5] - dm[5]) / (2 * eps);
    }
    VesselSignals sp = Sig(), sm = Sig();
    sp[Slot("rudder_rad")] = eps;
    sm[Slot("rudder_rad")] = -eps;
    std::array<double, 6> x0{0, 0, 0, 1, 0, 0};
    auto dp = Deriv(x0, sp), dm = Deriv(x0, sm);
    b << (dp[4] - dm[4]) / (2 * eps), (dp[5] - dm[5]) / (2 * eps);
  }
};

// Round-off bound for quantities of order 1 computed from a handful of products of the
// coefficients: a few ulps relative.
constexpr double kRoundoff = 1e-12;

TEST_F(MarinerFixture, CodeFormCoefficients) {
  // Digest §2.2 "final" column; these are exact decimal transcriptions of Table II-3 with
  // the code's signs, so only double round-off (relative 1e-15) separates them.
  const auto& c = hull->code();
  EXPECT_NEAR(c.A11, 0.015, 1e-15);
  EXPECT_NEAR(c.B11, 0.01243, 1e-15);
  EXPECT_NEAR(c.A21, 0.00027, 1e-15);
  EXPECT_NEAR(c.B21, 0.0051, 1e-15);
  EXPECT_NEAR(c.A12, 0.000197, 1e-15);
  EXPECT_NEAR(c.B12, 0.00351, 1e-15);
  EXPECT_NEAR(c.A22, 0.00068, 1e-15);
  EXPECT_NEAR(c.B22, 0.00227, 1e-15);
  EXPECT_NEAR(c.A33, 0.0085, 1e-15);
  EXPECT_NEAR(c.B33, 0.0012, 1e-15);
  EXPECT_NEAR(c.KA1, +0.0027, 1e-15);  // KA1 = -YDELR = +0.0027 (not negated twice)
  EXPECT_NEAR(c.KB1, -0.00126, 1e-15);
  EXPECT_EQ(c.KC1, 0.0);
  EXPECT_NEAR(c.NC, 0.0012, 1e-15);  // NC = -Xu * u0
  // D = 0.015*0.00068 - 0.000197*0.00027 = 1.014681e-5 exactly in decimal.
  EXPECT_NEAR(c.D, 1.014681e-5, 1e-5 * kRoundoff);
  // Normalisation comes through to the Hull base class.
  EXPECT_DOUBLE_EQ(hull->length_ft(), 527.8);
  EXPECT_DOUBLE_EQ(hull->speed_kt(), 15.0);
  EXPECT_DOUBLE_EQ(hull->time_scale_s(), 20.84765);
  EXPECT_DOUBLE_EQ(hull->geometry().length_ft, 527.8);
}

TEST_F(MarinerFixture, StatesAreTheRequiredSix) {
  auto st = hull->States();
  ASSERT_EQ(st.size(), 6u);
  const char* names[] = {"x_L", "y_L", "psi_rad", "u", "v", "r"};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(st[i].name, names[i]);
  EXPECT_EQ(st[3].initial, 1.0);  // u starts at u1
}

// Hand computation at psi = 30 deg, u = 0.9, v = 0.05, r = -0.02, delta = 0.1 rad,
// external X = 3e-5, Y = 1e-4, N = -2e-5 (prime units):
//   IF1 = 0.0027*0.1 + 1e-4                 = 3.7e-4
//   IF2 = -0.00126*0.1 - 2e-5               = -1.46e-4
//   IF3 = 0 + 0.0012 + 3e-5                 = 1.23e-3
//   I1  = -0.01243*0.05 - 0.0051*(-0.02) + IF1  = -1.495e-4
//   I2  = -0.00351*0.05 - 0.00227*(-0.02) + IF2 = -2.761e-4
//   I3  = -0.0012*0.9 + IF3                 = 1.5e-4
//   v'  = (I1*0.00068 - I2*0.00027)/1.014681e-5 = -2.672071320937e-3
//   r'  = (I2*0.015 - I1*0.000197)/1.014681e-5  = -4.052552969850e-1
//   u'  = I3/0.0085                          = 1.764705882353e-2
//   x'  = 0.9 cos30 - 0.05 sin30 = 0.7544228634060;  y' = 0.9 sin30 + 0.05 cos30 = 0.4933012701892
TEST_F(MarinerFixture, DerivativesAtAChosenState) {
  VesselSignals s = Sig();
  s[Slot("rudder_rad")] = 0.1;
  s.X = 3e-5;
  s.Y = 1e-4;
  s.N = -2e-5;
  const double psi = 30.0 * M_PI / 180.0;
  auto dx = Deriv({0.3, -0.7, psi, 0.9, 0.05, -0.02}, s);
  // The literals carry 13 significant digits: tolerance 1e-12 relative to each value.
  EXPECT_NEAR(dx[0], 7.544228634060e-01, 1e-12);
  EXPECT_NEAR(dx[1], 4.933012701892e-01, 1e-12);
  EXPECT_NEAR(dx[2], -0.02, 1e-15);
  EXPECT_NEAR(dx[3], 1.764705882353e-02, 1e-14);
  EXPECT_NEAR(dx[4], -2.672071320937e-03, 1e-15);
  EXPECT_NEAR(dx[5], -4.052552969850e-01, 1e-12);
}

// The same state with a propulsion plant setting u = 1.2 and a wave speed offset 0.05:
// kinematics use u_eff = 1.25, the hull's own surge equation is frozen (u' = 0), sway and
// yaw are unchanged (they do not depend on u in the linear model).
TEST_F(MarinerFixture, PropulsionSetsEffectiveSpeedAndFreezesSurge) {
  VesselSignals s = Sig();
  s[Slot("rudder_rad")] = 0.1;
  s.X = 3e-5;
  s.Y = 1e-4;
  s.N = -2e-5;
  s[Slot("surge_speed_set")] = 1.0;
  s[Slot("surge_speed_u")] = 1.2;
  s[Slot("surge_speed_offset")] = 0.05;
  const double psi = 30.0 * M_PI / 180.0;
  auto dx = Deriv({0.3, -0.7, psi, 0.9, 0.05, -0.02}, s);
  EXPECT_NEAR(dx[0], 1.057531754731e+00, 1e-12);
  EXPECT_NEAR(dx[1], 6.683012701892e-01, 1e-12);
  EXPECT_EQ(dx[3], 0.0);
  EXPECT_NEAR(dx[4], -2.672071320937e-03, 1e-15);
  EXPECT_NEAR(dx[5], -4.052552969850e-01, 1e-12);
}

// Rudder-equivalent inputs (waves) are multiplied by the hull's own KA1/KB1/KC1:
// rudder_equivalent_Y = 0.1 alone gives the same sway force as delta = 0.1 but no yaw moment.
TEST_F(MarinerFixture, RudderEquivalentInputsUseHullCoefficients) {
  VesselSignals a = Sig(), b = Sig();
  a[Slot("rudder_equivalent_Y")] = 0.1;
  b.Y = 0.0027 * 0.1;  // KA1 * 0.1 as a plain force
  auto da = Deriv({0, 0, 0, 1, 0, 0}, a), db = Deriv({0, 0, 0, 1, 0, 0}, b);
  EXPECT_NEAR(da[4], db[4], 1e-15);
  EXPECT_NEAR(da[5], db[5], 1e-15);
  VesselSignals c = Sig(), d = Sig();
  c[Slot("rudder_equivalent_N")] = 0.1;
  d.N = -0.00126 * 0.1;
  auto dc = Deriv({0, 0, 0, 1, 0, 0}, c), dd = Deriv({0, 0, 0, 1, 0, 0}, d);
  EXPECT_NEAR(dc[4], dd[4], 1e-15);
  EXPECT_NEAR(dc[5], dd[5], 1e-15);
  // At the operating point u = 1 with no inputs the surge equation is in equilibrium.
  auto d0 = Deriv({0, 0, 0, 1, 0, 0}, Sig());
  EXPECT_NEAR(d0[3], 0.0, 1e-15);
}

TEST_F(MarinerFixture, SwayYawEigenvalues) {
  Eigen::Matrix2d J;
  Eigen::Vector2d b;
  SwayYaw(J, b);
  Eigen::EigenSolver<Eigen::Matrix2d> es(J);
  ASSERT_EQ(es.info(), Eigen::Success);
  std::vector<double> ev;
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(es.eigenvalues()[i].imag(), 0.0, 1e-12);  // real modes
    ev.push_back(es.eigenvalues()[i].real());
  }
  std::sort(ev.begin(), ev.end());
  // README §8 prints 4 decimals (-3.7233, -0.2730); rounding allows 5e-5. The exact values
  // from the coefficients are -3.723296130 and -0.273033751 (hand computation with the
  // closed form of a 2x2 characteristic polynomial), checked to 1e-8 (finite differences
  // of a linear function: round-off only, about eps/1e-3 * |J| ~ 1e-12).
  EXPECT_NEAR(ev[0], -3.7233, 5e-5);
  EXPECT_NEAR(ev[1], -0.2730, 5e-5);
  EXPECT_NEAR(ev[0], -3.723296130105912, 1e-8);
  EXPECT_NEAR(ev[1], -0.2730337509108798, 1e-8);
  // Straight-line stable, time constants 0.2686 T and 3.663 T (README §8, 4 digits).
  EXPECT_NEAR(-1.0 / ev[0], 0.2686, 5e-5);
  EXPECT_NEAR(-1.0 / ev[1], 3.663, 5e-4);
}

TEST_F(MarinerFixture, SteadyRudderGains) {
  Eigen::Matrix2d J;
  Eigen::Vector2d b;
  SwayYaw(J, b);
  // Steady state: 0 = J [v r]' + b delta  =>  [v r]'/delta = -J^-1 b.
  Eigen::Vector2d g = -J.fullPivLu().solve(b);
  // README §8: v'/delta = +1.2171, r'/delta = -2.4371 (4 decimals: rounding 5e-5); exact
  // values from the coefficients 1.217147677 and -2.437087377 to round-off (1e-8).
  EXPECT_NEAR(g(0), 1.2171, 5e-5);
  EXPECT_NEAR(g(1), -2.4371, 5e-5);
  EXPECT_NEAR(g(0), 1.2171476767069638, 1e-8);
  EXPECT_NEAR(g(1), -2.437087376758345, 1e-8);
  // Sign convention (seed lines 798-800): negative (right) rudder gives positive yaw rate.
  EXPECT_GT(-g(1), 0.0);
}

TEST_F(MarinerFixture, SurgeTimeConstant) {
  // du'/du = -B33/A33; time constant A33/B33 = 0.0085/0.0012 = 7.0833 T (README §8: 7.083,
  // 3 decimals: rounding 5e-4). Linear, so the difference quotient is exact to round-off.
  VesselSignals s = Sig();
  auto d1 = Deriv({0, 0, 0, 1.1, 0, 0}, s), d0 = Deriv({0, 0, 0, 0.9, 0, 0}, s);
  const double slope = (d1[3] - d0[3]) / 0.2;
  EXPECT_NEAR(-1.0 / slope, 7.083, 5e-4);
  EXPECT_NEAR(-1.0 / slope, 0.0085 / 0.0012, 1e-10);
  EXPECT_NEAR(-1.0 / slope * hull->time_scale_s(), 147.7, 0.05);  // 147.67 s, README §8
}

// A singular mass matrix is rejected with a message naming the coefficients block.
TEST(Linear3DofErrors, SingularMassMatrixAndPositiveSurgeMass) {
  const std::string hull_path = MarinerHull();
  auto make = [&](const std::vector<std::string>& overrides) {
    ConfigNode y = ConfigNode::LoadFile(hull_path, overrides);
    ConfigNode norm = y.Child("normalisation");
    helmsman::HullContext ctx{&y, helmsman::LoadHullGeometry(y.Path("geometry")), norm.Number("length_ft"),
                              norm.Number("speed_kt"), norm.Number("time_scale_s")};
    Linear3Dof h(ctx);
  };
  // Yrdot = -0.015 and Nvdot = -0.00068 make A21 = A11 and A12 = A22, so that
  // D = A11*A22 - A12*A21 = 0 exactly in floating point.
  std::string m = MessageOf<helmsman::ConfigError>([&] {
    make({"coefficients.Yrdot=-0.015", "coefficients.Nvdot=-0.00068"});
  });
  EXPECT_TRUE(Contains(m, "coefficients: the sway-yaw mass matrix is singular")) << m;
  EXPECT_TRUE(Contains(m, hull_path)) << m;
  m = MessageOf<helmsman::ConfigError>([&] { make({"coefficients.Xudot_minus_m=0.0085"}); });
  EXPECT_TRUE(Contains(m, "coefficients.Xudot_minus_m: must be negative")) << m;
}

}  // namespace
