// The checks of the conformance suite (conformance.hpp, README.md).
#include "conformance.hpp"

#include <boost/filesystem.hpp>
#include <cctype>
#include <cmath>
#include <cstring>
#include <exception>
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>

#include "helmsman/output.hpp"
#include "helmsman/simulator.hpp"

namespace helmsman_conformance {

using namespace helmsman;
namespace fs = boost::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The run every minimal configuration gets unless it gives its own `time:` -- 100 RK4 steps
// of 0.04 T, long enough for every component to act (guidance samples, events, memories).
const char* const kDefaultTime = "{integrator: rk4, dt_T: 0.04, t_end_T: 4.0}";

bool IsOptimizer(const TypeRef& t) { return t.interface_name == "Optimizer"; }

// How many components of the type the scenario has.
std::size_t Uses(const Scenario& s, const TypeRef& t) {
  std::size_t n = 0;
  const std::string& i = t.interface_name;
  for (const auto& v : s.vessels()) {
    if (i == "Hull") n += v.hull_type == t.type_name;
    for (const auto& a : v.actuators) n += i == "Actuator" && a.type == t.type_name;
    for (const auto& f : v.forces) n += i == "ForceModel" && f.type == t.type_name;
    for (const auto& sn : v.sensors) n += i == "Sensor" && sn.type == t.type_name;
  }
  for (const auto& in : s.interactions()) n += i == "InteractionModel" && in.type == t.type_name;
  for (const auto& g : s.guidance()) n += i == "GuidanceLaw" && g.type == t.type_name;
  for (const auto& e : s.events()) n += i == "Event" && e.type == t.type_name;
  for (const auto& m : s.monitors()) n += i == "Monitor" && m.type == t.type_name;
  return n;
}

// The small problem every optimiser is given: a shifted quadratic bowl in a box.
OptimProblem Bowl() {
  OptimProblem p;
  p.names = {"a", "b"};
  p.lower = {-1.0, -1.0};
  p.upper = {1.0, 1.0};
  p.start = {0.5, 0.5};
  p.evaluate = [](const std::vector<std::vector<double>>& x, std::vector<double>& f) {
    f.resize(x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
      f[i] = (x[i][0] - 0.3) * (x[i][0] - 0.3) + 2.0 * (x[i][1] + 0.2) * (x[i][1] + 0.2);
  };
  p.budget.max_evaluations = 300;
  return p;
}

// Every state moved by 5 % of (1 + |x|), alternating in sign: away from rest in every
// coordinate (u = 1 becomes 0.9, v and r 0 become -/+0.05, a rudder angle 0.05 deg...).
std::vector<double> Perturbed(const std::vector<double>& x) {
  std::vector<double> p = x;
  for (std::size_t k = 0; k < p.size(); ++k) p[k] += (k % 2 ? -0.05 : 0.05) * (1.0 + std::fabs(p[k]));
  return p;
}

// One whole run: the recorded rows, the final state and the events.
struct Run {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::vector<double> final_state;
  std::vector<std::string> events;
  std::string error;  // the run's exception, if any
};

Run RunOnce(const Scenario& s) {
  Run r;
  try {
    auto d = s.AllocateData();
    MemoryRecorder rec;
    const RunResult res = Simulate(s, *d, &rec);
    r.columns = rec.columns();
    r.rows = rec.rows();
    r.final_state = res.final_state;
    for (const auto& e : res.events) {
      std::ostringstream os;
      os.precision(17);
      os << e.T << " " << e.what;
      r.events.push_back(os.str());
    }
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

// Every string value that names an existing file or directory relative to `dir` (a hull
// file, a plugin's data or module directory), made absolute; other values stay as they are.
void AbsolutePaths(YAML::Node n, const fs::path& dir) {
  if (n.IsMap()) {
    for (auto it = n.begin(); it != n.end(); ++it)
      if (it->first.as<std::string>() != "type") AbsolutePaths(it->second, dir);
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) AbsolutePaths(n[i], dir);
  } else if (n.IsScalar()) {
    const fs::path p(n.as<std::string>());
    boost::system::error_code ec;
    if (!p.empty() && p.is_relative() && fs::exists(dir / p, ec)) n = (dir / p).lexically_normal().string();
  }
}

bool SameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

std::string Num(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

// "" if b is bitwise a, else where they first differ.
std::string Compare(const Run& a, const Run& b, const std::string& what) {
  if (!a.error.empty()) return "the run failed: " + a.error;
  if (!b.error.empty()) return what + " failed: " + b.error;
  if (a.rows.size() != b.rows.size())
    return what + " recorded " + std::to_string(b.rows.size()) + " rows, the first " +
           std::to_string(a.rows.size());
  for (std::size_t r = 0; r < a.rows.size(); ++r) {
    if (SameBits(a.rows[r], b.rows[r])) continue;
    for (std::size_t c = 0; c < a.rows[r].size(); ++c)
      if (std::memcmp(&a.rows[r][c], &b.rows[r][c], sizeof(double)) != 0)
        return what + " differs at row " + std::to_string(r) + " (T = " + Num(a.rows[r][1]) + "), column '" +
               a.columns[c] + "': " + Num(b.rows[r][c]) + " instead of " + Num(a.rows[r][c]);
  }
  if (!SameBits(a.final_state, b.final_state)) return what + " differs in the final state";
  if (a.events != b.events) return what + " records other events";
  return "";
}

struct Opt {
  OptimResult r;
  std::string error;
};
Opt MinimizeOnce(const Optimizer& o) {
  Opt out;
  try {
    out.r = o.Minimize(Bowl());
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}
std::string CompareOpt(const Opt& a, const Opt& b, const std::string& what) {
  if (!a.error.empty()) return "Minimize failed: " + a.error;
  if (!b.error.empty()) return what + " failed: " + b.error;
  if (!SameBits(a.r.x, b.r.x) || std::memcmp(&a.r.f, &b.r.f, sizeof(double)) != 0 ||
      a.r.evaluations != b.r.evaluations)
    return what + " differs: f " + Num(b.r.f) + " after " + std::to_string(b.r.evaluations) +
           " evaluations instead of " + Num(a.r.f) + " after " + std::to_string(a.r.evaluations);
  return "";
}

// "" if f throws a NumericalError naming the component (c.Describe()) and `input`; else why not.
template <class F>
std::string ExpectNamed(F f, const CheckContext& c, const std::string& input, const std::string& injected) {
  try {
    f();
  } catch (const NumericalError& e) {
    const std::string m = e.what();
    if (m.find(c.Describe()) == std::string::npos || m.find(input) == std::string::npos)
      return injected + ": the error does not name '" + c.Describe() + "' and " + input + ": " + m;
    return "";
  } catch (const std::exception& e) {
    return injected + ": " + e.what() + " instead of a NumericalError naming " + c.Describe();
  }
  return injected + ": no error from the checked entry point of " + c.Describe();
}

// A NaN command: either a NumericalError naming the component and the command, or finite
// outputs (the component treats NaN as unset, ChannelSpec).
template <class F>
std::string ExpectNamedOrFinite(F f, const CheckContext& c, const std::string& command) {
  try {
    f();
  } catch (const NumericalError& e) {
    const std::string m = e.what();
    if (m.find(c.Describe()) == std::string::npos || m.find("command '" + command + "'") == std::string::npos)
      return "NaN command '" + command + "': the error does not name " + c.Describe() +
             " and the command: " + m;
  } catch (const std::exception& e) {
    return "NaN command '" + command + "': " + e.what() + " instead of a NumericalError or finite outputs";
  }
  return "";
}

// An actuator that declares ReadsKinematics() false: its outputs and derivatives with every
// kinematic quantity NaN are bitwise those with the vessel's kinematics at rest (any
// arithmetic on a NaN gives NaN), or why not.
std::string KinematicsUnread(const Actuator& a, const CheckContext& c, const double* x, std::size_t n,
                             RunMemory* mem, const Commands& cmd, const Kinematics& kin,
                             const VesselSignals& sig) {
  const Kinematics nan_kin{kNaN, kNaN, kNaN, kNaN, kNaN, kNaN};
  VesselSignals s1 = sig, s2 = sig;
  std::vector<double> d1(n, 0.0), d2(n, 0.0);
  try {
    const ActuatorIO real{1.0, x, mem, cmd, kin}, nan{1.0, x, mem, cmd, nan_kin};
    a.Outputs(real, s1);
    a.Derivatives(real, s1, d1.data());
    a.Outputs(nan, s2);
    a.Derivatives(nan, s2, d2.data());
  } catch (const std::exception& e) {
    return c.Describe() + " declares ReadsKinematics() false; with NaN kinematics: " + e.what();
  }
  const bool same_signals =
      s1.v.size() == s2.v.size() && SameBits(s1.v, s2.v) && std::memcmp(&s1.X, &s2.X, sizeof(double)) == 0 &&
      std::memcmp(&s1.Y, &s2.Y, sizeof(double)) == 0 && std::memcmp(&s1.N, &s2.N, sizeof(double)) == 0 &&
      std::memcmp(&s1.K, &s2.K, sizeof(double)) == 0;
  if (!same_signals || !SameBits(d1, d2))
    return c.Describe() + " declares ReadsKinematics() false, but its " +
           (same_signals ? "derivatives" : "outputs") + " change when its kinematics are NaN";
  return "";
}

// An actuator that declares AssignsSignals(): its outputs with every signal it writes NaN
// beforehand are bitwise those with the signals as they are (an output that adds to its
// signal, or leaves it alone on some calls, keeps the NaN), or why not.
std::string SignalsAssigned(const Actuator& a, const CheckContext& c, const ActuatorIO& io,
                            const std::vector<std::pair<std::size_t, std::string>>& written,
                            const VesselSignals& sig) {
  VesselSignals s1 = sig, s2 = sig;
  for (const auto& w : written) s2.v[w.first] = kNaN;
  try {
    a.Outputs(io, s1);
    a.Outputs(io, s2);
  } catch (const std::exception& e) {
    return c.Describe() + " declares AssignsSignals(); with its signals NaN beforehand: " + e.what();
  }
  for (const auto& w : written) {
    const std::size_t k = w.first;
    if (std::memcmp(&s1.v[k], &s2.v[k], sizeof(double)) != 0)
      return c.Describe() + " declares AssignsSignals(), but its signal '" + w.second +
             "' depends on what it held before Outputs(): " + FormatNumber(s2.v[k]) +
             " with NaN beforehand, " + FormatNumber(s1.v[k]) + " without";
  }
  return "";
}

WorldView WithNanSpeed(const WorldView& w, std::size_t vessel) {
  WorldView out = w;
  out.vessels[vessel].kin.u = kNaN;
  return out;
}

std::string Join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v)
    if (!s.empty()) out += (out.empty() ? "" : "; ") + s;
  return out;
}

}  // namespace

std::string TypeRef::Describe() const {
  return interface_name + " " + type_name + " (" + fs::path(library).filename().string() + ")";
}

std::vector<TypeRef> TypesOf(const Registry& r) {
  std::vector<TypeRef> out;
  for (const auto& e : r.entries()) out.push_back({e.interface_name, e.type_name, e.library});
  return out;
}

std::string ConformanceFileOf(const TypeRef& t, const std::string& source_dir) {
  const fs::path src(source_dir);
  if (t.library == "built-in") return (src / "tests/conformance/builtins.yaml").string();
  std::string name = fs::path(t.library).filename().string();
  const std::string prefix = "libhelmsman_plugin_", suffix = ".so";
  if (name.rfind(prefix, 0) == 0) name = name.substr(prefix.size());
  if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
    name.resize(name.size() - suffix.size());
  for (const char* root : {"plugins", "tests/conformance"}) {
    const fs::path f = src / root / name / "conformance.yaml";
    if (fs::exists(f)) return f.string();
  }
  return "";
}

std::string Build(const TypeRef& t, const std::string& source_dir, PluginHost& host,
                  const std::string& work_dir, Subject& out) {
  out.ref = t;
  out.file = ConformanceFileOf(t, source_dir);
  if (out.file.empty())
    return t.Describe() +
           " has no minimal configuration: add plugins/<plugin>/conformance.yaml with an entry '" +
           t.type_name + "' (tests/conformance/README.md)";
  try {
    const ConfigNode root = ConfigNode::LoadFile(out.file);
    if (!root.IsMap() || !root.Has(t.type_name))
      return t.Describe() + " has no minimal configuration: " + out.file + " has no entry '" + t.type_name +
             "' (tests/conformance/README.md)";
    const ConfigNode entry = root.Child(t.type_name);
    if (IsOptimizer(t)) {
      const ConfigNode o = entry.Child("optimizer");
      if (o.Require<std::string>("type") != t.type_name)
        o.Child("type").Fail("the minimal configuration of " + t.type_name + " builds another type",
                             "type: " + t.type_name);
      if (entry.Has("refused")) {
        out.refused = entry.Require<std::string>("refused");
        try {
          host.registry().Get<Optimizer>(t.type_name, o.Child("type"))(o, BuildContext{});
        } catch (const ConfigError& e) {
          if (std::string(e.what()).find(out.refused) != std::string::npos) return "";
          return t.Describe() + ": refused with '" + e.what() + "', not with '" + out.refused + "'";
        }
        return t.Describe() + ": built, but its minimal configuration says it is refused ('" + out.refused +
               "')";
      }
      out.optimizer = host.registry().Get<Optimizer>(t.type_name, o.Child("type"))(o, BuildContext{});
      o.CheckAllKeysUsed();
      return out.optimizer ? "" : t.Describe() + ": the factory returned nothing";
    }
    // A scenario: the entry, with a name, a default run length and its paths made absolute
    // (they are written relative to the conformance.yaml; the scenario is written elsewhere).
    YAML::Node doc = YAML::Clone(entry.yaml());
    if (!doc.IsMap())
      entry.Fail("a minimal configuration is a scenario fragment (a map)", "vessels:, guidance:, ...");
    doc["scenario"] = "conformance";
    if (!doc["time"]) doc["time"] = YAML::Load(kDefaultTime);
    AbsolutePaths(doc, fs::path(out.file).parent_path());
    YAML::Emitter em;
    em << doc;
    std::string name = t.type_name;
    for (char& c : name)
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    const std::string path = (fs::path(work_dir) / (t.interface_name + "_" + name + ".yaml")).string();
    {
      std::ofstream f(path);
      f << "# the minimal configuration of " << t.type_name << " from " << out.file << "\n"
        << em.c_str() << "\n";
    }
    out.scenario = Scenario::Load(path, host);
  } catch (const Error& e) {
    return t.Describe() + ": its minimal configuration (" + out.file + ") does not build: " + e.what();
  }
  if (Uses(*out.scenario, t) == 0)
    return t.Describe() + ": its minimal configuration in " + out.file + " does not use it";
  return "";
}

std::string FiniteDerivatives(const Subject& s) {
  if (!s.refused.empty()) return "";
  if (s.optimizer) {
    const Opt o = MinimizeOnce(*s.optimizer);
    if (!o.error.empty()) return "Minimize failed: " + o.error;
    bool ok = std::isfinite(o.r.f) && o.r.x.size() == 2;
    for (std::size_t i = 0; ok && i < o.r.x.size(); ++i)
      ok = std::isfinite(o.r.x[i]) && std::fabs(o.r.x[i]) <= 1.0;
    return ok ? "" : "Minimize returned f = " + Num(o.r.f) + " or a point outside [-1, 1]^2";
  }
  const Scenario& sc = *s.scenario;
  auto at = [&](double T, const std::vector<double>& x, const std::string& where) -> std::string {
    auto d = sc.AllocateData();
    std::vector<double> dx(x.size(), 0.0);
    try {
      CheckedEvaluation(*d, T, x, dx);
    } catch (const std::exception& e) {
      return where + ": " + e.what();
    }
    for (std::size_t k = 0; k < dx.size(); ++k)
      if (!std::isfinite(dx[k])) return where + ": d/dT of " + sc.state_names()[k] + " = " + Num(dx[k]);
    return "";
  };
  return Join({at(0.0, sc.initial_state(), "at rest (T = 0, the initial state)"),
               at(1.0, Perturbed(sc.initial_state()), "at a perturbed state (T = 1, every state moved)")});
}

std::string TwoRunsIdentical(const Subject& s) {
  if (!s.refused.empty()) return "";
  if (s.optimizer)
    return CompareOpt(MinimizeOnce(*s.optimizer), MinimizeOnce(*s.optimizer), "the second Minimize");
  return Compare(RunOnce(*s.scenario), RunOnce(*s.scenario), "the second run");
}

std::string ThreadsIdentical(const Subject& s) {
  if (!s.refused.empty()) return "";
  if (s.optimizer) {
    const Opt ref = MinimizeOnce(*s.optimizer);
    Opt a, b;
    std::thread ta([&] { a = MinimizeOnce(*s.optimizer); });
    std::thread tb([&] { b = MinimizeOnce(*s.optimizer); });
    ta.join();
    tb.join();
    return Join({CompareOpt(ref, a, "Minimize on thread 1"), CompareOpt(ref, b, "Minimize on thread 2")});
  }
  const Run ref = RunOnce(*s.scenario);
  Run a, b;
  std::thread ta([&] { a = RunOnce(*s.scenario); });
  std::thread tb([&] { b = RunOnce(*s.scenario); });
  ta.join();
  tb.join();
  return Join({Compare(ref, a, "the run on thread 1"), Compare(ref, b, "the run on thread 2")});
}

std::string NanInputsNamed(const Subject& s) {
  if (!s.refused.empty()) return "";
  if (s.optimizer) {
    OptimProblem p = Bowl();
    p.start[0] = kNaN;
    try {
      s.optimizer->Minimize(p);
    } catch (const ConfigError& e) {
      const std::string m = e.what();
      return m.find(s.ref.type_name) != std::string::npos && m.find("'a'") != std::string::npos
                 ? ""
                 : "a NaN start: the error does not name " + s.ref.type_name + " and coordinate 'a': " + m;
    } catch (const std::exception& e) {
      return std::string("a NaN start: ") + e.what() + " instead of a ConfigError";
    }
    return "a NaN start: no error";
  }
  const Scenario& sc = *s.scenario;
  const TypeRef& t = s.ref;
  const std::string& i = t.interface_name;
  // The outputs at rest, as the components see them.
  auto d = sc.AllocateData();
  const std::vector<double> x0 = sc.initial_state();
  std::vector<double> dx(x0.size(), 0.0);
  try {
    CheckedEvaluation(*d, 0.0, x0, dx);
  } catch (const std::exception& e) {
    return std::string("at rest: ") + e.what();
  }
  const WorldView w = d->World();
  std::vector<std::string> fails;
  const auto& vs = sc.vessels();
  for (std::size_t vi = 0; vi < vs.size(); ++vi) {
    const Vessel& v = vs[vi];
    if (i == "Hull" && v.hull_type == t.type_name) {
      const CheckContext c = HullContextOf(v);
      for (std::size_t k = 0; k < v.hull_states.specs.size(); ++k) {
        std::vector<double> x = x0;
        x[v.hull_states.offset + k] = kNaN;
        const std::string st = "state '" + v.hull_states.specs[k].name + "'";
        fails.push_back(ExpectNamed(
            [&] {
              v.hull->CheckedDerivatives(c, 0.0, x.data() + v.hull_states.offset, d->signals[vi], dx.data());
            },
            c, st, "NaN " + st));
        fails.push_back(ExpectNamed(
            [&] { v.hull->CheckedEffectiveSpeed(c, x.data() + v.hull_states.offset, d->signals[vi]); }, c, st,
            "NaN " + st + " (effective speed)"));
      }
    }
    for (std::size_t a = 0; a < v.actuators.size(); ++a) {
      const ActuatorSlot& slot = v.actuators[a];
      if (i != "Actuator" || slot.type != t.type_name) continue;
      const CheckContext c = ActuatorContextOf(v, slot);
      RunMemory* mem = d->actuator_memory[vi][a].get();
      for (std::size_t k = 0; k < slot.states.specs.size(); ++k) {
        std::vector<double> x = x0;
        x[slot.states.offset + k] = kNaN;
        const std::string st = "state '" + slot.states.specs[k].name + "'";
        fails.push_back(ExpectNamed(
            [&] {
              VesselSignals sig = d->signals[vi];
              slot.model->CheckedOutputs(
                  c, ActuatorIO{0.0, x.data() + slot.states.offset, mem, d->cmd[vi], d->kin[vi]}, sig);
            },
            c, st, "NaN " + st));
      }
      if (slot.model->ReadsKinematics()) {  // NaN kinematics (what its derivatives see of the vessel)
        Kinematics k = d->kin[vi];
        k.u = kNaN;
        fails.push_back(ExpectNamed(
            [&] {
              slot.model->CheckedDerivatives(
                  c, ActuatorIO{0.0, x0.data() + slot.states.offset, mem, d->cmd[vi], k}, d->signals[vi],
                  dx.data() + slot.states.offset);
            },
            c, "kinematics u", "NaN kinematics u"));
      } else {
        fails.push_back(KinematicsUnread(*slot.model, c, x0.data() + slot.states.offset,
                                         slot.states.specs.size(), mem, d->cmd[vi], d->kin[vi],
                                         d->signals[vi]));
      }
      if (slot.model->AssignsSignals()) {  // the evaluation does not reset its signals
        std::vector<std::pair<std::size_t, std::string>> written;
        for (const auto& w : slot.model->SignalsWritten())
          written.emplace_back(v.layout.SignalIndex(w.name), w.name);
        fails.push_back(SignalsAssigned(
            *slot.model, c, ActuatorIO{0.0, x0.data() + slot.states.offset, mem, d->cmd[vi], d->kin[vi]},
            written, d->signals[vi]));
      }
      for (const auto& cs : slot.model->CommandsRead()) {
        const std::size_t k = v.layout.CommandIndex(cs.name);
        if (k == std::string::npos) continue;
        Commands cmd = d->cmd[vi];
        cmd.v[k] = kNaN;
        fails.push_back(ExpectNamedOrFinite(
            [&] {
              VesselSignals sig = d->signals[vi];
              const ActuatorIO io{0.0, x0.data() + slot.states.offset, mem, cmd, d->kin[vi]};
              slot.model->CheckedOutputs(c, io, sig);
              slot.model->CheckedDerivatives(c, io, sig, dx.data() + slot.states.offset);
            },
            c, cs.name));
      }
    }
    for (std::size_t f = 0; f < v.forces.size(); ++f) {
      if (i != "ForceModel" || v.forces[f].type != t.type_name) continue;
      const CheckContext c = ForceContextOf(v, v.forces[f]);
      Kinematics k = d->kin[vi];
      k.u = kNaN;
      fails.push_back(ExpectNamed(
          [&] {
            VesselSignals sig = d->signals[vi];
            v.forces[f].model->CheckedApply(c, 0.0, k, d->force_memory[vi][f].get(), sig);
          },
          c, "kinematics u", "NaN kinematics u"));
    }
    for (const auto& sn : v.sensors) {
      if (i != "Sensor" || sn.type != t.type_name) continue;
      const CheckContext c = SensorContextOf(v, sn);
      std::vector<double> out(d->measurements[vi].size(), 0.0);
      for (std::size_t other = 0; other < vs.size(); ++other)
        fails.push_back(ExpectNamed(
            [&] { sn.model->CheckedMeasure(c, WithNanSpeed(w, other), vi, out.data() + sn.channel_offset); },
            c, "vessel '" + vs[other].name + "' kinematics u", "NaN speed of vessel " + vs[other].name));
    }
  }
  const auto& ins = sc.interactions();
  for (const auto& in : ins) {
    if (i != "InteractionModel" || in.type != t.type_name) continue;
    const CheckContext c = InteractionContextOf(sc, in);
    Kinematics kb = d->kin[in.b];
    kb.u = kNaN;
    fails.push_back(ExpectNamed(
        [&] {
          in.model->CheckedCalc(c, 0.0, VesselInfo{vs[in.a].hull.get(), d->kin[in.a]},
                                VesselInfo{vs[in.b].hull.get(), kb});
        },
        c, "vessel '" + vs[in.b].name + "' kinematics u", "NaN speed of vessel " + vs[in.b].name));
  }
  const auto& gs = sc.guidance();
  for (std::size_t g = 0; g < gs.size(); ++g) {
    if (i != "GuidanceLaw" || gs[g].type != t.type_name) continue;
    const CheckContext c = GuidanceContextOf(sc, gs[g]);
    const std::size_t vi = gs[g].vessel;
    const WorldView wn = WithNanSpeed(w, vi);
    fails.push_back(ExpectNamed(
        [&] {
          Commands out = d->held[vi];
          GuidanceContext gc{0.0, wn, vi, d->measurements[vi], vs[vi].channels};
          gs[g].model->CheckedUpdate(c, gc, d->guidance_memory[g].get(), out);
        },
        c, "vessel '" + vs[vi].name + "' kinematics u", "NaN speed of the controlled vessel"));
    if (gs[g].model->HasContinuousPart())
      fails.push_back(ExpectNamed(
          [&] {
            Commands out = d->cmd[vi];
            GuidanceContext gc{0.0, wn, vi, d->measurements[vi], vs[vi].channels};
            gs[g].model->CheckedEvaluateContinuous(c, gc, d->guidance_memory[g].get(), out);
          },
          c, "vessel '" + vs[vi].name + "' kinematics u",
          "NaN speed of the controlled vessel (continuous part)"));
  }
  for (const auto& e : sc.events()) {
    if (i != "Event" || e.type != t.type_name) continue;
    const CheckContext c = EventContextOf(sc, e);
    fails.push_back(ExpectNamed(
        [&] {
          std::vector<Commands> cmds = d->cmd;
          e.model->CheckedApply(c, kNaN, e.vessel, cmds);
        },
        c, "input T = nan", "NaN time"));
  }
  const auto& ms = sc.monitors();
  for (std::size_t m = 0; m < ms.size(); ++m) {
    if (i != "Monitor" || ms[m].type != t.type_name) continue;
    const CheckContext c = MonitorContextOf(ms[m]);
    for (std::size_t other = 0; other < vs.size(); ++other)
      fails.push_back(ExpectNamed(
          [&] {
            std::vector<MonitorEvent> ev;
            ms[m].model->CheckedCheck(c, WithNanSpeed(w, other), d->monitor_memory[m].get(), ev);
          },
          c, "vessel '" + vs[other].name + "' kinematics u", "NaN speed of vessel " + vs[other].name));
  }
  return Join(fails);
}

}  // namespace helmsman_conformance
