// _helmsman: the C++ half of the Python package `helmsman` (python/README.md). It holds
// the plugin host of the process, loads scenarios, runs them with the GIL released and
// runs the standard manoeuvres of tools/manoeuvre. The pure-Python half
// (python/helmsman/__init__.py) wraps what is returned here (numpy arrays, dicts) into the
// documented API; units are documented there.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/filesystem.hpp>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <set>
#include <shared_mutex>
#include <string>
#include <thread>
#include <vector>

#include "app/plugins.hpp"
#include "app/sweep.hpp"
#include "helmsman/errors.hpp"
#include "helmsman/output.hpp"
#include "helmsman/plugin.hpp"
#include "helmsman/scenario.hpp"
#include "helmsman/simulator.hpp"
#include "manoeuvre_run.hpp"
#include "optimize.hpp"

// Set by python/CMakeLists.txt.
#ifndef HELMSMAN_PY_BUILD_MODULE_DIR
#error "HELMSMAN_PY_BUILD_MODULE_DIR must be defined (the build tree's python/helmsman)"
#endif

namespace py = pybind11;
namespace fs = boost::filesystem;
using namespace helmsman;

namespace {

// ---------------------------------------------------------------------------------------
// The plugin host of the process. Never destroyed (as the CLI's): a scenario or an exception
// that came from a plugin never outlives the plugin's code. Loading plugins (LoadDirectory,
// Scenario::Load, which loads a scenario's `plugins:`) takes the mutex exclusively; running a
// manoeuvre (which loads its generated scenario, without `plugins:`) takes it shared.
// Simulate() does not touch the host and takes no lock.
struct Host {
  PluginHost host;
  std::shared_mutex mutex;
  bool searched = false;              // the default directory and HELMSMAN_PLUGIN_PATH are loaded
  std::vector<std::string> dirs;      // every directory loaded, in order
  std::size_t warnings_reported = 0;  // host.warnings() already passed to Python
};

Host& TheHost() {
  static Host* h = new Host();
  return *h;
}

// The default plugin directory. The module in the build tree (<build>/python/helmsman) uses
// the build tree's <build>/lib/helmsman/plugins; an installed module
// (<prefix>/<python dir>/helmsman) uses <prefix>/lib/helmsman/plugins, found relative to
// itself (HELMSMAN_PY_INSTALL_PLUGIN_REL), so that a relocated install still works.
std::string DefaultPluginDir() {
  const fs::path here = boost::dll::this_line_location().parent_path();
  boost::system::error_code ec;
  if (fs::equivalent(here, fs::path(HELMSMAN_PY_BUILD_MODULE_DIR), ec) && !ec)
    return HELMSMAN_PY_BUILD_PLUGIN_DIR;
  return (here / HELMSMAN_PY_INSTALL_PLUGIN_REL).lexically_normal().string();
}

std::vector<std::string> EnvPluginDirs() {
  std::vector<std::string> out;
  const char* env = std::getenv("HELMSMAN_PLUGIN_PATH");
  if (!env) return out;
  std::string d;
  for (const char* p = env;; ++p) {
    if (*p == ':' || *p == '\0') {
      if (!d.empty()) out.push_back(d);
      d.clear();
      if (*p == '\0') break;
    } else {
      d += *p;
    }
  }
  return out;
}

// Loads (once each) the default directory, then HELMSMAN_PLUGIN_PATH, then `extra`, as the
// CLI's search path does. The default directory may be missing when other directories are
// given. Call with h.mutex held exclusively. A directory is recorded before it is loaded, so
// a failed directory is not loaded twice (its good libraries stay registered).
void LoadPluginsLocked(Host& h, const std::vector<std::string>& extra) {
  auto load = [&](const std::string& dir) {
    const std::string key = fs::weakly_canonical(fs::absolute(dir)).string();
    for (const auto& d : h.dirs)
      if (d == key) return;
    h.dirs.push_back(key);
    h.host.LoadDirectory(key);
  };
  if (!h.searched) {
    h.searched = true;
    const std::vector<std::string> env = EnvPluginDirs();
    const std::string def = DefaultPluginDir();
    if (fs::is_directory(def) || (env.empty() && extra.empty())) load(def);
    for (const auto& d : env) load(d);
  }
  for (const auto& d : extra) load(d);
}

// What the loader skipped since the last call, as Python RuntimeWarnings (GIL held).
// The mutex is only ever taken with the GIL released: a thread that holds it may need the GIL
// (a guidance law written in Python, plugins/guidance_python, loads and runs under it).
void ReportPluginWarnings() {
  Host& h = TheHost();
  std::vector<std::string> fresh;
  {
    py::gil_scoped_release nogil;
    std::unique_lock<std::shared_mutex> lock(h.mutex);  // warnings_reported changes
    const auto& w = h.host.warnings();
    for (std::size_t i = h.warnings_reported; i < w.size(); ++i) fresh.push_back(w[i]);
    h.warnings_reported = w.size();
  }
  for (const auto& w : fresh)
    if (PyErr_WarnEx(PyExc_RuntimeWarning, ("helmsman: " + w).c_str(), 1) != 0) throw py::error_already_set();
}

void EnsurePlugins(const std::vector<std::string>& extra) {
  {
    py::gil_scoped_release nogil;
    Host& h = TheHost();
    std::unique_lock<std::shared_mutex> lock(h.mutex);
    LoadPluginsLocked(h, extra);
  }
  ReportPluginWarnings();
}

// ---------------------------------------------------------------------------------------
// Exceptions: helmsman::Error and its subclasses (helmsman/errors.hpp) as Python classes.
struct PyErrors {
  PyObject *error, *config, *plugin, *numerical, *internal;
};
PyErrors g_errors{};

PyObject* NewError(py::module_& m, const char* name, PyObject* bases, const char* doc) {
  const std::string full = std::string("helmsman.") + name;
  PyObject* e = PyErr_NewExceptionWithDoc(full.c_str(), doc, bases, nullptr);
  if (!e) throw py::error_already_set();
  Py_INCREF(e);  // kept for the life of the process (the translator uses it)
  m.add_object(name, py::handle(e));
  return e;
}

PyObject* Bases(std::initializer_list<PyObject*> b) {
  PyObject* t = PyTuple_New(static_cast<Py_ssize_t>(b.size()));
  Py_ssize_t i = 0;
  for (PyObject* o : b) {
    Py_INCREF(o);
    PyTuple_SET_ITEM(t, i++, o);
  }
  return t;
}

void RegisterErrors(py::module_& m) {
  g_errors.error = NewError(m, "Error", Bases({PyExc_Exception}),
                            "Base of every error raised by Helmsman's C++ code (helmsman::Error).");
  g_errors.config = NewError(m, "ConfigError", Bases({g_errors.error, PyExc_ValueError}),
                             "Bad input in a scenario, hull or data file, or in a set= override. The message "
                             "reads 'file:line:col: error: key.path: what is wrong; what is allowed'.");
  g_errors.plugin = NewError(m, "PluginError", Bases({g_errors.config}),
                             "A plugin library or directory could not be loaded (the message names it).");
  g_errors.numerical =
      NewError(m, "NumericalError", Bases({g_errors.error, PyExc_ArithmeticError}),
               "NaN, Inf or blow-up during a run; the message holds the time and the state.");
  g_errors.internal = NewError(m, "InternalError", Bases({g_errors.error, PyExc_RuntimeError}),
                               "A broken invariant inside Helmsman (a bug; please report it).");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const PluginError& e) {
      PyErr_SetString(g_errors.plugin, e.what());
    } catch (const ConfigError& e) {
      PyErr_SetString(g_errors.config, e.what());
    } catch (const NumericalError& e) {
      PyErr_SetString(g_errors.numerical, e.what());
    } catch (const InternalError& e) {
      PyErr_SetString(g_errors.internal, e.what());
    } catch (const Error& e) {
      PyErr_SetString(g_errors.error, e.what());
    }
  });
}

