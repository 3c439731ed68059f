// BOXPLX: V44 (the routine's documented example, Box's problem B) and V46 (the RANDU stream).
#include <gtest/gtest.h>

#include <cmath>

#include "boxplx.hpp"
#include "helmsman/config.hpp"
#include "helmsman/plugin.hpp"

using namespace helmsman;

namespace {

// The documented example (seed lines 2004-2061): FE = -X2^3 (9 - (X1-3)^2) / 46.76538, with
// the implicit constraints of KE: 0 <= X1 + 1.732051 X2 <= 6 and X1/1.732051 - X2 >= 0.
OptimProblem BoxProblemB() {
  OptimProblem p;
  p.names = {"X1", "X2"};
  p.lower = {0.0, 0.0};
  p.upper = {6.0, 6.0};
  p.start = {1.0, 0.5};
  p.evaluate = [](const std::vector<std::vector<double>>& x, std::vector<double>& f) {
    f.resize(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double a = x[i][0] - 3.0;
      f[i] = -(std::pow(x[i][1], 3) * (9.0 - a * a)) / 46.76538;
    }
  };
  p.feasible = [](const std::vector<double>& x) {
    const double x3 = x[0] + 1.732051 * x[1];
    if (x3 < 0.0 || x3 > 6.0) return false;
    return x[0] / 1.732051 - x[1] >= 0.0;
  };
  return p;
}

}  // namespace

TEST(BoxplxRandu, V46StreamFromR2) {
  // R = 2.0 (what MINIBXPX passes) is outside (0,1): replaced by 1/3, IQR0 = 3333333.
  const std::uint32_t iqr0 = box::Randu::SeedFromR(2.0);
  EXPECT_EQ(iqr0, 3333333u);
  box::Randu r(iqr0);
  const std::uint32_t expect[] = {1567463039u, 784843645u, 1339312759u, 972283749u, 222338607u};
  const double rqx[] = {0.7299069, 0.3654713, 0.6236661, 0.4527549, 0.1035345};
  for (int i = 0; i < 5; ++i) {
    const std::uint32_t v = r.NextInt();
    EXPECT_EQ(v, expect[i]) << "IQR" << i + 1;
    EXPECT_NEAR(v * 0.4656613e-9, rqx[i], 5e-8) << "RQX" << i + 1;
  }
}

TEST(BoxplxRandu, SeedMadeOdd) {
  EXPECT_EQ(box::Randu::SeedFromR(0.5), 5000101u);         // 5000000 even -> +101
  EXPECT_EQ(box::Randu::SeedFromR(9.0 / 13.0), 6923077u);  // IEEE (IBM hex float: 6923177)
  EXPECT_EQ(box::Randu::SeedFromR(0.0), 3333333u);
  EXPECT_EQ(box::Randu::SeedFromR(1.0), 3333333u);
}

TEST(Boxplx, V44DocumentedExample) {
  OptimProblem p = BoxProblemB();
  box::Settings s;
  s.R = 9.0 / 13.0;
  s.NTA = 5000;
  s.EP = 1e-5;
  s.KV = 5;
  const box::Result r = box::Boxplx(p, s);
  std::printf("V44: IER %d, FE %.9f at (%.9f, %.9f), NT %ld, NPT %ld, NFE %ld, restarts %d\n", r.IER, r.YMN,
              r.XS[0], r.XS[1], r.NT, r.NPT, r.NFE, r.restarts);
  EXPECT_EQ(r.IER, 0);
  // IER 0 means KV = 5 consecutive trials within EP = 1e-5 (relative) of each other, so FE
  // is within a few EP of the optimum -1: 1e-4. The measured point is within 5e-6 of
  // (3, 1.732051); the tolerance on x, 1e-3, allows a complex that stopped early on the
  // flat objective, as the KV/EP test only bounds the spread of F, not of x.
  EXPECT_LT(std::fabs(r.YMN + 1.0), 1e-4);
  EXPECT_NEAR(r.XS[0], 3.0, 1e-3);
  EXPECT_NEAR(r.XS[1], 1.732051, 1e-3);
  EXPECT_TRUE(p.feasible(r.XS));
}

TEST(Boxplx, DeterministicAndBatchInvariant) {
  // Two runs give the same path; a batch evaluator that evaluates in reverse order too.
  OptimProblem p = BoxProblemB();
  box::Settings s;
  s.R = 9.0 / 13.0;
  s.NTA = 5000;
  const box::Result a = box::Boxplx(p, s);
  auto inner = p.evaluate;
  p.evaluate = [&](const std::vector<std::vector<double>>& x, std::vector<double>& f) {
    f.assign(x.size(), 0.0);
    for (std::size_t i = x.size(); i-- > 0;) {
      std::vector<double> g;
      inner({x[i]}, g);
      f[i] = g[0];
    }
  };
  const box::Result b = box::Boxplx(p, s);
  EXPECT_EQ(a.YMN, b.YMN);
  EXPECT_EQ(a.XS, b.XS);
  EXPECT_EQ(a.NFE, b.NFE);
}

TEST(Boxplx, InfeasibleStartIsDeadEnd) {
  OptimProblem p = BoxProblemB();
  p.start = {0.5, 3.0};  // violates X1/1.732051 - X2 >= 0
  const box::Result r = box::Boxplx(p, box::Settings{});
  EXPECT_EQ(r.IER, -1);
}

TEST(Boxplx, TrialLimitAndIntegerOption) {
  OptimProblem p;
  p.lower = {-5, -5};
  p.upper = {5, 5};
  p.start = {4, 4};
  p.evaluate = [](const std::vector<std::vector<double>>& x, std::vector<double>& f) {
    f.resize(x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
      f[i] = (x[i][0] - 1.2) * (x[i][0] - 1.2) + (x[i][1] + 2.7) * (x[i][1] + 2.7);
  };
  box::Settings s;
  s.NTA = 10;
  box::Result r = box::Boxplx(p, s);
  EXPECT_EQ(r.IER, 3);
  EXPECT_GE(r.NT, 10);
  s.NTA = 2000;
  s.IP = true;
  r = box::Boxplx(p, s);
  EXPECT_EQ(r.XS[0], std::trunc(r.XS[0]));
  EXPECT_EQ(r.XS[1], std::trunc(r.XS[1]));
  EXPECT_EQ(r.XS[0], 1.0);
  EXPECT_EQ(r.XS[1], -3.0);
}

TEST(BoxComplexPlugin, RegisteredAndConfigurable) {
  PluginHost host;
  host.LoadLibrary(std::string(HELMSMAN_PLUGIN_OUTPUT_DIR) + "/libhelmsman_plugin_optimizer_box_complex.so");
  ConfigNode c = ConfigNode::LoadString("type: box_complex\nR: 0.6923076923\nNTA: 5000\nEP: 1.0e-5\nKV: 5\n",
                                        "opt.yaml");
  auto opt = host.registry().Get<Optimizer>("box_complex", c.Child("type"))(c, BuildContext{});
  OptimProblem p = BoxProblemB();
  const OptimResult r = opt->Minimize(p);
  EXPECT_EQ(r.code, 0);
  EXPECT_LT(std::fabs(r.f + 1.0), 1e-4);
  EXPECT_GT(r.evaluations, 10);
  ConfigNode bad = ConfigNode::LoadString("type: box_complex\nKV: 0\n", "opt.yaml");
  EXPECT_THROW(host.registry().Get<Optimizer>("box_complex", bad.Child("type"))(bad, BuildContext{}),
               ConfigError);
}
