// GuidanceLaw `python`: a guidance law written in Python (README.md beside this file). This is
// the library that embeds the interpreter, libhelmsman_guidance_python_impl.so: the plugin
// (plugin.cpp) loads it, and with it libpython, on the first `type: python` law, so that a
// process without one does not pay for loading Python.
//
//   guidance:
//     - {type: python, vessel: ship, period_T: 0.04, module: heading_law, class: HeadingPID,
//        path: ., commands: [rudder_deg], params: {Kp: 1.0, ...}}
//
// At load the module is imported (from `path:`, relative to the scenario file, default the
// scenario's directory), the class is checked and constructed once as a check. Every run
// constructs its own instance, `cls(params, info)`, with a deep copy of `params:`: the
// instance is the run's memory, so one loaded scenario can run in several threads at once.
// Every sample calls `instance.update(ctx)` with the context a C++ law gets (time, the
// measurements, the world view, the commands) and writes the returned {command: value}.
//
// The interpreter: inside a Python process (the helmsman package) the running interpreter
// is used; otherwise (the CLI) this library starts one (without signal handlers, so Ctrl-C
// stays the CLI's) and releases its GIL at once. Every call into Python takes the GIL
// (PyGILState_Ensure), from whatever thread the run is on: runs release the GIL in the
// helmsman package, and the optimiser and sweep threads are not Python threads.
#include <pybind11/embed.h>
#include <pybind11/stl.h>

#include <boost/filesystem.hpp>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "helmsman/config.hpp"
#include "helmsman/errors.hpp"
#include "helmsman/plugin.hpp"

namespace helmsman::guidance_python {
namespace {

namespace py = pybind11;
namespace fs = boost::filesystem;

// Holds the GIL for its scope; works on any thread, also when the GIL is held already.
class Gil {
 public:
  Gil() : state_(PyGILState_Ensure()) {}
  ~Gil() { PyGILState_Release(state_); }
  Gil(const Gil&) = delete;
  Gil& operator=(const Gil&) = delete;

 private:
  PyGILState_STATE state_;
};

void FlushPython() {
  if (!Py_IsInitialized()) return;
  Gil gil;
  for (const char* name : {"stdout", "stderr"}) {
    PyObject* f = PySys_GetObject(name);  // borrowed
    if (f && f != Py_None) {
      PyObject* r = PyObject_CallMethod(f, "flush", nullptr);
      Py_XDECREF(r);
    }
  }
  PyErr_Clear();
}

// Starts the interpreter once, unless the process runs one already (the helmsman package).
void EnsureInterpreter() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (Py_IsInitialized()) return;
    py::initialize_interpreter(/*init_signal_handlers=*/false, 0, nullptr, /*add_program_dir_to_path=*/false);
    PyEval_SaveThread();  // release the GIL: every use takes it with Gil
    // The interpreter is never finalised (a plugin is never unloaded); what a law printed is
    // flushed at exit.
    std::atexit(FlushPython);
  });
}

// A Python exception (the GIL held) as text: the traceback module's format, without the
// last newline.
std::string Traceback(py::error_already_set& e) {
  try {
    py::list lines =
        py::module_::import("traceback").attr("format_exception")(e.type(), e.value(), e.trace());
    std::string out;
    for (const auto& l : lines) out += l.cast<std::string>();
    while (!out.empty() && out.back() == '\n') out.pop_back();
    return out;
  } catch (const std::exception&) {
    return e.what();
  }
}

// The exception's last line, "ValueError: bad gain".
std::string LastLine(const std::string& tb) {
  const std::size_t p = tb.rfind('\n');
  return p == std::string::npos ? tb : tb.substr(p + 1);
}

