// The rudder servo of Fig. II-4 / Program #2 through a scenario (tests/data/rudder_servo_step.yaml):
//   d delta/dT = K'g * sat_7(sat_30(delta_c) - delta),  K'g = KG*LUC = (2/7)*20.84765 = 5.956471
// Table II-4 (seed lines 405-424): commands +30..+5 from -30..-5 and from 0.
// Analytic response: while |error| > 7 deg the rate is K'g*7 = 41.6953 deg/T (2 deg/s);
// from the moment |error| = 7 deg it decays exponentially with tau = 1/K'g = 0.1679 T (3.5 s).
#include <gtest/gtest.h>

#include <cmath>

#include "helmsman/units.hpp"
#include "support/test_support.hpp"

using namespace helmsman_test;

namespace {

constexpr double kLUC = 20.84765;                               // s per T (mariner.yaml time_scale_s)
constexpr double kKgCode = 2.0 / 7.0 * kLUC;                    // 5.956471 per T (code form, seed 6240-6246)
constexpr double kKgText = 2.0 / 7.0 * 527.8 / (15.0 * 1.689);  // 5.95224 per T (text, seed 391)
constexpr double kMaxRateDegPerT = 2.0 * kLUC;  // 41.6953 deg/T = 2 deg/s (V47, DELRM seed 6118)
constexpr double kEmax = 7.0;                   // pump stroke limit, deg (seed 371)
// The stops come from the URDF's rudder_joint limits, +-0.5235987756 rad (10 digits), which
// is 30.0000000004 deg: comparisons with 30 deg allow 1e-9 deg.
constexpr double kStopsTol = 1e-9;

// The exact solution of the servo ODE for |command| <= 30.
double Analytic(double d0, double c, double K, double T) {
  const double e0 = c - d0;
  const double sgn = e0 >= 0 ? 1.0 : -1.0;
  double t1 = 0;
  if (std::fabs(e0) > kEmax) {
    t1 = (std::fabs(e0) - kEmax) / (K * kEmax);  // end of the rate-limited phase
    if (T <= t1) return d0 + sgn * K * kEmax * T;
  }
  return c - sgn * std::min(std::fabs(e0), kEmax) * std::exp(-K * (T - t1));
}

std::unique_ptr<RunOutput> RunServo(double d0, double c, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> ov{"vessels[0].commands.rudder_deg=" + std::to_string(c),
                              "vessels[0].actuators[0].initial_deg=" + std::to_string(d0)};
  ov.insert(ov.end(), extra.begin(), extra.end());
  return RunScenario(DataPath("rudder_servo_step.yaml"), ov);
}

struct Case {
  double d0, c;
};
void PrintTo(const Case& k, std::ostream* os) { *os << "from " << k.d0 << " deg to " << k.c << " deg"; }
std::string Name(const ::testing::TestParamInfo<Case>& i) {
  auto n = [](double v) { return (v < 0 ? "m" : "p") + std::to_string(static_cast<int>(std::fabs(v))); };
  return "from_" + n(i.param.d0) + "_to_" + n(i.param.c);
}

class TableII4 : public ::testing::TestWithParam<Case> {};

TEST_P(TableII4, MatchesAnalyticResponseAndHonoursLimits) {
  const Case k = GetParam();
  auto run = RunServo(k.d0, k.c);
  const auto T = run->Col("T");
  const auto delta = run->Col("A.rudder_servo.delta_deg");
  const auto rudder = run->Col("A.rudder_deg");
  const double h = run->scenario->integrator().dt_T;
  ASSERT_EQ(h, 0.04);
  // 1.7/0.04 = 42.5 steps: Simulate rounds up to 43 steps (T_end = 1.72) and records all.
  ASSERT_EQ(T.size(), 44u);
  ASSERT_EQ(delta.front(), k.d0);

  // RK4 is exact on the rate-limited (constant-rate) part and has relative error
  // ~(K h)^5/120 per step on the exponential part (< 1e-4 deg here). The step that contains
  // the switch |e| = 7 integrates a right-hand side with a kink: delta'' jumps by
  // K*(7K) = 248 deg/T^2, and the local error of that one step is bounded by
  // |jump| h^3 / 2 = 0.0079 deg (measured: 0.0054 deg). The error then decays.
  const double tol = 0.5 * kKgCode * (kEmax * kKgCode) * h * h * h;
  double max_rate = 0;
  for (std::size_t i = 0; i < T.size(); ++i) {
    EXPECT_NEAR(delta[i], Analytic(k.d0, k.c, kKgCode, T[i]), tol) << "T = " << T[i];
    // The hull sees the servo output (deg -> rad -> deg round trip: 1e-13).
    EXPECT_NEAR(rudder[i], delta[i], 1e-12);
    // V47: never beyond the stops, never faster than 2 deg/s, on every recorded step.
    EXPECT_LE(std::fabs(delta[i]), 30.0 + kStopsTol);
    // The servo never overshoots the (limited) command: RK4's amplification factor for
    // this decay, R(-K h) = 0.79, is positive, so the approach is monotonic.
    EXPECT_LE((delta[i] - k.c) * (k.d0 < k.c ? 1 : -1), 1e-12);
    if (i > 0) {
      const double rate = std::fabs(delta[i] - delta[i - 1]) / (T[i] - T[i - 1]);
      max_rate = std::max(max_rate, rate);
      // 1e-9 relative: round-off of the difference quotient of values ~30 deg over 0.04 T.
      EXPECT_LE(rate, kMaxRateDegPerT * (1 + 1e-9)) << "T = " << T[i];
    }
  }
  if (std::fabs(k.c - k.d0) > kEmax) {
    // The rate limit is actually reached, i.e. it is the servo's limit and not a loose bound.
    EXPECT_NEAR(max_rate, kMaxRateDegPerT, 1e-9 * kMaxRateDegPerT);
    // The rate-limited phase lasts (|e0| - 7 deg)/(2 deg/s): find the last sample with
    // |e| > 7 and extrapolate at the exact constant rate (RK4 is exact there).
    std::size_t last = 0;
    for (std::size_t i = 0; i < T.size(); ++i)
      if (std::fabs(k.c - delta[i]) > kEmax) last = i;
    const double t_switch = T[last] + (std::fabs(k.c - delta[last]) - kEmax) / kMaxRateDegPerT;
    const double expected_s = (std::fabs(k.c - k.d0) - kEmax) / 2.0;  // seconds at 2 deg/s
    EXPECT_NEAR(t_switch * kLUC, expected_s, 1e-9);                   // round-off only
  }
}

INSTANTIATE_TEST_SUITE_P(Rudder, TableII4,
                         ::testing::Values(Case{-30, 30}, Case{-25, 25}, Case{-20, 20}, Case{-15, 15},
                                           Case{-10, 10}, Case{-5, 5}, Case{0, 30}, Case{0, 25}, Case{0, 20},
                                           Case{0, 15}, Case{0, 10}, Case{0, 5},
                                           // and the mirror image, right rudder
                                           Case{30, -30}, Case{0, -30}),
                         Name);

// Digest §3 DERIVED: -30 -> +30 gives 29.46 deg and 0 -> 30 gives 29.99 deg at
// FINTIM = 1.7 T (35.4 s). dt_T = 0.02 so that T = 1.7 is a step (85 steps).
TEST(RudderServo, DigestValuesAtFintim) {
  for (auto [d0, c, expected] : {std::tuple<double, double, double>{-30, 30, 29.46}, {0, 30, 29.99}}) {
    auto run = RunServo(d0, c, {"time.dt_T=0.02"});
    const auto T = run->Col("T");
    const auto delta = run->Col("A.rudder_servo.delta_deg");
    ASSERT_NEAR(T.back(), 1.7, 1e-12);
    // The digest prints 2 decimals (rounding 0.005); the RK4 error at h = 0.02 is below
    // |jump| h^3/2 = 0.001 deg.
    EXPECT_NEAR(delta.back(), expected, 0.005 + 0.001);
    // and the analytic solution itself reproduces the digest
    EXPECT_NEAR(Analytic(d0, c, kKgCode, 1.7), expected, 0.005);
    EXPECT_NEAR(delta.back(), Analytic(d0, c, kKgCode, 1.7), 0.001);
  }
}

// Commands beyond the stops are limited to +-30 deg before the error limiter.
TEST(RudderServo, CommandsBeyondStopsAreLimited) {
  for (double c : {45.0, -45.0}) {
    auto run = RunServo(0, c, {"time.t_end_T=4.0"});
    const auto delta = run->Col("A.rudder_servo.delta_deg");
    const auto limited = run->Col("A.rudder_servo.command_limited_deg");
    for (std::size_t i = 0; i < delta.size(); ++i) {
      EXPECT_LE(std::fabs(delta[i]), 30.0 + kStopsTol);
      EXPECT_NEAR(limited[i], std::copysign(30.0, c), kStopsTol);
    }
    // After 4 T the rudder sits on 30 deg: 30 - 7 exp(-K (4 - 0.552)) = 30 - 8e-9.
    EXPECT_NEAR(delta.back(), std::copysign(30.0, c), 1e-6);
  }
}

// Parameters override the URDF limits: stops 20 deg, max rate 3 deg/s.
TEST(RudderServo, ParametersOverrideUrdfLimits) {
  auto run =
      RunServo(0, 30, {"vessels[0].actuators[0].stops_deg=20", "vessels[0].actuators[0].max_rate_deg_s=3.0"});
  const auto T = run->Col("T");
  const auto delta = run->Col("A.rudder_servo.delta_deg");
  double max_rate = 0;
  for (std::size_t i = 1; i < T.size(); ++i)
    max_rate = std::max(max_rate, std::fabs(delta[i] - delta[i - 1]) / (T[i] - T[i - 1]));
  EXPECT_NEAR(max_rate, 3.0 * kLUC, 1e-9 * kLUC);  // round-off of the difference quotient
  for (double d : delta) EXPECT_LE(d, 20.0 + 1e-12);
}

// K'g: code form KG*LUC = 5.956471 (default) vs text form Kg*L/(15*1.689) = 5.95224.
// Measured from the constant rate of the rate-limited phase, rate = 7*K'g exactly.
TEST(RudderServo, GainForms) {
  auto measure = [](const std::vector<std::string>& ov) {
    auto run = RunServo(-30, 30, ov);
    const auto T = run->Col("T");
    const auto delta = run->Col("A.rudder_servo.delta_deg");
    return (delta[1] - delta[0]) / (T[1] - T[0]) / kEmax;  // first step: fully rate-limited
  };
  const double code = measure({});
  const double code_explicit = measure({"vessels[0].actuators[0].gain_form=code"});
  const double text = measure({"vessels[0].actuators[0].gain_form=text"});
  // The thesis prints 7 and 6 significant digits: rounding 5e-7 and 5e-6.
  EXPECT_NEAR(code, 5.956471, 5e-7);
  EXPECT_EQ(code, code_explicit);
  EXPECT_NEAR(text, 5.95224, 5e-6);
  // The URDF stores the rate in rad/s to 10 digits (0.03490658504): 3e-12 relative.
  EXPECT_NEAR(text, kKgText, 1e-10 * kKgText);
  // The two differ by 0.07 % (README §4); the test would not tell them apart otherwise.
  EXPECT_NEAR(code / text - 1, 7.1e-4, 0.05e-4);
  std::string m =
      MessageOf<helmsman::ConfigError>([] { RunServo(-30, 30, {"vessels[0].actuators[0].gain_form=dsl"}); });
  EXPECT_TRUE(
      Contains(m, "vessels[0].actuators[0].gain_form: 'dsl' is not a valid choice; allowed: code, text"))
      << m;
}

}  // namespace

