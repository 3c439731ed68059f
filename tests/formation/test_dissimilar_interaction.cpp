// Interaction between dissimilar ships (interaction_slopes / interaction_famic option
// `dissimilar:`): the thesis default is bit-identical, equal ships with the option on are
// bit-identical too, and the corrections match hand-computed factors.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "helmsman/config.hpp"
#include "support/test_support.hpp"

using namespace helmsman_test;
using helmsman::BuildContext;
using helmsman::ConfigNode;
using helmsman::InteractionModel;
using helmsman::Kinematics;
using helmsman::PairForces;
using helmsman::VesselInfo;

namespace {

class FakeHull : public helmsman::Hull {
 public:
  FakeHull(double length_ft, double speed_kt) {
    length_ft_ = length_ft;
    speed_kt_ = speed_kt;
    time_scale_s_ = length_ft / (speed_kt * 1.6878);
  }
  std::vector<helmsman::StateSpec> States() const override { return {}; }
  void Derivatives(double, const double*, const helmsman::VesselSignals&, double*) const override {}
};

std::unique_ptr<InteractionModel> Model(const std::string& type, const std::string& yaml,
                                        double scenario_length_ft = 527.8) {
  ConfigNode n = ConfigNode::LoadString(yaml, "test");
  BuildContext ctx;
  ctx.length_ft = scenario_length_ft;
  ctx.time_scale_s = 20.84765;
  auto m = Host().registry().Get<InteractionModel>(type, n)(n, ctx);
  return m;
}

Kinematics At(double x, double y, double u = 1.0) {
  Kinematics k;
  k.x = x;
  k.y = y;
  k.u = u;
  return k;
}

void ExpectBitEqual(const PairForces& a, const PairForces& b, const std::string& what) {
  EXPECT_EQ(a.Ya, b.Ya) << what;
  EXPECT_EQ(a.Na, b.Na) << what;
  EXPECT_EQ(a.Yb, b.Yb) << what;
  EXPECT_EQ(a.Nb, b.Nb) << what;
}

const char* kTypes[] = {"interaction_slopes", "interaction_famic"};

}  // namespace

// Equal Mariners (527.8 ft, 15 kt, u = 1): default, option off and option on give the same
// bits over a grid of positions covering both cut-offs (legacy FIX arithmetic included).
TEST(DissimilarInteraction, EqualShipsBitIdentical) {
  FakeHull m(527.8, 15.0);
  for (const char* type : kTypes) {
    auto def = Model(type, "apply_to: both\n");
    auto off = Model(type, "apply_to: both\ndissimilar: {enabled: false}\n");
    auto on = Model(type, "apply_to: both\ndissimilar: {enabled: true}\n");
    int nonzero = 0;
    for (double dx = -1.3; dx <= 1.3; dx += 0.05)
      for (double dy = -0.5; dy <= 0.5; dy += 0.0125) {
        VesselInfo a{&m, At(0, 0)}, b{&m, At(dx, dy)};
        const PairForces p0 = def->Calc(0, a, b);
        ExpectBitEqual(p0, off->Calc(0, a, b), std::string(type) + " off");
        ExpectBitEqual(p0, on->Calc(0, a, b), std::string(type) + " on");
        nonzero += p0.Yb != 0;
      }
    EXPECT_GT(nonzero, 100) << type;
  }
}