// ---------------------------------------------------------------------------------------
// A loaded scenario (immutable; every run allocates its own ScenarioData).
struct Interrupted {};  // Ctrl-C during a run (PyErr_CheckSignals set KeyboardInterrupt)

class LoadedScenario {
 public:
  explicit LoadedScenario(std::unique_ptr<Scenario> s) : s_(std::move(s)) {}
  const Scenario& get() const { return *s_; }

  py::list Vessels() const {
    py::list out;
    for (const Vessel& v : s_->vessels()) {
      py::dict d;
      d["name"] = v.name;
      d["hull"] = v.hull_file;
      d["hull_model"] = v.hull_type;
      d["length_ft"] = v.hull->geometry().length_ft;
      std::vector<std::string> actuators, commands;
      for (const auto& a : v.actuators) actuators.push_back(a.id);
      for (const auto& c : v.layout.commands) commands.push_back(c.name);
      d["actuators"] = actuators;
      d["commands"] = commands;
      out.append(d);
    }
    return out;
  }

  // One run: {"columns", "data" (float64, shape (columns, rows)), "events" [(T, text)],
  // "final_state" {name: value}, "steps", "T_end", "wall_s"}.
  py::dict Run() const {
    MemoryRecorder rec;
    RunResult r;
    bool interrupted = false;
    {
      py::gil_scoped_release nogil;
      auto data = s_->AllocateData();
      // Lets Ctrl-C stop a long run: a look at Python's signals every 0.1 s of wall time.
      using Clock = std::chrono::steady_clock;
      auto next = Clock::now() + std::chrono::milliseconds(100);
      auto progress = [&](double) {
        if (Clock::now() < next) return;
        next = Clock::now() + std::chrono::milliseconds(100);
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) throw Interrupted{};
      };
      try {
        r = Simulate(*s_, *data, &rec, progress);
      } catch (const Interrupted&) {
        interrupted = true;
      }
    }
    if (interrupted) throw py::error_already_set();
    const auto& rows = rec.rows();
    const std::size_t nc = rec.columns().size(), nr = rows.size();
    py::array_t<double> arr(
        std::vector<py::ssize_t>{static_cast<py::ssize_t>(nc), static_cast<py::ssize_t>(nr)});
    auto a = arr.mutable_unchecked<2>();
    for (std::size_t i = 0; i < nr; ++i)
      for (std::size_t j = 0; j < nc; ++j)
        a(static_cast<py::ssize_t>(j), static_cast<py::ssize_t>(i)) = rows[i][j];
    py::list events;
    for (const auto& e : r.events) events.append(py::make_tuple(e.T, e.what));
    py::dict final_state;
    for (std::size_t k = 0; k < r.final_state.size(); ++k)
      final_state[py::str(s_->state_names()[k])] = r.final_state[k];
    py::dict out;
    out["columns"] = rec.columns();
    out["data"] = arr;
    out["events"] = events;
    out["final_state"] = final_state;
    out["steps"] = r.steps;
    out["T_end"] = r.T_end;
    out["wall_s"] = r.wall_s;
    return out;
  }

 private:
  std::unique_ptr<Scenario> s_;
};

