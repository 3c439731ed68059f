#include "sweep.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <boost/filesystem.hpp>
#include <boost/math/distributions/normal.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <numeric>
#include <random>
#include <sstream>
#include <thread>

#include "helmsman/json.hpp"
#include "helmsman/output.hpp"
#include "helmsman/random.hpp"
#include "manoeuvre_run.hpp"
#include "helmsman/scenario.hpp"
#include "helmsman/simulator.hpp"

namespace fs = boost::filesystem;

namespace helmsman::sweep {

// The manoeuvre base's scenario: the hull probed (its steady approach), the scenario of
// helmsman manoeuvre written to a temporary directory, removed with the Spec.
struct GeneratedScenario {
  manoeuvre::HullInfo hull;
  fs::path dir;
  std::string file;
  ~GeneratedScenario() {
    boost::system::error_code ec;
    if (!dir.empty()) fs::remove_all(dir, ec);
  }
};

namespace {

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// A value of the design as override text; commas and quotes would break the CSV row.
std::string ValueText(const ConfigNode& n) {
  if (!n.IsScalar()) n.Fail("must be a single value", "a number or a word");
  const std::string v = n.As<std::string>();
  if (v.empty() || v.find_first_of(",\"\n\r") != std::string::npos)
    n.Fail("value '" + v + "' is empty or contains a comma, quote or line break", "a number or a plain word");
  return v;
}

// A uniform number in [0, 1) from a 64-bit generator, the same on every platform.
double Uniform01(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * (1.0 / 9007199254740992.0); }

// A named distribution over one key: maps u in (0, 1) to a value (inverse CDF).
struct Distribution {
  enum Kind { kUniform, kNormal, kTruncNormal, kChoice } kind = kUniform;
  double a = 0, b = 1, mean = 0, sd = 1;
  std::vector<std::string> choices;
  std::string Value(double u) const {
    u = std::min(std::max(u, 1e-300), 1.0 - 1e-16);
    const boost::math::normal N(0.0, 1.0);
    switch (kind) {
      case kUniform:
        return FormatShortest(a + u * (b - a));
      case kNormal:
        return FormatShortest(mean + sd * boost::math::quantile(N, u));
      case kTruncNormal: {
        const double pa = boost::math::cdf(N, (a - mean) / sd), pb = boost::math::cdf(N, (b - mean) / sd);
        return FormatShortest(mean + sd * boost::math::quantile(N, pa + u * (pb - pa)));
      }
      case kChoice: {
        std::size_t k = static_cast<std::size_t>(std::floor(u * static_cast<double>(choices.size())));
        return choices[std::min(k, choices.size() - 1)];
      }
    }
    return "nan";
  }
};

Distribution ReadDistribution(const ConfigNode& n) {
  Distribution d;
  const std::string t = n.Choice("distribution", {"uniform", "normal", "truncated_normal", "choice"});
  if (t == "uniform") {
    d.kind = Distribution::kUniform;
    d.a = n.Number("low");
    d.b = n.Number("high");
    if (!(d.b > d.a)) n.Child("high").Fail("must exceed low", "low < high");
  } else if (t == "normal" || t == "truncated_normal") {
    d.kind = t == "normal" ? Distribution::kNormal : Distribution::kTruncNormal;
    d.mean = n.Number("mean");
    d.sd = n.Number("sd", 1e-300, INFINITY);
    if (d.kind == Distribution::kTruncNormal) {
      d.a = n.Number("low");
      d.b = n.Number("high");
      if (!(d.b > d.a)) n.Child("high").Fail("must exceed low", "low < high");
    }
  } else {
    d.kind = Distribution::kChoice;
    for (const auto& it : n.Child("values").Items()) d.choices.push_back(ValueText(it));
    if (d.choices.empty()) n.Child("values").Fail("is empty", "list at least one value");
  }
  return d;
}

std::uint64_t Fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

}  // namespace

std::uint32_t CaseSeed(std::uint64_t master, std::size_t index, std::size_t k) {
  const std::uint64_t z = random::StreamSeed(master, index * 65537ull + k);
  return static_cast<std::uint32_t>((z % 2147483647ull) | 1u);  // odd, in [1, 2^31)
}

const std::vector<std::string>& ManoeuvreMetricNames(const std::string& type) {
  static const std::map<std::string, std::vector<std::string>> names{
      {"turning_circle",
       {"advance_L", "transfer_L", "tactical_diameter_L", "advance_180_L", "T90", "T180", "steady_diameter_L",
        "steady_r_prime", "speed_loss", "drift_deg", "rudder_deg", "max_heading_change_deg", "imo_failed"}},
      {"zigzag_10_10",
       {"first_overshoot_deg", "second_overshoot_deg", "time_to_first_reversal_T", "period_T",
        "reach_at_check_L", "imo_failed"}},
      {"zigzag_20_20",
       {"first_overshoot_deg", "second_overshoot_deg", "time_to_first_reversal_T", "period_T",
        "reach_at_check_L", "imo_failed"}},
      {"pull_out", {"r_release", "r_residual", "residual_ratio", "other_r_residual", "residual_difference"}},
      {"spiral", {"loop_width_deg", "loop_height_r_prime", "zero_first_leg_deg", "zero_return_leg_deg"}}};
  static const std::vector<std::string> none;
  const auto it = names.find(type);
  return it == names.end() ? none : it->second;
}

namespace {

// The base of the cases: exactly one of scenario:, manoeuvre: and optimization:.
void ReadBase(const ConfigNode& root, Spec& s) {
  const bool sc = root.Has("scenario"), ma = root.Has("manoeuvre"), op = root.Has("optimization");
  const int bases = int{sc} + int{ma} + int{op};
  if (bases != 1)
    (sc   ? root.Child("scenario")
     : ma ? root.Child("manoeuvre")
     : op ? root.Child("optimization")
          : root)
        .Fail(bases > 1 ? "names more than one base" : "names no base of the cases",
              "exactly one of scenario: FILE, manoeuvre: {hull: FILE, type: ...} or optimization: FILE");
  std::string base_text;
  if (sc) {
    s.scenario_file = root.Path("scenario");
    if (!fs::is_regular_file(s.scenario_file))
      root.Child("scenario")
          .Fail("no such scenario file '" + s.scenario_file + "'", "a scenario YAML, relative to this file");
    base_text = ReadText(s.scenario_file);
  } else if (ma) {
    // the options of helmsman manoeuvre (tools/manoeuvre/README.md), one run per case
    s.base = Spec::kManoeuvre;
    ConfigNode m = root.Child("manoeuvre");
    ManoeuvreBase& b = s.manoeuvre;
    b.node = m;
    s.generated = std::make_shared<GeneratedScenario>();
    b.hull = m.Path("hull");
    if (!fs::is_regular_file(b.hull))
      m.Child("hull").Fail("no such hull file '" + b.hull + "'", "a hull YAML, relative to this file");
    b.type = m.Choice("type", {"turning_circle", "zigzag_10_10", "zigzag_20_20", "pull_out", "spiral"});
    b.side = m.Choice("side", {"starboard", "port"}, "starboard");
    b.trimmed = m.Choice("approach", {"trimmed", "zero_rudder"}, "trimmed") == "trimmed";
    b.dt_T = m.Number("dt_T", 0.02, 1e-6, 1.0);
    if (m.Has("sample_T")) {
      b.sample_T = m.Number("sample_T", 1e-6, 1e6);
      const double k = b.sample_T / b.dt_T;
      if (!(k >= 1) || std::fabs(k - std::round(k)) > 1e-9)
        m.Child("sample_T")
            .Fail("must be a whole number (>= 1) of dt_T steps",
                  "e.g. sample_T: " + FormatNumber(2 * b.dt_T));
    }
    if (m.Has("propeller_speed")) b.propeller_speed = m.Number("propeller_speed");
    s.scenario_file = b.hull;
    // the numbers with 17 significant digits, as the journals of earlier versions were
    // fingerprinted (Journal::Fingerprint): a journal keeps resuming
    auto g17 = [](double v) {
      char t[40];
      std::snprintf(t, sizeof t, "%.17g", v);
      return std::isnan(v) ? std::string("nan") : std::string(t);
    };
    base_text = ReadText(b.hull) + "\n" + b.type + " " + b.side + " " +
                (b.trimmed ? "trimmed" : "zero_rudder") + " " + g17(b.dt_T) + " " + g17(b.sample_T) + " " +
                g17(b.propeller_speed);
  } else {
    // an optimisation file (configs/optimize/README.md): its scenario and parameter names
    s.base = Spec::kOptimization;
    s.optimization_file = root.Path("optimization");
    if (!fs::is_regular_file(s.optimization_file))
      root.Child("optimization")
          .Fail("no such optimisation file '" + s.optimization_file + "'",
                "an optimisation YAML (configs/optimize/README.md), relative to this file");
    const ConfigNode o = ConfigNode::LoadFile(s.optimization_file);
    s.scenario_file = o.Path("scenario");
    for (const auto& p : o.Child("parameters").Items())
      s.optimum_names.push_back(p.Require<std::string>("name"));
    base_text = ReadText(s.optimization_file) + "\n---\n" + ReadText(s.scenario_file);
  }
  s.text = ReadText(s.file) + "\n---\n" + base_text;
}

}  // namespace

Spec LoadSpec(const std::string& path) {
  ConfigNode root = ConfigNode::LoadFile(path);
  Spec s;
  s.file = path;
  s.name = root.Require<std::string>("sweep");
  if (s.name.empty() || s.name.find_first_of("/\\") != std::string::npos || s.name == "." || s.name == "..")
    root.Child("sweep").Fail("'" + s.name + "' is not a sweep name",
                             "a name without '/' (the default output is out/sweeps/<name>)");
  root.Optional<std::string>("description", "");
  ReadBase(root, s);
  const double seed = root.Number("seed", 1975, 0, 9.007199254740992e15);
  if (seed != std::floor(seed)) root.Child("seed").Fail("must be a whole number", "");
  s.seed = static_cast<std::uint64_t>(seed);
  for (const auto& it : root.OptionalChild("seeds").Items()) s.seed_keys.push_back(it.As<std::string>());
  for (const auto& it : root.OptionalChild("set").Items()) {
    const std::string a = it.As<std::string>();
    if (a.find('=') == std::string::npos)
      it.Fail("'" + a + "' is not key.path=value", "e.g. time.t_end_T=45");
    s.extra_set.push_back(a);
  }

  ConfigNode d = root.Child("design");
  const std::string type = d.Choice("type", {"grid", "cases", "latin_hypercube", "monte_carlo"});
  const double limit_cases = 1e6;
  if (type == "grid") {
    ConfigNode ps = d.Child("parameters");
    if (!ps.IsMap() || ps.Keys().empty())
      ps.Fail("must map key paths to lists of values", "e.g. {vessels[1].initial.y_L: [0.3, 0.4]}");
    std::vector<std::vector<std::string>> values;
    double n = 1;
    for (const auto& k : ps.Keys()) {
      s.inputs.push_back(k);
      std::vector<std::string> v;
      for (const auto& it : ps.Child(k).Items()) v.push_back(ValueText(it));
      if (v.empty()) ps.Child(k).Fail("is empty", "list at least one value");
      n *= static_cast<double>(v.size());
      values.push_back(v);
    }
    if (n > limit_cases) ps.Fail("the grid has " + FormatNumber(n) + " cases", "at most 1e6");
    // cartesian product, the last key varying fastest
    std::vector<std::size_t> idx(values.size(), 0);
    for (std::size_t c = 0; c < static_cast<std::size_t>(n); ++c) {
      std::vector<std::string> row;
      for (std::size_t j = 0; j < values.size(); ++j) row.push_back(values[j][idx[j]]);
      s.cases.push_back(row);
      for (std::size_t j = values.size(); j-- > 0;) {
        if (++idx[j] < values[j].size()) break;
        idx[j] = 0;
      }
    }
  } else if (type == "cases") {
    ConfigNode cs = d.Child("cases");
    const auto items = cs.Items();
    if (items.empty()) cs.Fail("is empty", "list at least one case: - {key.path: value, ...}");
    for (const auto& k : items[0].Keys()) s.inputs.push_back(k);
    for (const auto& c : items) {
      if (!c.IsMap()) c.Fail("must be a map of key paths to values", "");
      std::vector<std::string> row;
      for (const auto& k : s.inputs) row.push_back(ValueText(c.Child(k)));
      for (const auto& k : c.Keys())
        if (std::find(s.inputs.begin(), s.inputs.end(), k) == s.inputs.end())
          c.Child(k).Fail("key '" + k + "' is not in the first case", "every case sets the same keys");
      s.cases.push_back(row);
    }
  } else {
    const double n = d.Number("samples", 1, limit_cases);
    if (n != std::floor(n)) d.Child("samples").Fail("must be a whole number", "");
    const std::size_t N = static_cast<std::size_t>(n);
    ConfigNode ps = d.Child("parameters");
    if (!ps.IsMap() || ps.Keys().empty())
      ps.Fail("must map key paths to distributions",
              "e.g. {time.dt_T: {distribution: uniform, low: 0.02, high: 0.04}}");
    std::vector<Distribution> dist;
    for (const auto& k : ps.Keys()) {
      s.inputs.push_back(k);
      dist.push_back(ReadDistribution(ps.Child(k)));
    }
    s.cases.assign(N, std::vector<std::string>(dist.size()));
    if (type == "monte_carlo") {
      // case i, parameter j: its own stream, so a case does not depend on the others
      for (std::size_t i = 0; i < N; ++i)
        for (std::size_t j = 0; j < dist.size(); ++j) {
          std::mt19937_64 g(random::StreamSeed(s.seed, 1000003ull * (i + 1) + j));
          s.cases[i][j] = dist[j].Value(Uniform01(g));
        }
    } else {
      // Latin hypercube: one sample in each of N strata per parameter, strata permuted
      std::mt19937_64 g(random::StreamSeed(s.seed, 0));
      for (std::size_t j = 0; j < dist.size(); ++j) {
        std::vector<std::size_t> perm(N);
        std::iota(perm.begin(), perm.end(), 0);
        for (std::size_t i = N; i-- > 1;) std::swap(perm[i], perm[static_cast<std::size_t>(g() % (i + 1))]);
        for (std::size_t i = 0; i < N; ++i)
          s.cases[i][j] =
              dist[j].Value((static_cast<double>(perm[i]) + Uniform01(g)) / static_cast<double>(N));
      }
    }
  }
  for (const auto& k : s.seed_keys)
    if (std::find(s.inputs.begin(), s.inputs.end(), k) != s.inputs.end())
      root.Child("seeds").Fail("key '" + k + "' is also a design parameter", "give it in one place");

  s.design_node = d;
  if (s.base == Spec::kOptimization && root.Has("metrics"))
    root.Child("metrics").Fail("an optimisation sweep records the optimum of every case",
                               "remove metrics: (the columns are best.<parameter>, cost and evaluations)");
  ConfigNode m = s.base == Spec::kOptimization ? root.OptionalChild("metrics") : root.Child("metrics");
  for (const auto& it : m.OptionalChild("final").Items()) {
    s.finals.push_back(it.As<std::string>());
    s.metric_nodes.push_back(it);
  }
  for (const auto& it : m.OptionalChild("max_abs").Items()) {
    s.maxabs.push_back(it.As<std::string>());
    s.metric_nodes.push_back(it);
  }
  for (const auto& c : m.OptionalChild("costs").Items()) {
    s.metric_nodes.push_back(c.Child("signal"));
    CostMetric cm;
    cm.name = c.Require<std::string>("name");
    optimize::CostTerm t;
    t.node = c;
    t.signal = c.Require<std::string>("signal");
    const std::string k = c.Choice("kind", {"iae", "itae", "ise", "itse"}, "iae");
    t.kind = k == "iae"    ? optimize::CostTerm::kIAE
             : k == "itae" ? optimize::CostTerm::kITAE
             : k == "ise"  ? optimize::CostTerm::kISE
                           : optimize::CostTerm::kITSE;
    t.target = c.Number("target", 0.0, -INFINITY, INFINITY);
    t.scale = c.Number("scale", 1.0, -INFINITY, INFINITY);
    cm.spec.terms.push_back(t);
    if (c.Has("window_T")) {
      const auto w = c.Child("window_T").Items();
      if (w.size() != 2) c.Child("window_T").Fail("must be [from, to]", "two times in T");
      cm.spec.t0 = w[0].As<double>();
      cm.spec.t1 = w[1].As<double>();
      if (!(cm.spec.t1 > cm.spec.t0))
        c.Child("window_T").Fail("the window ends before it starts", "[from, to] with from < to");
    }
    s.costs.push_back(cm);
  }
  if (m.Has("manoeuvre")) {
    if (s.base != Spec::kManoeuvre)
      m.Child("manoeuvre")
          .Fail("manoeuvre metrics need a manoeuvre base",
                "give manoeuvre: {hull, type} instead of scenario:");
    const auto& known = ManoeuvreMetricNames(s.manoeuvre.type);
    for (const auto& it : m.Child("manoeuvre").Items()) {
      const std::string n = it.As<std::string>();
      if (std::find(known.begin(), known.end(), n) == known.end()) {
        std::string list;
        for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
        it.Fail("'" + n + "' is not a metric of " + s.manoeuvre.type, "one of " + list);
      }
      s.manoeuvre.metrics.push_back(n);
    }
  }
  if (s.base != Spec::kOptimization && s.finals.empty() && s.maxabs.empty() && s.costs.empty() &&
      s.manoeuvre.metrics.empty())
    m.Fail("no metrics", s.base == Spec::kManoeuvre
                             ? "list manoeuvre: [names], final: [columns], max_abs: [columns] or costs: [...]"
                             : "list final: [columns], max_abs: [columns] or costs: [...]");
  s.hdf5 = root.Choice("format", {"csv", "hdf5"}, "csv") == "hdf5";
  if (root.Has("series")) {
    const ConfigNode se = root.Child("series");
    if (!se.IsMap()) se.Fail("must be a map", "{every: N, columns: [patterns], max_cases: M}");
    s.series.on = true;
    const double every = se.Number("every", 1, 1, 1e9), max_cases = se.Number("max_cases", 100, 1, 1e6);
    if (every != std::floor(every)) se.Child("every").Fail("must be a whole number", "1, 2, ...");
    if (max_cases != std::floor(max_cases)) se.Child("max_cases").Fail("must be a whole number", "1, 2, ...");
    s.series.every = static_cast<std::size_t>(every);
    s.series.max_cases = static_cast<std::size_t>(max_cases);
    for (const auto& it : se.OptionalChild("columns").Items()) {
      s.series.columns.push_back(it.As<std::string>());
      s.series.column_nodes.push_back(it);
    }
  }
  root.CheckAllKeysUsed();
  return s;
}

std::vector<std::string> CaseOverrides(const Spec& s, std::size_t i) {
  std::vector<std::string> o = s.extra_set;
  for (std::size_t j = 0; j < s.inputs.size(); ++j) o.push_back(s.inputs[j] + "=" + s.cases[i][j]);
  for (std::size_t k = 0; k < s.seed_keys.size(); ++k)
    o.push_back(s.seed_keys[k] + "=" + std::to_string(CaseSeed(s.seed, i, k)));
  return o;
}

std::vector<std::string> MetricNames(const Spec& s) {
  std::vector<std::string> out;
  if (s.base == Spec::kOptimization) {
    for (const auto& p : s.optimum_names) out.push_back("best." + p);
    out.push_back("cost");
    out.push_back("evaluations");
    return out;
  }
  for (const auto& f : s.finals) out.push_back("final." + f);
  for (const auto& f : s.maxabs) out.push_back("max_abs." + f);
  for (const auto& c : s.costs) out.push_back("cost." + c.name);
  for (const auto& m : s.manoeuvre.metrics) out.push_back("manoeuvre." + m);
  out.push_back("events");
  out.push_back("collision_warnings");
  return out;
}

std::string Header(const Spec& s) {
  std::string h = "case";
  for (const auto& k : s.inputs) h += "," + k;
  for (const auto& k : s.seed_keys) h += "," + k;
  for (const auto& m : MetricNames(s)) h += "," + m;
  return h + ",status,reason";
}

namespace {
// The time series of one case for Spec::series: the selected columns of every n-th recorded
// row and the last, numbers in the shortest form that reads back to the same double.
std::string SeriesCsv(const Spec& s, const std::vector<std::string>& cols,
                      const std::vector<std::vector<double>>& rows) {
  std::vector<std::size_t> keep(cols.size());
  std::iota(keep.begin(), keep.end(), 0);
  if (!s.series.columns.empty()) keep = SelectColumns(cols, s.series.columns, nullptr);
  std::string out;
  for (std::size_t k = 0; k < keep.size(); ++k) out += (k ? "," : "") + cols[keep[k]];
  out += "\n";
  char b[32];
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i % s.series.every != 0 && i + 1 != rows.size()) continue;
    for (std::size_t k = 0; k < keep.size(); ++k) {
      if (k) out += ',';
      out.append(b, FormatShortest(b, rows[i][keep[k]]));
    }
    out += "\n";
  }
  return out;
}
}  // namespace

