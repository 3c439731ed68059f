#include "optimize.hpp"

#include <boost/filesystem.hpp>

#include <cmath>
#include <exception>
#include <fstream>
#include <sstream>
#include <thread>

#include "helmsman/json.hpp"
#include "helmsman/output.hpp"
#include "helmsman/simulator.hpp"

namespace helmsman::optimize {

namespace {

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

struct LimitHit {
  double cost;
};

// The message of a scenario's ConfigError without its "file...: error: " prefix.
std::string Reason(const ConfigError& e) {
  const std::string m = e.what();
  const auto p = m.find(": error: ");
  return p == std::string::npos ? m : m.substr(p + 9);
}

// An error at `key` of a parameter, term or limit entry of the optimisation file.
[[noreturn]] void FailAt(const ConfigNode& entry, const std::string& key, const std::string& file,
                         const std::string& what, const std::string& allowed) {
  if (!entry.IsNull()) entry.Child(key).Fail(what, allowed);
  throw ConfigError(file + ": error: " + key + ": " + what + (allowed.empty() ? "" : "; " + allowed));
}

// The --set overrides of a candidate: the spec's own, then the `set:` parameters at x.
std::vector<std::string> SetOverrides(const Spec& s, const std::vector<double>& x) {
  std::vector<std::string> sets = s.overrides;
  for (std::size_t i = 0; i < s.params.size(); ++i)
    if (!s.params[i].tunable) sets.push_back(s.params[i].path + "=" + FormatShortest(x[i]));
  return sets;
}

// Accumulates the cost while the run records (no time series is kept).
class CostRecorder : public Recorder {
 public:
  CostRecorder(const Spec& s) : s_(s) {}
  void Begin(const std::vector<std::string>& columns) override {
    auto find = [&](const std::string& name, const ConfigNode& entry) {
      for (std::size_t i = 0; i < columns.size(); ++i)
        if (columns[i] == name) return i;
      std::string known;
      for (const auto& c : columns) known += (known.empty() ? "" : ", ") + c;
      FailAt(entry, "signal", s_.file, "the scenario records no signal '" + name + "'",
             "recorded signals: " + known);
    };
    iT_ = find("T", ConfigNode());
    term_idx_.clear();
    limit_idx_.clear();
    for (const auto& t : s_.terms) term_idx_.push_back(find(t.signal, t.node));
    for (const auto& l : s_.limits) limit_idx_.push_back(find(l.signal, l.node));
    have_prev_ = false;
    cost_ = 0;
  }
  void Row(const std::vector<double>& v) override {
    const double T = v[iT_];
    const double eps = 1e-9;
    if (T < s_.t0 - eps || T > s_.t1 + eps) {
      have_prev_ = false;
      return;
    }
    for (std::size_t k = 0; k < s_.limits.size(); ++k)
      if (!(std::fabs(s_.limits[k].scale * v[limit_idx_[k]]) <= s_.limits[k].max_abs))
        throw LimitHit{s_.limits[k].cost};
    double g = 0;
    for (std::size_t k = 0; k < s_.terms.size(); ++k) {
      const CostTerm& t = s_.terms[k];
      const double e = t.scale * v[term_idx_[k]] - t.target;
      const double h = (t.kind == CostTerm::kIAE || t.kind == CostTerm::kITAE) ? std::fabs(e) : e * e;
      const double w = (t.kind == CostTerm::kITAE || t.kind == CostTerm::kITSE) ? T : 1.0;
      g += t.weight * w * h;
    }
    if (have_prev_) cost_ += 0.5 * (T - prev_T_) * (g + prev_g_);
    prev_T_ = T;
    prev_g_ = g;
    have_prev_ = true;
  }
  void End() override {}
  void Abort() override {}
  double cost() const { return cost_; }