std::unique_ptr<LoadedScenario> Load(const std::string& path, const std::vector<std::string>& overrides,
                                     const std::vector<std::string>& plugin_dirs) {
  std::unique_ptr<Scenario> s;
  {
    py::gil_scoped_release nogil;
    Host& h = TheHost();
    std::unique_lock<std::shared_mutex> lock(h.mutex);
    LoadPluginsLocked(h, plugin_dirs);
    s = Scenario::Load(path, h.host, overrides);
  }
  ReportPluginWarnings();
  return std::make_unique<LoadedScenario>(std::move(s));
}

py::list Plugins(const std::vector<std::string>& plugin_dirs) {
  EnsurePlugins(plugin_dirs);
  Host& h = TheHost();
  app::PluginsResult r;
  {
    py::gil_scoped_release nogil;
    std::shared_lock<std::shared_mutex> lock(h.mutex);
    r = app::Plugins({}, h.host);  // as `helmsman plugins`
  }
  py::list out;
  for (const auto& t : r.types) {
    py::dict d;
    d["interface"] = t.interface_name;
    d["type"] = t.type_name;
    d["library"] = t.library;
    d["summary"] = t.summary;
    out.append(d);
  }
  return out;
}

std::vector<std::string> LoadedPluginDirs() {
  Host& h = TheHost();
  py::gil_scoped_release nogil;
  std::shared_lock<std::shared_mutex> lock(h.mutex);
  return h.dirs;
}

