// Standard manoeuvres: metrics on synthetic tracks with known answers, the zig-zag law at
// hand-computed points, and every hull in hulls/ (turning circle, zig-zags, grid convergence).
#include <gtest/gtest.h>

#include <boost/filesystem.hpp>
#include <cmath>

#include "helmsman/channels.hpp"
#include "helmsman/config.hpp"
#include "helmsman/plugin.hpp"
#include "manoeuvre_metrics.hpp"
#include "manoeuvre_run.hpp"

namespace fs = boost::filesystem;
using namespace helmsman;
using namespace helmsman::manoeuvre;

namespace {
constexpr double kPi = 3.14159265358979323846;

PluginHost& Host() {
  static PluginHost* h = [] {
    auto* p = new PluginHost;
    p->LoadDirectory(HELMSMAN_PLUGIN_DIR);
    return p;
  }();
  return *h;
}

std::string Hull(const std::string& name) {
  return std::string(HELMSMAN_SOURCE_DIR) + "/hulls/" + name + "/" + name + ".yaml";
}

HullInfo Info(const std::string& name) { return ProbeHull(Host(), Hull(name)); }

// A circle of radius R at yaw rate w, starboard, executed at T = 0 (command -10 deg).
Track Circle(double R, double w, double T_end, double dT) {
  Track t;
  for (double T = 0; T <= T_end + 1e-12; T += dT) {
    const double th = w * T;
    t.T.push_back(T);
    t.x.push_back(R * std::sin(th));
    t.y.push_back(R * (1 - std::cos(th)));
    t.psi_deg.push_back(th * 180 / kPi);
    t.u.push_back(R * w);
    t.v.push_back(0);
    t.r.push_back(w);
    t.rudder_deg.push_back(-10);
    t.cmd_rudder_deg.push_back(-10);
  }
  return t;
}
}  // namespace

TEST(ManoeuvreMetrics, CircleOfKnownRadius) {
  const double R = 2.0, w = 0.5;
  Track t = Circle(R, w, 40.0, 0.01);
  t.time_scale_s = 20.0;
  TurningMetrics m = Turning(t);
  EXPECT_DOUBLE_EQ(m.execute_T, 0.0);
  EXPECT_EQ(m.side, 1.0);
  // Linear interpolation on the circle: error <= R (w dT)^2 / 8 = 6e-6 L.
  EXPECT_NEAR(m.advance_L, R, 1e-4);
  EXPECT_NEAR(m.transfer_L, R, 1e-4);
  EXPECT_NEAR(m.tactical_diameter_L, 2 * R, 1e-4);
  EXPECT_NEAR(m.advance_180_L, 0.0, 1e-4);
  EXPECT_NEAR(m.steady_diameter_L, 2 * R, 1e-9);
  EXPECT_NEAR(m.steady_diameter_rate_L, 2 * R, 1e-12);
  EXPECT_NEAR(m.T90, kPi / 2 / w, 1e-9);
  EXPECT_NEAR(m.t180_s, kPi / w * 20.0, 1e-6);
  EXPECT_NEAR(m.steady_r, w, 1e-12);
  EXPECT_NEAR(m.steady_r_deg_s, w * 180 / kPi / 20.0, 1e-12);
  EXPECT_NEAR(m.speed_loss, 0.0, 1e-12);
  EXPECT_TRUE(m.steady);
  // The same circle to port (mirror y, psi, command).
  for (std::size_t i = 0; i < t.size(); ++i) {
    t.y[i] = -t.y[i];
    t.psi_deg[i] = -t.psi_deg[i];
    t.cmd_rudder_deg[i] = 10;
  }
  TurningMetrics p = Turning(t);
  EXPECT_EQ(p.side, -1.0);
  EXPECT_NEAR(p.transfer_L, R, 1e-4);
  EXPECT_NEAR(p.tactical_diameter_L, 2 * R, 1e-4);
}

