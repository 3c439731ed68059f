#include "runner.hpp"

#include <boost/filesystem.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <limits>
#include <thread>

#include "helmsman/config.hpp"
#include "optimize.hpp"
#include "writers.hpp"

namespace helmsman::reproduce {
namespace fs = boost::filesystem;

// ---------------------------------------------------------------------------------------
// The context: runs, optimisations and costs, each computed once (also when two threads ask
// for it at the same time: the second waits for the first).

namespace {
// The target being measured on this thread, and how many runs it has asked for so far:
// runs() lists runs by (target, call), the order of a serial reproduction.
thread_local int tl_target = std::numeric_limits<int>::max();
thread_local int tl_call = 0;
using Order = std::pair<int, int>;
Order NextOrder() { return {tl_target, tl_call++}; }

// A value computed once: the first caller computes, the others wait for it.
template <class T>
struct Once {
  std::mutex m;
  std::condition_variable cv;
  bool done = false;
  std::exception_ptr error;
  std::unique_ptr<T> value;
  Order order{std::numeric_limits<int>::max(), std::numeric_limits<int>::max()};  // under Context::mu_

  template <class F>
  T& Get(bool compute, F&& f) {
    if (compute) {
      try {
        auto v = f();
        std::lock_guard<std::mutex> lock(m);
        value = std::move(v);
        done = true;
      } catch (...) {
        std::lock_guard<std::mutex> lock(m);
        error = std::current_exception();
        done = true;
      }
      cv.notify_all();
    }
    std::unique_lock<std::mutex> lock(m);
    cv.wait(lock, [&] { return done; });
    if (error) std::rethrow_exception(error);
    return *value;
  }
  bool Ready() {
    std::lock_guard<std::mutex> lock(m);
    return done && value;
  }
};

std::string ExactKey(const std::vector<double>& x) {
  std::string k;
  char buf[40];
  for (double v : x) {
    std::snprintf(buf, sizeof buf, "%a,", v);
    k += buf;
  }
  return k;
}
}  // namespace

struct Context::RunSlot : Once<Run> {};
struct Context::OptSlot : Once<OptRun> {};
struct Context::CostSlot : Once<double> {};
struct Context::LoadSlot : Once<Scenario> {};

Context::Context(PluginHost& host, std::string source_dir, std::string out_dir)
    : host_(host), source_dir_(std::move(source_dir)), out_dir_(std::move(out_dir)) {}

Context::~Context() = default;

void Context::SetCurrentTarget(int index) {
  tl_target = index;
  tl_call = 0;
}

int Context::threads() const {
  return threads_ > 0 ? threads_ : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

const Run& Context::RunScenario(const std::string& rel_file, const std::vector<std::string>& overrides,
                                const std::string& name, bool figures) {
  std::string key = rel_file;
  for (const auto& o : overrides) key += " " + o;
  std::shared_ptr<RunSlot> slot;
  bool compute = false;
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto& e = cache_[key];
    if (!e) {
      e = std::make_shared<RunSlot>();
      compute = true;
    }
    slot = e;
    slot->order = std::min(slot->order, NextOrder());
  }
  Run& run = slot->Get(compute, [&] {
    auto r = std::make_unique<Run>();
    r->scenario = Scenario::Load((fs::path(source_dir_) / rel_file).string(), host_, overrides);
    auto data = r->scenario->AllocateData();
    r->result = Simulate(*r->scenario, *data, &r->rec);
    return r;
  });
  if (figures) {
    bool write = false;
    {
      std::lock_guard<std::mutex> lock(slot->m);
      write = !run.figures;
      run.figures = true;
    }
    if (write && !out_dir_.empty()) {
      const std::string dir =
          (fs::path(out_dir_) / "runs" / (name.empty() ? run.scenario->name() : name)).string();
      WriteRunFiles(run, dir);
      run.run_dir = dir;
      if (on_figure_run) on_figure_run(run);
    }
  }
  return run;
}

const Scenario& Context::Load(const std::string& rel_file) {
  std::shared_ptr<LoadSlot> slot;
  bool compute = false;
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto& e = load_cache_[rel_file];
    if (!e) {
      e = std::make_shared<LoadSlot>();
      compute = true;
    }
    slot = e;
  }
  return slot->Get(compute,
                   [&] { return Scenario::Load((fs::path(source_dir_) / rel_file).string(), host_); });
}

