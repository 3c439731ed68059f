// Validation targets on configs/uhrin1976 (shared/thesis/validation-targets.csv):
//   V10 reference-ship total yaw change for a 5 deg rudder command held 1 T (35 <= T < 36);
//   V47 rudder limits honoured (|delta| <= 30 deg, |d delta/dt| <= 2 deg/s = 41.695 deg/T).
// Also the Program #3 engine step of configs/uhrin1976/program03_propulsion_step.yaml when
// that file exists.
#include <gtest/gtest.h>

#include <cmath>

#include "helmsman/units.hpp"
#include "support/test_support.hpp"

using namespace helmsman_test;

namespace {

constexpr double kLUC = 20.84765;
constexpr double kRPerDelta = -2.437087376758345;  // steady r'/delta from the coefficients (README §8)

std::string Turn() { return SourcePath("configs/uhrin1976/reference_turn.yaml"); }

// V10. The thesis says the 5 deg, 1 T rudder pulse gives "a total reference yaw change of
// 15 degrees" (seed line 906). The listed linear coefficients cannot give that: for a
// stable linear hull the total heading change is (steady r'/delta) * integral(delta dT), and
// the servo (|error| <= 5 < 7 deg, so linear) returns exactly integral(delta dT) = 5 deg * 1 T.
// So  delta_psi = -2.437087 * 5 deg = -12.185 deg  (digest §2.4 / V10 CHECK: ~12.2 deg).
// The sign is negative because positive (left) rudder turns the ship to port. The
// discrepancy with the thesis's 15 deg is unresolved (a different coefficient set, or the
// nonlinear model, may have been used for that sentence); the test asserts what the model
// gives, and that it is not 15 deg.
TEST(ValidationV10, ReferenceTurnTotalYawChange) {
  // T = 100: the pulse ends at 36 (+ servo tail 0.17 T), the slow hull mode (3.663 T) has
  // decayed to exp(-64/3.663) = 3e-8 of its amplitude by then.
  auto run = RunScenario(Turn(), {"time.t_end_T=100", "time.record_every=1"});
  const auto T = run->Col("T");
  const auto psi = run->Col("A.psi_deg");
  const auto r = run->Col("A.r");
  const auto delta = run->Col("A.rudder_deg");
  ASSERT_NEAR(T.back(), 100.0, 1e-9);
  EXPECT_EQ(psi.front(), 0.0);
  const double expected = kRPerDelta * 5.0;  // deg: -12.1854
  EXPECT_NEAR(expected, -12.2, 0.05);        // the digest's rounded figure
  // Tolerance 1e-4 deg. The pulse edges T = 35 and 36 fall on step boundaries; the event is
  // applied at every RK stage with from_T <= T < to_T, so at both edges the last stage of
  // the step ending on the edge already sees the new command (see the V47 test). Both
  // edges lead alike, so integral(delta dT) is preserved; were only one edge affected, the
  // error would be h/6 * 5 deg * 2.437 = 0.08 deg. What is left is RK4's error on the
  // servo transients: (K'g h)^5/120 = 6e-6 relative per step of a contribution of
  // 2.437 * 5 deg * tau = 2 deg, i.e. ~1e-5 deg (measured: 2.4e-7 deg).
  EXPECT_NEAR(psi.back(), expected, 1e-4);
  EXPECT_GT(std::fabs(std::fabs(psi.back()) - 15.0), 2.5);  // thesis text: 15 deg (see above)
  EXPECT_NEAR(r.back(), 0.0, 1e-8);                         // settled
  // Nothing happens before the pulse: the ship steams straight north at u = 1.
  for (std::size_t i = 0; i < T.size() && T[i] <= 35.0 - 1e-9; ++i) {
    EXPECT_EQ(psi[i], 0.0) << "T = " << T[i];
    EXPECT_EQ(delta[i], 0.0) << "T = " << T[i];
  }
  // Positive rudder turns to port: the heading only decreases.
  for (std::size_t i = 1; i < T.size(); ++i) EXPECT_LE(psi[i], psi[i - 1] + 1e-12) << "T = " << T[i];
  // Position: x advances at u = 1 (x' = u cos psi), 5 L start.
  EXPECT_NEAR(run->Col("A.x_L")[875], 5.0 + 35.0, 1e-9);
}

// The configured run (to T = 45) stops 9 T after the pulse: the yaw has not settled yet, so
// the thesis's turn phase ends mid-turn. This documents the configuration, with the value
// the linear model gives (regression value; the settled value above is the physics check).
TEST(ValidationV10, ConfiguredRunEndsBeforeTheTurnSettles) {
  auto run = RunScenario(Turn());
  const auto psi = run->Col("A.psi_deg");
  EXPECT_NEAR(run->result.T_end, 45.0, 1e-9);
  EXPECT_LT(psi.back(), 0.0);
  EXPECT_GT(psi.back(), kRPerDelta * 5.0);  // not yet at -12.19 deg
  // Slow mode left after 9 T: exp(-(45 - 36)/3.663) = 8.6 % of the yaw-rate step, so the
  // heading is between 80 % and 95 % of the final change.
  EXPECT_GT(psi.back() / (kRPerDelta * 5.0), 0.80);
  EXPECT_LT(psi.back() / (kRPerDelta * 5.0), 0.95);
  // Regression value of this model with RK4, dt_T 0.04: -11.37182 deg (0.001: far above
  // the integration error, far below any change of coefficients, servo or event timing).
  EXPECT_NEAR(psi.back(), -11.37182, 1e-3);
}

// V47 on the reference turn: every recorded step.
TEST(ValidationV47, RudderLimitsOnTheReferenceTurn) {
  auto run = RunScenario(Turn(), {"time.t_end_T=45", "time.record_every=1"});
  const auto T = run->Col("T");
  const auto delta = run->Col("A.rudder_deg");
  double dmax = 0;
  for (std::size_t i = 0; i < T.size(); ++i) {
    EXPECT_LE(std::fabs(delta[i]), 30.0);
    // "never allowed to slam into the stops" and never beyond its 5 deg command
    EXPECT_LE(delta[i], 5.0 + 1e-12);
    EXPECT_GE(delta[i], -1e-12);
    dmax = std::max(dmax, delta[i]);
    if (i > 0) {
      const double rate = std::fabs(delta[i] - delta[i - 1]) / (T[i] - T[i - 1]);
      EXPECT_LE(rate, 2.0 * kLUC * (1 + 1e-9)) << "T = " << T[i];  // round-off only
      EXPECT_LE(rate / kLUC, 2.0 * (1 + 1e-9));                    // deg/s
    }
  }
  // The 5 deg step is below the 7 deg error limit: the servo is a pure first-order lag.
  // The event is evaluated at every RK stage (DSL STEP semantics), and T = 35 is a step
  // boundary: the last stage (weight h/6) of the step 34.96 -> 35 already sees 5 deg, so
  // delta(35) = h/6 * K'g * 5 = 0.1985 deg, and from there
  //   delta(T) = 5 - (5 - delta(35)) exp(-K'g (T - 35)).
  // Symmetrically the step 35.96 -> 36 ends with a stage seeing 0, so the largest recorded
  // angle is at T = 35.96: 4.98423 deg (a continuous-time pulse would give 4.98705 at 36).
  // Tolerance: RK4's (K'g h)^5/120 = 6e-6 relative per step over 24 steps of a 5 deg
  // transient, 1e-5 deg (measured: 1e-5 deg).
  const double K = 2.0 / 7.0 * kLUC, h = 0.04;
  const double d35 = h / 6 * K * 5.0;
  std::size_t i35 = 0;
  while (T[i35] < 35.0 - 1e-9) ++i35;
  EXPECT_NEAR(delta[i35], d35, 1e-12);  // a single stage: exact to round-off
  EXPECT_EQ(delta[i35 - 1], 0.0);       // nothing before
  EXPECT_NEAR(dmax, 5.0 - (5.0 - d35) * std::exp(-K * 0.96), 2e-5);
  EXPECT_NEAR(dmax, delta[i35 + 24], 1e-15);  // at T = 35.96
}

// Program #3 from configs/ (the test copy in tests/data is checked tightly by the unit
// tests). The configs file may use the thesis's DELT = 0.8 s, so this compares with the
// digest's closed form: 20 kt until 14.88 s, then 20 + 1.73 (1 - exp(-0.092 (t - 14.88))).
TEST(ValidationProgram3, ConfigsFileFollowsTheDigestResponse) {
  const std::string f = SourcePath("configs/uhrin1976/program03_propulsion_step.yaml");
  ASSERT_TRUE(boost::filesystem::exists(f)) << f;
  auto run = RunScenario(f);
  const auto& s = *run->scenario;
  // The vessel with the engine model.
  std::string vessel;
  for (const auto& v : s.vessels())
    for (const auto& a : v.actuators)
      if (a.type == "propulsion_first_order_delay") vessel = v.name;
  ASSERT_FALSE(vessel.empty()) << "no propulsion_first_order_delay actuator in " << f;
  const auto t = run->Col("t_s");
  const auto kt = run->Col(vessel + ".speed_kt");
  const double dt_s = s.integrator().dt_T * s.time_scale_s();
  // Allowed: digest rounding of K*1.75 = 1.7285 to 1.73 and the 0.0015 kt mismatch creep
  // (0.003 kt together), plus the delay line's one-step interpolation of the step and
  // RK4's error where the delayed input has corners inside a step: bounded by the change of
  // the speed over one step, G * 1.73 kt * dt.
  const double tol = 0.003 + 0.092 * 1.73 * dt_s;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double digest = t[i] <= 14.88 ? 20.0 : 20 + 1.73 * (1 - std::exp(-0.092 * (t[i] - 14.88)));
    EXPECT_NEAR(kt[i], digest, tol) << "t = " << t[i] << " s";
  }
}

}  // namespace