py::array_t<double> Array(const std::vector<double>& v) { return py::array_t<double>(v.size(), v.data()); }

// One standard manoeuvre: {"metrics_json", "imo_json", "track" {name: array}, "hull" {...},
// "approach" {...}, "wall_s"}.
py::dict Manoeuvre(const std::string& hull, const std::string& type, const std::string& side, double dt_T,
                   const std::vector<std::string>& plugin_dirs) {
  EnsurePlugins(plugin_dirs);
  manoeuvre::HullInfo info;
  manoeuvre::ManoeuvreRun run;
  {
    py::gil_scoped_release nogil;
    Host& h = TheHost();
    std::shared_lock<std::shared_mutex> lock(h.mutex);
    info = manoeuvre::ProbeHull(h.host, hull);
    run = manoeuvre::RunManoeuvre(h.host, info, type, dt_T, "", side);
  }
  const manoeuvre::Track& t = run.track;
  std::vector<double> t_s(t.T.size());
  for (std::size_t i = 0; i < t.T.size(); ++i) t_s[i] = t.T[i] * t.time_scale_s;
  py::dict track;
  track["T"] = Array(t.T);
  track["t_s"] = Array(t_s);
  track["x_L"] = Array(t.x);
  track["y_L"] = Array(t.y);
  track["psi_deg"] = Array(t.psi_deg);
  track["u"] = Array(t.u);
  track["v"] = Array(t.v);
  track["r"] = Array(t.r);
  track["rudder_deg"] = Array(t.rudder_deg);
  track["cmd_rudder_deg"] = Array(t.cmd_rudder_deg);
  py::dict hull_info;
  hull_info["name"] = info.name;
  hull_info["path"] = info.path;
  hull_info["rudder_stops_deg"] = info.stops_deg;
  hull_info["rudder_rate_deg_s"] = info.rate_deg_s;
  hull_info["service_speed_u1"] = info.u0;
  hull_info["length_m"] = info.length_m();
  hull_info["speed_m_s"] = info.speed_m_s();
  hull_info["L_over_V_s"] = info.L_over_V_s();
  hull_info["time_scale_s"] = t.time_scale_s;
  py::dict approach;
  approach["mode"] = info.approach_mode;
  approach["rudder_trim_deg"] = info.approach.rudder_deg;
  approach["speed_u1"] = info.approach.u;
  approach["command"] = info.approach.command;
  approach["command_value"] =
      info.approach.command.empty() ? py::object(py::none()) : py::float_(info.approach.command_value);
  approach["residual"] = info.approach.residual;
  py::dict out;
  out["metrics_json"] = run.metrics_json;
  out["imo_json"] = run.imo_json;
  out["track"] = track;
  out["hull"] = hull_info;
  out["approach"] = approach;
  out["wall_s"] = run.wall_s;
  return out;
}

