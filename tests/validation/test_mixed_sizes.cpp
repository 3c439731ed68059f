// Vessels of different size in one scenario: positions are in the first vessel's lengths
// and time in its L/u1; each hull keeps its own nondimensional u, v, r.
#include <gtest/gtest.h>

#include <cmath>

#include "support/test_support.hpp"

using namespace helmsman_test;

TEST(MixedSizes, SameSpeedShipsKeepTheirSeparationAndRatesScale) {
  auto run = RunScenario(DataPath("mixed_sizes.yaml"), {"time.record_every=1"});
  const auto& v = run->scenario->vessels();
  ASSERT_EQ(v.size(), 2u);
  EXPECT_DOUBLE_EQ(v[1].length_ratio, 2.0);
  EXPECT_DOUBLE_EQ(v[1].time_ratio, 0.5);
  const auto T = run->Col("T");
  const auto xa = run->Col("A.x_L"), xb = run->Col("B.x_L");
  // Before B's rudder step at T = 10 both steam north at 15 kt: the gap stays 3 L (of A)
  // to rounding (the rates are exact multiples).
  for (std::size_t i = 0; i < T.size() && T[i] < 10.0; ++i) EXPECT_NEAR(xb[i] - xa[i], -3.0, 1e-9) << T[i];
  // After the step B turns: its heading rate per scenario T is time_ratio * r (own units).
  const auto psi = run->Col("B.psi_deg");
  const auto r = run->Col("B.r");
  const std::size_t n = T.size() - 1;
  const double dpsi = (psi[n] - psi[n - 1]) * M_PI / 180.0 / (T[n] - T[n - 1]);
  EXPECT_NEAR(dpsi, 0.5 * 0.5 * (r[n] + r[n - 1]), 1e-4 * std::fabs(dpsi));  // trapezoid of r, RK4 step
  EXPECT_LT(r[n], 0.0);                                                      // positive rudder turns to port
}