 private:
  const Spec& s_;
  std::size_t iT_ = 0;
  std::vector<std::size_t> term_idx_, limit_idx_;
  bool have_prev_ = false;
  double prev_T_ = 0, prev_g_ = 0, cost_ = 0;
};

}  // namespace

double CostOfColumns(const Spec& spec, const std::vector<std::string>& columns,
                     const std::vector<std::vector<double>>& rows) {
  CostRecorder r(spec);
  r.Begin(columns);
  try {
    for (const auto& row : rows) r.Row(row);
  } catch (const LimitHit& h) {
    return h.cost;
  }
  return r.cost();
}

// ---------------------------------------------------------------------------------------
// The optimisation file

Loaded LoadSpec(const std::string& path, PluginHost& host) {
  ConfigNode root = ConfigNode::LoadFile(path);
  Loaded L;
  Spec& s = L.spec;
  s.file = path;
  s.name = root.Require<std::string>("optimization");
  s.description = root.Optional<std::string>("description", "");
  s.scenario_file = root.Path("scenario");
  if (!boost::filesystem::exists(s.scenario_file))
    root.Child("scenario")
        .Fail("no such file '" + s.scenario_file + "'", "a scenario YAML, relative to this file");
  s.text = ReadText(path) + "\n---\n" + ReadText(s.scenario_file);

  ConfigNode ps = root.Child("parameters");
  if (!ps.IsSequence() || ps.Items().empty())
    ps.Fail("must be a non-empty list", "- {name, tunable|set, lower, upper, start}");
  for (const ConfigNode& p : ps.Items()) {
    Parameter q;
    q.node = p;
    q.name = p.Require<std::string>("name");
    for (const auto& o : s.params)
      if (o.name == q.name) p.Child("name").Fail("duplicate parameter name '" + q.name + "'", "");
    const bool t = p.Has("tunable"), o = p.Has("set");
    if (t == o)
      p.Fail("give exactly one of 'tunable' (a ScenarioData tunable path) and 'set' (a --set path)", "");
    q.tunable = t;
    q.path = p.Require<std::string>(t ? "tunable" : "set");
    q.lower = p.Number("lower");
    q.upper = p.Number("upper");
    if (!(q.lower < q.upper)) p.Child("upper").Fail("must exceed lower", "");
    q.start = p.Number("start", q.lower, q.upper);
    s.params.push_back(q);
  }

  ConfigNode c = root.Child("cost");
  if (c.Has("window_T")) {
    auto w = c.Child("window_T").Items();
    if (w.size() != 2) c.Child("window_T").Fail("must be [T0, T1]", "");
    s.window = c.Child("window_T");
    s.t0 = w[0].As<double>();
    s.t1 = w[1].As<double>();
    if (!(s.t1 > s.t0)) c.Child("window_T").Fail("T1 must exceed T0", "");
  }
  ConfigNode terms = c.Child("terms");
  if (!terms.IsSequence() || terms.Items().empty()) terms.Fail("must be a non-empty list", "");
  for (const ConfigNode& t : terms.Items()) {
    CostTerm k;
    k.node = t;
    k.signal = t.Require<std::string>("signal");
    const std::string kind = t.Choice("kind", {"iae", "itae", "ise", "itse"}, "iae");
    k.kind = kind == "iae"    ? CostTerm::kIAE
             : kind == "itae" ? CostTerm::kITAE
             : kind == "ise"  ? CostTerm::kISE
                              : CostTerm::kITSE;
    k.weight = t.Number("weight", 1.0, -1e12, 1e12);
    k.target = t.Number("target", 0.0, -1e12, 1e12);
    k.scale = t.Number("scale", 1.0, -1e12, 1e12);
    s.terms.push_back(k);
  }
  for (const ConfigNode& l : c.OptionalChild("limits").Items()) {
    Limit k;
    k.node = l;
    k.signal = l.Require<std::string>("signal");
    k.max_abs = l.Number("max_abs", 0.0, INFINITY);
    k.scale = l.Number("scale", 1.0, -1e12, 1e12);
    k.cost = l.Number("cost", 1e6, -1e300, 1e300);
    s.limits.push_back(k);
  }
  if (c.Has("numerical_error_cost")) {
    ConfigNode n = c.Child("numerical_error_cost");
    const std::string allowed =
        "write a finite decimal number (the cost of a run that blows up, e.g. 1.0e6) or 'error' (stop the "
        "optimisation at the first numerical error)";
    if (!n.IsScalar()) n.Fail("expected a number or the word 'error'", allowed);
    const std::string text = n.yaml().Scalar();
    if (text == "error") {
      s.numerical_error_cost = NAN;
    } else {
      bool ok = true;
      try {
        s.numerical_error_cost = n.yaml().as<double>();
      } catch (const YAML::Exception&) {
        ok = false;
      }
      if (!ok || !std::isfinite(s.numerical_error_cost))
        n.Fail("'" + text + "' is neither a finite number nor the word 'error'", allowed);
    }
  }

  ConfigNode o = root.Child("optimizer");
  s.optimizer_type = o.Require<std::string>("type");
  s.budget.max_evaluations = o.Optional<int>("max_evaluations", 0);
  s.budget.max_trials = o.Optional<int>("max_trials", 0);
  s.budget.max_time_s = o.Number("max_time_s", 0.0, 0.0, 1e9);
  s.tolerances.ftol_rel = o.Number("ftol_rel", 0.0, 0.0, 1.0);
  s.tolerances.ftol_abs = o.Number("ftol_abs", 0.0, 0.0, 1e300);
  s.tolerances.xtol_rel = o.Number("xtol_rel", 0.0, 0.0, 1.0);
  s.tolerances.xtol_abs = o.Number("xtol_abs", 0.0, 0.0, 1e300);
  if (s.budget.max_evaluations < 0) o.Child("max_evaluations").Fail("must be >= 0", "0 = no limit");
  L.optimizer = host.registry().Get<Optimizer>(s.optimizer_type, o.Child("type"))(o, BuildContext{});
  s.threads = root.Optional<int>("threads", 0);
  if (s.threads < 0) root.Child("threads").Fail("must be >= 0", "0 = one per hardware thread");
  root.CheckAllKeysUsed();
  return L;
}

// ---------------------------------------------------------------------------------------
// Objective

namespace {

// The scenario with the `set:` parameters at their start values. An override the scenario
// rejects is reported at its parameters[i].set (an error of the scenario itself as it is).
std::unique_ptr<Scenario> LoadAtStart(const Spec& s, PluginHost& host) {
  std::vector<double> x0;
  for (const auto& p : s.params) x0.push_back(p.start);
  try {
    return Scenario::Load(s.scenario_file, host, SetOverrides(s, x0));
  } catch (const ConfigError&) {
    Scenario::Load(s.scenario_file, host, s.overrides);
    for (const auto& p : s.params) {
      if (p.tunable) continue;
      std::vector<std::string> one = s.overrides;
      one.push_back(p.path + "=" + FormatShortest(p.start));
      try {
        Scenario::Load(s.scenario_file, host, one);
      } catch (const ConfigError& e) {
        FailAt(p.node, "set", s.file,
               "the scenario " + s.scenario_file + " rejects --set " + p.path + " (at the start value " +
                   FormatNumber(p.start) + "): " + Reason(e),
               "");
      }
    }
    throw;
  }
}

}  // namespace

Objective::Objective(const Spec& spec, PluginHost& host) : spec_(spec), host_(host) {
  for (const auto& p : spec.params) all_tunable_ = all_tunable_ && p.tunable;
  threads_ = spec.threads > 0 ? spec.threads : std::max(1u, std::thread::hardware_concurrency());
  // Check the file against the scenario once, so that a typo is reported before any
  // optimisation: with `set:` parameters, against the scenario at the start point.
  std::unique_ptr<Scenario> at_start;
  if (all_tunable_)
    scenario_ = Scenario::Load(spec.scenario_file, host, spec.overrides);
  else
    at_start = LoadAtStart(spec, host);
  const Scenario& check = all_tunable_ ? *scenario_ : *at_start;
  auto d = check.AllocateData();
  for (const auto& p : spec.params) {
    if (!p.tunable) continue;
    try {
      d->SetTunable(p.path, p.start);
    } catch (const ConfigError& e) {
      std::string why = Reason(e);
      const std::string own = "tunable '" + p.path + "': ";
      if (why.rfind(own, 0) == 0) why = why.substr(own.size());
      FailAt(p.node, "tunable", spec.file,
             "'" + p.path + "' is not a tunable of " + spec.scenario_file + ": " + why, "");
    }
  }
  CostRecorder r(spec_);
  r.Begin(RecordColumns(check));
  const double t_end = check.integrator().t_end_T;
  if (!spec.window.IsNull() && (spec.t0 < 0 || spec.t1 > t_end + 1e-9 * std::max(1.0, t_end)))
    spec.window.Fail("[" + FormatNumber(spec.t0) + ", " + FormatNumber(spec.t1) +
                         "] is not within the run (the scenario " + spec.scenario_file +
                         " runs from T = 0 to t_end_T = " + FormatNumber(t_end) + ")",
                     "allowed: 0 <= T0 < T1 <= " + FormatNumber(t_end));
}

Objective::~Objective() = default;

double Objective::Run(const Scenario& s, const std::vector<double>& x) const {
  auto d = s.AllocateData();
  for (std::size_t i = 0; i < spec_.params.size(); ++i)
    if (spec_.params[i].tunable) d->SetTunable(spec_.params[i].path, x[i]);
  CostRecorder rec(spec_);
  try {
    Simulate(s, *d, &rec);
  } catch (const LimitHit& h) {
    return h.cost;
  } catch (const NumericalError&) {
    if (std::isnan(spec_.numerical_error_cost)) throw;
    return spec_.numerical_error_cost;
  }
  return rec.cost();
}

double Objective::Evaluate(const std::vector<double>& x) const {
  std::vector<double> f;
  EvaluateBatch({x}, f);
  return f[0];
}

void Objective::EvaluateBatch(const std::vector<std::vector<double>>& xs, std::vector<double>& f) const {
  EvaluateBatch(xs, f, threads_);
}

void Objective::EvaluateBatch(const std::vector<std::vector<double>>& xs, std::vector<double>& f,
                              int threads) const {
  const std::size_t n = xs.size();
  f.assign(n, 0.0);
  if (n == 0) return;
  for (const auto& x : xs)
    if (x.size() != spec_.params.size()) throw InternalError("candidate of the wrong size");
  // Scenarios: the one loaded scenario, or one per candidate with the `set:` overrides
  // (loaded here, serially: plugin loading is not thread-safe).
  std::vector<std::unique_ptr<Scenario>> own;
  if (!all_tunable_)
    for (const auto& x : xs)
      own.push_back(Scenario::Load(spec_.scenario_file, host_, SetOverrides(spec_, x)));
  auto scen = [&](std::size_t i) -> const Scenario& { return all_tunable_ ? *scenario_ : *own[i]; };
  const std::size_t nt = std::min<std::size_t>(n, static_cast<std::size_t>(std::max(1, threads)));
  std::vector<std::exception_ptr> err(n);
  if (nt <= 1) {
    for (std::size_t i = 0; i < n; ++i) f[i] = Run(scen(i), xs[i]);
    return;
  }
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < nt; ++t) {
    pool.emplace_back([&, t] {
      for (std::size_t i = t; i < n; i += nt) {
        try {
          f[i] = Run(scen(i), xs[i]);
        } catch (...) {
          err[i] = std::current_exception();
        }
      }
    });
  }
  for (auto& th : pool) th.join();
  for (auto& e : err)
    if (e) std::rethrow_exception(e);
}

OptimProblem Objective::Problem() const {
  OptimProblem p;
  for (const auto& q : spec_.params) {
    p.names.push_back(q.name);
    p.lower.push_back(q.lower);
    p.upper.push_back(q.upper);
    p.start.push_back(q.start);
  }
  p.budget = spec_.budget;
  p.tolerances = spec_.tolerances;
  p.evaluate = [this](const std::vector<std::vector<double>>& x, std::vector<double>& f) {
    EvaluateBatch(x, f);
  };
  return p;
}

}  // namespace helmsman::optimize