// Ship A 527.8 ft (the scenario unit) at 15 kt; ship B 263.9 ft (half) at u = 1.2 of its
// 15 kt = 18 kt. Lm = 395.85 ft, L0/Lm = 4/3. Defaults x_exponent 1, y_exponent 0,
// force_exponent 2, speed_exponent 2, reference 15 kt:
//   look-up at ADX * 4/3, ADY unchanged;
//   on A: (Lb/La)^2 (Ub/15)^2 = 0.25 * 1.44 = 0.36;  on B: (La/Lb)^2 (Ua/15)^2 = 4.
// The reference values come from the thesis model (equal ships, u = 1) at the look-up point.
TEST(DissimilarInteraction, HandComputedLengthAndSpeedFactors) {
  FakeHull big(527.8, 15.0), small(263.9, 15.0);
  for (const char* type : kTypes) {
    auto thesis = Model(type, "apply_to: both\ninterpolation: bilinear\n");
    const std::string on_yaml =
        std::string("apply_to: both\n") +
        (std::string(type) == "interaction_slopes" ? "interpolation: bilinear\n" : "") +
        "dissimilar: {enabled: true}\n";
    auto on = Model(type, std::string(type) == "interaction_slopes"
                              ? on_yaml
                              : "apply_to: both\ndissimilar: {enabled: true}\n");
    if (std::string(type) == "interaction_famic") thesis = Model(type, "apply_to: both\n");
    const double pts[][2] = {{0.3, 0.2}, {-0.45, 0.15}, {0.15, -0.25}, {0.6, 0.3}};
    for (const auto& q : pts) {
      const double dx = q[0], dy = q[1];
      VesselInfo a{&big, At(0, 0, 1.0)}, b{&small, At(dx, dy, 1.2)};
      const PairForces got = on->Calc(0, a, b);
      VesselInfo ra{&big, At(0, 0)}, rb{&big, At(dx * 4.0 / 3.0, dy)};
      const PairForces ref = thesis->Calc(0, ra, rb);
      ASSERT_NE(ref.Yb, 0.0) << type << " at " << dx << ", " << dy;
      EXPECT_NEAR(got.Ya, ref.Ya * 0.36, 1e-12 * std::fabs(ref.Ya) + 1e-18) << type << " " << dx;
      EXPECT_NEAR(got.Na, ref.Na * 0.36, 1e-12 * std::fabs(ref.Na) + 1e-18) << type << " " << dx;
      EXPECT_NEAR(got.Yb, ref.Yb * 4.0, 1e-12 * std::fabs(ref.Yb) + 1e-18) << type << " " << dx;
      EXPECT_NEAR(got.Nb, ref.Nb * 4.0, 1e-12 * std::fabs(ref.Nb) + 1e-18) << type << " " << dx;
    }
  }
}

// Positions arrive in the scenario's length unit: with a 263.9-ft first vessel, 0.6 scenario
// lengths are 158.34 ft, the same as 0.3 Mariner lengths. With equal 263.9-ft ships at 15 kt
// (speed factor 1, length factor 1) and L0/Lm = 2, x_exponent 0 and y_exponent 0 the look-up
// is at ADX*263.9/527.8 = 0.3 (in L0): the physical-feet mapping; the thesis default would
// look up at 0.6 L instead.
TEST(DissimilarInteraction, PositionsConvertWithTheScenarioLength) {
  FakeHull small(263.9, 15.0), mariner(527.8, 15.0);
  for (const char* type : kTypes) {
    auto on =
        Model(type, "apply_to: both\ndissimilar: {enabled: true, x_exponent: 0, y_exponent: 0}\n", 263.9);
    auto thesis = Model(type, "apply_to: both\n");
    VesselInfo a{&small, At(0, 0)}, b{&small, At(0.6, 0.4)};
    VesselInfo ra{&mariner, At(0, 0)}, rb{&mariner, At(0.3, 0.2)};
    const PairForces got = on->Calc(0, a, b), ref = thesis->Calc(0, ra, rb);
    ASSERT_NE(ref.Yb, 0.0) << type;
    EXPECT_NEAR(got.Yb, ref.Yb, 1e-12 * std::fabs(ref.Yb)) << type;
    EXPECT_NEAR(got.Ya, ref.Ya, 1e-12 * std::fabs(ref.Ya) + 1e-18) << type;
  }
}

TEST(DissimilarInteraction, FamicRejectsDoubleSpeedScaling) {
  const std::string msg = MessageOf<helmsman::ConfigError>([] {
    Model("interaction_famic", "speed_factor: reference_speed_squared\ndissimilar: {enabled: true}\n");
  });
  EXPECT_NE(msg.find("speed_exponent"), std::string::npos) << msg;
}