// A YAML value as a Python object: maps as dicts, lists as lists, quoted scalars as str, plain
// scalars as bool (true/false), None (null, ~, empty), int, float or str (YAML 1.2 core schema).
py::object FromYaml(const YAML::Node& n) {
  if (!n || n.IsNull()) return py::none();
  if (n.IsMap()) {
    py::dict d;
    for (auto it = n.begin(); it != n.end(); ++it) d[py::str(it->first.Scalar())] = FromYaml(it->second);
    return std::move(d);
  }
  if (n.IsSequence()) {
    py::list l;
    for (const auto& it : n) l.append(FromYaml(it));
    return std::move(l);
  }
  const std::string s = n.Scalar();
  if (n.Tag() == "!") return py::str(s);  // quoted: always a string
  if (s == "true" || s == "True" || s == "TRUE") return py::bool_(true);
  if (s == "false" || s == "False" || s == "FALSE") return py::bool_(false);
  if (s == "null" || s == "Null" || s == "NULL" || s == "~" || s.empty()) return py::none();
  if (s.find_first_not_of("+-0123456789") == std::string::npos) {
    try {
      return py::int_(py::str(s));
    } catch (py::error_already_set&) {
    }
  }
  if (s == ".inf" || s == "+.inf" || s == ".Inf") return py::float_(INFINITY);
  if (s == "-.inf" || s == "-.Inf") return py::float_(-INFINITY);
  if (s == ".nan" || s == ".NaN") return py::float_(NAN);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end && *end == '\0' && s.find_first_of("0123456789") != std::string::npos &&
      s.find_first_of("xXpP") == std::string::npos)
    return py::float_(v);
  return py::str(s);
}

// One run's instance of the law's class; the GIL is taken to drop it.
struct Memory : RunMemory {
  py::object instance, update, record;
  ~Memory() override {
    if (!Py_IsInitialized()) {  // after the interpreter: leak rather than touch it
      instance.release();
      update.release();
      record.release();
      return;
    }
    Gil gil;
    instance = py::object();
    update = py::object();
    record = py::object();
  }
};

class PythonLaw : public GuidanceLaw {
 public:
  struct Params {
    std::string module, cls, id;
    std::vector<CommandPort> commands;
    std::vector<std::string> columns;
    std::string where, key;  // the `class:` node: "file:line:col", "guidance[i].class"
    double time_scale_s = 1;
  };
  // With the GIL held.
  PythonLaw(Params p, py::object cls, py::object params, py::object info)
      : p_(std::move(p)),
        cls_(std::move(cls)),
        params_(std::move(params)),
        info_(std::move(info)),
        deepcopy_(py::module_::import("copy").attr("deepcopy")),
        namespace_(py::module_::import("types").attr("SimpleNamespace")) {}
  ~PythonLaw() override {
    if (!Py_IsInitialized()) {
      cls_.release();
      params_.release();
      info_.release();
      deepcopy_.release();
      return;
    }
    Gil gil;
    cls_ = params_ = info_ = deepcopy_ = py::object();
  }

  std::vector<ChannelSpec> CommandsWritten() const override {
    std::vector<ChannelSpec> out;
    for (const auto& c : p_.commands) out.push_back(c.Spec());
    return out;
  }
  void Connect(const ChannelMap& m) override {
    for (auto& c : p_.commands) c.Connect(m);
  }

  // A new instance of the class for the run: cls(deep copy of params, info).
  std::unique_ptr<RunMemory> AllocateMemory() const override {
    auto m = std::make_unique<Memory>();
    Gil gil;
    try {
      NewInstance(*m);
    } catch (py::error_already_set& e) {
      ThrowError(e, "constructing " + Name() + "(params, info) raised " + LastLine(Traceback(e)));
    }
    return m;
  }

