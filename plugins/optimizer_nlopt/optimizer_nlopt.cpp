// Optimizer `nlopt:<ALGORITHM>`: every derivative-free NLopt algorithm, by NLopt's own name
// (nlopt_algorithm_to_string: LN_SBPLX, LN_COBYLA, LN_BOBYQA, GN_CRS2_LM, ...). The names are
// enumerated from NLopt's algorithm list at registration, so an unknown name is the
// registry's ConfigError listing every valid one. See README.md.
#include <nlopt.hpp>

#include <exception>
#include <sstream>

#include "helmsman/config.hpp"
#include "helmsman/plugin.hpp"

namespace helmsman::nlopt_plugin {

namespace {

bool NeedsGradient(const std::string& name) { return name.size() > 1 && name[1] == 'D'; }
// MLSL and AUGLAG run a local ("subsidiary") optimiser: G_MLSL*, GN_MLSL*, AUGLAG*, LN_AUGLAG*.
// It is always given here (LN_BOBYQA unless `local_algorithm:`), with the problem's
// tolerances: NLopt 2.7's own default local optimiser copies xtol_abs from a NULL pointer
// when xtol_abs was never set (SIGSEGV).
bool NeedsLocal(const std::string& name) {
  return name.find("MLSL") != std::string::npos || name.find("AUGLAG") != std::string::npos;
}

std::string ResultName(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "NLOPT_SUCCESS";
    case nlopt::STOPVAL_REACHED:
      return "NLOPT_STOPVAL_REACHED: stopval reached";
    case nlopt::FTOL_REACHED:
      return "NLOPT_FTOL_REACHED: ftol_rel or ftol_abs reached";
    case nlopt::XTOL_REACHED:
      return "NLOPT_XTOL_REACHED: xtol_rel or xtol_abs reached";
    case nlopt::MAXEVAL_REACHED:
      return "NLOPT_MAXEVAL_REACHED: evaluation budget reached";
    case nlopt::MAXTIME_REACHED:
      return "NLOPT_MAXTIME_REACHED: time budget reached";
    case nlopt::FAILURE:
      return "NLOPT_FAILURE";
    case nlopt::INVALID_ARGS:
      return "NLOPT_INVALID_ARGS";
    case nlopt::OUT_OF_MEMORY:
      return "NLOPT_OUT_OF_MEMORY";
    case nlopt::ROUNDOFF_LIMITED:
      return "NLOPT_ROUNDOFF_LIMITED";
    case nlopt::FORCED_STOP:
      return "NLOPT_FORCED_STOP";
    default:
      return "nlopt result " + std::to_string(static_cast<int>(r));
  }
}

}  // namespace

struct Settings {
  std::string algorithm;        // e.g. "LN_SBPLX"
  std::string local_algorithm;  // for G_MLSL*/AUGLAG*
  double initial_step = 0;      // 0: NLopt's default; else a fraction of (upper - lower)
  unsigned population = 0;      // 0: NLopt's default
  unsigned seed = 1975;         // nlopt::srand before every Minimize (stochastic algorithms)
  double stopval = -HUGE_VAL;
};

class NloptOptimizer : public Optimizer {
 public:
  explicit NloptOptimizer(Settings s) : s_(std::move(s)) {}

