// helmsman optimize as a function (app/optimize.hpp).
#include "app/optimize.hpp"

#include <boost/filesystem.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>

#include "helmsman/json.hpp"
#include "helmsman/output.hpp"
#include "helmsman/random.hpp"
#include "optimize/optimize.hpp"

namespace fs = boost::filesystem;

namespace helmsman::app {

namespace {

struct Interrupted {
  std::string why;
};

std::uint64_t Fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

struct Evaluation {
  std::vector<double> x;
  double f;
};

std::string HistoryCsv(const optimize::Spec& s, const std::vector<Evaluation>& h) {
  std::ostringstream os;
  os << "evaluation";
  for (const auto& p : s.params) os << "," << p.name;
  os << ",cost\n";
  for (std::size_t i = 0; i < h.size(); ++i) {
    os << i + 1;
    for (double v : h[i].x) os << "," << FormatShortest(v);
    os << "," << FormatShortest(h[i].f) << "\n";
  }
  return os.str();
}

std::string CheckpointText(const optimize::Spec& s, const std::string& fp, const std::vector<Evaluation>& h) {
  std::ostringstream os;
  os << "# helmsman optimize checkpoint v1: evaluations in the optimiser's order; replayed on resume\n";
  os << "fingerprint " << fp << "\n";
  os << "optimization " << s.name << "\n";
  os << "parameters " << s.params.size() << "\n";
  for (const auto& e : h) {
    os << "eval";
    for (double v : e.x) os << " " << FormatShortest(v);
    os << " " << FormatShortest(e.f) << "\n";
  }
  return os.str();
}

// Reads the checkpoints of this version (shortest round-trip numbers) and of the versions
// before it (17 significant digits): both read back to the same doubles.
std::vector<Evaluation> ReadCheckpoint(const std::string& path, const optimize::Spec& s,
                                       const std::string& fp) {
  std::ifstream in(path);
  std::vector<Evaluation> out;
  std::string line;
  bool fp_ok = false;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "fingerprint") {
      std::string v;
      ls >> v;
      if (v != fp)
        throw ConfigError(path + ":" + std::to_string(lineno) +
                          ": error: the checkpoint belongs to a different optimisation file or scenario "
                          "(fingerprint " +
                          v + ", now " + fp + "); delete it or use another --out");
      fp_ok = true;
    } else if (tag == "eval") {
      Evaluation e;
      e.x.resize(s.params.size());
      bool ok = true;
      for (auto& v : e.x) ok = ok && static_cast<bool>(ls >> v);
      ok = ok && static_cast<bool>(ls >> e.f);
      if (!ok) break;  // a torn last line (cannot happen with atomic writes): ignore the rest
      out.push_back(e);
    }
  }
  if (!fp_ok) throw ConfigError(path + ": error: not a helmsman optimize checkpoint (no fingerprint line)");
  return out;
}

std::string BestJson(const optimize::Spec& s, const Optimizer& opt, const OptimResult& r, long replayed,
                     double wall, long new_evals) {
  JsonWriter j;
  j.BeginObject();
  j.Field("optimization", s.name).Field("file", s.file).Field("scenario", s.scenario_file);
  j.Field("optimizer", opt.Describe());
  j.Key("best").BeginObject(JsonWriter::kInline);
  for (std::size_t i = 0; i < s.params.size(); ++i) j.Field(s.params[i].name, r.x[i]);
  j.EndObject();
  j.Field("cost", r.f).Field("evaluations", r.evaluations).Field("trials", r.trials).Field("code", r.code);
  j.Field("termination", r.reason).Field("success", r.success);
  j.Field("replayed_evaluations", replayed).Field("new_evaluations", new_evals).Field("wall_s", wall);
  j.Key("wall_s_per_new_evaluation");
  if (new_evals > 0)
    j.Value(wall / static_cast<double>(new_evals));
  else
    j.Null();
  j.EndObject();
  return j.str();
}

void Report(const OptimizeOptions& o, const OptimizeProgress& p) {
  if (o.progress) o.progress(p);
}