TEST(ManoeuvreMetrics, SinusoidalHeadingZigzag) {
  // chi = A sin(w T), check 10 deg: reversals at w T = asin(c/A) + k pi, overshoots A - c,
  // period 2 pi / w (reversal 1 -> 3).
  const double A = 15, c = 10, w = 0.2, dT = 0.001;
  Track t;
  for (double T = 0; T <= 80; T += dT) {
    t.T.push_back(T);
    t.x.push_back(T);
    t.y.push_back(0);
    t.psi_deg.push_back(A * std::sin(w * T));
    t.u.push_back(1);
    t.v.push_back(0);
    t.r.push_back(A * w * std::cos(w * T) * kPi / 180);
    t.rudder_deg.push_back(0);
    t.cmd_rudder_deg.push_back(0);
  }
  ZigzagMetrics m = Zigzag(t, c, 0.0);
  EXPECT_FALSE(m.reversals_from_command);
  ASSERT_GE(m.reversal_T.size(), 4u);
  const double a = std::asin(c / A);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(m.reversal_T[k], (a + k * kPi) / w, 1e-6) << k;
  EXPECT_NEAR(m.first_overshoot_deg, A - c, 1e-6);
  EXPECT_NEAR(m.second_overshoot_deg, A - c, 1e-6);
  EXPECT_NEAR(m.overshoot_T[0], kPi / 2 / w, 1e-3);
  EXPECT_NEAR(m.period_T, 2 * kPi / w, 1e-6);
  EXPECT_NEAR(m.time_to_first_reversal_T, a / w, 1e-6);
  EXPECT_NEAR(m.reach_at_check_L, a / w, 1e-6);  // U = 1: path = time
  // With a command that reverses at the same points (sampled), the command is used.
  for (std::size_t i = 0; i < t.size(); ++i) {
    int n = 0;
    for (double r : m.reversal_T) n += t.T[i] >= r ? 1 : 0;
    t.cmd_rudder_deg[i] = n % 2 == 0 ? -10 : 10;
  }
  ZigzagMetrics q = Zigzag(t, c, 0.0);
  EXPECT_TRUE(q.reversals_from_command);
  EXPECT_NEAR(q.reversal_T[0], m.reversal_T[0], dT);
  EXPECT_NEAR(q.first_overshoot_deg, A - c, 1e-6);
  EXPECT_NEAR(q.period_T, 2 * kPi / w, 2 * dT);
}

TEST(ManoeuvreMetrics, ImoLimits) {
  EXPECT_DOUBLE_EQ(FirstOvershootLimit10(5), 10);
  EXPECT_DOUBLE_EQ(FirstOvershootLimit10(20), 15);
  EXPECT_DOUBLE_EQ(FirstOvershootLimit10(30), 20);
  EXPECT_DOUBLE_EQ(SecondOvershootLimit10(9.9), 25);
  EXPECT_DOUBLE_EQ(SecondOvershootLimit10(20), 32.5);
  EXPECT_DOUBLE_EQ(SecondOvershootLimit10(30), 40);
  TurningMetrics t;
  t.advance_L = 4.6;
  t.tactical_diameter_L = 4.9;
  auto c = ImoTurning(t);
  EXPECT_FALSE(c[0].pass);
  EXPECT_TRUE(c[1].pass);
}

// The zig-zag law at hand-computed points: 10/10, starboard, start_T = 1, one cycle.
TEST(ManoeuvreLaws, ZigzagHandComputed) {
  ConfigNode p = ConfigNode::LoadString(
      "type: zigzag\nrudder_deg: 10\nheading_deg: 10\ncycles: 1\nside: starboard\nstart_T: 1.0\n", "zz");
  p.Require<std::string>("type");
  BuildContext ctx;
  auto law = Host().registry().Get<GuidanceLaw>("zigzag", p.Child("type"))(p, ctx);
  p.CheckAllKeysUsed();
  // The law writes one command, the default rudder_deg; laid out alone.
  const auto written = law->CommandsWritten();
  ASSERT_EQ(written.size(), 1u);
  EXPECT_EQ(written[0].name, "rudder_deg");
  StandaloneChannels chans(written, {});
  law->Connect(chans);
  const std::size_t rudder = chans.Command("rudder_deg");
  auto mem = law->AllocateMemory();
  std::vector<double> meas;
  std::vector<std::string> ch;
  // (T, psi deg) -> expected command (delta > 0 = port rudder). psi0 = 5 deg (at T = 1);
  // chi = psi - 5: reversal when chi >= 10 (T = 3), chi <= -10 (T = 5); after 2 reversals
  // (one cycle) the next check crossing (T = 7) sets amidships.
  const double pts[][3] = {{0, 0, 0},       {1, 5, -10},    {2, 14.9, -10}, {3, 15.01, 10}, {4, -4.9, 10},
                           {5, -5.01, -10}, {6, 14.0, -10}, {7, 15.01, 0},  {8, -20, 0}};
  Commands out = chans.MakeCommands();
  for (const auto& q : pts) {
    WorldView w;
    w.T = q[0];
    w.vessels.push_back(VesselInfo{nullptr, Kinematics{0, 0, q[1] * kPi / 180, 1, 0, 0}});
    GuidanceContext c{q[0], w, 0, meas, ch};
    law->Update(c, mem.get(), out);
    EXPECT_DOUBLE_EQ(out[rudder], q[2]) << "T = " << q[0];
  }
}

