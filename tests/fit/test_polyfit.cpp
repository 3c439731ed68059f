// The least-squares fitting of `helmsman fit` (tools/fit): V34, V35, exact recovery of a
// known polynomial, and the interaction fits of the SLOPES table.
#include <gtest/gtest.h>

#include <cmath>

#include "fit_data.hpp"
#include "helmsman/errors.hpp"
#include "polyfit.hpp"
#include "support/test_support.hpp"

using namespace helmsman::fit;
using helmsman_test::SourcePath;

namespace {

SwitchingPoints TableIII4() {
  return LoadSwitchingPoints(SourcePath("configs/uhrin1976/table_III_4_switching_points.csv"));
}

// Table III-5 as printed (seed lines 1468-1477), c0..c_order.
const std::vector<std::vector<double>> kPrinted = {
    {0.524, 0.367928},
    {0.481, 0.582011, -0.194621},
    {0.496, 0.449472, 0.0927511, -0.174164},
    {0.521, 0.120113, 1.29791, -1.82096, 0.748543},
    {0.554, -0.409977, 4.08065, -8.04233, 6.93243, -2.24869},
};
// The unit of the last printed digit of each coefficient above.
const std::vector<std::vector<double>> kUnit = {
    {1e-3, 1e-6},
    {1e-3, 1e-6, 1e-6},
    {1e-3, 1e-6, 1e-7, 1e-6},
    {1e-3, 1e-6, 1e-5, 1e-5, 1e-6},
    {1e-3, 1e-6, 1e-5, 1e-5, 1e-5, 1e-5},
};
const double kPrintedSse[] = {2.2911e-3, 2.9117e-4, 1.9748e-4, 1.0517e-4, 6.5732e-5};

TEST(Fit, TableIII4DataFile) {
  const SwitchingPoints p = TableIII4();
  ASSERT_EQ(p.dS.size(), 10u);
  ASSERT_EQ(p.check_dS.size(), 3u);
  const double sw[] = {.545, .585, .626, .683, .729, .763, .7936, .82, .85, .865};
  for (int i = 0; i < 10; ++i) {
    EXPECT_NEAR(p.dS[i], 0.1 * (i + 1), 1e-12);
    EXPECT_EQ(p.SW[i], sw[i]);
  }
}

// V34. Tolerance per coefficient = half a unit of its last printed digit (rounding) plus an
// allowance for the thesis's own arithmetic: the printed values differ from the exact
// least-squares solution systematically by up to 7.5e-7 for orders 1-4 (e.g. exact
// 0.36792727 printed 0.367928, 0.0927506 printed 0.0927511) and by up to 8.8e-5 for
// order 5 (e.g. -2.248718 printed -2.24869): an 11-digit XDS 9300 solving the normal
// equations (cond(V)^2 = 9.4e5 at order 4, 4.3e7 at order 5) loses that much. Allowance:
// 1e-6 (orders 1-4), 1e-4 (order 5, i.e. ~5 significant digits). Constants: printed to 3
// decimals, so +-5e-4.
TEST(Fit, V34_TableIII5Coefficients) {
  const SwitchingPoints p = TableIII4();
  for (int m = 1; m <= 5; ++m) {
    const PolyFit f = FitPolynomial(p.dS, p.SW, m);
    ASSERT_EQ(f.coefficients.size(), static_cast<std::size_t>(m + 1));
    EXPECT_FALSE(f.ill_conditioned) << f.note;
    for (int k = 0; k <= m; ++k) {
      const double allowance = k == 0 ? 0.0 : (m <= 4 ? 1e-6 : 1e-4);
      const double tol = 0.5 * kUnit[m - 1][k] + allowance;
      EXPECT_NEAR(f.coefficients[k], kPrinted[m - 1][k], tol) << "order " << m << " power " << k;
    }
  }
}

// The documented order-5 discrepancy: exact least squares gives -2.248718 where the table
// prints -2.24869; the worst relative difference over c1..c5 is 1e-5..3e-5 (5 digits).
TEST(Fit, V34_Order5AgreesOnlyToFiveDigits) {
  const SwitchingPoints p = TableIII4();
  const PolyFit f = FitPolynomial(p.dS, p.SW, 5);
  EXPECT_NEAR(f.coefficients[5], -2.248718, 1e-6);  // printed -2.24869
  double worst = 0;
  for (int k = 1; k <= 5; ++k)
    worst = std::max(worst, std::fabs(f.coefficients[k] - kPrinted[4][k]) / std::fabs(kPrinted[4][k]));
  EXPECT_GT(worst, 1e-5);  // not 6 digits
  EXPECT_LT(worst, 3e-5);  // but 5
}

// V34. The sums of squares are printed with 5 significant digits: half a unit of the 5th.
TEST(Fit, V34_TableIII5SumOfSquares) {
  const SwitchingPoints p = TableIII4();
  for (int m = 1; m <= 5; ++m) {
    const PolyFit f = FitPolynomial(p.dS, p.SW, m);
    const double unit = std::pow(10.0, std::floor(std::log10(kPrintedSse[m - 1])) - 4);
    EXPECT_NEAR(f.sse, kPrintedSse[m - 1], 0.5 * unit) << "order " << m;
    double s = 0;  // SSE is the sum of the squared residuals of the returned coefficients
    for (std::size_t i = 0; i < p.dS.size(); ++i)
      s += std::pow(p.SW[i] - EvalPolynomial(f.coefficients, p.dS[i]), 2);
    EXPECT_NEAR(s, f.sse, 1e-12);
  }
}

// V35. "average error" = sqrt(SSE/10) * 527.8 ft: 7.99 / 2.848 / 1.353 ft (digest), quoted
// in the thesis as 8.0 / 2.848 / 1.35 ft (seed line 1460).
TEST(Fit, V35_AverageErrorFeet) {
  const SwitchingPoints p = TableIII4();
  auto avg = [&](int m) { return FitPolynomial(p.dS, p.SW, m).rms * 527.8; };
  EXPECT_NEAR(avg(1), 7.99, 0.005);
  EXPECT_NEAR(avg(2), 2.848, 0.0005);
  EXPECT_NEAR(avg(5), 1.353, 0.0005);
  EXPECT_NEAR(avg(1), 8.0, 0.05);
  EXPECT_NEAR(avg(5), 1.35, 0.005);
}

TEST(Fit, RecoversKnownPolynomialExactly) {
  const std::vector<double> c = {0.7, -1.25, 0.5, 3.0, -0.125, 0.0625};
  std::vector<double> x, y;
  for (int i = 0; i < 12; ++i) {
    x.push_back(-1.3 + 0.25 * i);
    y.push_back(EvalPolynomial(c, x.back()));
  }
  const PolyFit f = FitPolynomial(x, y, 5);
  for (int k = 0; k <= 5; ++k) EXPECT_NEAR(f.coefficients[k], c[k], 1e-12) << k;
  EXPECT_LT(f.sse, 1e-24);
  // Over-fitting by one order gives a zero leading coefficient.
  const PolyFit g = FitPolynomial(x, y, 6);
  EXPECT_NEAR(g.coefficients[6], 0.0, 1e-11);
}

// Order 18 on the 23-point interaction grid: refitting FAMIC's own Y80 polynomial (18th
// order) at its nodes gives back its coefficients, so the scaled QR solve is accurate there.
TEST(Fit, RecoversFamicOrder18OnTheInteractionGrid) {
  const auto famic =
      LoadFamicCoefficients(SourcePath("plugins/interaction_famic/data/famic_coefficients.csv"));
  const std::vector<double>& c = famic.at("Y80");
  ASSERT_EQ(c.size(), 19u);
  std::vector<double> x, y;
  for (int i = 1; i <= 23; ++i) {
    x.push_back(0.2 * (i - 12));
    y.push_back(EvalPolynomial(c, x.back()));
  }
  const PolyFit f = FitPolynomial(x, y, 18);
  EXPECT_FALSE(f.ill_conditioned) << f.note;
  EXPECT_LT(f.cond_scaled, 1e8);
  EXPECT_GT(f.cond_raw, 1e8);  // the unscaled X^k basis (|X| <= 2.2) is ~100x worse
  double cmax = 0;
  for (double v : c) cmax = std::max(cmax, std::fabs(v));
  for (std::size_t k = 0; k < c.size(); ++k) EXPECT_NEAR(f.coefficients[k], c[k], 1e-9 * cmax) << k;
}

TEST(Fit, FlagsRankDeficientFits) {
  const std::vector<double> x = {1, 1, 1, 2, 2, 2}, y = {1, 2, 3, 4, 5, 6};
  const PolyFit f = FitPolynomial(x, y, 3);  // only 2 distinct abscissae
  EXPECT_TRUE(f.ill_conditioned);
  EXPECT_LT(f.rank, 4);
  EXPECT_THROW(FitPolynomial(x, y, 6), std::invalid_argument);  // 6 points, 7 coefficients
}

// The SLOPES Y50 column (J = 1) with FAMIC's order 8 (Table C-2 modified order): sum e^2 and
// ebar = sqrt(sum e^2 / 23) are consistent, and the fit beats the FAMIC polynomial itself
// on this data (it is the least-squares optimum of that order).
TEST(Fit, InteractionFitOnSlopesColumn) {
  const SlopesTable t = LoadSlopesTable(SourcePath("plugins/interaction_slopes/data/slopes_Y_force.csv"));
  ASSERT_EQ(t.values.size(), 16u);
  ASSERT_EQ(t.values[0].size(), 23u);
  const auto famic =
      LoadFamicCoefficients(SourcePath("plugins/interaction_famic/data/famic_coefficients.csv"));
  std::vector<double> X;
  for (int i = 1; i <= 23; ++i) X.push_back(0.2 * (i - 12));
  for (auto [j, curve, order] : {std::tuple{0, "Y50", 8}, std::tuple{3, "Y80", 18}}) {
    const std::vector<double>& y = t.values[j];
    const PolyFit f = FitPolynomial(X, y, order);
    double s = 0, sf = 0;
    for (int i = 0; i < 23; ++i) {
      s += std::pow(y[i] - EvalPolynomial(f.coefficients, X[i]), 2);
      sf += std::pow(y[i] - EvalPolynomial(famic.at(curve), X[i]), 2);
    }
    EXPECT_NEAR(s, f.sse, 1e-9 * (1 + s)) << curve;
    const double ebar = f.rms;
    EXPECT_NEAR(ebar, std::sqrt(s / 23), 1e-9 * (1 + ebar)) << curve;  // rms = sqrt(SSE/n), recomputed here
    EXPECT_LT(f.sse, sf) << curve;
    // The SLOPES cells are integers (units of 1e-5): ebar well under 1 unit for these curves.
    EXPECT_GT(ebar, 0.1) << curve;
    EXPECT_LT(ebar, 1.0) << curve;
  }
}

// AutoOrder is the argmin of AICc = n ln(SSE/n) + 2k + 2k(k+1)/(n-k-1), k = order + 1, over
// the admissible orders; recomputed here from the fits' SSE (the fits are checked above).
TEST(Fit, AutoOrderMinimisesAICc) {
  const SlopesTable t = LoadSlopesTable(SourcePath("plugins/interaction_slopes/data/slopes_N_moment.csv"));
  std::vector<double> X;
  for (int i = 1; i <= 23; ++i) X.push_back(0.2 * (i - 12));
  for (std::size_t j : {0u, 3u, 8u}) {
    const std::vector<double>& y = t.values[j];
    const int n = 23;
    int best = 0;
    double best_aicc = 0;
    for (int order = 1; order <= 18; ++order) {
      const int k = order + 1;
      if (n - k - 1 <= 0) continue;
      const PolyFit f = FitPolynomial(X, y, order);
      if (f.ill_conditioned || f.sse == 0) continue;
      const double aicc = n * std::log(f.sse / n) + 2.0 * k + 2.0 * k * (k + 1) / (n - k - 1);
      if (best == 0 || aicc < best_aicc) best = order, best_aicc = aicc;
    }
    ASSERT_GT(best, 0) << "column " << j;
    EXPECT_EQ(AutoOrder(X, y, 18), best) << "column " << j;
    EXPECT_EQ(AutoOrder(X, y, best), best) << "column " << j;  // a cap at the optimum keeps it
  }
  // Three points leave no admissible order 1 (n - k - 1 = 0): none qualifies.
  EXPECT_EQ(AutoOrder({0.0, 1.0, 2.0}, {1.0, 3.0, 2.0}, 1), 0);
}

}  // namespace
