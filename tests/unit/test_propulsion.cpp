// Engine low-order model (ch. II.C; digest section 4): first-order lag with a transport
// delay. Program #3 step response against the analytic first-order-plus-delay solution.
#include <gtest/gtest.h>

#include <cmath>

#include "support/test_support.hpp"

using namespace helmsman_test;

namespace {

constexpr double kKt = 15.0;  // kt per unit u1

// Program #3 constants (seed lines 6305-6330) as written in the test YAML.
constexpr double kK = 0.9877272727272727;       // UF/A = 21.73/22.0
constexpr double kG = 0.092;                    // 1/s
constexpr double kDelay = 4.88;                 // s
constexpr double kBase = 1.35;                  // SPDDER = 20.25 kt
constexpr double kU0 = 1.3333333333333333;      // UIC = 20 kt
constexpr double kDemand = 1.4666666666666667;  // 22 kt from t = 10 s

// Response of y' = g (r(T) - y), y(-inf) = 0, to a unit ramp from 0 at ta to 1 at tb.
double RampResponse(double T, double ta, double tb, double g) {
  if (T <= ta) return 0.0;
  const double w = tb - ta;
  if (T <= tb) return ((T - ta) - (1 - std::exp(-g * (T - ta))) / g) / w;
  return 1.0 - (std::exp(-g * (T - tb)) - std::exp(-g * (T - ta))) / (g * w);
}

// The test's own copy (dt 0.04 s); configs/uhrin1976/program03_propulsion_step.yaml, if
// present, is checked by tests/validation against the same analytic solution.
std::string Program3() { return DataPath("program03_propulsion_step.yaml"); }

TEST(Propulsion, Program3StepMatchesFirstOrderPlusDelay) {
  auto run = RunScenario(Program3());
  const auto& s = *run->scenario;
  const double luc = s.time_scale_s();
  const double h = s.integrator().dt_T;  // 0.04 s / LUC, as the loader computes it
  ASSERT_NEAR(h * luc, 0.04, 1e-15);
  const auto T = run->Col("T");
  const auto t_s = run->Col("t_s");
  const auto u = run->Col("B.u");  // effective speed, units of u1
  const auto kt = run->Col("B.speed_kt");
  const auto state = run->Col("B.propulsion_first_order_delay.speed");
  ASSERT_EQ(T.size(), 3001u);  // 120 s / 0.04 s + 1

  // Where the step lands in the delay line: the event sets the command at every evaluation
  // with T >= from_T (from_T = 10 s / LUC); the delay line stores the command at the end of
  // each step, k*h. Linear interpolation in that history turns the step into a ramp over
  // the one step interval [(k0-1)h, k0 h], delayed by P. Reproduce k0 in the same
  // floating-point arithmetic as the framework.
  const double from_T = 10.0 / luc;
  long k0 = 0;
  while (static_cast<double>(k0) * h < from_T) ++k0;
  const double P = kDelay / luc;
  const double ta = (k0 - 1) * h + P, tb = k0 * h + P;
  const double g = kG * luc;         // 1/T
  const double A = kDemand - kBase;  // the part of the demand that goes through the delay
  // The 0.0015 kt mismatch (digest §4): the undelayed part K*SPDDER = 20.0015 kt is not
  // UIC = 20.0 kt, so the speed creeps up by 0.0015 (1 - exp(-G t)) kt from t = 0.
  const double u_inf0 = kK * kBase;
  EXPECT_NEAR(u_inf0 * kKt, 20.0015, 0.00005);  // 20.001477 kt; the digest rounds to 4 decimals

  auto analytic = [&](double TT) {
    return u_inf0 + (kU0 - u_inf0) * std::exp(-g * TT) + kK * A * RampResponse(TT, ta, tb, g);
  };
  // The forcing is linear within every step (the ramp's corners lie on step boundaries,
  // since P = 122 steps), so RK4's only error is (g h)^5/120 ~ 5e-15 per step; what is left
  // is round-off. 1e-9 kt would fail if the mismatch term (0.0015 kt), the ramp (up to
  // 0.003 kt) or any parameter were wrong.
  double max_err = 0;
  for (std::size_t i = 0; i < T.size(); ++i) {
    const double a = analytic(T[i]);
    max_err = std::max(max_err, std::fabs(u[i] - a) * kKt);
    EXPECT_NEAR(u[i] * kKt, a * kKt, 1e-9) << "t = " << t_s[i] << " s";
    EXPECT_NEAR(kt[i], u[i] * kKt, 1e-12);
    EXPECT_EQ(state[i], u[i]);  // the plant's state is the ship's speed (no speed offset here)
  }
  RecordProperty("max_abs_error_kt", std::to_string(max_err));

  // The digest's description (rounded values): 20.0 kt until 14.88 s ...
  for (std::size_t i = 0; i < T.size(); ++i) {
    if (t_s[i] > 14.88 - 1e-9) break;
    EXPECT_GE(u[i] * kKt, 20.0 - 1e-12);
    EXPECT_LE(u[i] * kKt, 20.0015);  // only the mismatch creep
  }
  // ... then 20 + 1.73 (1 - exp(-0.092 (t - 14.88))). Differences allowed: the digest's
  // rounding of K*1.75 = 1.72852 to 1.73 (0.0015 kt), the mismatch creep (< 0.0015 kt) and
  // the one-step ramp (up to G*K*1.75*0.04 s = 0.0064 kt just after the delay, an effective
  // shift of 0.02 s): 0.01 kt in total.
  for (std::size_t i = 0; i < T.size(); ++i) {
    if (t_s[i] <= 14.88) continue;
    const double digest = 20 + 1.73 * (1 - std::exp(-0.092 * (t_s[i] - 14.88)));
    EXPECT_NEAR(u[i] * kKt, digest, 0.01) << "t = " << t_s[i] << " s";
  }
  // 63 % point: 21.09 kt at 25.75 s. Allowed: the digest's 2 decimals (0.005), and the
  // delay line's ramp: the step at exactly t = 10 s is stored at the sample t = 10 s, so the
  // delayed input ramps over [14.84, 14.88] s, half a step (0.02 s) early on average:
  // 1.73 kt * 0.092/s * exp(-1) * 0.02 s = 0.0012 kt. Linear interpolation between recorded
  // steps adds h^2/8 |u''| ~ 1e-6 kt.
  const double t63 = 25.75;
  std::size_t j = 0;
  while (t_s[j + 1] < t63) ++j;
  const double u63 = (u[j] + (u[j + 1] - u[j]) * (t63 - t_s[j]) / (t_s[j + 1] - t_s[j])) * kKt;
  EXPECT_NEAR(u63, 21.09, 0.005 + 0.0013);
  // The ramp is where the analysis above puts it: it starts one step before 14.88 s.
  EXPECT_NEAR(ta * luc, 14.84, 1e-9);
  EXPECT_NEAR(tb * luc, 14.88, 1e-9);
  // Final value K * 22 kt = 21.73 kt; at 120 s the transient left is 1.73 exp(-9.67) = 1e-4 kt.
  EXPECT_NEAR(u.back() * kKt, 21.73, 2e-4);
  EXPECT_LT(u.back() * kKt, 21.73);
  // The hull's own surge state is frozen while the plant sets the speed.
  const auto& names = s.state_names();
  const std::size_t iu = std::find(names.begin(), names.end(), "B.u") - names.begin();
  ASSERT_LT(iu, names.size());
  EXPECT_EQ(run->result.final_state[iu], kU0);
}

// Speed form (Programs #8-#10): SPDIN = SPDDES(T - P), so K cancels and the result must not
// depend on it; the speed holds until T = 2 + P, then rises towards the new command.
TEST(Propulsion, SpeedFormGainCancels) {
  auto a = RunScenario(DataPath("propulsion_speed_form.yaml"));
  auto b = RunScenario(DataPath("propulsion_speed_form.yaml"), {"vessels[0].actuators[0].K=0.5"});
  const auto T = a->Col("T");
  const auto ua = a->Col("B.u"), ub = b->Col("B.u");
  ASSERT_EQ(ua.size(), ub.size());
  const double P = 4.88 / a->scenario->time_scale_s();  // 0.234079 T
  EXPECT_NEAR(P, 0.234079, 5e-7);
  for (std::size_t i = 0; i < T.size(); ++i) {
    // K enters as K*(e/K ...): different rounding only, 1e-12.
    EXPECT_NEAR(ua[i], ub[i], 1e-12) << "T = " << T[i];
    // The delayed step cannot arrive before T = 2 + P (one step of interpolation earlier
    // at most: the history ramps over the step interval before T = 2).
    if (T[i] <= 2.0 + P - 0.04 - 1e-9) {
      EXPECT_NEAR(ua[i], 1.0, 1e-14) << "T = " << T[i];
    }
  }
  // First-order lag G*LUC = 1.917984 /T: after 12 - 2.234 = 9.77 T, exp(-18.7) ~ 7e-9 left.
  EXPECT_NEAR(ua.back(), 1.2, 1e-7);
  // Halfway point: 1.1 at T = 2 + P + ln2/(G LUC) = 2.5955 (the ramp shifts it by h/2 at
  // most: slope 0.2*1.918/2 = 0.19 per T -> 0.004 in u).
  const double Th = 2.0 + P + std::log(2.0) / (0.092 * a->scenario->time_scale_s());
  std::size_t j = 0;
  while (T[j + 1] < Th) ++j;
  const double uh = ua[j] + (ua[j + 1] - ua[j]) * (Th - T[j]) / (T[j + 1] - T[j]);
  EXPECT_NEAR(uh, 1.1, 0.004);
}

}  // namespace