  void Update(const GuidanceContext& c, RunMemory* mem, Commands& out) const override {
    auto& m = *static_cast<Memory*>(mem);
    Gil gil;
    py::object ret;
    try {
      ret = m.update(Context(c, out));
    } catch (py::error_already_set& e) {
      ThrowError(e, Name() + ".update(ctx) raised " + LastLine(Traceback(e)) + " at T = " + Num(c.T) +
                        " (t = " + Num(c.T * p_.time_scale_s) + " s)");
    }
    if (ret.is_none()) return;  // no change: every command keeps its held value
    if (!py::isinstance<py::dict>(ret))
      throw ConfigError(Prefix() + Name() + ".update(ctx) returned a " +
                        std::string(py::str(py::type::handle_of(ret).attr("__name__"))) +
                        " at T = " + Num(c.T) +
                        "; return a dict {command: value} of the commands listed in `commands:` (" +
                        CommandList() + "), or None to keep them");
    for (const auto& kv : py::reinterpret_borrow<py::dict>(ret)) {
      const std::string name =
          py::isinstance<py::str>(kv.first) ? kv.first.cast<std::string>() : std::string(py::repr(kv.first));
      const CommandPort* port = nullptr;
      for (const auto& p : p_.commands)
        if (p.name == name) port = &p;
      if (!port)
        throw ConfigError(Prefix() + Name() + ".update(ctx) returned command '" + name +
                          "' at T = " + Num(c.T) +
                          ", which is not in its `commands:`; commands it may write: " + CommandList());
      const double v = Number(kv.second, "update(ctx) returned " + name, c.T);
      if (!std::isfinite(v))
        throw NumericalError(Prefix() + Name() + ".update(ctx) returned " + name + " = " + Num(v) +
                             " at T = " + Num(c.T) + "; a command must be finite");
      out[port->slot] = v;
    }
  }

  Columns RecordColumns() const override { return {p_.columns}; }
  void Record(const RunMemory* mem, double* out) const override {
    if (p_.columns.empty()) return;
    const auto& m = *static_cast<const Memory*>(mem);
    Gil gil;
    py::object ret;
    try {
      ret = m.record();
    } catch (py::error_already_set& e) {
      ThrowError(e, Name() + ".record() raised " + LastLine(Traceback(e)));
    }
    const std::string want =
        "return a sequence of " + std::to_string(p_.columns.size()) + " numbers, one per name in `columns`";
    if (!py::isinstance<py::sequence>(ret) || py::isinstance<py::str>(ret) ||
        py::len(ret) != p_.columns.size())
      throw ConfigError(Prefix() + Name() + ".record() returned " + std::string(py::repr(ret)) + "; " + want);
    auto seq = py::reinterpret_borrow<py::sequence>(ret);
    for (std::size_t i = 0; i < p_.columns.size(); ++i)
      out[i] = Number(seq[i], "record() returned " + p_.columns[i], NAN);
  }

  // With the GIL held: a new instance into m (raises the Python error).
  void NewInstance(Memory& m) const {
    m.instance = cls_(deepcopy_(params_), info_);
    m.update = m.instance.attr("update");
    if (!p_.columns.empty()) m.record = m.instance.attr("record");
  }
  std::string Name() const { return "python law " + p_.module + "." + p_.cls; }

 private:
  static std::string Num(double v) {
    std::ostringstream os;
    os.precision(10);
    os << v;
    return os.str();
  }
  std::string Prefix() const { return p_.where + ": error: " + p_.key + ": "; }
  std::string CommandList() const {
    std::string s;
    for (const auto& c : p_.commands) s += (s.empty() ? "" : ", ") + c.name;
    return s;
  }
  // A Python exception as a helmsman error at the `class:` key, with the traceback:
  // ArithmeticError (ZeroDivisionError, OverflowError, FloatingPointError) is a
  // NumericalError, any other exception a ConfigError (the law's code is part of the input).
  [[noreturn]] void ThrowError(py::error_already_set& e, const std::string& what) const {
    const std::string msg = Prefix() + what + "; fix the law's code\n" + Traceback(e);
    if (e.matches(PyExc_ArithmeticError)) throw NumericalError(msg);
    throw ConfigError(msg);
  }
  // A returned value as a double (int, float, numpy scalars: anything with __float__).
  double Number(const py::handle& v, const std::string& what, double T) const {
    if (!py::isinstance<py::bool_>(v) && !py::isinstance<py::str>(v)) {
      const double d = PyFloat_AsDouble(v.ptr());
      if (!(d == -1.0 && PyErr_Occurred())) return d;
      PyErr_Clear();
    }
    throw ConfigError(Prefix() + Name() + "." + what + " = " + std::string(py::repr(v)) +
                      (std::isnan(T) ? std::string() : " at T = " + Num(T)) +
                      "; give a number (int or float)");
  }

