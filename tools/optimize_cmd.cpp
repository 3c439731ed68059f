// helmsman optimize OPT.yaml [--out DIR] [--threads N] [--stop-after N]
//
// Runs the optimiser of an optimisation file (tools/optimize, configs/optimize/README.md)
// and writes, atomically (temporary file + rename, after every batch of evaluations):
//   DIR/history.csv   every evaluation: evaluation, <parameter names...>, cost
//   DIR/checkpoint    the same evaluations (17 digits) with a fingerprint of the
//                     optimisation file and its scenario
//   DIR/best.json     at the end: best point, cost, evaluation count, termination reason
// Resume: if DIR/checkpoint exists (same fingerprint), the recorded evaluations are replayed
// in order: the optimisers are deterministic given their seed, so the re-run asks for the
// same points, gets the recorded costs back without simulating, and continues from where the
// interrupted run stopped. No evaluation is lost: the checkpoint is rewritten after every
// batch, and SIGINT/SIGTERM stop the run after the current batch has been saved.
// --stop-after N stops (as an interruption, exit 130) after N new evaluations: for tests.
#include <boost/filesystem.hpp>
#include <boost/program_options.hpp>
#include <algorithm>
#include <functional>
#include <mutex>
#include <random>
#include <thread>

#include "helmsman/random.hpp"
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "helmsman/output.hpp"
#include "helmsman/plugin.hpp"
#include "dealer.hpp"
#include "optimize.hpp"

namespace po = boost::program_options;
namespace fs = boost::filesystem;
using namespace helmsman;

namespace {

volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

struct Interrupted {
  std::string why;
};

std::string Num17(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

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
    for (double v : h[i].x) os << "," << Num17(v);
    os << "," << Num17(h[i].f) << "\n";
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
    for (double v : e.x) os << " " << Num17(v);
    os << " " << Num17(e.f) << "\n";
  }
  return os.str();
}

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

void LoadPluginDirs(PluginHost& host, const std::vector<std::string>& extra) { host.LoadSearchPath(extra); }

std::string Json(const optimize::Spec& s, const Optimizer& opt, const OptimResult& r, long replayed,
                 double wall, long new_evals) {
  std::ostringstream j;
  j << "{\n  \"optimization\": \"" << JsonEscape(s.name) << "\",\n";
  j << "  \"file\": \"" << JsonEscape(s.file) << "\",\n";
  j << "  \"scenario\": \"" << JsonEscape(s.scenario_file) << "\",\n";
  j << "  \"optimizer\": \"" << JsonEscape(opt.Describe()) << "\",\n";
  j << "  \"best\": {";
  for (std::size_t i = 0; i < s.params.size(); ++i)
    j << (i ? ", " : "") << "\"" << JsonEscape(s.params[i].name) << "\": " << Num17(r.x[i]);
  j << "},\n";
  j << "  \"cost\": " << Num17(r.f) << ",\n";
  j << "  \"evaluations\": " << r.evaluations << ",\n";
  j << "  \"trials\": " << r.trials << ",\n";
  j << "  \"code\": " << r.code << ",\n";
  j << "  \"termination\": \"" << JsonEscape(r.reason) << "\",\n";
  j << "  \"success\": " << (r.success ? "true" : "false") << ",\n";
  j << "  \"replayed_evaluations\": " << replayed << ",\n";
  j << "  \"new_evaluations\": " << new_evals << ",\n";
  j << "  \"wall_s\": " << Num17(wall) << ",\n";
  j << "  \"wall_s_per_new_evaluation\": " << (new_evals > 0 ? Num17(wall / new_evals) : std::string("null"))
    << "\n";
  j << "}\n";
  return j.str();
}

// --restarts N: N independent runs of the optimiser, the first from the file's start point,
// the others from start points drawn uniformly in the bounds (helmsman/random.hpp StreamSeed of
// --seed and the restart index, so the same command gives the same starts). The restarts are
// dealt to threads, or under mpirun to ranks, by the sweep engine (tools/sweep/dealer.hpp):
// `threads` workers per process take the next restart from the shared counter, each running
// its candidates on threads / workers threads (the costs do not depend on it). Rank 0 gathers
// the results and alone writes DIR/restarts.csv (one row per restart: start, best point, cost,
// evaluations; the same bytes on 1 thread, N threads and N ranks) and DIR/best.json (the best
// of all, with the spread of the optima). Restarts do not resume from a checkpoint.
struct Restart {
  std::size_t k = 0;
  std::string row;  // its restarts.csv line
  OptimResult r;
};

