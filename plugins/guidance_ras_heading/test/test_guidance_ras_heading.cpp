// Tests of the hdgras_autopilot guidance law: HDGRAS, the autopilot, SWTCH/SWTCHF at
// hand-computed points, the plugin's Update()/EvaluateContinuous(), the zero-order-hold
// option, and an end-to-end alongside scenario through Scenario::Load / Simulate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "hdgras.hpp"
#include "helmsman/channels.hpp"
#include "helmsman/config.hpp"
#include "helmsman/errors.hpp"
#include "helmsman/geometry.hpp"
#include "helmsman/output.hpp"
#include "helmsman/plugin.hpp"
#include "helmsman/scenario.hpp"
#include "helmsman/simulator.hpp"
#include "rbmeas.hpp"

namespace helmsman::ras {
std::unique_ptr<GuidanceLaw> MakeHdgrasAutopilot(const ConfigNode& c, const BuildContext& ctx);
}

namespace {

using namespace helmsman::ras;
constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kLUC = 20.84765;

Measurements FromGeometry(double psiA, double x1, double y1, double psiB, double x2, double y2,
                          double D = 1.0) {
  auto r = helmsman::rbmeas::Measure(psiA, x1, y1, psiB, x2, y2, D, D);
  return Measurements{r.R1, r.B1, r.BB1, r.R2, r.B2, r.BB2};
}

HdgrasInput Input(const Measurements& m, double psiB, double RSENS, double WTSENS) {
  HdgrasInput in;
  in.m = m;
  in.PSIB = psiB;
  in.RSENS = RSENS;
  in.WTSENS = WTSENS;
  return in;
}

// ---------------------------------------------------------------------------------------
// HDGRAS

// Start of the approach: A at (5, 0), B at (0, 0.4), headings 0, IS = 1, DD = 0.2.
//   DA sin(AA1) = -0.4, DDC = +0.2 -> PSIADC = 1.86642 * (0.2 - 0.4) = -0.373284 rad
//   (= -21.3876 deg: turn to port, towards A); WT = 0, PSIDIF = 0;
//   PSIDES = PSIADC + PSIB = -0.373284 -> PSIDED = 338.6124 deg.
TEST(Hdgras, ApproachStart) {
  auto o = Hdgras(Input(FromGeometry(0, 5, 0, 0, 0, 0.4), 0.0, 1.86642, 2.38692));
  EXPECT_NEAR(o.DA, 5.015974481593781, 1e-12);
  EXPECT_NEAR(o.AA1, -0.07982998571223732, 1e-12);
  EXPECT_DOUBLE_EQ(o.DDC, 0.2);
  EXPECT_NEAR(o.PSIADC, -0.373284, 1e-12);
  EXPECT_NEAR(o.WT, 0.0, 1e-15);
  EXPECT_NEAR(o.PSIDIF, 0.0, 1e-15);
  EXPECT_NEAR(o.PSIDES, -0.373284, 1e-12);
  EXPECT_NEAR(o.PSIDED, 338.61240224023857, 1e-9);
  EXPECT_NEAR(o.PSIADD, 338.61240224023857, 1e-9);
  // A1 = 2 pi + AA1 -> 360 - 4.574 deg (the prose's "360 degrees - relative bearing")
  EXPECT_NEAR(o.A1D, 360.0 - 4.573921259900861, 1e-6);
}

// On station (B 0.2 L to starboard, abeam, headings equal): no correction at all.
TEST(Hdgras, OnStationNoCorrection) {
  auto o = Hdgras(Input(FromGeometry(0.3, 1, 2, 0.3, 1 - 0.2 * std::sin(0.3), 2 + 0.2 * std::cos(0.3)), 0.3,
                        1.99765, 0.7357));
  EXPECT_NEAR(o.DA, 0.2, 1e-12);
  EXPECT_NEAR(o.AA1, -90 * kDeg, 1e-9);  // A abeam to port
  EXPECT_NEAR(o.PSIADC, 0.0, 1e-9);
  EXPECT_NEAR(o.PSIDIF, 0.0, 1e-12);
  EXPECT_NEAR(o.PSIDES, 0.3, 1e-9);
}

// PSIDIF = psiA - psiB for small heading differences (alongside, B 0.2 L to starboard).
TEST(Hdgras, PsidifIsHeadingDifference) {
  for (double dpsi_deg : {-3.0, -1.0, 0.5, 2.0, 5.0}) {
    const double psiB = -1.0 * kDeg, psiA = psiB + dpsi_deg * kDeg;
    auto o = Hdgras(Input(FromGeometry(psiA, 0, 0, psiB, 0.02, 0.2), psiB, 1.99765, 0.7357));
    EXPECT_NEAR(o.WT, std::sin(dpsi_deg * kDeg), 1e-14) << dpsi_deg;
    EXPECT_NEAR(o.PSIDIF, dpsi_deg * kDeg, 1e-13) << dpsi_deg;
    // PSIDES - psiB = RSENS*(lateral error) + WTSENS*(psiA - psiB)
    EXPECT_NEAR(o.PSIDES - psiB, o.PSIADC + 0.7357 * dpsi_deg * kDeg, 1e-13);
  }
}

// The ARSIN guard: |WT| > 1 (only from round-off or inconsistent spacings) is clamped.
TEST(Hdgras, ArcsinClamp) {
  Measurements m{1.0, 0, 90 * kDeg, 0.2, 0, -90 * kDeg};  // R1 sin BB1 - R2 sin BB2 = 1.2
  auto in = Input(m, 0.0, 1.0, 1.0);
  auto o = Hdgras(in);
  EXPECT_DOUBLE_EQ(o.WT, 1.0);
  EXPECT_DOUBLE_EQ(o.PSIDIF, std::asin(1.0));
  EXPECT_FALSE(std::isnan(o.PSIDES));
  in.RD = 1.0;
  in.m = Measurements{0.2, 0, -90 * kDeg, 1.0, 0, 90 * kDeg};  // -1.2 -> -1
  EXPECT_DOUBLE_EQ(Hdgras(in).WT, -1.0);
  // the alternative reading: shrink by 0.99 until |WT| <= 1: 1.2*0.99^19 = 0.99140...
  in.m = m;
  in.guard = ArcsinGuard::kShrink;
  in.shrink_factor = 0.99;
  EXPECT_NEAR(Hdgras(in).WT, 0.9914023486027039, 1e-12);
  // inside [-1, 1] both leave WT alone
  EXPECT_DOUBLE_EQ(GuardArcsinArgument(0.7, ArcsinGuard::kClamp, 0.99), 0.7);
  EXPECT_DOUBLE_EQ(GuardArcsinArgument(-1.0, ArcsinGuard::kShrink, 0.99), -1.0);
}

// Starboard side to (IS = 0): B 0.4 L to port of A; DDC = -DD -> PSIADC = +0.373 (to starboard).
TEST(Hdgras, StarboardSideTo) {
  auto in = Input(FromGeometry(0, 5, 0, 0, 0, -0.4), 0.0, 1.86642, 2.38692);
  in.IS = 0;
  auto o = Hdgras(in);
  EXPECT_DOUBLE_EQ(o.DDC, -0.2);
  EXPECT_NEAR(o.PSIADC, 0.373284, 1e-12);
  // IS = 1 with B on the wrong (port) side: heads for the starboard side, PSIADC = R*(0.2+0.4)
  in.IS = 1;
  EXPECT_NEAR(Hdgras(in).PSIADC, 1.86642 * 0.6, 1e-12);
}

// Arithmetic (faithful) vs circular mean when the bearings straddle +-180 deg.
TEST(Hdgras, MeanBearing) {
  EXPECT_DOUBLE_EQ(CentreBearing(3.1, -3.1, false), 0.0);  // the faithful 180 deg flip
  EXPECT_NEAR(std::fabs(CentreBearing(3.1, -3.1, true)), 3.14159265358979, 1e-12);
  EXPECT_NEAR(CentreBearing(0.2, 0.4, true), 0.3, 1e-15);
  EXPECT_DOUBLE_EQ(CentreBearing(0.2, 0.4, false), 0.30000000000000004);
}

// ---------------------------------------------------------------------------------------
// Autopilot and DDUMB wraps

TEST(RasAutopilot, DdumbWraps) {
  // YAWD2 = 359, PSIDED = 1: 358 -> -2 (turn 2 deg to starboard: negative = right rudder)
  auto a = Autopilot(359 * kDeg, 0.0, 1.0, 0.0, 1.0, 30.0);
  EXPECT_NEAR(a.YAWD2, 359.0, 1e-9);
  EXPECT_NEAR(a.DDUMB, -2.0, 1e-9);
  EXPECT_NEAR(a.DLTS, -2.0, 1e-9);
  // YAWD2 = 1, PSIDED = 359: -358 -> +2
  a = Autopilot(1 * kDeg, 0.0, 359.0, 0.0, 1.0, 30.0);
  EXPECT_NEAR(a.DDUMB, 2.0, 1e-9);
  // a negative heading is wrapped by DEGRAD(0,0): psi = -1 deg -> YAWD2 = 359
  a = Autopilot(-1 * kDeg, 0.0, 1.0, 0.0, 1.0, 30.0);
  EXPECT_NEAR(a.YAWD2, 359.0, 1e-9);
  EXPECT_NEAR(a.DDUMB, -2.0, 1e-9);
  // exactly 180 is not wrapped (GT / LT tests)
  a = Autopilot(180 * kDeg, 0.0, 0.0, 0.0, 1.0, 30.0);
  EXPECT_NEAR(a.DDUMB, 180.0, 1e-9);
  // a single pass, as listed: 170 + 430 = 600 -> 240 (not wrapped again)
  a = Autopilot(170 * kDeg, 430.0 / 1.0 * kDeg, 0.0, 1.0, 1.0, 30.0);
  EXPECT_NEAR(a.BDOT2D, 430.0, 1e-9);
  EXPECT_NEAR(a.DDUMB, 240.0, 1e-9);
}

TEST(RasAutopilot, RateFeedbackGainAndLimit) {
  // r = 0.1 rad/T -> BDOT2D = 5.729578 deg/T; VFBG 0.5 -> +2.864789; heading error 0
  auto a = Autopilot(10 * kDeg, 0.1, 10.0, 0.5, 2.0, 30.0);
  EXPECT_NEAR(a.BDOT2D, 5.729577951308233, 1e-12);
  EXPECT_NEAR(a.DDUMB, 2.8647889756541165, 1e-9);
  EXPECT_NEAR(a.DLTS, 5.729577951308233, 1e-9);
  // desired heading above the current one -> negative (right) rudder, limited at -30
  a = Autopilot(0.0, 0.0, 2.0, 0.0, 23.41847, 30.0);
  EXPECT_NEAR(a.DDUMB, -2.0, 1e-12);
  EXPECT_DOUBLE_EQ(a.DLTS, -30.0);
  a = Autopilot(0.0, 0.0, 358.0, 0.0, 23.41847, 25.0);
  EXPECT_DOUBLE_EQ(a.DLTS, 25.0);
  // 1.0 deg error * 23.41847 = 23.41847 (below the stops)
  a = Autopilot(1 * kDeg, 0.0, 0.0, 0.0, 23.41847, 30.0);
  EXPECT_NEAR(a.DLTS, 23.41847, 1e-9);
}

// ---------------------------------------------------------------------------------------
// SWTCH / SWTCHF

// A abeam to port of B (AA1 = -90 deg), DA = 0.2 - AMDY (IS = 1, DD = 0.2) -> AMDX = 0.
struct Sched {
  ScheduleParams p;
  ScheduleState s;
  ScheduleOutput Call(double amdy, double amdx = 0.0, double bdot2d = 0.0, double xofs = 0.0) {
    // DA, AA1 from the wanted AMDY, AMDX: DA sin AA1 = AMDY - 0.2, DA cos AA1 = AMDX
    const double sy = amdy - 0.2, sx = amdx;
    return Schedule(p, 0.2, std::hypot(sx, sy), std::atan2(sy, sx), 1, bdot2d, xofs, s);
  }
};

TEST(Swtch, ApproachSettlingTurn) {
  Sched k;
  auto o = k.Call(-0.1);
  EXPECT_NEAR(o.AMDY, -0.1, 1e-15);
  EXPECT_NEAR(o.AMDX, 0.0, 1e-15);
  EXPECT_EQ(k.s.set, kApproach);
  EXPECT_EQ(k.s.N, 1);
  EXPECT_DOUBLE_EQ(k.s.gains.RSENS, 1.86642);
  EXPECT_DOUBLE_EQ(k.s.gains.WTSENS, 2.38692);
  EXPECT_DOUBLE_EQ(k.s.gains.RGN, 23.41847);
  EXPECT_DOUBLE_EQ(k.s.gains.VFBG, 4.35162);
  k.Call(-0.049);  // |AMDY| < 0.05
  EXPECT_EQ(k.s.set, kSettling);
  EXPECT_EQ(k.s.N, 1);
  EXPECT_DOUBLE_EQ(k.s.gains.RSENS, 4.0);
  EXPECT_DOUBLE_EQ(k.s.gains.WTSENS, 2.38692);
  EXPECT_DOUBLE_EQ(k.s.gains.RGN, 23.41847);
  EXPECT_DOUBLE_EQ(k.s.gains.VFBG, 4.35162);
  k.Call(-0.0500001);  // not < 0.05 -> approach
  EXPECT_EQ(k.s.set, kApproach);
  k.Call(0.004);  // |AMDY| < 0.005 and |AMDX| < 0.5 -> turn, N = 2
  EXPECT_EQ(k.s.set, kTurn);
  EXPECT_EQ(k.s.N, 2);
  EXPECT_DOUBLE_EQ(k.s.gains.RSENS, 1.99765);
  EXPECT_DOUBLE_EQ(k.s.gains.WTSENS, 0.7357);
  EXPECT_DOUBLE_EQ(k.s.gains.RGN, 49.97757);
  EXPECT_DOUBLE_EQ(k.s.gains.VFBG, 0.084028);
  k.Call(0.0);
  EXPECT_EQ(k.s.N, 3);
  // back into the settling band before the latch: settling, N = 1
  k.Call(0.01);
  EXPECT_EQ(k.s.set, kSettling);
  EXPECT_EQ(k.s.N, 1);
  // on station but not alongside (|AMDX| >= 0.5): settling
  k.Call(0.0, 0.5000001);
  EXPECT_EQ(k.s.set, kSettling);
}

TEST(Swtch, CounterLatchAt150) {
  Sched k;
  for (int i = 0; i < 149; ++i) k.Call(0.0);  // N = 1 + 149 = 150
  EXPECT_EQ(k.s.N, 150);
  Sched k2 = k;
  k2.Call(0.02);  // N.GT.150 false -> settling, N = 1
  EXPECT_EQ(k2.s.set, kSettling);
  EXPECT_EQ(k2.s.N, 1);
  k.Call(0.0);  // N = 151
  EXPECT_EQ(k.s.N, 151);
  k.Call(0.02);  // latched: GO TO 1 -> turn, N = 152
  EXPECT_EQ(k.s.set, kTurn);
  EXPECT_EQ(k.s.N, 152);
  EXPECT_DOUBLE_EQ(k.s.gains.RSENS, 1.99765);
  k.Call(-0.049, 0.9);  // latched, |AMDX| 0.9 (not alongside, no reset): still turn
  EXPECT_EQ(k.s.set, kTurn);
  EXPECT_EQ(k.s.N, 153);
  k.Call(-0.06);  // |AMDY| >= 0.05 -> approach, N = 1
  EXPECT_EQ(k.s.set, kApproach);
  EXPECT_EQ(k.s.N, 1);
}

TEST(Swtch, ResetWhenFarFromAlongside) {
  Sched k;
  for (int i = 0; i < 200; ++i) k.Call(0.0);
  EXPECT_EQ(k.s.N, 201);
  k.Call(0.02, 0.9999999);  // |AMDX| <= 1.0: no reset, latched turn
  EXPECT_EQ(k.s.set, kTurn);
  k.Call(0.02, -1.01);  // |AMDX| > 1 -> N = 1 -> settling, N = 1
  EXPECT_EQ(k.s.set, kSettling);
  EXPECT_EQ(k.s.N, 1);
}

// Damping override: SWTCH increments N first and tests N.LT.150; SWTCHF tests N.LE.150 first.
TEST(Swtch, DampingOverrideOrdering) {
  Sched k;                // SWTCH
  k.Call(0.0, 0.0, 2.5);  // N 1 -> 2 < 150, |BDOT2D| > 2 -> VFBG = 1.0
  EXPECT_EQ(k.s.N, 2);
  EXPECT_DOUBLE_EQ(k.s.gains.VFBG, 1.0);
  k.Call(0.0, 0.0, 2.0);  // |BDOT2D| = 2.0 is not > 2.0
  EXPECT_DOUBLE_EQ(k.s.gains.VFBG, 0.084028);
  k.Call(0.0, 0.0, -2.5);  // sign does not matter
  EXPECT_DOUBLE_EQ(k.s.gains.VFBG, 1.0);
  k.s.N = 148;
  k.Call(0.0, 0.0, 3.0);  // N -> 149 < 150: override
  EXPECT_EQ(k.s.N, 149);
  EXPECT_DOUBLE_EQ(k.s.gains.VFBG, 1.0);
  k.Call(0.0, 0.0, 3.0);  // N -> 150, not < 150: no override
  EXPECT_EQ(k.s.N, 150);
  EXPECT_DOUBLE_EQ(k.s.gains.VFBG, 0.084028);

  Sched f;  // SWTCHF, turn VFBG 0.1
  f.p.final_form = true;
  f.p.turn.VFBG = 0.1;
  f.s.N = 149;
  f.Call(0.0, 0.0, 3.0);  // 149 <= 150: override, then N = 150
  EXPECT_EQ(f.s.N, 150);
  EXPECT_DOUBLE_EQ(f.s.gains.VFBG, 1.0);
  f.Call(0.0, 0.0, 3.0);  // 150 <= 150: override, then N = 151
  EXPECT_EQ(f.s.N, 151);
  EXPECT_DOUBLE_EQ(f.s.gains.VFBG, 1.0);
  f.Call(0.0, 0.0, 3.0);  // 151: no override
  EXPECT_EQ(f.s.N, 152);
  EXPECT_DOUBLE_EQ(f.s.gains.VFBG, 0.1);
  // the latch GO TO 1 path also applies the override rule (N = 152 > 150: none)
  f.Call(0.02, 0.0, 3.0);
  EXPECT_EQ(f.s.set, kTurn);
  EXPECT_DOUBLE_EQ(f.s.gains.VFBG, 0.1);
}

TEST(Swtch, DampingThresholdInDegPerSecond) {
  Sched k;
  k.p.rate_scale = 1.0 / kLUC;  // damping_rate_units: deg_per_s
  k.Call(0.0, 0.0, 2.5);        // 2.5 deg/T = 0.12 deg/s: no override
  EXPECT_DOUBLE_EQ(k.s.gains.VFBG, 0.084028);
  k.Call(0.0, 0.0, 2.1 * kLUC);
  EXPECT_DOUBLE_EQ(k.s.gains.VFBG, 1.0);
}

TEST(Swtchf, OffsetInStationTests) {
  Sched f;
  f.p.final_form = true;
  // literal AMDX - XOFS: AMDX = 0.3, XOFS = 0.3 -> 0: alongside -> turn
  f.Call(0.0, 0.3, 0.0, 0.3);
  EXPECT_EQ(f.s.set, kTurn);
  // AMDX = -0.3, XOFS = 0.3 -> -0.6: not alongside -> settling
  f.Call(0.0, -0.3, 0.0, 0.3);
  EXPECT_EQ(f.s.set, kSettling);
  EXPECT_EQ(f.s.N, 1);
  // reset uses the offset too: AMDX 0.2, XOFS -0.9 -> 1.1 > 1 -> N = 1
  f.s.N = 300;
  f.Call(0.02, 0.2, 0.0, -0.9);
  EXPECT_EQ(f.s.N, 1);
  EXPECT_EQ(f.s.set, kSettling);
  // the sign-consistent option AMDX + XOFS
  f.p.xofs_consistent = true;
  f.Call(0.0, -0.3, 0.0, 0.3);
  EXPECT_EQ(f.s.set, kTurn);
}

// ---------------------------------------------------------------------------------------
// The plugin: factory, Update(), EvaluateContinuous(), Record()

class GeometryHull : public helmsman::Hull {
 public:
  explicit GeometryHull(helmsman::HullGeometry g) {
    geometry_ = std::move(g);
    length_ft_ = geometry_.length_ft;
    speed_kt_ = 15.0;
    time_scale_s_ = kLUC;
  }
  std::vector<helmsman::StateSpec> States() const override { return {}; }
  void Derivatives(double, const double*, const helmsman::VesselSignals&, double*) const override {}
};

enum Col {
  kPSIADC,
  kPSIDIF,
  kPSIDES,
  kDA,
  kAA1,
  kAMDX,
  kAMDY,
  kSet,
  kN,
  kRSENS,
  kWTSENS,
  kRGN,
  kVFBG,
  kCmd,
  kXOFS,
  kDDUMB
};

struct HdgrasPlugin : ::testing::Test {
  GeometryHull hull{
      helmsman::LoadHullGeometry(std::string(HELMSMAN_SOURCE_DIR) + "/hulls/mariner/mariner.urdf")};
  std::vector<std::string> channels{"other.X",           "range_bearing.R1", "range_bearing.B1",
                                    "range_bearing.BB1", "range_bearing.R2", "range_bearing.B2",
                                    "range_bearing.BB2"};
  helmsman::Kinematics ka, kb;
  std::vector<double> meas = std::vector<double>(7, 0.0);