  // The context of one sample (the GIL held): what GuidanceContext holds, in Python, and the
  // held values of the commands the law writes.
  py::object Context(const GuidanceContext& c, const Commands& held) const {
    const WorldView& w = c.world;
    py::list vessels;
    for (std::size_t i = 0; i < w.vessels.size(); ++i) {
      const Kinematics& k = w.vessels[i].kin;
      vessels.append(namespace_(py::arg("name") = w.names[i], py::arg("x") = k.x, py::arg("y") = k.y,
                                py::arg("psi") = k.psi, py::arg("u") = k.u, py::arg("v") = k.v,
                                py::arg("r") = k.r));
    }
    py::dict measurements;
    for (std::size_t j = 0; j < c.channels.size() && j < c.measurements.size(); ++j)
      measurements[py::str(c.channels[j])] = c.measurements[j];
    py::dict commands;
    for (const auto& q : p_.commands) commands[py::str(q.name)] = held[q.slot];
    return namespace_(py::arg("T") = c.T, py::arg("t_s") = c.T * p_.time_scale_s,
                      py::arg("vessel") = w.names[c.controlled], py::arg("own") = vessels[c.controlled],
                      py::arg("vessels") = vessels, py::arg("measurements") = measurements,
                      py::arg("commands") = commands);
  }

  Params p_;
  py::object cls_, params_, info_, deepcopy_, namespace_;  // touched only with the GIL held
};

