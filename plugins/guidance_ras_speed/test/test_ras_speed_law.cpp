// Unit tests of the GuidanceLaw `ras_speed` built by its factory, on hand-made world views:
// parameters and their errors, ADX from TRANS and from range/bearing channels, Update vs the
// continuous part, the XOFS switch at ATIME > 450 s (V30), recorded columns.
#include <gtest/gtest.h>

#include <cmath>

#include "helmsman/channels.hpp"
#include "helmsman/config.hpp"
#include "helmsman/errors.hpp"
#include "ras_speed.hpp"

using namespace helmsman;
using namespace helmsman::ras_speed;

namespace {

constexpr double kLuc = 20.84765;  // s per unit T (seed line 2968)

BuildContext Ctx() {
  BuildContext c;
  c.vessel = "B";
  c.vessel_index = 1;
  c.vessel_names = {"A", "B"};
  c.time_scale_s = kLuc;
  c.initial_u = 1.5;
  return c;
}

// B's commands: a rudder command the law does not write, then the speed command it writes
// (unset, NaN, until something writes it).
const StandaloneChannels& Chans() {
  static const StandaloneChannels ch({{"rudder_deg", "deg", 0.0}, {"speed", "u1", std::nan("")}}, {});
  return ch;
}
std::size_t Speed() { return Chans().Command("speed"); }
std::size_t Rudder() { return Chans().Command("rudder_deg"); }
Commands NewCommands() { return Chans().MakeCommands(); }

std::unique_ptr<RasSpeed> Make(const std::string& yaml, const BuildContext& ctx = Ctx()) {
  ConfigNode n = ConfigNode::LoadString(yaml, "test.yaml");
  auto g = MakeRasSpeed(n, ctx);
  const auto written = g->CommandsWritten();
  EXPECT_EQ(written.size(), 1u);
  EXPECT_EQ(written.at(0).name, "speed");
  g->Connect(Chans());
  return std::unique_ptr<RasSpeed>(static_cast<RasSpeed*>(g.release()));
}

std::string ErrorOf(const std::string& yaml, const BuildContext& ctx = Ctx()) {
  try {
    Make(yaml, ctx);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// A world with A and B; B's channels are given separately.
struct World {
  WorldView w;
  std::vector<double> meas;
  std::vector<std::string> channels;
  World(Kinematics a, Kinematics b, double T = 0) {
    w.T = T;
    w.vessels = {VesselInfo{nullptr, a}, VesselInfo{nullptr, b}};
    w.names = {"A", "B"};
  }
  GuidanceContext Ctx(double T) const { return GuidanceContext{T, w, 1, meas, channels}; }
};

Kinematics At(double x, double y, double psi_deg = 0) {
  Kinematics k;
  k.x = x;
  k.y = y;
  k.psi = psi_deg * M_PI / 180;
  k.u = 1;
  return k;
}

// ---------------------------------------------------------------------------------------

TEST(RasSpeedFactory, DefaultsFollowTheThesis) {
  auto g = Make("{law: spdrec, reference: A}");
  const auto& p = g->params();
  EXPECT_EQ(p.law, Law::kSpdrec);
  EXPECT_EQ(p.reference, 0u);
  EXPECT_EQ(p.controlled, 1u);
  EXPECT_EQ(p.spd01, 1.0);
  EXPECT_EQ(p.spd02, 1.5);  // the vessel's initial u
  EXPECT_TRUE(p.sw_from_swcl);
  EXPECT_NEAR(p.sw, 0.72689, 5e-6);
  EXPECT_EQ(p.dead_zone, 0.001);
  EXPECT_EQ(p.upper, UpperBranch::kSymmetric);
  EXPECT_EQ(p.adx_source, AdxSource::kTrans);
  EXPECT_TRUE(p.per_stage);
  EXPECT_TRUE(g->HasContinuousPart());
  EXPECT_EQ(g->RecordColumns().names, (std::vector<std::string>{"ADX", "XOFS", "SW", "speed_cmd"}));

  auto c = Make("{law: spdctr, reference: A, evaluate: per_sample}");
  EXPECT_TRUE(std::isnan(c->params().sw));
  EXPECT_FALSE(c->HasContinuousPart());

  auto o = Make(
      "{law: spdofc, reference: A, SW: 0.8, SPD01: 1.1, SPD02: 1.6, XOFSD: -0.1, upper_branch: literal, "
      "dead_zone_L: 0.002}");
  EXPECT_EQ(o->params().sw, 0.8);
  EXPECT_FALSE(o->params().sw_from_swcl);
  EXPECT_EQ(o->params().xofsd, -0.1);
  EXPECT_EQ(o->params().offset_switch_s, 450.0);
  EXPECT_EQ(o->params().upper, UpperBranch::kLiteral);
  EXPECT_EQ(o->params().dead_zone, 0.002);
  EXPECT_EQ(Make("{law: spdrec, reference: A, SW: swcl, SPD02: 1.3}")->params().sw, Swcl(1.0, 1.3));
}

TEST(RasSpeedFactory, Errors) {
  auto has = [](const std::string& msg, const std::string& part) {
    return msg.find(part) != std::string::npos;
  };
  std::string e = ErrorOf("{law: spdrec, reference: C}");
  EXPECT_TRUE(has(e, "test.yaml:1:")) << e;
  EXPECT_TRUE(has(e, "no vessel named 'C'")) << e;
  EXPECT_TRUE(has(e, "vessels: A, B")) << e;
  EXPECT_TRUE(has(ErrorOf("{law: spdrec, reference: B}"), "must differ from the controlled vessel"));
  EXPECT_TRUE(has(ErrorOf("{reference: A}"), "required key 'law'"));
  EXPECT_TRUE(has(ErrorOf("{law: spdxyz, reference: A}"), "allowed: spdctr, spdrec, spdofc"));
  EXPECT_TRUE(has(ErrorOf("{law: spdctr, reference: A, SW: 0.7}"), "threshold is fixed at |ADX| = 1.0 L"));
  EXPECT_TRUE(has(ErrorOf("{law: spdrec, reference: A, SW: fast}"), "'fast' is neither a number nor swcl"));
  EXPECT_TRUE(has(ErrorOf("{law: spdrec, reference: A, SW: -0.5}"), "must be > 0"));
  EXPECT_TRUE(has(ErrorOf("{law: spdrec, reference: A, SPD02: 2.5}"),
                  "SWCL is valid for SPD02 - SPD01 in [0.1, 1.0]"));
  EXPECT_TRUE(has(ErrorOf("{law: spdrec, reference: A, SPD02: 1.0}"), "must exceed SPD01"));
  BuildContext slow = Ctx();
  slow.initial_u = 0.9;
  EXPECT_TRUE(has(ErrorOf("{law: spdrec, reference: A}", slow), "defaults to the vessel's initial.u"));
  EXPECT_TRUE(has(ErrorOf("{law: spdrec, reference: A, XOFSD: 0.1}"), "applies to law spdofc only"));
  EXPECT_TRUE(has(ErrorOf("{law: spdctr, reference: A, offset_switch_s: 10}"), "applies to law spdofc only"));
  EXPECT_TRUE(has(ErrorOf("{law: spdrec, reference: A, sensor: rb}"), "only with adx_source: sensor"));
  EXPECT_TRUE(has(ErrorOf("{law: spdrec, reference: A, adx_source: gps}"), "allowed: trans, sensor"));
  EXPECT_TRUE(
      has(ErrorOf("{law: spdrec, reference: A, evaluate: sometimes}"), "allowed: per_stage, per_sample"));
  EXPECT_TRUE(has(ErrorOf("{law: spdrec, reference: A, dead_zone_L: -0.1}"), "out of range"));
  EXPECT_TRUE(has(ErrorOf("{law: spdrec, reference: A, upper_branch: odd}"), "allowed: symmetric, literal"));
}

// ---------------------------------------------------------------------------------------

TEST(RasSpeedLaw, AdxFromTransInTheReferenceShipsAxes) {
  auto g = Make("{law: spdctr, reference: A}");
  // A heading 030; B 0.5 L ahead of A along A's heading and 0.2 L to its starboard.
  const double psi = 30 * M_PI / 180;
  const double bx = 1.0 + 0.5 * std::cos(psi) - 0.2 * std::sin(psi);
  const double by = 2.0 + 0.5 * std::sin(psi) + 0.2 * std::cos(psi);
  World w(At(1.0, 2.0, 30), At(bx, by, 10));  // B's own heading does not enter TRANS
  EXPECT_NEAR(g->Adx(w.Ctx(0)), 0.5, 1e-14);
  // The reference vessel may be any index: swap the roles of the names.
  BuildContext c = Ctx();
  c.vessel_names = {"B", "A"};
  c.vessel_index = 1;
  c.vessel = "A";
  auto h = Make("{law: spdctr, reference: B}", c);
  EXPECT_EQ(h->params().reference, 0u);
}

TEST(RasSpeedLaw, AdxFromRangeBearingChannels) {
  auto g = Make("{law: spdctr, reference: A, adx_source: sensor, sensor: rb}");
  World w(At(0, 0), At(-1.1, 0.2));
  // RBMEAS with equal headings: R1 = R2 = |A - B|, BB1 = BB2 = bearing of A from B's bow.
  const double r = std::hypot(1.1, -0.2), bb = std::atan2(-0.2, 1.1);
  w.channels = {"other.X", "rb.R1", "rb.B1", "rb.BB1", "rb.R2", "rb.B2", "rb.BB2"};
  w.meas = {99, r, bb + 2 * M_PI, bb, r, bb + 2 * M_PI, bb};
  EXPECT_NEAR(g->Adx(w.Ctx(0)), -1.1, 1e-14);  // -DA*cos(AA1)
  // Fore and aft differ: DA and AA1 are the scalar means (the thesis's AA1=(BB1+BB2)/2).
  w.meas = {0, 1.0, 0, 0.1, 1.2, 0, -0.3};
  EXPECT_NEAR(g->Adx(w.Ctx(0)), -1.1 * std::cos(-0.1), 1e-14);
  // A missing channel names what is there.
  w.channels = {"rb.R1", "rb.R2"};
  w.meas = {1, 1};
  try {
    g->Adx(w.Ctx(0));
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("needs the channel 'rb.BB1'"), std::string::npos) << m;
    EXPECT_NE(m.find("the vessel's channels are: rb.R1, rb.R2"), std::string::npos) << m;
  }
}

TEST(RasSpeedLaw, UpdateAndContinuousPartWriteTheSpeedCommand) {
  auto g = Make("{law: spdrec, reference: A, SW: 0.8}");  // s = 0.4
  auto m = g->AllocateMemory();
  World w(At(0, 0), At(-1.1, 0.2));
  Commands cmd = NewCommands();
  cmd[Rudder()] = 3.0;
  g->Update(w.Ctx(0), m.get(), cmd);
  EXPECT_EQ(cmd[Speed()], 1.5);
  EXPECT_EQ(cmd[Rudder()], 3.0);  // the law owns the speed only
  double rec[4];
  g->Record(m.get(), rec);
  EXPECT_NEAR(rec[0], -1.1, 1e-15);
  EXPECT_EQ(rec[1], 0.0);
  EXPECT_EQ(rec[2], 0.8);
  EXPECT_EQ(rec[3], 1.5);
  // The continuous part re-evaluates at the stage's positions; memory is untouched.
  World w2(At(0, 0), At(-0.2, 0.2));
  Commands c2 = cmd;
  g->EvaluateContinuous(w2.Ctx(0.02), m.get(), c2);
  EXPECT_DOUBLE_EQ(c2[Speed()], 1.1);
  g->Record(m.get(), rec);
  EXPECT_EQ(rec[3], 1.5);
  // Before any Update (the framework's first evaluation at T = 0) it works too.
  auto fresh = g->AllocateMemory();
  g->EvaluateContinuous(w2.Ctx(0), fresh.get(), c2);
  EXPECT_DOUBLE_EQ(c2[Speed()], 1.1);
  double rec0[4];
  g->Record(fresh.get(), rec0);
  EXPECT_TRUE(std::isnan(rec0[0]));
  EXPECT_TRUE(std::isnan(rec0[3]));
}

// V30: XOFS = XOFSD once ATIME = LUC*T > 450 s, set in Update() (once per step).
TEST(RasSpeedLaw, V30OffsetSwitchesAtTheFirstSampleAfter450s) {
  auto g = Make("{law: spdofc, reference: A, SW: 0.8, XOFSD: 0.1}");
  auto m = g->AllocateMemory();
  World w(At(0, 0), At(0.0, 0.2));  // alongside
  EXPECT_NEAR(450.0 / kLuc, 21.585, 5e-4);
  const double h = 0.04;
  long first = -1;
  for (long k = 0; k <= 600; ++k) {
    const double T = k * h;
    Commands cmd = NewCommands();
    g->Update(w.Ctx(T), m.get(), cmd);
    double rec[4];
    g->Record(m.get(), rec);
    if (kLuc * T > 450.0) {
      if (first < 0) first = k;
      EXPECT_EQ(rec[1], 0.1) << "T = " << T;
      EXPECT_DOUBLE_EQ(cmd[Speed()], 1.05) << "T = " << T;  // e = 0 - 0.1: linear, 1 + 0.1*0.5
    } else {
      EXPECT_EQ(rec[1], 0.0) << "T = " << T;
      EXPECT_EQ(cmd[Speed()], 1.0) << "T = " << T;  // alongside, XOFS = 0: dead zone
    }
  }
  EXPECT_EQ(first, 540);  // T = 21.60 (ATIME 450.31 s); T = 21.56 is ATIME 449.48 s
  EXPECT_LT(kLuc * 539 * h, 450.0);
  // The continuous part uses the XOFS the last Update left (the DSL DYNAMIC once per step):
  auto m2 = g->AllocateMemory();
  Commands c = NewCommands();
  g->Update(w.Ctx(21.56), m2.get(), c);
  g->EvaluateContinuous(w.Ctx(21.59), m2.get(), c);  // a stage past 450 s, same step
  EXPECT_EQ(c[Speed()], 1.0);
  g->Update(w.Ctx(21.60), m2.get(), c);
  g->EvaluateContinuous(w.Ctx(21.62), m2.get(), c);
  EXPECT_DOUBLE_EQ(c[Speed()], 1.05);
  // offset_switch_s is configurable; the switch is sticky.
  auto e = Make("{law: spdofc, reference: A, SW: 0.8, XOFSD: -0.1, offset_switch_s: 100}");
  auto m3 = e->AllocateMemory();
  e->Update(w.Ctx(4.8), m3.get(), c);  // 100.07 s
  EXPECT_DOUBLE_EQ(c[Speed()], 0.95);
  EXPECT_EQ(e->OffsetAt(4.79, -0.1), -0.1);
  EXPECT_EQ(e->OffsetAt(4.79, 0.0), 0.0);
  // laws without an offset never switch
  auto r = Make("{law: spdrec, reference: A}");
  EXPECT_EQ(r->OffsetAt(100.0, 0.0), 0.0);
}

}  // namespace