  OptimResult Minimize(const OptimProblem& p) const override {
    ValidateProblem(p, "nlopt:" + s_.algorithm);
    const unsigned n = static_cast<unsigned>(p.start.size());
    nlopt::opt opt(static_cast<nlopt::algorithm>(nlopt_algorithm_from_string(s_.algorithm.c_str())), n);
    if (NeedsLocal(s_.algorithm)) {
      nlopt::opt local(
          static_cast<nlopt::algorithm>(nlopt_algorithm_from_string(
              (s_.local_algorithm.empty() ? std::string("LN_BOBYQA") : s_.local_algorithm).c_str())),
          n);
      local.set_ftol_rel(p.tolerances.ftol_rel > 0 ? p.tolerances.ftol_rel : 1e-8);
      local.set_ftol_abs(p.tolerances.ftol_abs);
      local.set_xtol_rel(p.tolerances.xtol_rel);
      local.set_xtol_abs(p.tolerances.xtol_abs);
      opt.set_local_optimizer(local);
    }
    opt.set_lower_bounds(p.lower);
    opt.set_upper_bounds(p.upper);
    if (p.budget.max_evaluations > 0) opt.set_maxeval(static_cast<int>(p.budget.max_evaluations));
    if (p.budget.max_time_s > 0) opt.set_maxtime(p.budget.max_time_s);
    if (p.tolerances.ftol_rel > 0) opt.set_ftol_rel(p.tolerances.ftol_rel);
    if (p.tolerances.ftol_abs > 0) opt.set_ftol_abs(p.tolerances.ftol_abs);
    if (p.tolerances.xtol_rel > 0) opt.set_xtol_rel(p.tolerances.xtol_rel);
    // Always set (0 = unused): NLopt 2.7 leaves xtol_abs a NULL pointer otherwise, and MLSL
    // reads it unconditionally.
    opt.set_xtol_abs(p.tolerances.xtol_abs);
    if (p.budget.max_evaluations <= 0 && p.budget.max_time_s <= 0 && p.tolerances.ftol_rel <= 0 &&
        p.tolerances.ftol_abs <= 0 && p.tolerances.xtol_rel <= 0 && p.tolerances.xtol_abs <= 0)
      opt.set_maxeval(2000);  // never run unbounded
    if (s_.stopval > -HUGE_VAL) opt.set_stopval(s_.stopval);
    if (s_.population > 0) opt.set_population(s_.population);
    if (s_.initial_step > 0) {
      std::vector<double> dx(n);
      for (unsigned i = 0; i < n; ++i) dx[i] = s_.initial_step * (p.upper[i] - p.lower[i]);
      opt.set_initial_step(dx);
    }
    nlopt::srand(s_.seed);

    EvaluationCounter ec(p);
    std::exception_ptr error;
    struct Ctx {
      EvaluationCounter* ec;
      std::exception_ptr* error;
      bool budget_hit;
    } ctx{&ec, &error, false};
    opt.set_min_objective(
        [](unsigned nn, const double* x, double* grad, void* data) -> double {
          (void)grad;
          auto* c = static_cast<Ctx*>(data);
          // The budget is a hard limit (AUGLAG asks for one point more than maxeval).
          if (c->ec->BudgetExhausted()) {
            c->budget_hit = true;
            throw nlopt::forced_stop();
          }
          try {
            return c->ec->Evaluate1(std::vector<double>(x, x + nn));
          } catch (...) {
            *c->error = std::current_exception();
            throw nlopt::forced_stop();
          }
        },
        &ctx);
    std::vector<double> x = p.start;
    for (unsigned i = 0; i < n; ++i) x[i] = std::min(std::max(x[i], p.lower[i]), p.upper[i]);
    double f = 0;
    nlopt::result r = nlopt::FAILURE;
    std::string what;
    try {
      r = opt.optimize(x, f);
    } catch (const nlopt::forced_stop&) {
      r = nlopt::FORCED_STOP;
    } catch (const nlopt::roundoff_limited&) {
      r = nlopt::ROUNDOFF_LIMITED;
    } catch (const std::invalid_argument& e) {
      throw ConfigError("nlopt:" + s_.algorithm + ": error: NLopt rejected the problem: " + e.what());
    } catch (const std::runtime_error& e) {
      r = nlopt::FAILURE;
      what = e.what();
    }
    if (error) std::rethrow_exception(error);
    if (ctx.budget_hit && r == nlopt::FORCED_STOP) r = nlopt::MAXEVAL_REACHED;
    OptimResult o;
    // NLopt returns its best point; the counter's best is the same point (kept for safety).
    o.x = ec.progress().best_x.empty() ? x : ec.progress().best_x;
    o.f = ec.progress().best_x.empty() ? f : ec.progress().best_f;
    o.evaluations = ec.progress().evaluations;
    o.trials = o.evaluations;
    o.code = static_cast<int>(r);
    o.reason = ResultName(r) + (what.empty() ? "" : " (" + what + ")");
    o.success = r > 0;
    return o;
  }
  std::string Describe() const override {
    std::ostringstream os;
    os << "nlopt:" << s_.algorithm << " ("
       << nlopt_algorithm_name(nlopt_algorithm_from_string(s_.algorithm.c_str())) << ")"
       << (s_.local_algorithm.empty() ? "" : ", local " + s_.local_algorithm) << ", seed " << s_.seed;
    return os.str();
  }