// The linear Mariner's steady turn, analytically: steady state of the linear sway-yaw
// equations, (Yv v + (Yr-mu) r + Yd d = 0, Nv v + Nr r + Nd d = 0), r = -2.4372 d (rad/T);
// 15 deg starboard: r = 0.6374, digest D = 2 u / r' = 3.13 L; the midship point moves at
// U = sqrt(u^2 + v^2), so its circle has D = 2 U / r.
TEST(ManoeuvreHulls, LinearMarinerSteadyTurnAnalytic) {
  const HullInfo h = Info("mariner");
  const double Yv = -0.01243, Yr = -0.0051, Yd = 0.0027, Nv = -0.00351, Nr = -0.00227, Nd = -0.00126;
  const double d = -15 * kPi / 180, det = Yv * Nr - Nv * Yr;
  const double v = -(Yd * Nr - Yr * Nd) * d / det, r = -(Yv * Nd - Nv * Yd) * d / det;
  // The digest's r' = 2.4371 delta, printed to 5 figures: +-5e-5 on the gain is 1.3e-5 in r.
  EXPECT_NEAR(r, 2.4371 * 15 * kPi / 180, 2e-5);
  ManoeuvreRun run = RunManoeuvre(Host(), h, "turning_circle", 0.02, "", "starboard", 15.0);
  const auto& m = run.turning;
  ASSERT_TRUE(m.steady);
  EXPECT_NEAR(m.steady_r, r, 1e-6);
  EXPECT_NEAR(2 * m.u_steady / m.steady_r, 2.0 / r, 1e-5);  // 2 u / r' = 3.1347 L
  EXPECT_NEAR(2 * m.u_steady / m.steady_r, 3.13, 0.01);     // digest: about 3.13 L
  EXPECT_NEAR(m.steady_diameter_L, 2 * std::hypot(1.0, v) / r, 1e-5);
  EXPECT_NEAR(m.steady_diameter_rate_L, m.steady_diameter_L, 1e-6);
  EXPECT_NEAR(m.u_steady, 1.0, 1e-9);  // the surge equation holds u0 (X_delta = 0)
}