int RunRestarts(const std::string& file, PluginHost& host, const optimize::Spec& spec,
                const optimize::Objective& obj, const std::string& out, int restarts, std::uint64_t seed,
                int threads, bool quiet, sweep::Dealer& dealer) {
  OutputDir dir(out);
  const std::size_t n = static_cast<std::size_t>(restarts);
  const std::size_t workers = std::min<std::size_t>(n, static_cast<std::size_t>(std::max(1, threads)));
  const int per_run = std::max(1, threads / static_cast<int>(workers));
  // an optimiser per worker (their state is their own), loaded before the threads start
  std::vector<optimize::Loaded> opts;
  for (std::size_t w = 0; w < workers; ++w) opts.push_back(optimize::LoadSpec(file, host));
  std::mutex mu;
  std::vector<Restart> mine;
  std::string stopped, error;
  const auto t0 = std::chrono::steady_clock::now();
  auto worker = [&](std::size_t w) {
    try {
      for (std::size_t k; (k = dealer.Next()) < n;) {
        OptimProblem p = obj.Problem();
        if (k > 0) {
          std::mt19937_64 g(random::StreamSeed(seed, static_cast<std::uint64_t>(k)));
          for (std::size_t i = 0; i < p.start.size(); ++i)
            p.start[i] = p.lower[i] + static_cast<double>(g() >> 11) * (1.0 / 9007199254740992.0) *
                                          (p.upper[i] - p.lower[i]);
        }
        p.evaluate = [&](const std::vector<std::vector<double>>& xs, std::vector<double>& f) {
          obj.EvaluateBatch(xs, f, per_run);
          if (g_stop) throw Interrupted{"signal"};
        };
        Restart rs;
        rs.k = k;
        rs.r = opts[w].optimizer->Minimize(p);
        std::ostringstream csv;
        csv << std::setprecision(17) << k;
        for (double v : p.start) csv << "," << v;
        for (double v : rs.r.x) csv << "," << v;
        csv << "," << rs.r.f << "," << rs.r.evaluations << "," << rs.r.reason << "\n";
        rs.row = csv.str();
        std::lock_guard<std::mutex> lock(mu);
        if (!quiet)
          std::cerr << spec.name << ": restart " << k + 1 << "/" << restarts << ": cost "
                    << std::setprecision(17) << rs.r.f
                    << (dealer.mpi() ? " (rank " + std::to_string(dealer.rank()) + ")" : "") << "\n";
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
  text << std::setprecision(17);
  if (!error.empty()) text << "E " << error << "\n";
  if (!stopped.empty()) text << "S " << stopped << "\n";
  for (const auto& rs : mine) {
    text << "R " << rs.k << " " << rs.r.f << " " << rs.r.evaluations;
    for (double v : rs.r.x) text << " " << v;
    text << "\n" << rs.row;
  }
  const std::vector<std::string> all = dealer.GatherOnRoot(text.str());
  if (!error.empty()) throw Error(error);
  if (dealer.rank() != 0) return stopped.empty() ? 0 : 130;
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
    std::cerr << spec.name << ": interrupted (" << (stopped.empty() ? "a rank stopped" : stopped)
              << "); restarts do not resume\n";
    return 130;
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
  // the spread of the optima: cost and every parameter, min / max / standard deviation
  auto spread = [&](const std::function<double(const OptimResult&)>& get) {
    double lo = INFINITY, hi = -INFINITY, m = 0, v = 0;
    for (const auto& r : results) {
      const double x = get(r);
      lo = std::min(lo, x);
      hi = std::max(hi, x);
      m += x;
    }
    m /= static_cast<double>(results.size());
    for (const auto& r : results) v += (get(r) - m) * (get(r) - m);
    std::ostringstream o;
    o << std::setprecision(17) << "{\"min\": " << lo << ", \"max\": " << hi << ", \"mean\": " << m
      << ", \"sd\": " << std::sqrt(v / std::max<double>(1.0, static_cast<double>(results.size()) - 1)) << "}";
    return o.str();
  };
  std::ostringstream j;
  j << std::setprecision(17) << "{\n  \"optimization\": \"" << JsonEscape(spec.name)
    << "\",\n  \"restarts\": " << restarts << ",\n  \"seed\": " << seed << ",\n  \"best_restart\": " << best
    << ",\n  \"cost\": " << results[best].f << ",\n  \"best\": {";
  for (std::size_t i = 0; i < spec.params.size(); ++i)
    j << (i ? ", " : "") << "\"" << JsonEscape(spec.params[i].name) << "\": " << results[best].x[i];
  j << "},\n  \"spread\": {\"cost\": " << spread([](const OptimResult& r) { return r.f; });
  for (std::size_t i = 0; i < spec.params.size(); ++i)
    j << ", \"" << JsonEscape(spec.params[i].name)
      << "\": " << spread([i](const OptimResult& r) { return r.x[i]; });
  j << "},\n  \"wall_time_s\": " << wall << "\n}\n";
  dir.Create();
  WriteFileAtomic((fs::path(out) / "restarts.csv").string(), csv.str());
  WriteFileAtomic((fs::path(out) / "best.json").string(), j.str());
  dir.Keep();
  if (!quiet)
    std::cout << spec.name << ": best of " << restarts << " restarts: cost " << std::setprecision(10)
              << results[best].f << " (restart " << best << "); wrote " << out << "/restarts.csv and " << out
              << "/best.json\n";
  return 0;
}

}  // namespace

int CmdOptimize(const std::vector<std::string>& args, const std::vector<std::string>& plugin_dirs,
                bool quiet) {
  po::options_description od("optimize");
  std::string out;
  std::vector<std::string> files;
  int threads = 0, restarts = 1;
  long stop_after = 0;
  double seed = 1975;
  od.add_options()("out", po::value(&out))("threads", po::value(&threads))(
      "stop-after", po::value(&stop_after))("restarts", po::value(&restarts))("seed", po::value(&seed))(
      "file", po::value(&files));
  po::positional_options_description pos;
  pos.add("file", -1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(od).positional(pos).run(), vm);
  po::notify(vm);
  if (files.size() != 1) throw po::error("optimize needs exactly one OPT.yaml");
  if (threads < 0 || stop_after < 0) throw po::error("--threads and --stop-after must be >= 0");
  if (restarts < 1 || restarts > 100000) throw po::error("--restarts must be in 1..100000");
  if (!(seed >= 0 && seed < 9e15) || seed != std::floor(seed))
    throw po::error("--seed must be a whole number >= 0");
  if (restarts > 1 && stop_after > 0)
    throw po::error("--stop-after does not combine with --restarts (restarts do not resume)");

  if (sweep::Dealer::UnderMpi() && restarts == 1)
    throw po::error("under mpirun, optimize deals restarts to the ranks: give --restarts N (N > 1)");
  sweep::Dealer dealer("optimize");  // the restarts' counter, on threads or MPI ranks
  return dealer.Run([&]() -> int {
    PluginHost host;
    LoadPluginDirs(host, plugin_dirs);
    optimize::Loaded L = optimize::LoadSpec(files[0], host);
    const optimize::Spec& spec = L.spec;
    optimize::Objective obj(spec, host);
    if (threads > 0) obj.set_threads(threads);
    if (out.empty()) out = "out/optimize/" + spec.name;
    // DIR is made with the first file written; a run that fails before (a numerical error with
    // numerical_error_cost: error at the first batch) leaves no empty directory behind, one
    // that fails later keeps its checkpoint for a resume.
    OutputDir dir(out);
    const std::string ckpt = (fs::path(out) / "checkpoint").string();
    const std::string hist = (fs::path(out) / "history.csv").string();
    std::ostringstream fps;
    fps << std::hex << std::setw(16) << std::setfill('0') << Fnv1a(spec.text);
    const std::string fp = fps.str();

    std::vector<Evaluation> replay;
    if (fs::exists(ckpt)) replay = ReadCheckpoint(ckpt, spec, fp);
    std::size_t replay_pos = 0;
    long replayed = 0, new_evals = 0;
    std::vector<Evaluation> history;
    const bool tty = !quiet && isatty(2);
    if (!quiet && !replay.empty())
      std::cerr << spec.name << ": resuming from " << ckpt << " (" << replay.size()
                << " recorded evaluations)\n";

    auto prev_int = std::signal(SIGINT, OnSignal);
    auto prev_term = std::signal(SIGTERM, OnSignal);
    struct Restore {
      decltype(prev_int) a, b;
      ~Restore() {
        std::signal(SIGINT, a);
        std::signal(SIGTERM, b);
      }
    } restore{prev_int, prev_term};
    if (restarts > 1)
      return RunRestarts(files[0], host, spec, obj, out, restarts, static_cast<std::uint64_t>(seed),
                         threads > 0    ? threads
                         : dealer.mpi() ? 1
                                        : obj.threads(),
                         quiet, dealer);

    OptimProblem p = obj.Problem();
    p.evaluate = [&](const std::vector<std::vector<double>>& xs, std::vector<double>& f) {
      f.assign(xs.size(), 0.0);
      std::vector<std::size_t> todo;
      for (std::size_t i = 0; i < xs.size(); ++i) {
        if (todo.empty() && replay_pos < replay.size()) {
          if (replay[replay_pos].x == xs[i]) {
            f[i] = replay[replay_pos++].f;
            ++replayed;
            continue;
          }
          std::cerr << spec.name << ": warning: the run departs from the checkpoint at evaluation "
                    << replay_pos + 1 << "; the remaining " << replay.size() - replay_pos
                    << " recorded evaluations are evaluated again\n";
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
        new_evals += static_cast<long>(todo.size());
      }
      for (std::size_t i = 0; i < xs.size(); ++i) history.push_back({xs[i], f[i]});
      if (!todo.empty()) {
        dir.Create();
        WriteFileAtomic(ckpt, CheckpointText(spec, fp, history));
        WriteFileAtomic(hist, HistoryCsv(spec, history));
      }
      if (g_stop) throw Interrupted{"signal"};
      if (stop_after > 0 && new_evals >= stop_after)
        throw Interrupted{"--stop-after " + std::to_string(stop_after)};
    };
    p.progress = [&](const OptimProgress& pr) {
      if (!tty) return;
      std::cerr << "\r" << spec.name << ": trials " << pr.trials << ", evaluations " << pr.evaluations << " ("
                << replayed << " replayed), best cost " << std::setprecision(8) << pr.best_f << "    "
                << std::flush;
    };

    const auto t0 = std::chrono::steady_clock::now();
    OptimResult r;
    try {
      r = L.optimizer->Minimize(p);
    } catch (const Interrupted& e) {
      if (tty) std::cerr << "\n";
      std::cerr << spec.name << ": interrupted (" << e.why << ") after " << history.size() << " evaluations; "
                << ckpt << " and " << hist << " are saved; run the same command to resume\n";
      return 130;
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (tty) std::cerr << "\n";
    dir.Create();
    if (history.empty() || !fs::exists(hist)) {
      WriteFileAtomic(ckpt, CheckpointText(spec, fp, history));
      WriteFileAtomic(hist, HistoryCsv(spec, history));
    }
    WriteFileAtomic((fs::path(out) / "best.json").string(),
                    Json(spec, *L.optimizer, r, replayed, wall, new_evals));
    if (!quiet) {
      std::cout << spec.name << ": cost " << std::setprecision(10) << r.f << " at";
      for (std::size_t i = 0; i < spec.params.size(); ++i)
        std::cout << " " << spec.params[i].name << "=" << r.x[i];
      std::cout << "; " << r.evaluations << " evaluations (" << replayed << " replayed) in "
                << std::setprecision(3) << wall << " s; " << r.reason << "; wrote " << out
                << "/best.json and " << out << "/history.csv\n";
    }
    dir.Keep();
    return 0;
  });
}
