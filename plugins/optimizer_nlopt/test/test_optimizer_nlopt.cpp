// optimizer_nlopt: algorithms by name on Rosenbrock and Box's problem; unknown names.
#include <gtest/gtest.h>

#include <cmath>

#include <nlopt.h>

#include "helmsman/config.hpp"
#include "helmsman/plugin.hpp"

using namespace helmsman;

namespace {

struct Host {
  PluginHost host;
  Host() {
    host.LoadLibrary(std::string(HELMSMAN_PLUGIN_OUTPUT_DIR) + "/libhelmsman_plugin_optimizer_nlopt.so");
  }
  std::unique_ptr<Optimizer> Make(const std::string& yaml) {
    ConfigNode c = ConfigNode::LoadString(yaml, "opt.yaml");
    const std::string type = c.Require<std::string>("type");
    auto o = host.registry().Get<Optimizer>(type, c.Child("type"))(c, BuildContext{});
    c.CheckAllKeysUsed();
    return o;
  }
};

OptimProblem Rosenbrock() {
  OptimProblem p;
  p.names = {"x", "y"};
  p.lower = {-2.0, -1.0};
  p.upper = {2.0, 3.0};
  p.start = {-1.2, 1.0};
  p.evaluate = [](const std::vector<std::vector<double>>& x, std::vector<double>& f) {
    f.resize(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double a = 1 - x[i][0], b = x[i][1] - x[i][0] * x[i][0];
      f[i] = a * a + 100 * b * b;
    }
  };
  p.budget.max_evaluations = 5000;
  p.tolerances.ftol_abs = 1e-14;
  p.tolerances.xtol_rel = 1e-10;
  return p;
}

}  // namespace

class NloptLocal : public ::testing::TestWithParam<const char*> {};

TEST_P(NloptLocal, Rosenbrock) {
  Host h;
  auto opt = h.Make(std::string("type: nlopt:") + GetParam() + "\n");
  OptimProblem p = Rosenbrock();
  const OptimResult r = opt->Minimize(p);
  std::printf("%s: f %.3g at (%.6f, %.6f), %ld evaluations, %s\n", GetParam(), r.f, r.x[0], r.x[1],
              r.evaluations, r.reason.c_str());
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_LT(r.f, 1e-6);
  // f < 1e-6 bounds the distance from the minimum along Rosenbrock's flat valley
  // (f ~ (x - 1)^2 there): |x - 1| <~ 1e-3 and, since y ~ x^2, |y - 1| <~ 2e-3. Twice that.
  EXPECT_NEAR(r.x[0], 1.0, 2e-3);
  EXPECT_NEAR(r.x[1], 1.0, 4e-3);
  EXPECT_LE(r.evaluations, 5000);
}
INSTANTIATE_TEST_SUITE_P(ByName, NloptLocal, ::testing::Values("LN_SBPLX", "LN_BOBYQA", "LN_NELDERMEAD"));