// The restarts (app/optimize.hpp): dealt by `dealing`, gathered and written on rank 0.
struct Restart {
  std::size_t k = 0;
  std::string row;  // its restarts.csv line
  OptimResult r;
};

void RunRestarts(const OptimizeOptions& o, PluginHost& host, const optimize::Spec& spec,
                 const optimize::Objective& obj, int threads, Dealing& dealing, OptimizeResult& res) {
  OutputDir dir(res.out);
  const std::size_t n = static_cast<std::size_t>(o.restarts);
  const std::size_t workers = std::min<std::size_t>(n, static_cast<std::size_t>(std::max(1, threads)));
  const int per_run = std::max(1, threads / static_cast<int>(workers));
  // an optimiser per worker (their state is their own), loaded before the threads start
  std::vector<optimize::Loaded> opts;
  for (std::size_t w = 0; w < workers; ++w) opts.push_back(optimize::LoadSpec(o.file, host));
  std::mutex mu;
  std::vector<Restart> mine;
  std::string stopped, error;
  const auto t0 = std::chrono::steady_clock::now();
  auto worker = [&](std::size_t w) {
    try {
      for (std::size_t k; (k = dealing.Next()) < n;) {
        OptimProblem p = obj.Problem();
        if (k > 0) {
          std::mt19937_64 g(random::StreamSeed(o.seed, static_cast<std::uint64_t>(k)));
          for (std::size_t i = 0; i < p.start.size(); ++i)
            p.start[i] = p.lower[i] + static_cast<double>(g() >> 11) * (1.0 / 9007199254740992.0) *
                                          (p.upper[i] - p.lower[i]);
        }
        p.evaluate = [&](const std::vector<std::vector<double>>& xs, std::vector<double>& f) {
          obj.EvaluateBatch(xs, f, per_run);
          if (o.stop && o.stop()) throw Interrupted{"signal"};
        };
        Restart rs;
        rs.k = k;
        rs.r = opts[w].optimizer->Minimize(p);
        std::ostringstream csv;
        csv << k;
        for (double v : p.start) csv << "," << FormatShortest(v);
        for (double v : rs.r.x) csv << "," << FormatShortest(v);
        csv << "," << FormatShortest(rs.r.f) << "," << rs.r.evaluations << "," << rs.r.reason << "\n";
        rs.row = csv.str();
        std::lock_guard<std::mutex> lock(mu);
        OptimizeProgress pr;
        pr.kind = OptimizeProgress::kRestart;
        pr.name = spec.name;
        pr.restart = k;
        pr.best_cost = rs.r.f;
        pr.rank = dealing.rank();
        pr.mpi = dealing.mpi();
        Report(o, pr);
        mine.push_back(std::move(rs));
      }
    } catch (const Interrupted& e) {
      std::lock_guard<std::mutex> lock(mu);
      stopped = e.why;
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mu);
      if (error.empty()) error = e.what();
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t w = 0; w < workers; ++w) pool.emplace_back(worker, w);
  for (auto& t : pool) t.join();
  // to rank 0: "R k f evaluations x..." lines then the row, or "S why" / "E message" (no hang:
  // every rank takes part in the gather, whatever happened on it)
  std::ostringstream text;
  if (!error.empty()) text << "E " << error << "\n";
  if (!stopped.empty()) text << "S " << stopped << "\n";
  for (const auto& rs : mine) {
    text << "R " << rs.k << " " << FormatShortest(rs.r.f) << " " << rs.r.evaluations;
    for (double v : rs.r.x) text << " " << FormatShortest(v);
    text << "\n" << rs.row;
  }
  const std::vector<std::string> all = dealing.GatherOnRoot(text.str());
  if (!error.empty()) throw Error(error);
  if (dealing.rank() != 0) {
    res.root = false;
    res.interrupted = !stopped.empty();
    res.interruption = stopped;
    return;
  }
  std::vector<Restart> got(n);
  std::vector<bool> have(n, false);
  for (const auto& t : all) {
    std::istringstream in(t);
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("E ", 0) == 0) throw Error(line.substr(2));
      if (line.rfind("S ", 0) == 0) stopped = line.substr(2);
      if (line.rfind("R ", 0) != 0) continue;
      std::istringstream ls(line.substr(2));
      Restart rs;
      ls >> rs.k >> rs.r.f >> rs.r.evaluations;
      rs.r.x.resize(spec.params.size());
      for (auto& v : rs.r.x) ls >> v;
      std::getline(in, rs.row);
      rs.row += "\n";
      have.at(rs.k) = true;
      got[rs.k] = std::move(rs);
    }
  }
  if (!stopped.empty() || std::find(have.begin(), have.end(), false) != have.end()) {
    res.interrupted = true;
    res.interruption = stopped.empty() ? "a rank stopped" : stopped;
    return;
  }
  std::ostringstream csv;
  csv << "restart";
  for (const auto& q : spec.params) csv << ",start." << q.name;
  for (const auto& q : spec.params) csv << ",best." << q.name;
  csv << ",cost,evaluations,reason\n";
  std::vector<OptimResult> results;
  for (const auto& rs : got) {
    csv << rs.row;
    results.push_back(rs.r);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::size_t best = 0;
  for (std::size_t k = 1; k < results.size(); ++k)
    if (results[k].f < results[best].f) best = k;
  // the spread of the optima: cost and every parameter, min / max / mean / standard deviation
  JsonWriter j;
  auto spread = [&](const std::string& key, const std::function<double(const OptimResult&)>& get) {
    double lo = INFINITY, hi = -INFINITY, m = 0, v = 0;
    for (const auto& r : results) {
      const double x = get(r);
      lo = std::min(lo, x);
      hi = std::max(hi, x);
      m += x;
    }
    m /= static_cast<double>(results.size());
    for (const auto& r : results) v += (get(r) - m) * (get(r) - m);
    j.Key(key).BeginObject();
    j.Field("min", lo).Field("max", hi).Field("mean", m);
    j.Field("sd", std::sqrt(v / std::max<double>(1.0, static_cast<double>(results.size()) - 1)));
    j.EndObject();
  };
  j.BeginObject();
  j.Field("optimization", spec.name).Field("restarts", o.restarts).Field("seed", o.seed);
  j.Field("best_restart", best).Field("cost", results[best].f);
  j.Key("best").BeginObject(JsonWriter::kInline);
  for (std::size_t i = 0; i < spec.params.size(); ++i) j.Field(spec.params[i].name, results[best].x[i]);
  j.EndObject();
  j.Key("spread").BeginObject(JsonWriter::kInline);
  spread("cost", [](const OptimResult& r) { return r.f; });
  for (std::size_t i = 0; i < spec.params.size(); ++i)
    spread(spec.params[i].name, [i](const OptimResult& r) { return r.x[i]; });
  j.EndObject();
  j.Field("wall_time_s", wall);
  j.EndObject();
  res.restarts_csv = (fs::path(res.out) / "restarts.csv").string();
  dir.Create();
  WriteFileAtomic(res.restarts_csv, csv.str());
  WriteFileAtomic(res.best_json, j.str());
  dir.Keep();
  res.best = results[best];
  res.best_restart = best;
  res.wall_s = wall;
}

}  // namespace

