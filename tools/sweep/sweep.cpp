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
#include <numeric>
#include <random>
#include <sstream>

#include "helmsman/output.hpp"
#include "helmsman/random.hpp"
#include "helmsman/scenario.hpp"
#include "helmsman/simulator.hpp"

namespace fs = boost::filesystem;

namespace helmsman::sweep {
namespace {

std::string Num(double v) {
  if (std::isnan(v)) return "nan";
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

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
        return Num(a + u * (b - a));
      case kNormal:
        return Num(mean + sd * boost::math::quantile(N, u));
      case kTruncNormal: {
        const double pa = boost::math::cdf(N, (a - mean) / sd), pb = boost::math::cdf(N, (b - mean) / sd);
        return Num(mean + sd * boost::math::quantile(N, pa + u * (pb - pa)));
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

Spec LoadSpec(const std::string& path) {
  ConfigNode root = ConfigNode::LoadFile(path);
  Spec s;
  s.file = path;
  s.name = root.Require<std::string>("sweep");
  if (s.name.empty() || s.name.find_first_of("/\\") != std::string::npos || s.name == "." || s.name == "..")
    root.Child("sweep").Fail("'" + s.name + "' is not a sweep name",
                             "a name without '/' (the default output is out/sweeps/<name>)");
  root.Optional<std::string>("description", "");
  s.scenario_file = root.Path("scenario");
  if (!fs::is_regular_file(s.scenario_file))
    root.Child("scenario")
        .Fail("no such scenario file '" + s.scenario_file + "'", "a scenario YAML, relative to this file");
  s.text = ReadText(path) + "\n---\n" + ReadText(s.scenario_file);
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
  ConfigNode m = root.Child("metrics");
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
  if (s.finals.empty() && s.maxabs.empty() && s.costs.empty())
    m.Fail("no metrics", "list final: [columns], max_abs: [columns] or costs: [...]");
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
  for (const auto& f : s.finals) out.push_back("final." + f);
  for (const auto& f : s.maxabs) out.push_back("max_abs." + f);
  for (const auto& c : s.costs) out.push_back("cost." + c.name);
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
    auto sc = Scenario::Load(s.scenario_file, host, CaseOverrides(s, i));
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
    double warnings = 0;
    for (const auto& e : res.events) warnings += e.what.rfind("collision warning:", 0) == 0 ? 1 : 0;
    r.metrics.push_back(static_cast<double>(res.events.size()));
    r.metrics.push_back(warnings);
    for (double v : r.metrics) row << "," << Num(v);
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

void Validate(const Spec& s, PluginHost& host) {
  std::unique_ptr<Scenario> sc;
  try {
    sc = Scenario::Load(s.scenario_file, host, CaseOverrides(s, 0));
  } catch (const ConfigError& e) {
    std::string what = e.what();
    s.design_node.Fail("case 0 does not load: " + what.substr(0, what.find('\n')),
                       "every design key must be a --set path of the scenario " + s.scenario_file);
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
  if (fd_ >= 0) ::close(fd_);
}

void Journal::Append(const CaseResult& r) {
  const std::string line = r.row + "," + Num(r.wall_s) + "\n";
  // one write per line (O_APPEND): a kill leaves whole lines, or a last partial one that
  // ReadJournal skips; fdatasync so that a finished case survives a crash of the machine
  if (::write(fd_, line.data(), line.size()) != static_cast<ssize_t>(line.size()))
    throw Error("cannot write the journal " + file_);
  ::fdatasync(fd_);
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

void WriteOutputs(const std::string& dir, const Spec& s, const std::map<std::size_t, CaseResult>& done) {
  std::ostringstream csv;
  csv << Header(s) << ",wall_s\n";
  for (const auto& [i, r] : done) csv << r.row << "," << Num(r.wall_s) << "\n";
  WriteFileAtomic((fs::path(dir) / "results.csv").string(), csv.str());
  // statistics over the ok cases
  const auto names = MetricNames(s);
  std::size_t failures = 0;
  for (const auto& [i, r] : done) failures += r.ok ? 0 : 1;
  std::ostringstream j;
  j << "{\n  \"sweep\": \"" << JsonEscape(s.name) << "\",\n  \"file\": \"" << JsonEscape(s.file)
    << "\",\n  \"cases\": " << s.cases.size() << ",\n  \"finished\": " << done.size()
    << ",\n  \"failures\": " << failures << ",\n  \"seed\": " << s.seed << ",\n  \"metrics\": {";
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
    auto js = [](double x) { return std::isfinite(x) ? Num(x) : std::string("null"); };
    j << (k ? ",\n" : "\n") << "    \"" << JsonEscape(names[k]) << "\": {\"count\": " << v.size()
      << ", \"mean\": " << js(mean) << ", \"sd\": " << js(sd)
      << ", \"min\": " << js(v.empty() ? NAN : v.front()) << ", \"max\": " << js(v.empty() ? NAN : v.back())
      << ", \"q05\": " << js(q(0.05)) << ", \"q25\": " << js(q(0.25)) << ", \"median\": " << js(q(0.5))
      << ", \"q75\": " << js(q(0.75)) << ", \"q95\": " << js(q(0.95)) << "}";
  }
  j << "\n  }\n}\n";
  WriteFileAtomic((fs::path(dir) / "summary.json").string(), j.str());
}

}  // namespace helmsman::sweep