TEST(Nlopt, CobylaQuadraticWithActiveBound) {
  // COBYLA is slow on Rosenbrock's valley; a quadratic whose minimum (1.5, -2) lies outside
  // the box y >= -1 ends on the bound at (1.5, -1).
  Host h;
  auto opt = h.Make("type: nlopt:LN_COBYLA\n");
  OptimProblem p = Rosenbrock();
  p.evaluate = [](const std::vector<std::vector<double>>& x, std::vector<double>& f) {
    f.resize(x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
      f[i] = (x[i][0] - 1.5) * (x[i][0] - 1.5) + 3 * (x[i][1] + 2) * (x[i][1] + 2);
  };
  const OptimResult r = opt->Minimize(p);
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_NEAR(r.x[0], 1.5, 1e-5);
  EXPECT_NEAR(r.x[1], -1.0, 1e-9);
  EXPECT_NEAR(r.f, 3.0, 1e-8);
}

TEST(Nlopt, GlobalCrs2OnBoxProblemBBounds) {
  Host h;
  auto opt = h.Make("type: nlopt:GN_CRS2_LM\nseed: 7\n");
  OptimProblem p = Rosenbrock();
  p.budget.max_evaluations = 20000;
  p.tolerances = {};
  p.tolerances.ftol_rel = 1e-12;
  const OptimResult r = opt->Minimize(p);
  EXPECT_LT(r.f, 1e-4) << r.reason;
  // deterministic with the seed
  const OptimResult r2 = opt->Minimize(p);
  EXPECT_EQ(r.f, r2.f);
  EXPECT_EQ(r.evaluations, r2.evaluations);
}

TEST(Nlopt, BudgetIsHonoured) {
  Host h;
  auto opt = h.Make("type: nlopt:LN_SBPLX\n");
  OptimProblem p = Rosenbrock();
  p.budget.max_evaluations = 37;
  p.tolerances = {};
  const OptimResult r = opt->Minimize(p);
  EXPECT_EQ(r.evaluations, 37);
  EXPECT_EQ(r.code, 5) << r.reason;  // NLOPT_MAXEVAL_REACHED
}

TEST(Nlopt, UnknownAlgorithmListsValidNames) {
  Host h;
  try {
    h.Make("type: nlopt:LN_SUBPLEXX\n");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("opt.yaml:1:7"), std::string::npos) << m;
    EXPECT_NE(m.find("unknown Optimizer type 'nlopt:LN_SUBPLEXX'"), std::string::npos) << m;
    for (const char* n : {"nlopt:LN_SBPLX", "nlopt:LN_COBYLA", "nlopt:GN_CRS2_LM", "nlopt:LN_BOBYQA"})
      EXPECT_NE(m.find(n), std::string::npos) << n << " missing in: " << m;
    EXPECT_EQ(m.find("nlopt:LD_MMA"), std::string::npos) << "gradient algorithms are not offered";
  }
  EXPECT_THROW(h.Make("type: nlopt:LN_SBPLX\nbogus: 1\n"), ConfigError);
}

TEST(Nlopt, EvaluatorExceptionPropagates) {
  Host h;
  auto opt = h.Make("type: nlopt:LN_SBPLX\n");
  OptimProblem p = Rosenbrock();
  int n = 0;
  p.evaluate = [&](const std::vector<std::vector<double>>& x, std::vector<double>& f) {
    if (++n == 5) throw NumericalError("boom");
    f.assign(x.size(), 1.0 * n);
  };
  EXPECT_THROW(opt->Minimize(p), NumericalError);
}

// Regression (fixed): MLSL and AUGLAG crashed (SIGSEGV in nlopt_optimize) when no xtol_abs
// was set: the plugin gave a local optimiser only to names starting with G_MLSL or AUGLAG,
// and NLopt 2.7's own default local optimiser (GN_MLSL*, LN_AUGLAG*) copies xtol_abs from a
// NULL pointer. Every MLSL/AUGLAG name now gets LN_BOBYQA (or local_algorithm:) and xtol_abs
// is always set. Only a budget is given here, as in the crashing optimisation files.
namespace {
OptimProblem Bowl() {
  OptimProblem p = Rosenbrock();
  p.evaluate = [](const std::vector<std::vector<double>>& x, std::vector<double>& f) {
    f.resize(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double q = (x[i][0] - 0.5) * (x[i][0] - 0.5) + 2 * (x[i][1] - 0.25) * (x[i][1] - 0.25);
      f[i] = 1 + q + q * q;
    }
  };
  p.tolerances = {};
  p.budget.max_evaluations = 300;
  // q(start) = q(-1.2, 1) = 4.015, f = 21.135; minimum 1 at (0.5, 0.25), inside the box. (Not a
  // quadratic: BOBYQA's model would be exact and end NLOPT_ROUNDOFF_LIMITED at the minimum.)
  return p;
}
}  // namespace

class NloptSubsidiary : public ::testing::TestWithParam<const char*> {};