namespace {

// The manoeuvre metrics of a finished case (tools/manoeuvre Measure), in the order of
// s.manoeuvre.metrics. The zig-zag's check angle is the case's guidance[0].heading_deg if it
// sets one, else the type's (10 or 20 deg).
std::vector<double> ManoeuvreMetrics(const Spec& s, const Scenario& sc, const MemoryRecorder& rec,
                                     std::size_t i) {
  manoeuvre::ManoeuvreRun run;
  run.type = s.manoeuvre.type;
  if (run.type != "pull_out" && run.type != "spiral") run.side = s.manoeuvre.side;
  double check = NAN;
  const std::string key = "guidance[0].heading_deg=";
  for (const auto& o : CaseOverrides(s, i))
    if (o.rfind(key, 0) == 0) check = std::stod(o.substr(key.size()));
  manoeuvre::Measure(run, s.generated->hull, rec, sc.time_scale_s(), s.manoeuvre.side, check);
  const auto& t = run.turning;
  const auto& z = run.zigzag;
  double imo_failed = 0;
  for (const auto& c : run.imo) imo_failed += c.pass ? 0 : 1;
  const std::map<std::string, double> v{
      {"advance_L", t.advance_L},
      {"transfer_L", t.transfer_L},
      {"tactical_diameter_L", t.tactical_diameter_L},
      {"advance_180_L", t.advance_180_L},
      {"T90", t.T90},
      {"T180", t.T180},
      {"steady_diameter_L", t.steady_diameter_L},
      {"steady_r_prime", t.steady_r_prime},
      {"speed_loss", t.speed_loss},
      {"drift_deg", t.drift_deg},
      {"rudder_deg", t.rudder_deg},
      {"max_heading_change_deg", t.max_heading_change_deg},
      {"imo_failed", imo_failed},
      {"first_overshoot_deg", z.first_overshoot_deg},
      {"second_overshoot_deg", z.second_overshoot_deg},
      {"time_to_first_reversal_T", z.time_to_first_reversal_T},
      {"period_T", z.period_T},
      {"reach_at_check_L", z.reach_at_check_L},
      {"r_release", run.pull_out.r_release},
      {"r_residual", run.pull_out.r_residual},
      {"residual_ratio", run.pull_out.residual_ratio},
      {"other_r_residual", run.pull_out_other.r_residual},
      {"residual_difference", std::fabs(run.pull_out.r_residual - run.pull_out_other.r_residual)},
      {"loop_width_deg", run.spiral.loop_width_deg},
      {"loop_height_r_prime", run.spiral.loop_height_r_prime},
      {"zero_first_leg_deg", run.spiral.zero_first_leg_deg},
      {"zero_return_leg_deg", run.spiral.zero_return_leg_deg}};
  std::vector<double> out;
  for (const auto& n : s.manoeuvre.metrics) out.push_back(v.at(n));
  return out;
}

// The optimum of case i: the optimisation file run on its scenario with the case's
// overrides, its candidates on one thread (the cases run in parallel): best.<parameter>...,
// cost, evaluations.
std::vector<double> OptimumMetrics(const Spec& s, PluginHost& host, std::size_t i) {
  optimize::Loaded L = optimize::LoadSpec(s.optimization_file, host);
  L.spec.overrides = CaseOverrides(s, i);
  optimize::Objective obj(L.spec, host);
  obj.set_threads(1);
  const OptimResult o = L.optimizer->Minimize(obj.Problem());
  std::vector<double> m = o.x;
  m.push_back(o.f);
  m.push_back(static_cast<double>(o.evaluations));
  return m;
}

}  // namespace