double Context::CostAt(const std::string& rel_file, const std::vector<double>& x) {
  const std::string key = rel_file + "|" + ExactKey(x);
  std::shared_ptr<CostSlot> slot;
  bool compute = false;
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto& e = cost_cache_[key];
    if (!e) {
      e = std::make_shared<CostSlot>();
      compute = true;
    }
    slot = e;
  }
  return slot->Get(compute, [&] {
    auto L = optimize::LoadSpec((fs::path(source_dir_) / rel_file).string(), host_);
    optimize::Objective obj(L.spec, host_);
    obj.set_threads(1);
    return std::make_unique<double>(obj.Evaluate(x));
  });
}

const OptRun& Context::Optimize(const std::string& rel_file, const std::string& optimizer_yaml,
                                long max_evaluations) {
  const std::string key = rel_file + "|" + optimizer_yaml + "|" + std::to_string(max_evaluations);
  std::shared_ptr<OptSlot> slot;
  bool compute = false;
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto& e = opt_cache_[key];
    if (!e) {
      e = std::make_shared<OptSlot>();
      compute = true;
    }
    slot = e;
    slot->order = std::min(slot->order, NextOrder());
  }
  return slot->Get(compute, [&] {
    auto run = std::make_unique<OptRun>();
    auto L = optimize::LoadSpec((fs::path(source_dir_) / rel_file).string(), host_);
    if (max_evaluations > 0) L.spec.budget.max_evaluations = max_evaluations;
    std::unique_ptr<Optimizer> other;
    if (!optimizer_yaml.empty()) {
      ConfigNode n = ConfigNode::LoadString(optimizer_yaml, "reproduce optimizer");
      const std::string type = n.Require<std::string>("type");
      other = host_.registry().Get<Optimizer>(type, n.Child("type"))(n, BuildContext{});
      n.CheckAllKeysUsed();
    }
    const Optimizer& opt = other ? *other : *L.optimizer;
    optimize::Objective obj(L.spec, host_);
    // The candidates are evaluated one after another (the results do not depend on the
    // thread count); in a parallel reproduction the other targets use the other threads.
    obj.set_threads(threads() > 1 ? 1 : 0);
    OptimProblem p = obj.Problem();
    auto* hist = &run->best_history;
    p.progress = [hist](const OptimProgress& pr) {
      if (hist->empty() || pr.best_f < hist->back().second) hist->emplace_back(pr.evaluations, pr.best_f);
    };
    run->cost_at_start = CostAt(rel_file, p.start);
    const auto t0 = std::chrono::steady_clock::now();
    run->result = opt.Minimize(p);
    run->wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    run->best_history.emplace_back(run->result.evaluations, run->result.f);  // the curve runs to the end
    run->file = rel_file;
    run->optimizer = opt.Describe();
    return run;
  });
}

namespace {
template <class Slot, class T>
std::vector<const T*> InOrder(const std::map<std::string, std::shared_ptr<Slot>>& m) {
  std::vector<std::pair<Order, const T*>> v;
  for (const auto& kv : m)
    if (kv.second->Ready()) v.emplace_back(kv.second->order, kv.second->value.get());
  std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<const T*> out;
  for (const auto& e : v) out.push_back(e.second);
  return out;
}
}  // namespace

const std::vector<const OptRun*> Context::optimizations() const {
  std::lock_guard<std::mutex> lock(mu_);
  return InOrder<OptSlot, OptRun>(opt_cache_);
}