TEST_P(NloptSubsidiary, RunsWithOnlyABudget) {
  Host h;
  auto opt = h.Make(std::string("type: nlopt:") + GetParam() + "\n");
  const OptimResult r = opt->Minimize(Bowl());
  std::printf("%s: f %.3g at (%.6f, %.6f), %ld evaluations, %s\n", GetParam(), r.f, r.x[0], r.x[1],
              r.evaluations, r.reason.c_str());
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_GT(r.evaluations, 0);
  EXPECT_LE(r.evaluations, 300);  // a hard limit (AUGLAG used to ask for one point more)
  // The local searches end at the minimum, to the local ftol_rel of 1e-8 (plugin default).
  EXPECT_LT(r.f - 1, 1e-7);
}
INSTANTIATE_TEST_SUITE_P(ByName, NloptSubsidiary,
                         ::testing::Values("GN_MLSL", "GN_MLSL_LDS", "G_MLSL", "G_MLSL_LDS", "LN_AUGLAG",
                                           "LN_AUGLAG_EQ", "AUGLAG", "AUGLAG_EQ"));

TEST(Nlopt, BudgetIsAHardLimitForAuglag) {
  Host h;
  auto opt = h.Make("type: nlopt:LN_AUGLAG\n");
  OptimProblem p = Rosenbrock();
  p.tolerances = {};
  p.budget.max_evaluations = 30;
  const OptimResult r = opt->Minimize(p);
  EXPECT_EQ(r.evaluations, 30);
  EXPECT_EQ(r.code, 5) << r.reason;  // NLOPT_MAXEVAL_REACHED
}

TEST(Nlopt, LocalAlgorithm) {
  Host h;
  auto opt = h.Make("type: nlopt:GN_MLSL_LDS\nlocal_algorithm: LN_NELDERMEAD\n");
  EXPECT_NE(opt->Describe().find("local LN_NELDERMEAD"), std::string::npos) << opt->Describe();
  const OptimResult r = opt->Minimize(Bowl());
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_LE(r.evaluations, 300);
  EXPECT_LT(r.f - 1, 1e-3) << r.reason;  // Nelder-Mead, to ftol_rel 1e-8: well within
  try {
    h.Make("type: nlopt:LN_SBPLX\nlocal_algorithm: LN_BOBYQA\n");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "opt.yaml:2:18: error: local_algorithm: nlopt:LN_SBPLX uses no local optimiser; "
              "local_algorithm is for the MLSL and AUGLAG algorithms");
  }
  try {
    h.Make("type: nlopt:GN_MLSL\nlocal_algorithm: GN_CRS2_LM\n");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "opt.yaml:2:18: error: local_algorithm: must be a local derivative-free algorithm; "
              "an LN_* name");
  }
}

// Regression (fixed): nlopt:GN_AGS was listed but crashed: an NLopt built without AGS (such
// as Debian's 2.7.1, whose name for it ends "(NOT COMPILED)") rejects every problem at
// optimize(). Such an algorithm is now refused at configuration, with the reason; with an
// NLopt that has AGS it runs.
TEST(Nlopt, AgsRunsOrIsRefusedAtConfiguration) {
  Host h;
  const bool compiled =
      std::string(nlopt_algorithm_name(NLOPT_GN_AGS)).find("NOT COMPILED") == std::string::npos;
  std::printf("this NLopt %s AGS\n", compiled ? "has" : "lacks");
  if (compiled) {
    auto opt = h.Make("type: nlopt:GN_AGS\n");
    OptimProblem p = Bowl();
    const OptimResult r = opt->Minimize(p);
    EXPECT_LE(r.evaluations, 300);
    EXPECT_LT(r.f, 21.135) << r.reason;
  } else {
    try {
      h.Make("type: nlopt:GN_AGS\n");
      FAIL() << "no error";
    } catch (const ConfigError& e) {
      EXPECT_EQ(
          std::string(e.what()),
          "opt.yaml:1:7: error: type: NLopt algorithm GN_AGS is not available: the installed NLopt was built "
          "without it (NLopt would reject every problem); use another derivative-free global algorithm, e.g. "
          "nlopt:GN_CRS2_LM, nlopt:GN_DIRECT_L, nlopt:GN_ISRES or nlopt:GN_MLSL_LDS");
    }
  }
}