// Every hull in hulls/: turning circle and zig-zags against the values of this
// implementation (dt_T = 0.02, RK4; see plugins/manoeuvres/README.md section 6), and the
// change when the step is doubled.
struct Expected {
  double advance, transfer, tactical, diameter, speed_loss, os10_1, os10_2, os20_1;
};
TEST(ManoeuvreHulls, EveryHullTurningAndZigzag) {
  const std::map<std::string, Expected> expected = {
      {"mariner", {2.98857, 1.20113, 2.80620, 1.85856, -0.18581, 5.8717, 9.6237, 17.2605}},
      // Chislett Mariner from its trimmed approach (+1.1078 deg of rudder holds it straight;
      // from the zero-rudder start these were 3.50463, 2.60869, 6.39293, 6.90637, 0.22123,
      // 5.2481, 4.6397, 7.8456).
      {"mariner_nonlinear", {3.57998, 2.62466, 6.41196, 6.91729, 0.21908, 4.3449, 5.4321, 7.3978}},
      // Son & Nomoto container ship (linear, rudder stops 10 deg: the "20/20" zig-zag is
      // clipped at 10 deg; its steady speed rises with the drift angle as the surge is held).
      {"container_son_nomoto", {5.14226, 2.78262, 5.77736, 4.31945, -0.02936, 4.2294, 7.4904, 6.8592}},
      // Son & Nomoto 4-DOF (MSS container.m) at 7.0 m/s with 66.85 rpm held, stops 10 deg.
      {"container_4dof", {5.72807, 3.87582, 8.47975, 8.22003, 0.19755, 3.4876, 4.6563, 4.4972}},
      // KVLCC2 (MMG standard method) at 1.179 m/s with 11.85 rps held; the full-scale ship is
      // the same nondimensionally (Froude scaling in data).
      {"kvlcc2_l7", {3.08133, 1.33158, 3.11835, 2.32330, 0.61696, 5.1105, 13.8036, 10.8989}},
      {"kvlcc2_full", {3.08133, 1.33158, 3.11835, 2.32330, 0.61696, 5.1105, 13.8036, 10.8989}}};
  int n = 0;
  for (fs::directory_iterator it(fs::path(HELMSMAN_SOURCE_DIR) / "hulls"), end; it != end; ++it) {
    const std::string name = it->path().filename().string();
    if (!fs::exists(it->path() / (name + ".yaml"))) continue;
    SCOPED_TRACE(name);
    ++n;
    auto e = expected.find(name);
    ASSERT_NE(e, expected.end()) << "new hull " << name << ": add its expected manoeuvre values";
    const HullInfo h = Info(name);
    const auto tc = RunManoeuvre(Host(), h, "turning_circle", 0.02, "").turning;
    const auto tc4 = RunManoeuvre(Host(), h, "turning_circle", 0.04, "").turning;
    EXPECT_NEAR(tc.advance_L, e->second.advance, 1e-4);
    EXPECT_NEAR(tc.transfer_L, e->second.transfer, 1e-4);
    EXPECT_NEAR(tc.tactical_diameter_L, e->second.tactical, 1e-4);
    EXPECT_NEAR(tc.steady_diameter_L, e->second.diameter, 1e-4);
    EXPECT_NEAR(tc.speed_loss, e->second.speed_loss, 1e-4);
    // Grid convergence dt_T 0.04 vs 0.02: observed changes <= 1e-4 L (turning is sampled
    // once, at execute, so only the integration error enters); tolerance 5e-4 L.
    EXPECT_NEAR(tc4.advance_L, tc.advance_L, 5e-4);
    EXPECT_NEAR(tc4.tactical_diameter_L, tc.tactical_diameter_L, 5e-4);
    EXPECT_NEAR(tc4.steady_diameter_L, tc.steady_diameter_L, 5e-4);
    const auto z10 = RunManoeuvre(Host(), h, "zigzag_10_10", 0.02, "").zigzag;
    const auto z20 = RunManoeuvre(Host(), h, "zigzag_20_20", 0.02, "").zigzag;
    EXPECT_NEAR(z10.first_overshoot_deg, e->second.os10_1, 1e-3);
    EXPECT_NEAR(z10.second_overshoot_deg, e->second.os10_2, 1e-3);
    EXPECT_NEAR(z20.first_overshoot_deg, e->second.os20_1, 1e-3);
    // Zig-zag grid convergence with the guidance sample period held at 0.04 T for both
    // steps (the reversal is quantised by the sample period; with period = dt the
    // overshoots move by up to 0.35 deg, the sampling effect, not integration error).
    for (const char* t : {"zigzag_10_10", "zigzag_20_20"}) {
      const auto a = RunManoeuvre(Host(), h, t, 0.02, "", "starboard", kNaN, 0.04).zigzag;
      const auto b = RunManoeuvre(Host(), h, t, 0.04, "", "starboard", kNaN, 0.04).zigzag;
      EXPECT_NEAR(a.first_overshoot_deg, b.first_overshoot_deg, 0.01) << t;
      EXPECT_NEAR(a.second_overshoot_deg, b.second_overshoot_deg, 0.01) << t;
      EXPECT_NEAR(a.time_to_first_reversal_s, b.time_to_first_reversal_s, 1e-6) << t;
    }
  }
  EXPECT_GE(n, 2);
}