const std::string& CaseScenarioFile(const Spec& s) {
  return s.base == Spec::kManoeuvre ? s.generated->file : s.scenario_file;
}

CaseResult RunCase(const Spec& s, PluginHost& host, std::size_t i) {
  CaseResult r;
  r.index = i;
  const auto t0 = std::chrono::steady_clock::now();
  std::ostringstream row;
  row << i;
  for (const auto& v : s.cases[i]) row << "," << v;
  for (std::size_t k = 0; k < s.seed_keys.size(); ++k) row << "," << CaseSeed(s.seed, i, k);
  const std::size_t nm = MetricNames(s).size();
  try {
    if (s.base == Spec::kOptimization) {
      r.metrics = OptimumMetrics(s, host, i);
    } else {
      auto sc = Scenario::Load(CaseScenarioFile(s), host, CaseOverrides(s, i));
      auto d = sc->AllocateData();
      MemoryRecorder rec;
      const RunResult res = Simulate(*sc, *d, &rec);
      const auto& cols = rec.columns();
      const auto& rows = rec.rows();
      auto col = [&](const std::string& n) -> std::size_t {
        const auto it = std::find(cols.begin(), cols.end(), n);
        if (it == cols.end())
          throw ConfigError(s.file + ": error: metrics: no recorded column '" + n +
                            "'; see the CSV header of helmsman run");
        return static_cast<std::size_t>(it - cols.begin());
      };
      for (const auto& f : s.finals) r.metrics.push_back(rows.back()[col(f)]);
      for (const auto& f : s.maxabs) {
        const std::size_t c = col(f);
        double m = 0;
        for (const auto& rw : rows) m = std::max(m, std::fabs(rw[c]));
        r.metrics.push_back(m);
      }
      for (const auto& c : s.costs) {
        col(c.spec.terms[0].signal);
        r.metrics.push_back(optimize::CostOfColumns(c.spec, cols, rows));
      }
      if (!s.manoeuvre.metrics.empty())
        for (double v : ManoeuvreMetrics(s, *sc, rec, i)) r.metrics.push_back(v);
      double warnings = 0;
      for (const auto& e : res.events) warnings += e.what.rfind("collision warning:", 0) == 0 ? 1 : 0;
      r.metrics.push_back(static_cast<double>(res.events.size()));
      r.metrics.push_back(warnings);
      if (s.series.on && i < s.series.max_cases) r.series = SeriesCsv(s, cols, rows);
    }
    for (double v : r.metrics) row << "," << FormatShortest(v);
    row << ",ok,";
    r.ok = true;
  } catch (const ConfigError&) {
    throw;  // a sweep file or design error: the whole sweep stops
  } catch (const std::exception& e) {
    std::string why = e.what();
    why = why.substr(0, why.find('\n'));
    for (char& c : why)
      if (c == ',' || c == '"' || c == '\r') c = ';';
    for (std::size_t k = 0; k < nm; ++k) row << ",nan";
    row << ",failed," << why;
    r.metrics.assign(nm, std::nan(""));
  }
  r.row = row.str();
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void RunPool(const Spec& s, PluginHost& host, const std::vector<std::size_t>& pending, int threads,
             const std::function<std::size_t()>& next, const std::function<bool()>& stop,
             const std::function<void(const CaseResult&, std::size_t)>& done) {
  std::mutex mu;
  std::exception_ptr error;
  auto worker = [&]() {
    try {
      for (;;) {
        if (stop()) return;
        const std::size_t k = next();
        if (k >= pending.size()) return;
        CaseResult r = RunCase(s, host, pending[k]);
        std::lock_guard<std::mutex> lock(mu);
        done(r, k);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mu);
      if (!error) error = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

void Validate(const Spec& s, PluginHost& host) {
  if (s.base == Spec::kOptimization) {
    optimize::Loaded L = optimize::LoadSpec(s.optimization_file, host);
    { optimize::Objective as_it_is(L.spec, host); }  // errors of the optimisation file itself
    L.spec.overrides = CaseOverrides(s, 0);
    try {
      optimize::Objective at_case0(L.spec, host);
    } catch (const ConfigError& e) {
      std::string what = e.what();
      s.design_node.Fail("case 0 does not load: " + what.substr(0, what.find('\n')),
                         "every design key must be a --set path of the scenario " + s.scenario_file);
    }
    return;
  }
  if (s.base == Spec::kManoeuvre && s.generated->file.empty()) {
    const ManoeuvreBase& b = s.manoeuvre;
    GeneratedScenario& g = *s.generated;
    g.hull = manoeuvre::ProbeHull(host, b.hull, b.trimmed, b.propeller_speed);
    if (std::isfinite(b.propeller_speed) && g.hull.approach.command.empty())
      b.node.Child("propeller_speed")
          .Fail("the hull " + b.hull + " has no approach command (equipment.approach_command)",
                "remove propeller_speed");
    g.dir = fs::temp_directory_path() / fs::unique_path("helmsman-sweep-%%%%%%%%");
    fs::create_directories(g.dir);
    WriteFileAtomic((g.dir / "scenario.yaml").string(),
                    manoeuvre::ScenarioYaml(g.hull, b.type, b.dt_T, b.side, manoeuvre::kNaN, b.sample_T));
    g.file = (g.dir / "scenario.yaml").string();
  }
  std::unique_ptr<Scenario> sc;
  try {
    sc = Scenario::Load(CaseScenarioFile(s), host, CaseOverrides(s, 0));
  } catch (const ConfigError& e) {
    std::string what = e.what();
    s.design_node.Fail(
        "case 0 does not load: " + what.substr(0, what.find('\n')),
        "every design key must be a --set path of " +
            (s.base == Spec::kManoeuvre ? "the " + s.manoeuvre.type + " scenario of " + s.manoeuvre.hull
                                        : "the scenario " + s.scenario_file));
  }
  const auto cols = RecordColumns(*sc);
  std::vector<std::string> wanted = s.finals;
  wanted.insert(wanted.end(), s.maxabs.begin(), s.maxabs.end());
  for (const auto& c : s.costs) wanted.push_back(c.spec.terms[0].signal);
  for (std::size_t k = 0; k < wanted.size(); ++k)
    if (std::find(cols.begin(), cols.end(), wanted[k]) == cols.end())
      s.metric_nodes[k].Fail(
          "the scenario records no column '" + wanted[k] + "'",
          "a column of its timeseries.csv, e.g. " + cols[std::min<std::size_t>(2, cols.size() - 1)]);
  std::vector<std::size_t> unmatched;
  SelectColumns(cols, s.series.columns, &unmatched);
  if (!unmatched.empty())
    s.series.column_nodes[unmatched.front()].Fail(
        "'" + s.series.columns[unmatched.front()] + "' matches no recorded column of the scenario",
        "glob patterns (* ? [...]) over its columns " + ListColumns(cols));
  for (const auto& c : s.costs) {
    if (c.spec.t1 < 1e300 && c.spec.t1 > sc->integrator().t_end_T + 1e-9)
      c.spec.terms[0]
          .node.Child("window_T")
          .Fail("the window ends after the run (t_end_T = " + FormatNumber(sc->integrator().t_end_T) + ")",
                "a window within the run");
  }
}

CaseResult ParseRow(const Spec& s, const std::string& line) {
  CaseResult r;
  const auto f = SplitCsv(line);
  const std::size_t nin = s.inputs.size() + s.seed_keys.size(), nm = MetricNames(s).size();
  if (f.size() < 1 + nin + nm + 3)
    throw Error("journal line has " + std::to_string(f.size()) + " fields: " + line);
  r.index = static_cast<std::size_t>(std::stoull(f[0]));
  for (std::size_t k = 0; k < nm; ++k)
    r.metrics.push_back(f[1 + nin + k] == "nan" ? std::nan("") : std::stod(f[1 + nin + k]));
  r.ok = f[1 + nin + nm] == "ok";
  r.wall_s = std::stod(f.back());
  r.row = line.substr(0, line.rfind(','));
  return r;
}

std::string Journal::Fingerprint(const Spec& s) {
  char b[32];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(Fnv1a(s.text)));
  return b;
}

Journal::Journal(const std::string& dir, const Spec& s, const std::string& writer) : dir_(dir) {
  const fs::path jd = fs::path(dir) / "journal";
  fs::create_directories(jd);
  const fs::path fp = jd / "fingerprint";
  const std::string mine = Fingerprint(s);
  if (fs::exists(fp)) {
    std::string have;
    std::ifstream(fp.string()) >> have;
    if (have != mine)
      throw ConfigError(s.file + ": error: the sweep or its scenario changed since " + dir +
                        "/journal was started (fingerprint " + have + ", now " + mine +
                        "); use another --out directory, or remove " + dir + "/journal to start afresh");
  } else {
    const std::string tmp = fp.string() + "." + writer + ".tmp";
    std::ofstream(tmp) << mine << "\n";
    fs::rename(tmp, fp);
  }
  file_ = (jd / (writer + ".csv")).string();
  fd_ = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd_ < 0) throw Error("cannot open the journal " + file_);
}

Journal::~Journal() {
  if (fd_ >= 0) {
    ::fdatasync(fd_);
    ::close(fd_);
  }
}

void Journal::Append(const CaseResult& r) {
  // the case's time series first: a journal line means its series file is complete
  if (!r.series.empty()) {
    const fs::path sd = fs::path(dir_) / "journal" / "series";
    fs::create_directories(sd);
    WriteFileAtomic((sd / (std::to_string(r.index) + ".csv")).string(), r.series);
  }
  const std::string line = r.row + "," + FormatShortest(r.wall_s) + "\n";
  // one write per line (O_APPEND): a kill leaves whole lines, or a last partial one that
  // ReadJournal skips. A killed process loses nothing write() has taken (the kernel holds
  // it); fdatasync, for a crash of the machine, at most once a second and at the end, so a
  // crash loses at most the last second's cases (a resume runs them again). A sync per case
  // (about 6 ms on a virtual disk, under the pool's lock) was the sweep's serial section.
  if (::write(fd_, line.data(), line.size()) != static_cast<ssize_t>(line.size()))
    throw Error("cannot write the journal " + file_);
  const auto now = std::chrono::steady_clock::now();
  if (now - synced_ >= std::chrono::seconds(1)) {
    ::fdatasync(fd_);
    synced_ = now;
  }
}

std::map<std::size_t, CaseResult> ReadJournal(const std::string& dir, const Spec& s) {
  std::map<std::size_t, CaseResult> done;
  const fs::path jd = fs::path(dir) / "journal";
  if (!fs::is_directory(jd)) return done;
  for (fs::directory_iterator it(jd), end; it != end; ++it) {
    if (it->path().extension() != ".csv") continue;
    std::ifstream in(it->path().string());
    std::string line;
    while (std::getline(in, line)) {
      if (in.eof() && !line.empty()) break;  // a last line without its newline: cut by a kill
      if (line.empty()) continue;
      try {
        CaseResult r = ParseRow(s, line);
        if (r.index < s.cases.size()) done.emplace(r.index, std::move(r));
      } catch (const std::exception&) {
        // a damaged line: the case runs again
      }
    }
  }
  return done;
}

namespace {

// A CSV field as a number, if all of it is one ("nan" included), for the HDF5 columns.
bool ParseNumber(const std::string& t, double& v) {
  if (t.empty()) return false;
  char* end = nullptr;
  v = std::strtod(t.c_str(), &end);
  return end == t.c_str() + t.size();
}

// The columns of CSV rows: float64 where every row's field is a number, else strings.
void WriteCsvColumns(Hdf5File& f, const std::string& group, const std::vector<std::string>& names,
                     const std::vector<std::vector<std::string>>& rows) {
  for (std::size_t j = 0; j < names.size(); ++j) {
    std::vector<double> nums;
    std::vector<std::string> texts;
    bool numeric = true;
    for (const auto& r : rows) {
      texts.push_back(j < r.size() ? r[j] : "");
      double v = 0;
      numeric = numeric && ParseNumber(texts.back(), v);
      nums.push_back(v);
    }
    const std::string name = group.empty() ? names[j] : group + "/" + names[j];
    if (numeric && !rows.empty())
      f.Numbers(name, nums, ColumnUnit(names[j]));
    else
      f.Texts(name, texts);
  }
  f.Attribute(group.empty() ? "/" : group, "columns", names);
}

void WriteResultsHdf5(const std::string& dir, const Spec& s, const std::map<std::size_t, CaseResult>& done) {
  std::vector<std::string> names = SplitCsv(Header(s));
  names.push_back("wall_s");
  std::vector<std::vector<std::string>> rows;
  for (const auto& [i, r] : done) {
    rows.push_back(SplitCsv(r.row));
    rows.back().push_back(FormatShortest(r.wall_s));
  }
  Hdf5File f((fs::path(dir) / "results.h5").string());
  WriteCsvColumns(f, "", names, rows);
  f.Attribute("/", "sweep", s.name);
  f.Attribute("/", "sweep_file", s.file);
  f.Attribute("/", "scenario_file", s.scenario_file);
  f.Commit();
}

// The journal's per-case series (Journal::Append) as DIR/series.h5, one group case_<index>
// per case, or as DIR/series/case_<index>.csv.
void WriteSeries(const std::string& dir, const Spec& s, const std::map<std::size_t, CaseResult>& done) {
  const fs::path from = fs::path(dir) / "journal" / "series";
  std::unique_ptr<Hdf5File> f;
  if (s.hdf5) {
    f = std::make_unique<Hdf5File>((fs::path(dir) / "series.h5").string());
    f->Attribute("/", "sweep", s.name);
    f->Attribute("/", "every", std::to_string(s.series.every));
  } else {
    fs::create_directories(fs::path(dir) / "series");
  }
  for (const auto& [i, r] : done) {
    const fs::path p = from / (std::to_string(i) + ".csv");
    if (!r.ok || !fs::is_regular_file(p)) continue;
    const std::string name = "case_" + std::to_string(i);
    const std::string text = ReadText(p.string());
    if (!f) {
      WriteFileAtomic((fs::path(dir) / "series" / (name + ".csv")).string(), text);
      continue;
    }
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    const auto names = SplitCsv(line);
    std::vector<std::vector<std::string>> rows;
    while (std::getline(in, line))
      if (!line.empty()) rows.push_back(SplitCsv(line));
    WriteCsvColumns(*f, name, names, rows);
    std::string overrides;
    for (const auto& o : CaseOverrides(s, i)) overrides += (overrides.empty() ? "" : "\n") + o;
    f->Attribute(name, "overrides", overrides);
  }
  if (f) f->Commit();
}

}  // namespace

void WriteOutputs(const std::string& dir, const Spec& s, const std::map<std::size_t, CaseResult>& done) {
  std::ostringstream csv;
  csv << Header(s) << ",wall_s\n";
  for (const auto& [i, r] : done) csv << r.row << "," << FormatShortest(r.wall_s) << "\n";
  WriteFileAtomic((fs::path(dir) / "results.csv").string(), csv.str());
  if (s.hdf5) WriteResultsHdf5(dir, s, done);
  if (s.series.on) WriteSeries(dir, s, done);
  // statistics over the ok cases
  const auto names = MetricNames(s);
  std::size_t failures = 0;
  for (const auto& [i, r] : done) failures += r.ok ? 0 : 1;
  JsonWriter j;
  j.BeginObject();
  j.Field("sweep", s.name)
      .Field("file", s.file)
      .Field("cases", s.cases.size())
      .Field("finished", done.size());
  j.Field("failures", failures).Field("seed", s.seed);
  j.Key("metrics").BeginObject();
  for (std::size_t k = 0; k < names.size(); ++k) {
    std::vector<double> v;
    for (const auto& [i, r] : done)
      if (r.ok && k < r.metrics.size() && std::isfinite(r.metrics[k])) v.push_back(r.metrics[k]);
    std::sort(v.begin(), v.end());
    const double n = static_cast<double>(v.size());
    double mean = 0, var = 0;
    for (double x : v) mean += x;
    mean = v.empty() ? NAN : mean / n;
    for (double x : v) var += (x - mean) * (x - mean);
    const double sd = v.size() > 1 ? std::sqrt(var / (n - 1)) : NAN;
    auto q = [&](double p) -> double {  // linear interpolation between order statistics (type 7)
      if (v.empty()) return NAN;
      const double h = (n - 1) * p;
      const std::size_t lo = static_cast<std::size_t>(std::floor(h));
      const std::size_t hi = std::min(lo + 1, v.size() - 1);
      return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
    };
    j.Key(names[k]).BeginObject(JsonWriter::kInline);
    j.Field("count", v.size()).Field("mean", mean).Field("sd", sd);
    j.Field("min", v.empty() ? NAN : v.front()).Field("max", v.empty() ? NAN : v.back());
    j.Field("q05", q(0.05)).Field("q25", q(0.25)).Field("median", q(0.5)).Field("q75", q(0.75));
    j.Field("q95", q(0.95));
    j.EndObject();
  }
  j.EndObject();
  j.EndObject();
  WriteFileAtomic((fs::path(dir) / "summary.json").string(), j.str());
}

}  // namespace helmsman::sweep