// ---------------------------------------------------------------------------------------
// helmsman optimize OPT.yaml, in memory: the library of tools/optimize (LoadSpec, Objective,
// the optimiser of the file), as the CLI runs it without --out files, checkpoint or restarts.
// Returns {"name", "file", "scenario", "optimizer", "parameters" [{name, lower, upper, start,
// tunable}], "x", "cost", "evaluations", "trials", "code", "termination", "success",
// "history_x" (float64, shape (evaluations, parameters)), "history_cost", "wall_s"}.
py::dict Optimize(const std::string& path, int threads, const std::vector<std::string>& plugin_dirs) {
  EnsurePlugins(plugin_dirs);
  optimize::Spec spec;
  std::string optimizer;
  OptimResult r;
  std::vector<std::vector<double>> hx;
  std::vector<double> hf;
  bool interrupted = false;
  double wall = 0;
  {
    py::gil_scoped_release nogil;
    Host& h = TheHost();
    // exclusive: the objective loads scenarios (which may list `plugins:`)
    std::unique_lock<std::shared_mutex> lock(h.mutex);
    optimize::Loaded L = optimize::LoadSpec(path, h.host);
    optimize::Objective obj(L.spec, h.host);
    if (threads > 0) obj.set_threads(threads);
    OptimProblem p = obj.Problem();
    p.evaluate = [&](const std::vector<std::vector<double>>& xs, std::vector<double>& f) {
      obj.EvaluateBatch(xs, f);
      hx.insert(hx.end(), xs.begin(), xs.end());
      hf.insert(hf.end(), f.begin(), f.end());
      py::gil_scoped_acquire gil;  // Ctrl-C between batches
      if (PyErr_CheckSignals() != 0) throw Interrupted{};
    };
    const auto t0 = std::chrono::steady_clock::now();
    try {
      r = L.optimizer->Minimize(p);
    } catch (const Interrupted&) {
      interrupted = true;
    }
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    spec = L.spec;
    optimizer = L.optimizer->Describe();
  }
  if (interrupted) throw py::error_already_set();
  py::list params;
  for (const auto& q : spec.params) {
    py::dict d;
    d["name"] = q.name;
    d["lower"] = q.lower;
    d["upper"] = q.upper;
    d["start"] = q.start;
    d["tunable"] = q.tunable;
    params.append(d);
  }
  const std::size_t n = hf.size(), m = spec.params.size();
  py::array_t<double> arr(std::vector<py::ssize_t>{static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(m)});
  auto a = arr.mutable_unchecked<2>();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < m && j < hx[i].size(); ++j)
      a(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j)) = hx[i][j];
  py::dict out;
  out["name"] = spec.name;
  out["file"] = spec.file;
  out["scenario"] = spec.scenario_file;
  out["optimizer"] = optimizer;
  out["parameters"] = params;
  out["x"] = Array(r.x);
  out["cost"] = r.f;
  out["evaluations"] = r.evaluations;
  out["trials"] = r.trials;
  out["code"] = r.code;
  out["termination"] = r.reason;
  out["success"] = r.success;
  out["history_x"] = arr;
  out["history_cost"] = Array(hf);
  out["wall_s"] = wall;
  return out;
}