 private:
  Settings s_;
};

std::vector<std::string> DerivativeFreeNames() {
  std::vector<std::string> v;
  for (int a = 0; a < NLOPT_NUM_ALGORITHMS; ++a) {
    const char* s = nlopt_algorithm_to_string(static_cast<nlopt_algorithm>(a));
    if (s && !NeedsGradient(s)) v.push_back(s);
  }
  return v;
}

// Whether this NLopt build has `name`: NLopt names the algorithms it was built without
// "... (NOT COMPILED)" (GN_AGS needs a C++11 build; Debian's 2.7.1 lacks it), and
// nlopt_optimize then rejects every problem.
bool Available(const std::string& name) {
  return std::string(nlopt_algorithm_name(nlopt_algorithm_from_string(name.c_str()))).find("NOT COMPILED") ==
         std::string::npos;
}

void Register(Registry& r) {
  for (const std::string& name : DerivativeFreeNames()) {
    const std::string summary =
        std::string("NLopt ") + nlopt_algorithm_name(nlopt_algorithm_from_string(name.c_str()));
    if (!Available(name)) {
      // Listed, but refused at configuration with the reason (never a failure at run time).
      r.Add<Optimizer>(
          "nlopt:" + name,
          [name](const ConfigNode& c, const BuildContext&) -> std::unique_ptr<Optimizer> {
            c.Child("type").Fail("NLopt algorithm " + name +
                                     " is not available: the installed NLopt was built "
                                     "without it (NLopt would reject every problem)",
                                 "use another derivative-free global algorithm, e.g. nlopt:GN_CRS2_LM, "
                                 "nlopt:GN_DIRECT_L, nlopt:GN_ISRES or nlopt:GN_MLSL_LDS");
          },
          summary + "; refused: not in this NLopt build");
      continue;
    }
    r.Add<Optimizer>(
        "nlopt:" + name,
        [name](const ConfigNode& c, const BuildContext&) -> std::unique_ptr<Optimizer> {
          Settings s;
          s.algorithm = name;
          if (c.Has("local_algorithm") && !NeedsLocal(name))
            c.Child("local_algorithm")
                .Fail("nlopt:" + name + " uses no local optimiser",
                      "local_algorithm is for the MLSL and AUGLAG algorithms");
          if (c.Has("local_algorithm")) {
            const auto valid = DerivativeFreeNames();
            s.local_algorithm = c.Choice("local_algorithm", valid);
            if (s.local_algorithm.rfind("LN_", 0) != 0)
              c.Child("local_algorithm").Fail("must be a local derivative-free algorithm", "an LN_* name");
          }
          s.initial_step = c.Number("initial_step", 0.0, 0.0, 1.0);
          s.population = c.Optional<unsigned>("population", 0);
          s.seed = c.Optional<unsigned>("seed", 1975);
          s.stopval = c.Number("stopval", -HUGE_VAL, -HUGE_VAL, HUGE_VAL);
          return std::make_unique<NloptOptimizer>(s);
        },
        summary);
  }
}

}  // namespace helmsman::nlopt_plugin

HELMSMAN_PLUGIN("optimizer_nlopt", "1.0.0", helmsman::nlopt_plugin::Register)