std::unique_ptr<GuidanceLaw> Make(const ConfigNode& c, const BuildContext& ctx) {
  PythonLaw::Params p;
  p.id = c.Optional<std::string>("id", "python");
  const ConfigNode module_node = c.Child("module"), class_node = c.Child("class");
  p.module = module_node.As<std::string>();
  p.cls = class_node.As<std::string>();
  p.where = class_node.Where();
  p.key = class_node.key_path();
  p.time_scale_s = ctx.time_scale_s;
  // path: the module's directory, relative to the scenario file (default: its directory)
  fs::path dir_path = c.Dir();
  if (c.Has("path")) {
    const fs::path given = c.Child("path").As<std::string>();
    dir_path = given.is_absolute() ? given : fs::path(c.Dir()) / given;
  }
  const std::string dir = fs::absolute(dir_path).lexically_normal().string();
  if (!fs::is_directory(dir))
    (c.Has("path") ? c.Child("path") : c)
        .Fail("'" + dir + "' is not a directory",
              "the directory of the module, relative to the scenario file");
  const ConfigNode cmds = c.Child("commands");
  for (const auto& it : cmds.Items()) {
    const std::string name = it.As<std::string>();
    for (const auto& q : p.commands)
      if (q.name == name) it.Fail("command '" + name + "' is listed twice", "list each command once");
    p.commands.push_back({name, ""});
  }
  if (p.commands.empty()) cmds.Fail("is empty", "list the commands the law writes, e.g. [rudder_deg]");
  const ConfigNode params_node = c.OptionalChild("params");
  if (!params_node.IsNull() && !params_node.IsMap())
    params_node.Fail("must be a map", "e.g. {Kp: 1.0, Kd_s: 10}");
  params_node.MarkAllUsed();
  // the sample period, for info (the loader checks period_T / period_s itself)
  const double period_s = c.Has("period_s")
                              ? c.Number("period_s")
                              : c.Number("period_T", ctx.dt_T, 1e-12, INFINITY) * ctx.time_scale_s;

  EnsureInterpreter();
  Gil gil;
  auto fail = [&](const ConfigNode& at, py::error_already_set& e, const std::string& what) {
    const std::string tb = Traceback(e);
    at.Fail(what + " (" + LastLine(tb) + ")", "fix the module\n" + tb);
  };
  py::object cls, params, info;
  try {
    // the module's directory first on sys.path (once)
    py::list sys_path = py::module_::import("sys").attr("path");
    bool present = false;
    for (const auto& d : sys_path)
      present = present || (py::isinstance<py::str>(d) && d.cast<std::string>() == dir);
    if (!present) sys_path.insert(0, dir);
  } catch (py::error_already_set& e) {
    fail(c, e, "cannot set up sys.path");
  }
  py::object mod;
  try {
    mod = py::module_::import("importlib").attr("import_module")(p.module);
  } catch (py::error_already_set& e) {
    fail(module_node, e,
         "cannot import Python module '" + p.module + "' (searched " + dir + " and sys.path)");
  }
  if (!py::hasattr(mod, p.cls.c_str())) {
    std::string classes;
    for (const auto& kv : py::reinterpret_borrow<py::dict>(mod.attr("__dict__")))
      if (PyType_Check(kv.second.ptr()) && !kv.first.cast<std::string>().empty() &&
          kv.first.cast<std::string>()[0] != '_')
        classes += (classes.empty() ? "" : ", ") + kv.first.cast<std::string>();
    class_node.Fail("module '" + p.module + "' (" + std::string(py::str(mod.attr("__file__"))) +
                        ") has no class '" + p.cls + "'",
                    "classes in it: " + (classes.empty() ? std::string("(none)") : classes));
  }
  cls = mod.attr(p.cls.c_str());
  if (!PyType_Check(cls.ptr()) || !py::hasattr(cls, "update") || !PyCallable_Check(cls.attr("update").ptr()))
    class_node.Fail("'" + p.module + "." + p.cls + "' is not a class with a method update(self, ctx)",
                    "a class with __init__(self, params, info) and update(self, ctx) -> {command: value}");
  if (py::hasattr(cls, "columns")) {
    try {
      for (const auto& n : py::reinterpret_borrow<py::iterable>(cls.attr("columns")))
        p.columns.push_back(n.cast<std::string>());
    } catch (const std::exception&) {
      class_node.Fail("'" + p.module + "." + p.cls + ".columns' is not a list of names",
                      "columns = (\"error_deg\", ...), recorded as <id>.<name>");
    }
    if (!py::hasattr(cls, "record"))
      class_node.Fail("'" + p.module + "." + p.cls + "' has `columns` but no method record(self)",
                      "record(self) returns one number per name in columns");
  }
  params = FromYaml(params_node.yaml());
  if (params.is_none()) params = py::dict();
  py::dict d;
  d["id"] = p.id;
  d["vessel"] = ctx.vessel;
  d["vessel_index"] = ctx.vessel_index;
  d["vessel_names"] = ctx.vessel_names;
  d["time_scale_s"] = ctx.time_scale_s;
  d["length_ft"] = ctx.length_ft;
  d["dt_T"] = ctx.dt_T;
  d["period_s"] = period_s;
  d["period_T"] = period_s / ctx.time_scale_s;
  std::vector<std::string> names;
  for (const auto& q : p.commands) names.push_back(q.name);
  d["commands"] = names;
  d["channels"] = ctx.sensor_channels ? *ctx.sensor_channels : std::vector<std::string>{};
  d["scenario_file"] = c.file();
  info = d;
  auto law = std::make_unique<PythonLaw>(p, cls, params, info);
  // one instance now, so that a constructor that fails is an error at load
  Memory probe;
  try {
    law->NewInstance(probe);
  } catch (py::error_already_set& e) {
    const std::string tb = Traceback(e);
    class_node.Fail("constructing " + law->Name() + "(params, info) raised " + LastLine(tb),
                    "fix the class or its params:\n" + tb);
  }
  return law;
}

}  // namespace
}  // namespace helmsman::guidance_python

// The entry point the plugin (plugin.cpp) looks up after loading this library: the factory of
// `type: python`, as a raw pointer (owned by the caller).
extern "C" __attribute__((visibility("default"))) helmsman::GuidanceLaw* helmsman_guidance_python_make(
    const helmsman::ConfigNode* c, const helmsman::BuildContext* ctx) {
  return helmsman::guidance_python::Make(*c, *ctx).release();
}