const std::vector<const Run*> Context::runs() const {
  std::lock_guard<std::mutex> lock(mu_);
  return InOrder<RunSlot, Run>(cache_);
}

// ---------------------------------------------------------------------------------------
// Measuring every target: the independent ones on the context's threads.

void RunTasks(const std::vector<std::function<void()>>& tasks, int threads) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr first;
  std::mutex em;
  auto work = [&] {
    for (;;) {
      if (stop) return;
      const std::size_t i = next++;
      if (i >= tasks.size()) return;
      try {
        tasks[i]();
      } catch (...) {
        std::lock_guard<std::mutex> lock(em);
        if (!first) first = std::current_exception();
        stop = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min<int>(threads, static_cast<int>(tasks.size())); ++t) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
  if (first) std::rethrow_exception(first);
}

namespace {
// The targets with figures go first (they are quick, and their plots, the longest part of a
// report, can then start), then those that take the longest (a better balance of the threads
// at the end); the rest in file order.
int TaskRank(const std::string& id) {
  static const std::vector<std::string> order{"V06", "V08", "V09", "V14", "V17", "V20", "V21",
                                              "V28", "V42", "V32", "V33", "V02", "V04", "V38"};
  const auto it = std::find(order.begin(), order.end(), id);
  return it == order.end() ? static_cast<int>(order.size()) : static_cast<int>(it - order.begin());
}
}  // namespace

std::vector<Row> ReproduceAll(Context& c, const ProgressFn& progress) {
  auto rows = LoadTargets((fs::path(c.source_dir()) / "configs/uhrin1976/validation-targets.csv").string());
  // V47 and V43 summarise the runs of the others: measure them last.
  std::stable_partition(rows.begin(), rows.end(),
                        [](const Row& r) { return r.id != "V47" && r.id != "V43"; });
  std::mutex progress_mu;
  auto measure = [&](std::size_t i) {
    Context::SetCurrentTarget(static_cast<int>(i));
    Row& r = rows[i];
    if (progress) {
      std::lock_guard<std::mutex> lock(progress_mu);
      progress({Progress::kTargetStarted, r.id, 0.0});
    }
    const auto t0 = std::chrono::steady_clock::now();
    if (!Measure(c, r)) {
      r.status = "not_yet";
      r.measured_value = "";
      r.tolerance = "";
      r.note = "not measured yet: belongs to later work (see the project issues)";
    }
    if (progress) {
      std::lock_guard<std::mutex> lock(progress_mu);
      progress({Progress::kTargetDone, r.id,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()});
    }
  };
  // Every target but the two summaries, and the optimisations CompareOptimizers will ask
  // for, in parallel: none depends on another except through the caches of the context.
  std::vector<std::size_t> first;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i].id != "V47" && rows[i].id != "V43") first.push_back(i);
  std::stable_sort(first.begin(), first.end(),
                   [&](std::size_t a, std::size_t b) { return TaskRank(rows[a].id) < TaskRank(rows[b].id); });
  std::vector<std::function<void()>> tasks;
  for (std::size_t k = 0; k < first.size(); ++k) {
    tasks.emplace_back([&, i = first[k]] { measure(i); });
    if (k == 13) {  // after the figures and the longest targets: the comparison's optimisations
      for (const ComparedOptimisation& o : ComparedOptimisations())
        tasks.emplace_back([&c, &o] {
          Context::SetCurrentTarget(std::numeric_limits<int>::max());
          c.Optimize(o.file, o.optimizer_yaml, kComparisonBudget);
        });
    }
  }
  RunTasks(tasks, c.threads());
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i].id == "V47" || rows[i].id == "V43") measure(i);
  Context::SetCurrentTarget(std::numeric_limits<int>::max());
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.id < b.id; });
  return rows;
}

}  // namespace helmsman::reproduce