OptimizeResult Optimize(const OptimizeOptions& o, PluginHost& host) {
  optimize::Loaded L = optimize::LoadSpec(o.file, host);
  const optimize::Spec& spec = L.spec;
  optimize::Objective obj(spec, host);
  if (o.threads > 0) obj.set_threads(o.threads);
  OptimizeResult res;
  res.name = spec.name;
  res.out = o.out.empty() ? "out/optimize/" + spec.name : o.out;
  res.restarts = o.restarts;
  res.optimizer = L.optimizer->Describe();
  for (const auto& p : spec.params) res.parameters.push_back(p.name);
  // OUT is made with the first file written; a run that fails before (a numerical error with
  // numerical_error_cost: error at the first batch) leaves no empty directory behind, one
  // that fails later keeps its checkpoint for a resume.
  OutputDir dir(res.out);
  res.checkpoint = (fs::path(res.out) / "checkpoint").string();
  res.history = (fs::path(res.out) / "history.csv").string();
  res.best_json = (fs::path(res.out) / "best.json").string();
  std::ostringstream fps;
  fps << std::hex << std::setw(16) << std::setfill('0') << Fnv1a(spec.text);
  const std::string fp = fps.str();

  std::vector<Evaluation> replay;
  if (fs::exists(res.checkpoint)) replay = ReadCheckpoint(res.checkpoint, spec, fp);
  std::size_t replay_pos = 0;
  std::vector<Evaluation> history;
  OptimizeProgress pr;
  pr.name = spec.name;
  pr.checkpoint = res.checkpoint;
  if (!replay.empty()) {
    pr.kind = OptimizeProgress::kResume;
    pr.recorded = static_cast<long>(replay.size());
    Report(o, pr);
  }
  if (o.restarts > 1) {
    Dealing local;
    Dealing& dealing = o.dealing ? *o.dealing : local;
    RunRestarts(o, host, spec, obj,
                o.threads > 0   ? o.threads
                : dealing.mpi() ? 1
                                : obj.threads(),
                dealing, res);
    return res;
  }

  OptimProblem p = obj.Problem();
  p.evaluate = [&](const std::vector<std::vector<double>>& xs, std::vector<double>& f) {
    f.assign(xs.size(), 0.0);
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < xs.size(); ++i) {
      if (todo.empty() && replay_pos < replay.size()) {
        if (replay[replay_pos].x == xs[i]) {
          f[i] = replay[replay_pos++].f;
          ++res.replayed;
          continue;
        }
        pr.kind = OptimizeProgress::kDeparture;
        pr.evaluation = static_cast<long>(replay_pos + 1);
        pr.recorded = static_cast<long>(replay.size() - replay_pos);
        Report(o, pr);
        replay.resize(replay_pos);
      }
      todo.push_back(i);
    }
    if (!todo.empty()) {
      std::vector<std::vector<double>> sub;
      for (auto i : todo) sub.push_back(xs[i]);
      std::vector<double> g;
      obj.EvaluateBatch(sub, g);
      for (std::size_t k = 0; k < todo.size(); ++k) f[todo[k]] = g[k];
      res.new_evaluations += static_cast<long>(todo.size());
    }
    for (std::size_t i = 0; i < xs.size(); ++i) history.push_back({xs[i], f[i]});
    if (!todo.empty()) {
      dir.Create();
      WriteFileAtomic(res.checkpoint, CheckpointText(spec, fp, history));
      WriteFileAtomic(res.history, HistoryCsv(spec, history));
    }
    if (o.stop && o.stop()) throw Interrupted{"signal"};
    if (o.stop_after > 0 && res.new_evaluations >= o.stop_after)
      throw Interrupted{"--stop-after " + std::to_string(o.stop_after)};
  };
  p.progress = [&](const OptimProgress& op) {
    pr.kind = OptimizeProgress::kTrial;
    pr.trials = op.trials;
    pr.evaluations = op.evaluations;
    pr.replayed = res.replayed;
    pr.best_cost = op.best_f;
    Report(o, pr);
  };

  const auto t0 = std::chrono::steady_clock::now();
  try {
    res.best = L.optimizer->Minimize(p);
  } catch (const Interrupted& e) {
    res.interrupted = true;
    res.interruption = e.why;
    res.recorded = history.size();
    return res;
  }
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.recorded = history.size();
  dir.Create();
  if (history.empty() || !fs::exists(res.history)) {
    WriteFileAtomic(res.checkpoint, CheckpointText(spec, fp, history));
    WriteFileAtomic(res.history, HistoryCsv(spec, history));
  }
  WriteFileAtomic(res.best_json,
                  BestJson(spec, *L.optimizer, res.best, res.replayed, res.wall_s, res.new_evaluations));
  dir.Keep();
  return res;
}

}  // namespace helmsman::app
