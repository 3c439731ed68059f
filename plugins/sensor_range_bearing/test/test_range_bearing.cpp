// Tests of the range_bearing sensor (RBMEAS, seed lines 3821-3928) at hand-computed
// geometries, and of its factory (target lookup, spacings from the URDF frames, N flag).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "helmsman/config.hpp"
#include "helmsman/errors.hpp"
#include "helmsman/geometry.hpp"
#include "helmsman/plugin.hpp"
#include "rbmeas.hpp"

namespace helmsman::range_bearing {
std::unique_ptr<Sensor> MakeRangeBearing(const ConfigNode& c, const BuildContext& ctx);
}

namespace {

using helmsman::rbmeas::kHalfPiListing;
using helmsman::rbmeas::kTwoPiListing;
using helmsman::rbmeas::Measure;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::string Mariner() { return std::string(HELMSMAN_SOURCE_DIR) + "/hulls/mariner/mariner.urdf"; }

// A hull that only carries a geometry.
class GeometryHull : public helmsman::Hull {
 public:
  explicit GeometryHull(helmsman::HullGeometry g) {
    geometry_ = std::move(g);
    length_ft_ = geometry_.length_ft;
    speed_kt_ = 15.0;
    time_scale_s_ = 20.84765;
  }
  std::vector<helmsman::StateSpec> States() const override { return {}; }
  void Derivatives(double, const double*, const helmsman::VesselSignals&, double*) const override {}
};

// ---------------------------------------------------------------------------------------
// Kernel

// B 5 L astern of A and 0.4 L to starboard, both heading north, D = 1:
//   fwd: A's reflector (5.5, 0), B's sensor (0.5, 0.4) -> (ADFX, ADFY) = (5, -0.4)
//   aft: A's reflector (4.5, 0), B's sensor (-0.5, 0.4) -> (ADAX, ADAY) = (5, -0.4)
//   R = sqrt(25.16) = 5.015974481593781, BB = atan(-0.4/5) = -0.07982998571223732 rad
TEST(Rbmeas, AsternToStarboardHeadingsZero) {
  auto r = Measure(0.0, 5.0, 0.0, 0.0, 0.0, 0.4, 1.0, 1.0);
  EXPECT_DOUBLE_EQ(r.ADFX, 5.0);
  EXPECT_DOUBLE_EQ(r.ADFY, -0.4);
  EXPECT_DOUBLE_EQ(r.ADAX, 5.0);
  EXPECT_DOUBLE_EQ(r.ADAY, -0.4);
  EXPECT_NEAR(r.R1, 5.015974481593781, 1e-15);
  EXPECT_NEAR(r.R2, 5.015974481593781, 1e-15);
  EXPECT_NEAR(r.BB1, -0.07982998571223732, 1e-15);
  EXPECT_NEAR(r.BB2, -0.07982998571223732, 1e-15);
  // B = BB + 6.283185307 (the listing's constant; not wrapped)
  EXPECT_DOUBLE_EQ(r.B1, r.BB1 + 6.283185307);
  EXPECT_DOUBLE_EQ(r.B2, r.BB2 + 6.283185307);
  // centre quantities: DA sin(AA1) = -0.4 (A 0.4 L to port of B), DA cos(AA1) = 5
  const double DA = (r.R1 + r.R2) / 2, AA1 = (r.BB1 + r.BB2) / 2;
  EXPECT_NEAR(DA * std::sin(AA1), -0.4, 1e-14);
  EXPECT_NEAR(DA * std::cos(AA1), 5.0, 1e-14);
}

// B heading 10 deg (to starboard), same positions:
//   SDF2 = 0.5 sin 10 = 0.08682408883, SDF4 = 0.5 cos 10 = 0.49240387650
//   ADFX = 5.5 - 0.4924038765 = 5.0075961235, ADFY = -0.0868240888 - 0.4 = -0.4868240888
//   ADAX = 4.5 + 0.4924038765 = 4.9924038765, ADAY = 0.0868240888 - 0.4 = -0.3131759112
//   BB1 = atan2(-0.4868240888, 5.0075961235) - 10 deg = -0.0969 - 0.1745 = -0.2714455016 rad
//   BB2 = atan2(-0.3131759112, 4.9924038765) - 10 deg = -0.0627 - 0.1745 = -0.2371813190 rad
TEST(Rbmeas, OwnHeadingTenDegrees) {
  auto r = Measure(0.0, 5.0, 0.0, 10 * kDeg, 0.0, 0.4, 1.0, 1.0);
  EXPECT_NEAR(r.ADFX, 5.007596123493896, 1e-12);
  EXPECT_NEAR(r.ADFY, -0.4868240888334652, 1e-12);
  EXPECT_NEAR(r.ADAX, 4.992403876506104, 1e-12);
  EXPECT_NEAR(r.ADAY, -0.31317591116653487, 1e-12);
  EXPECT_NEAR(r.R1, 5.031204292165011, 1e-12);
  EXPECT_NEAR(r.R2, 5.002217070208785, 1e-12);
  EXPECT_NEAR(r.BB1, -0.2714455016275113, 1e-12);
  EXPECT_NEAR(r.BB2, -0.23718131900623413, 1e-12);
  EXPECT_DOUBLE_EQ(r.B1, r.BB1 + kTwoPiListing);
  // P1 - P2 = R1 sin BB1 - R2 sin BB2 = D sin(psiA - psiB) = sin(-10 deg)
  EXPECT_NEAR(r.R1 * std::sin(r.BB1) - r.R2 * std::sin(r.BB2), std::sin(-10 * kDeg), 1e-14);
}

// ATAN2 guard at x = 0 (labels 2 and 5): A abeam of B, both headings equal.
TEST(Rbmeas, Atan2GuardAtXZero) {
  // B 0.4 L to starboard of A, abeam: ADFX = ADAX = 0 exactly, ADFY = ADAY = -0.4 -> -pi/2
  auto r = Measure(0.0, 0.0, 0.0, 0.0, 0.0, 0.4, 1.0, 1.0);
  EXPECT_EQ(r.ADFX, 0.0);
  EXPECT_EQ(r.ADAX, 0.0);
  EXPECT_DOUBLE_EQ(r.R1, 0.4);
  EXPECT_DOUBLE_EQ(r.R2, 0.4);
  EXPECT_EQ(r.BB1, -kHalfPiListing);  // the listing's 1.570796327, not atan2's pi/2
  EXPECT_EQ(r.BB2, -kHalfPiListing);
  EXPECT_EQ(r.B1, -kHalfPiListing + kTwoPiListing);
  // B to port of A: y > 0 -> +pi/2
  auto p = Measure(0.0, 0.0, 0.0, 0.0, 0.0, -0.4, 1.0, 1.0);
  EXPECT_EQ(p.BB1, kHalfPiListing);
  EXPECT_EQ(p.BB2, kHalfPiListing);
  // coincident points (x = y = 0): IF (ADFY.LE.0.0) gives -pi/2 (atan2(0, 0) would give 0)
  auto z = Measure(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0);
  EXPECT_EQ(z.R1, 0.0);
  EXPECT_EQ(z.BB1, -kHalfPiListing);
  // The guard path goes back through label 1: BB = +-pi/2 - PSIB (README decision R2).
  // Both ships heading 0.3 rad, abeam: SDF3 = SDF4 so ADFX = ADAX = 0 exactly.
  auto h = Measure(0.3, 0.0, 2.0, 0.3, 0.0, 2.4, 1.0, 1.0);
  EXPECT_EQ(h.ADFX, 0.0);
  EXPECT_EQ(h.ADAX, 0.0);
  EXPECT_DOUBLE_EQ(h.BB1, -kHalfPiListing - 0.3);
  EXPECT_DOUBLE_EQ(h.BB2, -kHalfPiListing - 0.3);
  EXPECT_DOUBLE_EQ(h.B1, -kHalfPiListing - 0.3 + kTwoPiListing);
}

// BB is not wrapped: after a large own heading the signed bearing leaves (-pi, pi].
TEST(Rbmeas, SignedBearingNotWrapped) {
  // B heading 350 deg, A dead ahead (north) 5 L: true bearing 0, BB = -350 deg (= +10 deg)
  auto r = Measure(0.0, 5.0, 0.0, 350 * kDeg, 0.0, 0.0, 1.0, 1.0);
  EXPECT_LT(r.BB1, -3.14159265358979323846);
  // Fwd sensor at 0.5 L along 350 deg, fwd reflector at (5.5, 0): atan2 of their offset
  // minus the own heading, by hand (1e-12: a few ulps of the 6-rad result).
  EXPECT_NEAR(r.BB1, std::atan2(0.5 * std::sin(10 * kDeg), 5.5 - 0.5 * std::cos(10 * kDeg)) - 350 * kDeg,
              1e-12);
  EXPECT_NEAR(r.B1, r.BB1 + kTwoPiListing, 0);
}

// Dissimilar spacings: P1 - P2 = D_reflector sin(psiA - psiB), whatever the sensor spacing.
TEST(Rbmeas, DissimilarSpacings) {
  const double dA = 0.7, dB = 1.0, psiA = 3 * kDeg, psiB = -2 * kDeg;
  auto r = Measure(psiA, 0.3, 0.1, psiB, 0.0, 0.35, dA, dB);
  EXPECT_NEAR(r.R1 * std::sin(r.BB1) - r.R2 * std::sin(r.BB2), dA * std::sin(psiA - psiB), 1e-14);
  // fwd vector = centre vector + (dA/2) eA - (dB/2) eB
  EXPECT_NEAR(r.ADFX, 0.3 + 0.35 * std::cos(psiA) - 0.5 * std::cos(psiB), 1e-15);
}

// ---------------------------------------------------------------------------------------
// Plugin factory and Measure()

struct RangeBearingPlugin : ::testing::Test {
  helmsman::HullGeometry mariner = helmsman::LoadHullGeometry(Mariner());
  GeometryHull hullA{mariner}, hullB{mariner};
  helmsman::BuildContext Ctx() const {
    helmsman::BuildContext c;
    c.hull = &hullB;
    c.vessel = "B";
    c.vessel_index = 1;
    c.vessel_names = {"A", "B"};
    c.time_scale_s = 20.84765;
    return c;
  }
  static helmsman::ConfigNode Yaml(const std::string& text) {
    return helmsman::ConfigNode::LoadString(text, "sensor.yaml");
  }
  helmsman::WorldView World(const helmsman::Hull* a, const helmsman::Kinematics& ka,
                            const helmsman::Kinematics& kb) const {
    helmsman::WorldView w;
    w.vessels = {helmsman::VesselInfo{a, ka}, helmsman::VesselInfo{&hullB, kb}};
    w.names = {"A", "B"};
    return w;
  }
};

TEST_F(RangeBearingPlugin, ChannelsAndMeasureFromWorld) {
  auto node = Yaml("{target: A}");
  auto s = helmsman::range_bearing::MakeRangeBearing(node, Ctx());
  node.CheckAllKeysUsed();
  EXPECT_EQ(s->Channels(), (std::vector<std::string>{"R1", "B1", "BB1", "R2", "B2", "BB2"}));
  helmsman::Kinematics a, b;
  a.x = 5.0;
  b.y = 0.4;
  double out[6];
  s->Measure(World(&hullA, a, b), 1, out);
  EXPECT_NEAR(out[0], 5.015974481593781, 1e-12);
  EXPECT_NEAR(out[2], -0.07982998571223732, 1e-12);
  EXPECT_DOUBLE_EQ(out[1], out[2] + kTwoPiListing);
  EXPECT_NEAR(out[3], 5.015974481593781, 1e-12);
  EXPECT_DOUBLE_EQ(out[4], out[5] + kTwoPiListing);
}

TEST_F(RangeBearingPlugin, DefaultSpacingFromUrdfIsOneShipLength) {
  EXPECT_NEAR(mariner.FrameSpacingL("fore_sensor", "aft_sensor"), 1.0, 1e-12);
  // abeam at 0.4 L with equal headings: R = 0.4 exactly only if both spacings are 1.0 L
  auto s = helmsman::range_bearing::MakeRangeBearing(Yaml("{target: A}"), Ctx());
  helmsman::Kinematics a, b;
  b.y = 0.4;
  a.psi = b.psi = 0.2;
  a.x = b.x = 0;  // centres abeam in the earth frame (y only)
  double out[6];
  s->Measure(World(&hullA, a, b), 1, out);
  // fwd vector = (0, -0.4) + 0.5 (eA - eB) = (0, -0.4): R1 = 0.4
  EXPECT_NEAR(out[0], 0.4, 1e-12);
  EXPECT_NEAR(out[3], 0.4, 1e-12);
}

TEST_F(RangeBearingPlugin, ExplicitSpacingIsUsedForSensorsTargetKeepsItsFrames) {
  // spacing_L 0.6 on B; A's reflectors from A's URDF (1.0 L). B abeam, headings 0:
  // fwd: (0.5 - 0.3, -0.4) -> R1 = sqrt(0.04 + 0.16)
  auto s = helmsman::range_bearing::MakeRangeBearing(Yaml("{target: A, spacing_L: 0.6}"), Ctx());
  helmsman::Kinematics a, b;
  b.y = 0.4;
  double out[6];
  s->Measure(World(&hullA, a, b), 1, out);
  EXPECT_NEAR(out[0], std::sqrt(0.2), 1e-12);
  EXPECT_NEAR(out[2], std::atan2(-0.4, 0.2), 1e-12);
  // both given: the listing's single D
  auto s2 = helmsman::range_bearing::MakeRangeBearing(
      Yaml("{target: A, spacing_L: 0.6, target_spacing_L: 0.6}"), Ctx());
  s2->Measure(World(&hullA, a, b), 1, out);
  EXPECT_NEAR(out[0], 0.4, 1e-12);
}

TEST_F(RangeBearingPlugin, TargetReflectorsFromTargetHullFrames) {
  // A dissimilar target whose reflectors are 0.8 L apart (frames at +-0.4 L)
  helmsman::HullGeometry g = mariner;
  const double L = g.length_ft * 0.3048;
  g.frames["fore_sensor"].x_m = 0.4 * L;
  g.frames["aft_sensor"].x_m = -0.4 * L;
  GeometryHull small(g);
  auto s = helmsman::range_bearing::MakeRangeBearing(Yaml("{target: A}"), Ctx());
  helmsman::Kinematics a, b;
  b.y = 0.4;
  double out[6];
  s->Measure(World(&small, a, b), 1, out);
  // fwd: (0.4 - 0.5, -0.4)
  EXPECT_NEAR(out[0], std::sqrt(0.01 + 0.16), 1e-12);
  EXPECT_NEAR(out[2], std::atan2(-0.4, -0.1), 1e-12);
}

TEST_F(RangeBearingPlugin, TargetWithoutFramesUsesOwnSpacing) {
  helmsman::HullGeometry g = mariner;
  g.frames.clear();
  GeometryHull bare(g);
  auto s = helmsman::range_bearing::MakeRangeBearing(Yaml("{target: A}"), Ctx());
  helmsman::Kinematics a, b;
  b.y = 0.4;
  double out[6];
  s->Measure(World(&bare, a, b), 1, out);
  EXPECT_NEAR(out[0], 0.4, 1e-12);
}

TEST_F(RangeBearingPlugin, DisabledLeavesOutputsUntouched) {
  auto s = helmsman::range_bearing::MakeRangeBearing(Yaml("{target: A, enabled: false}"), Ctx());
  helmsman::Kinematics a, b;
  a.x = 5;
  double out[6] = {1, 2, 3, 4, 5, 6};
  s->Measure(World(&hullA, a, b), 1, out);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(out[i], i + 1.0);
}

TEST_F(RangeBearingPlugin, UnknownTargetListsVesselNames) {
  try {
    helmsman::range_bearing::MakeRangeBearing(Yaml("{target: C}"), Ctx());
    FAIL() << "no error";
  } catch (const helmsman::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("no vessel named 'C'"), std::string::npos) << m;
    EXPECT_NE(m.find("vessels: A, B"), std::string::npos) << m;
    EXPECT_NE(m.find("sensor.yaml:1:"), std::string::npos) << m;
  }
  EXPECT_THROW(helmsman::range_bearing::MakeRangeBearing(Yaml("{target: B}"), Ctx()), helmsman::ConfigError);
  EXPECT_THROW(helmsman::range_bearing::MakeRangeBearing(Yaml("{spacing_L: 1.0}"), Ctx()),
               helmsman::ConfigError);
  EXPECT_THROW(helmsman::range_bearing::MakeRangeBearing(Yaml("{target: A, spacing_L: 0}"), Ctx()),
               helmsman::ConfigError);
}

TEST_F(RangeBearingPlugin, OwnHullWithoutFramesNeedsSpacing) {
  helmsman::HullGeometry g = mariner;
  g.frames.clear();
  GeometryHull bare(g);
  helmsman::BuildContext c = Ctx();
  c.hull = &bare;
  try {
    helmsman::range_bearing::MakeRangeBearing(Yaml("{target: A}"), c);
    FAIL() << "no error";
  } catch (const helmsman::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("give spacing_L"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(helmsman::range_bearing::MakeRangeBearing(Yaml("{target: A, spacing_L: 1.0}"), c));
}

TEST_F(RangeBearingPlugin, UnknownKeyIsRejected) {
  auto node = Yaml("{target: A, spacing: 1.0}");
  helmsman::range_bearing::MakeRangeBearing(node, Ctx());
  EXPECT_THROW(node.CheckAllKeysUsed(), helmsman::ConfigError);
}

}  // namespace