// Two rudders, each servo with its own joint (`joint:`): the URDF's second revolute joint
// has stops of 0.6108652382 rad (35.0000000 deg to 1e-8) and a rate of 0.05235987756 rad/s
// (3 deg/s). A command of 40 deg is then limited to 30 deg by the first servo and to 35 deg
// by the second, and while their errors exceed 7 deg they slew at 2 and 3 deg/s: after one
// step of 0.04 T (0.833906 s) 2*LUC*0.04 = 1.6678120 deg and 3*LUC*0.04 = 2.5017180 deg
// (RK4 is exact on a constant rate, so 1e-9 deg allows for the rounding of the radian
// limits). A `joint:` the URDF does not have is an error at that key, naming its joints.
TEST(RudderServo, EachServoTakesTheLimitsOfItsOwnJoint) {
  TempDir dir;
  std::string urdf = ReadFile(SourcePath("hulls/mariner/mariner.urdf"));
  const std::string end = "</robot>";
  urdf.replace(urdf.rfind(end), end.size(),
               "  <link name=\"rudder2\"/>\n"
               "  <joint name=\"rudder2_joint\" type=\"revolute\">\n"
               "    <parent link=\"base_link\"/>\n    <child link=\"rudder2\"/>\n"
               "    <origin xyz=\"-80.43672 5 0\" rpy=\"0 0 0\"/>\n    <axis xyz=\"0 0 1\"/>\n"
               "    <limit lower=\"-0.6108652382\" upper=\"0.6108652382\" velocity=\"0.05235987756\" "
               "effort=\"1e6\"/>\n  </joint>\n" +
                   end);
  WriteFile(dir / "two.urdf", urdf);
  std::string hull = ReadFile(SourcePath("hulls/mariner/mariner.yaml"));
  hull.replace(hull.find("geometry: mariner.urdf"), 22, "geometry: two.urdf    ");
  WriteFile(dir / "two.yaml", hull);
  const std::string scenario = dir / "two_rudders.yaml";
  WriteFile(scenario,
            "scenario: two_rudders\ntime: {integrator: rk4, dt_T: 0.04, t_end_T: 0.2}\nvessels:\n"
            "  - name: A\n    hull: two.yaml\n    commands: {rudder_deg: 40.0, rudder2_deg: 40.0}\n"
            "    actuators:\n      - type: rudder_servo\n      - type: rudder_servo\n        id: second\n"
            "        joint: rudder2_joint\n        command: rudder2_deg\n        signal: rudder2_rad\n");
  auto run = RunScenario(scenario);
  const auto first = run->Col("A.rudder_servo.delta_deg"), second = run->Col("A.second.delta_deg");
  EXPECT_NEAR(run->Col("A.rudder_servo.command_limited_deg")[0], 30.0, 1e-8);
  EXPECT_NEAR(run->Col("A.second.command_limited_deg")[0], 35.0, 1e-8);
  EXPECT_NEAR(first[1], 2.0 * kLUC * 0.04, 1e-9);
  EXPECT_NEAR(second[1], 3.0 * kLUC * 0.04, 1e-9);
  std::string bad = ReadFile(scenario);
  bad.replace(bad.find("rudder2_joint"), 13, "rudder3_joint");
  WriteFile(scenario, bad);
  EXPECT_EQ(
      MessageOf<helmsman::ConfigError>([&] { helmsman::Scenario::Load(scenario, Host()); }),
      scenario + ":11:16: error: vessels[0].actuators[1].joint: the hull's URDF (" + (dir / "two.urdf") +
          ") has no revolute or prismatic joint 'rudder3_joint' on base_link; joints there: rudder2_joint, "
          "rudder_joint");
}