  helmsman::BuildContext Ctx() const {
    helmsman::BuildContext c;
    c.hull = &hull;
    c.vessel = "B";
    c.vessel_index = 1;
    c.vessel_names = {"A", "B"};
    c.time_scale_s = kLUC;
    return c;
  }
  // The vessel's commands: the one the law writes (rudder_deg), and a speed command it
  // does not declare, unset (NaN), to show that it never touches it.
  helmsman::StandaloneChannels chans{{}, {}};
  std::unique_ptr<helmsman::GuidanceLaw> Make(const std::string& yaml) {
    auto node = helmsman::ConfigNode::LoadString(yaml, "guidance.yaml");
    auto law = MakeHdgrasAutopilot(node, Ctx());
    node.CheckAllKeysUsed();
    const auto written = law->CommandsWritten();
    EXPECT_EQ(written.size(), 1u);
    EXPECT_EQ(written.at(0).name, "rudder_deg");
    chans = helmsman::StandaloneChannels(written, {});
    chans.Add({{"speed", "u1", std::nan("")}}, {});
    law->Connect(chans);
    return law;
  }
  helmsman::WorldView World(double T) {
    auto r = helmsman::rbmeas::Measure(ka.psi, ka.x, ka.y, kb.psi, kb.x, kb.y, 1.0, 1.0);
    meas = {0.0, r.R1, r.B1, r.BB1, r.R2, r.B2, r.BB2};
    helmsman::WorldView w;
    w.T = T;
    w.vessels = {helmsman::VesselInfo{&hull, ka}, helmsman::VesselInfo{&hull, kb}};
    w.names = {"A", "B"};
    return w;
  }
  // Update at T; returns the held command.
  double Update(const helmsman::GuidanceLaw& law, helmsman::RunMemory* m, double T = 0.0) {
    auto w = World(T);
    helmsman::GuidanceContext c{T, w, 1, meas, channels};
    helmsman::Commands cmd = chans.MakeCommands();
    law.Update(c, m, cmd);
    EXPECT_TRUE(std::isnan(cmd[chans.Command("speed")]));  // never touches the speed
    return cmd[chans.Command("rudder_deg")];
  }
  double Continuous(const helmsman::GuidanceLaw& law, const helmsman::RunMemory* m, double T = 0.0) {
    auto w = World(T);
    helmsman::GuidanceContext c{T, w, 1, meas, channels};
    helmsman::Commands cmd = chans.MakeCommands();
    cmd[chans.Command("rudder_deg")] = 123.0;
    law.EvaluateContinuous(c, m, cmd);
    EXPECT_TRUE(std::isnan(cmd[chans.Command("speed")]));  // never touches the speed
    return cmd[chans.Command("rudder_deg")];
  }
  std::vector<double> Rec(const helmsman::GuidanceLaw& law, const helmsman::RunMemory* m) {
    std::vector<double> v(law.RecordColumns().names.size(), -999.0);
    law.Record(m, v.data());
    return v;
  }
};

TEST_F(HdgrasPlugin, ApproachStartCommandAndRecord) {
  auto law = Make("{}");  // all defaults: swtch, IS 1, DD 0.2, per_stage
  EXPECT_TRUE(law->HasContinuousPart());
  EXPECT_EQ(law->RecordColumns().names.size(), 16u);
  EXPECT_EQ(law->RecordColumns().names[kCmd], "rudder_cmd_deg");
  auto m = law->AllocateMemory();
  ka.x = 5.0;
  kb.y = 0.4;
  const double held = Update(*law, m.get());
  // PSIDED = 338.6124, YAWD2 = 0: DDUMB = -338.6124 < -180 -> 360 - 338.6124 = +21.3876 deg;
  // * RGN 23.41847 = 500.9 -> LIMIT -> +30. The desired heading is to port (-21.39 deg) and
  // positive rudder turns the ship to port, so +30 deg is the right sign.
  EXPECT_DOUBLE_EQ(held, 30.0);
  auto v = Rec(*law, m.get());
  EXPECT_NEAR(v[kPSIADC], -0.373284, 1e-12);
  EXPECT_NEAR(v[kPSIDIF], 0.0, 1e-15);
  EXPECT_NEAR(v[kPSIDES], 338.61240224023857, 1e-9);
  EXPECT_NEAR(v[kDA], 5.015974481593781, 1e-12);
  EXPECT_NEAR(v[kAA1], -4.573921259900861, 1e-9);
  EXPECT_NEAR(v[kAMDX], 5.0, 1e-12);
  EXPECT_NEAR(v[kAMDY], -0.2, 1e-12);
  EXPECT_EQ(v[kSet], 0.0);
  EXPECT_EQ(v[kN], 1.0);
  EXPECT_DOUBLE_EQ(v[kRSENS], 1.86642);
  EXPECT_DOUBLE_EQ(v[kVFBG], 4.35162);
  EXPECT_NEAR(v[kDDUMB], 21.387597759761423, 1e-9);
  EXPECT_DOUBLE_EQ(v[kCmd], 30.0);
  // the continuous part with a yaw rate to port: r = -0.1 rad/T -> BDOTFB = 4.35162*(-5.7296)
  kb.r = -0.1;
  const double cont = Continuous(*law, m.get());
  // DDUMB = 21.3876 + 4.35162*(-5.7296) = -3.545 deg -> -83.0 -> LIMIT -> -30 (counter-rudder)
  EXPECT_DOUBLE_EQ(cont, -30.0);
  EXPECT_NEAR(Rec(*law, m.get())[kDDUMB], 21.387597759761423 - 4.35162 * 5.729577951308233, 1e-9);
  EXPECT_NEAR(Rec(*law, m.get())[kCmd], cont, 0);
}

TEST_F(HdgrasPlugin, UsesOwnSensingOnly) {
  // The reference ship's true heading and yaw rate do not enter (only through the sensor).
  auto law = Make("{schedule: fixed}");
  auto m = law->AllocateMemory();
  ka.x = 0.3;
  kb.y = 0.25;
  kb.psi = 0.01;
  const double c1 = Update(*law, m.get());
  // same sensor geometry, but A's yaw rate and speed changed: command unchanged
  ka.r = 0.5;
  ka.u = 2.0;
  ka.v = 0.3;
  EXPECT_DOUBLE_EQ(Update(*law, m.get()), c1);
  EXPECT_DOUBLE_EQ(Continuous(*law, m.get()), c1);
}

TEST_F(HdgrasPlugin, ScheduleThroughUpdateAndGainsForNextStep) {
  auto law = Make("{schedule: swtch}");
  auto m = law->AllocateMemory();
  // B alongside on station: A abeam, 0.2 L to port
  kb.y = 0.2;
  Update(*law, m.get());
  auto v = Rec(*law, m.get());
  EXPECT_EQ(v[kSet], 2.0);
  EXPECT_EQ(v[kN], 2.0);
  EXPECT_DOUBLE_EQ(v[kRGN], 49.97757);
  EXPECT_NEAR(v[kAMDY], 0.0, 1e-12);
  // settling band
  kb.y = 0.23;
  Update(*law, m.get());
  v = Rec(*law, m.get());
  EXPECT_EQ(v[kSet], 1.0);
  EXPECT_EQ(v[kN], 1.0);
  EXPECT_DOUBLE_EQ(v[kRSENS], 4.0);
  // the continuous part uses the gains of the last Update: RSENS 4 -> PSIADC = 4*(0.2-0.23)
  Continuous(*law, m.get());
  EXPECT_NEAR(Rec(*law, m.get())[kPSIADC], 4.0 * (0.2 - 0.23), 1e-9);
}

TEST_F(HdgrasPlugin, FixedScheduleAndExplicitGains) {
  auto law = Make("{schedule: fixed, fixed_set: turn}");
  auto m = law->AllocateMemory();
  kb.y = 0.4;
  ka.x = 5;
  Update(*law, m.get());
  auto v = Rec(*law, m.get());
  EXPECT_EQ(v[kSet], 2.0);
  EXPECT_DOUBLE_EQ(v[kRSENS], 1.99765);
  EXPECT_DOUBLE_EQ(v[kVFBG], 0.084028);
  EXPECT_NEAR(v[kAMDY], -0.2, 1e-12);  // still computed for the record
  // FEA's printed 3-gain variant: VFBG = 0; everything else the approach set
  law = Make("{schedule: fixed, gains: {fixed: {VFBG: 0.0}, approach: {RGN: 20.0}}}");
  m = law->AllocateMemory();
  Update(*law, m.get());
  v = Rec(*law, m.get());
  EXPECT_EQ(v[kSet], 0.0);
  EXPECT_DOUBLE_EQ(v[kRSENS], 1.86642);
  EXPECT_DOUBLE_EQ(v[kRGN], 20.0);
  EXPECT_DOUBLE_EQ(v[kVFBG], 0.0);
  // settling defaults follow an overridden approach set (RSENS -> 4.0)
  law = Make("{gains: {approach: {WTSENS: 1.5}}}");
  m = law->AllocateMemory();
  kb.y = 0.23;
  ka.x = 0;
  Update(*law, m.get());
  v = Rec(*law, m.get());
  EXPECT_EQ(v[kSet], 1.0);
  EXPECT_DOUBLE_EQ(v[kRSENS], 4.0);
  EXPECT_DOUBLE_EQ(v[kWTSENS], 1.5);
}

TEST_F(HdgrasPlugin, SwtchfTurnVfbgAndOffsetSwitch) {
  auto law = Make("{schedule: swtchf, XOFSD: 0.8}");
  auto m = law->AllocateMemory();
  kb.y = 0.2;  // alongside on station, AMDX = 0
  Update(*law, m.get(), 449.0 / kLUC);
  auto v = Rec(*law, m.get());
  EXPECT_EQ(v[kSet], 2.0);
  EXPECT_DOUBLE_EQ(v[kVFBG], 0.1);
  EXPECT_EQ(v[kXOFS], 0.0);
  // ATIME 451 s > 450: this call still uses XOFS = 0 (turn), then XOFS = XOFSD
  Update(*law, m.get(), 451.0 / kLUC);
  v = Rec(*law, m.get());
  EXPECT_EQ(v[kSet], 2.0);
  EXPECT_DOUBLE_EQ(v[kXOFS], 0.8);
  // next step: |AMDX - XOFS| = 0.8 >= 0.5 -> not alongside -> settling (N = 3, not latched)
  Update(*law, m.get(), 452.0 / kLUC);
  v = Rec(*law, m.get());
  EXPECT_EQ(v[kSet], 1.0);
  EXPECT_EQ(v[kN], 1.0);
}

TEST_F(HdgrasPlugin, PerSampleHasNoContinuousPart) {
  auto law = Make("{evaluate: per_sample}");
  EXPECT_FALSE(law->HasContinuousPart());
  auto m = law->AllocateMemory();
  kb.y = 0.21;
  const double held = Update(*law, m.get());
  EXPECT_NEAR(held, Rec(*law, m.get())[kCmd], 0);
  // Both ships at the origin's latitude, headings 0: B 0.21 L abeam, AMDY = 0.01 inside the
  // settling band (0.005, 0.05) -> settling set (RSENS 4.0). The desired heading turns B
  // towards station (port), and RGN x DDUMB is beyond the limit: +30 deg, held as sampled,
  // with no yaw-rate term added between samples.
  EXPECT_EQ(Rec(*law, m.get())[kSet], 1.0);
  EXPECT_DOUBLE_EQ(held, 30.0);
}

TEST_F(HdgrasPlugin, StarboardSideToAndSideFlag) {
  auto law = Make("{side: 0, schedule: fixed}");
  auto m = law->AllocateMemory();
  ka.x = 5;
  kb.y = -0.4;
  EXPECT_DOUBLE_EQ(Update(*law, m.get()), -30.0);  // turn to starboard, towards A
  EXPECT_NEAR(Rec(*law, m.get())[kPSIADC], 0.373284, 1e-12);
}

TEST_F(HdgrasPlugin, MissingSensorChannelIsAClearError) {
  auto law = Make("{sensor: rb}");
  auto m = law->AllocateMemory();
  try {
    Update(*law, m.get());
    FAIL() << "no error";
  } catch (const helmsman::ConfigError& e) {
    const std::string s = e.what();
    EXPECT_NE(s.find("no sensor channel 'rb.R1'"), std::string::npos) << s;
    EXPECT_NE(s.find("range_bearing.R1"), std::string::npos) << s;
  }
}

TEST_F(HdgrasPlugin, ConfigErrors) {
  EXPECT_THROW(Make("{side: 2}"), helmsman::ConfigError);
  EXPECT_THROW(Make("{schedule: swtch, XOFSD: 0.1}"), helmsman::ConfigError);
  EXPECT_THROW(Make("{schedule: swtch, fixed_set: turn}"), helmsman::ConfigError);
  EXPECT_THROW(Make("{schedule: swtch, gains: {fixed: {RGN: 1}}}"), helmsman::ConfigError);
  EXPECT_THROW(Make("{schedule: fixed, latch_count: 100}"), helmsman::ConfigError);
  EXPECT_THROW(Make("{schedule: sometimes}"), helmsman::ConfigError);
  EXPECT_THROW(Make("{arcsin_shrink_factor: 0.9}"), helmsman::ConfigError);
  EXPECT_THROW(Make("{gains: {approach: {RSENSE: 1}}}"), helmsman::ConfigError);  // unknown key
  EXPECT_THROW(Make("{evaluate: sometimes}"), helmsman::ConfigError);
  EXPECT_NO_THROW(Make("{arcsin_guard: shrink, arcsin_shrink_factor: 0.9, mean_bearing: circular}"));
  EXPECT_NO_THROW(
      Make("{schedule: swtchf, XOFS: 0.0, XOFSD: -0.1, offset_switch_s: 450, xofs_form: consistent}"));
}

// ---------------------------------------------------------------------------------------
// End to end through Scenario::Load / Simulate with the built plugins.

helmsman::PluginHost& Host() {
  static helmsman::PluginHost* host = [] {
    auto* h = new helmsman::PluginHost();  // leaked: scenarios hold plugin code
    h->LoadDirectory(HELMSMAN_PLUGIN_OUTPUT_DIR);
    return h;
  }();
  return *host;
}

struct SimRun {
  std::unique_ptr<helmsman::Scenario> s;
  std::unique_ptr<helmsman::ScenarioData> d;
  helmsman::MemoryRecorder rec;
};

std::unique_ptr<SimRun> Simulate(const std::vector<std::string>& overrides = {},
                                 const std::string& file = "ras_alongside_calm.yaml") {
  auto r = std::make_unique<SimRun>();
  r->s = helmsman::Scenario::Load(std::string(HELMSMAN_RAS_TEST_DIR) + "/" + file, Host(), overrides);
  r->d = r->s->AllocateData();
  helmsman::Simulate(*r->s, *r->d, &r->rec);
  return r;
}

TEST(RasHeadingEndToEnd, AlongsideStationKeepingCalm) {
  auto r = Simulate();
  const auto T = r->rec.Column("T");
  const auto ady = r->rec.Column("rel.A.B.ADY");
  const auto adx = r->rec.Column("rel.A.B.ADX");
  const auto uA = r->rec.Column("A.u");
  const auto uB = r->rec.Column("B.u");
  const auto set = r->rec.Column("hdgras_autopilot.gain_set");
  const auto rud = r->rec.Column("B.rudder_deg");
  ASSERT_GE(T.back(), 24.0 - 1e-9);
  double worst = 0, min_ady = 1, max_rud = 0;
  for (std::size_t i = 0; i < T.size(); ++i) {
    EXPECT_DOUBLE_EQ(uA[i], 1.0);
    EXPECT_DOUBLE_EQ(uB[i], 1.0);
    min_ady = std::min(min_ady, ady[i]);
    max_rud = std::max(max_rud, std::fabs(rud[i]));
    if (T[i] >= 20.0 - 1e-9) worst = std::max(worst, std::fabs(ady[i] - 0.2));
  }
  std::printf(
      "alongside calm: ADY(0) = %.4f, min ADY = %.4f, max |ADY-DD| for T >= 20 = %.6f L "
      "(%.3f ft), ADX(end) = %.4f, gain set(end) = %g, max |rudder| = %.2f deg\n",
      ady.front(), min_ady, worst, worst * 527.8, adx.back(), set.back(), max_rud);
  EXPECT_NEAR(ady.front(), 0.4, 1e-12);
  EXPECT_LT(worst, 0.005);
  EXPECT_GT(min_ady, 0.04744);  // never inside the 25 ft collision warning
  EXPECT_LE(max_rud, 30.0 + 1e-9);
}

// Zero-order hold: with evaluate per_sample and period 0.2 T (5 steps), the rudder command is
// constant between samples and changes only at T = k * 0.2.
TEST(RasHeadingEndToEnd, ZeroOrderHoldOption) {
  auto r = Simulate({"guidance[0].evaluate=per_sample", "guidance[0].period_T=0.2", "time.t_end_T=12.0"});
  EXPECT_FALSE(r->s->has_continuous_guidance());
  const auto T = r->rec.Column("T");
  const auto cmd = r->rec.Column("B.cmd.rudder_deg");
  int changes_off_sample = 0, changes_on_sample = 0;
  for (std::size_t i = 1; i < T.size(); ++i) {
    const long step = std::lround(T[i] / 0.04);
    if (cmd[i] != cmd[i - 1]) (step % 5 == 0 ? changes_on_sample : changes_off_sample)++;
  }
  EXPECT_EQ(changes_off_sample, 0);
  EXPECT_GE(changes_on_sample, 10);
  // per_stage for comparison: the command moves between the same samples
  auto p = Simulate({"guidance[0].period_T=0.2", "time.t_end_T=12.0"});
  EXPECT_TRUE(p->s->has_continuous_guidance());
  const auto cmdp = p->rec.Column("B.cmd.rudder_deg");
  int moves = 0;
  for (std::size_t i = 1; i < cmdp.size(); ++i)
    if (std::lround(T[i] / 0.04) % 5 != 0 && cmdp[i] != cmdp[i - 1]) ++moves;
  EXPECT_GT(moves, 10);
}

// Turn phase (FEB-like, interaction-free): A turns away to port, B keeps station with fixed
// gains. Thesis (SLOPES on): 0.0038 L with the turn set, 0.105 L with the approach set
// (seed lines 938, 906); digest CHECK (SLOPES off): 0.0043 L and 0.1115 L.
TEST(RasHeadingEndToEnd, TurnPhaseExcursions) {
  auto worst = [](const SimRun& r) {
    double w = 0;
    for (double y : r.rec.Column("rel.A.B.ADY")) w = std::max(w, std::fabs(y - 0.2));
    return w;
  };
  auto turn = Simulate({}, "ras_turn_phase_calm.yaml");
  auto appr = Simulate({"guidance[0].fixed_set=approach"}, "ras_turn_phase_calm.yaml");
  auto relaxed = Simulate({"guidance[0].gains={fixed: {VFBG: 0.1}}"}, "ras_turn_phase_calm.yaml");
  const double wt = worst(*turn), wa = worst(*appr), wr = worst(*relaxed);
  const double yawA = turn->rec.Column("A.psi_deg").back();
  std::printf(
      "turn phase: max |ADY-DD| turn set %.5f L (%.2f ft), turn set VFBG 0.1 %.5f L (%.2f ft), "
      "approach set %.5f L (%.2f ft); A's heading change %.2f deg\n",
      wt, wt * 527.8, wr, wr * 527.8, wa, wa * 527.8, yawA);
  // Against the digest's CHECK run (SLOPES off): 0.0043 L and 0.1115 L. The digest's scratch
  // model is an independent reconstruction reported to 2-4 figures; we agree within 1.5 %,
  // asserted at 5 %.
  EXPECT_NEAR(wt, 0.0043, 0.05 * 0.0043);
  EXPECT_NEAR(wa, 0.1115, 0.05 * 0.1115);
  EXPECT_GT(wr, wt);  // relaxing VFBG costs a little (thesis: 2.3 ft vs 2.0 ft, seed 1550)
  // Pinned (no interaction, deterministic) to the printed figures: 0.5 %, ten times their
  // rounding.
  EXPECT_NEAR(wt, 0.00424, 0.005 * 0.00424);
  EXPECT_NEAR(wr, 0.00493, 0.005 * 0.00493);
  EXPECT_NEAR(wa, 0.11001, 0.005 * 0.11001);
  EXPECT_NEAR(yawA, -12.03, 0.01);  // a port turn (linear model: 12.19 deg for 1 T; thesis text: 15 deg)
}

// Approach from 5 L astern with the adaptive schedule, both sides (Table III-3 run 6 mirrors
// the baseline with IS = 0). Interaction-free, so the overshoot is far below the thesis's
// 10.6 ft (which includes SLOPES, seed line 1003).
TEST(RasHeadingEndToEnd, ApproachBothSides) {
  auto stbd = Simulate({}, "ras_approach_calm.yaml");
  auto port = Simulate({"vessels[1].initial.y_L=-0.4", "guidance[0].side=0"}, "ras_approach_calm.yaml");
  const auto T = stbd->rec.Column("T");
  const auto ys = stbd->rec.Column("rel.A.B.ADY"), yp = port->rec.Column("rel.A.B.ADY");
  const auto xs = stbd->rec.Column("rel.A.B.ADX");
  const auto set = stbd->rec.Column("hdgras_autopilot.gain_set");
  const auto N = stbd->rec.Column("hdgras_autopilot.N");
  double worst = 0, overshoot = 0, asym = 0;
  bool collision = false;
  for (std::size_t i = 0; i < T.size(); ++i) {
    if (T[i] >= 20.0 - 1e-9) worst = std::max(worst, std::fabs(ys[i] - 0.2));
    overshoot = std::max(overshoot, 0.2 - ys[i]);
    asym = std::max(asym, std::fabs(ys[i] + yp[i]));
    collision = collision || (std::fabs(ys[i]) < 0.04744 && std::fabs(xs[i]) < 1.0);
  }
  std::printf(
      "approach: max |ADY-DD| for T >= 20 = %.6f L, overshoot %.5f L (%.2f ft), ADX(end) = %.4f, "
      "set(end) %g, N(end) %g, max |ADY_stbd + ADY_port| = %.2e\n",
      worst, overshoot, overshoot * 527.8, xs.back(), set.back(), N.back(), asym);
  EXPECT_LT(worst, 0.005);
  EXPECT_LT(overshoot, 0.02);
  EXPECT_FALSE(collision);
  EXPECT_EQ(set.back(), 2.0);  // turn set
  EXPECT_GT(N.back(), 150.0);  // latched
  EXPECT_LT(asym, 1e-9);       // the mirrored approach is the exact mirror image
}

}  // namespace