// helmsman sweep SWEEP.yaml --out DIR --threads N: app::Sweep (tools/app/sweep.hpp), the
// same function as the CLI's, writing DIR/results.csv and DIR/summary.json (and resuming from
// DIR/journal). It runs on its own thread while this one looks at Python's signals every
// 0.1 s: Ctrl-C stops the sweep after the running cases (their rows are in the journal) and
// raises KeyboardInterrupt.
// Returns {"name", "file", "out", "cases", "finished", "failed", "resumed"}.
py::dict Sweep(const std::string& path, const std::string& out, int threads,
               const std::vector<std::string>& plugin_dirs) {
  EnsurePlugins(plugin_dirs);
  static std::atomic<int> calls{0};
  app::SweepOptions o;
  o.file = path;
  o.out = out;
  o.threads = threads;
  o.writer = "python-" + std::to_string(::getpid()) + "-" + std::to_string(calls++);
  std::atomic<bool> stop{false}, running{true};
  o.stop = [&]() { return stop.load(); };
  bool interrupted = false;
  app::SweepResult r;
  {
    py::gil_scoped_release nogil;
    Host& h = TheHost();
    std::unique_lock<std::shared_mutex> lock(h.mutex);  // cases load scenarios
    std::exception_ptr error;
    std::thread worker([&]() {
      try {
        r = app::Sweep(o, h.host);
      } catch (...) {
        error = std::current_exception();
      }
      running = false;
    });
    while (running.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      py::gil_scoped_acquire gil;
      if (!interrupted && PyErr_CheckSignals() != 0) {
        interrupted = true;
        stop = true;
      }
    }
    worker.join();
    if (error && !interrupted) std::rethrow_exception(error);
  }
  if (interrupted) throw py::error_already_set();
  py::dict d;
  d["name"] = r.name;
  d["file"] = path;
  d["out"] = out;
  d["cases"] = r.cases;
  d["finished"] = r.finished;
  d["failed"] = r.failed;
  d["resumed"] = r.already_done;
  return d;
}

}  // namespace

PYBIND11_MODULE(_helmsman, m) {
  m.doc() = "C++ part of the helmsman package; use `import helmsman` (python/README.md).";
  RegisterErrors(m);

  py::class_<LoadedScenario>(m, "LoadedScenario", "A loaded scenario (immutable); see helmsman.Scenario.")
      .def_property_readonly("name", [](const LoadedScenario& s) { return s.get().name(); })
      .def_property_readonly("description", [](const LoadedScenario& s) { return s.get().description(); })
      .def_property_readonly("file", [](const LoadedScenario& s) { return s.get().file(); })
      .def_property_readonly("state_names", [](const LoadedScenario& s) { return s.get().state_names(); })
      .def_property_readonly("columns", [](const LoadedScenario& s) { return RecordColumns(s.get()); })
      .def_property_readonly("time_scale_s", [](const LoadedScenario& s) { return s.get().time_scale_s(); })
      .def_property_readonly("length_ft", [](const LoadedScenario& s) { return s.get().length_ft(); })
      .def_property_readonly("integrator",
                             [](const LoadedScenario& s) { return s.get().integrator().scheme; })
      .def_property_readonly("dt_T", [](const LoadedScenario& s) { return s.get().integrator().dt_T; })
      .def_property_readonly("t_end_T", [](const LoadedScenario& s) { return s.get().integrator().t_end_T; })
      .def_property_readonly("vessels", &LoadedScenario::Vessels)
      .def("run", &LoadedScenario::Run, "Runs once (GIL released); returns the raw result dict.");

  m.def("load", &Load, py::arg("path"), py::arg("overrides"), py::arg("plugin_dirs"),
        "Loads a scenario file with 'key=value' overrides (GIL released).");
  m.def("plugins", &Plugins, py::arg("plugin_dirs"),
        "The registry entries (interface, type, library, summary).");
  m.def("loaded_plugin_dirs", &LoadedPluginDirs, "The plugin directories loaded so far, in order.");
  m.def("default_plugin_dir", &DefaultPluginDir, "The plugin directory this module loads first.");
  m.def("manoeuvre_types", &manoeuvre::ManoeuvreTypes, "The standard manoeuvre types.");
  m.def("manoeuvre", &Manoeuvre, py::arg("hull"), py::arg("type"), py::arg("side"), py::arg("dt_T"),
        py::arg("plugin_dirs"), "Runs one standard manoeuvre (GIL released); returns the raw result dict.");
  m.def("optimize", &Optimize, py::arg("path"), py::arg("threads"), py::arg("plugin_dirs"),
        "Runs the optimiser of an optimisation file (GIL released); returns the raw result dict.");
  m.def("sweep", &Sweep, py::arg("path"), py::arg("out"), py::arg("threads"), py::arg("plugin_dirs"),
        "Runs a sweep into the directory out (GIL released); returns the raw result dict.");
}
