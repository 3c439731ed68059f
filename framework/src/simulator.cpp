#include "helmsman/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <utility>

#include "helmsman/units.hpp"

namespace helmsman {
namespace {

// ---------------------------------------------------------------------------------------
// The fixed-step schemes, written once as templates over the derivative function so that
// Simulate() calls ScenarioData directly (no std::function, no virtual stepper) and the
// public Stepper classes (MakeStepper) share the very same arithmetic.
//
// f(T, x, dxdT, first): `first` is true for the one evaluation at the step's own (T, x),
// which Simulate() may answer from outputs it already has.

// The derivative functions write dx/dT element by element; loading those elements two at a
// time right after (vectorised combination loops) stalls on store forwarding, which costs
// more than the vector arithmetic saves at these state sizes. Keep the loops scalar.
#if defined(__GNUC__) && !defined(__clang__)
#define HELMSMAN_SCALAR_LOOPS __attribute__((optimize("no-tree-vectorize")))
#else
#define HELMSMAN_SCALAR_LOOPS
#endif

struct StepWork {
  std::vector<double> k1, k2, k3, k4, t, q;
  void Size(std::size_t n) {
    if (k1.size() == n) return;
    for (auto* v : {&k1, &k2, &k3, &k4, &t, &q}) v->assign(n, 0.0);
  }
};

// Classical fourth-order Runge-Kutta with the operations of Boost.odeint's runge_kutta4
// (explicit_generic_rk with its Butcher tableau: every stage state is x + (a_j*dt)*k_j
// summed left to right, stage times t + c_i*dt), so results are those of odeint. odeint
// also multiplies x by 1 and adds the zero coefficients' products (0*dt)*k_j; neither can
// change a finite non-zero sum (x*1 == x; s + (+-0) == s for s != 0), so they are left
// out: the results are bitwise odeint's except possibly for the sign of a zero.
// N > 0: the state has N elements, a constant (the loops are then unrolled); N = 0: any size.
template <std::size_t N, class F>
HELMSMAN_SCALAR_LOOPS void StepRk4(F& f, double T, double h, std::vector<double>& x, StepWork& w) {
  const std::size_t n = N ? N : x.size();
  w.Size(n);
  const double *k1 = w.k1.data(), *k2 = w.k2.data(), *k3 = w.k3.data(), *k4 = w.k4.data();
  double* t = w.t.data();
  double* X = x.data();
  const double a_half = (1.0 / 2.0) * h, a_one = 1.0 * h;
  const double b16 = (1.0 / 6.0) * h, b13 = (1.0 / 3.0) * h;
  f(T, x, w.k1, true);
  for (std::size_t i = 0; i < n; ++i) t[i] = X[i] + a_half * k1[i];
  f(T + (1.0 / 2.0) * h, w.t, w.k2, false);
  for (std::size_t i = 0; i < n; ++i) t[i] = X[i] + a_half * k2[i];
  f(T + (1.0 / 2.0) * h, w.t, w.k3, false);
  for (std::size_t i = 0; i < n; ++i) t[i] = X[i] + a_one * k3[i];
  f(T + 1.0 * h, w.t, w.k4, false);
  for (std::size_t i = 0; i < n; ++i) X[i] = X[i] + b16 * k1[i] + b13 * k2[i] + b13 * k3[i] + b16 * k4[i];
}

// Runge-Kutta-Gill exactly as the thesis's RKLDEQ (seed lines 3930-4160), including its
// Q registers (Gill's round-off compensation). Derivatives at x, x+h/2, x+h/2, x+h.
template <std::size_t N, class F>
HELMSMAN_SCALAR_LOOPS void StepGill(F& f, double T, double h, std::vector<double>& yv, StepWork& w) {
  const std::size_t n = N ? N : yv.size();
  w.Size(n);
  double *q = w.q.data(), *k = w.k1.data(), *y = yv.data();
  for (std::size_t l = 0; l < n; ++l) q[l] = 0.0;
  const double h2 = h / 2, h3 = 2 * h, h6 = h / 6;
  const double a[3] = {0.5, 0.2928932188134525, 1.7071067811865475};
  const double xs[3] = {T, T + h2, T + h2};
  for (int stage = 0; stage < 3; ++stage) {
    f(xs[stage], yv, w.k1, stage == 0);
    const double A = a[stage];
    for (std::size_t l = 0; l < n; ++l) {  // label 5 of RKLDEQ
      y[l] += A * (h * k[l] - q[l]);
      q[l] = h3 * A * k[l] + (1 - 3 * A) * q[l];
    }
  }
  f(T + h, yv, w.k1, false);
  for (std::size_t i = 0; i < n; ++i) y[i] += h6 * k[i] - q[i] / 3;  // label 4
}

// DSL "INTEG TRAPZ" (Program #1, seed line 6088): the trapezoidal predictor-corrector
// (Heun's method), second order.
template <class F>
HELMSMAN_SCALAR_LOOPS void StepTrapz(F& f, double T, double h, std::vector<double>& x, StepWork& w) {
  const std::size_t n = x.size();
  w.Size(n);
  double *k1 = w.k1.data(), *k2 = w.k2.data(), *xp = w.t.data();
  f(T, x, w.k1, true);
  for (std::size_t i = 0; i < n; ++i) xp[i] = x[i] + h * k1[i];
  f(T + h, w.t, w.k2, false);
  for (std::size_t i = 0; i < n; ++i) x[i] += 0.5 * h * (k1[i] + k2[i]);
}

template <class F>
HELMSMAN_SCALAR_LOOPS void StepEuler(F& f, double T, double h, std::vector<double>& x, StepWork& w) {
  const std::size_t n = x.size();
  w.Size(n);
  f(T, x, w.k1, true);
  const double* k = w.k1.data();
  for (std::size_t i = 0; i < n; ++i) x[i] += h * k[i];
}

enum class Scheme { kRk4, kGill, kTrapz, kEuler };

Scheme ParseScheme(const std::string& name) {
  if (name == "rk4") return Scheme::kRk4;
  if (name == "rk_gill") return Scheme::kGill;
  if (name == "trapz") return Scheme::kTrapz;
  if (name == "euler") return Scheme::kEuler;
  std::string list;
  for (const auto& k : KnownSteppers()) list += (list.empty() ? "" : ", ") + k;
  throw ConfigError("unknown integrator '" + name + "'; known integrators: " + list);
}

template <class F>
void StepWith(Scheme s, F& f, double T, double h, std::vector<double>& x, StepWork& w) {
  switch (s) {
    case Scheme::kRk4:
      StepRk4<0>(f, T, h, x, w);
      return;
    case Scheme::kGill:
      StepGill<0>(f, T, h, x, w);
      return;
    case Scheme::kTrapz:
      StepTrapz(f, T, h, x, w);
      return;
    case Scheme::kEuler:
      StepEuler(f, T, h, x, w);
      return;
  }
}

// Simulate()'s step: the scheme for a state of n elements, chosen once per run. RK4 and
// RK-Gill (the schemes of most runs) have a copy per size up to kFixedSizes, with the size a
// constant: the same arithmetic in the same order (bitwise the same results), without a
// loop counter per element.
template <class F>
using StepFn = void (*)(F&, double, double, std::vector<double>&, StepWork&);
constexpr std::size_t kFixedSizes = 16;

template <class F, std::size_t... I>
StepFn<F> FixedStep(Scheme s, std::size_t n, std::index_sequence<I...>) {
  StepFn<F> fn = nullptr;
  if (s == Scheme::kRk4) ((n == I + 1 ? (fn = &StepRk4<I + 1, F>) : fn), ...);
  if (s == Scheme::kGill) ((n == I + 1 ? (fn = &StepGill<I + 1, F>) : fn), ...);
  return fn;
}

template <class F>
StepFn<F> PickStep(Scheme s, std::size_t n) {
  if (StepFn<F> fn = FixedStep<F>(s, n, std::make_index_sequence<kFixedSizes>{})) return fn;
  switch (s) {
    case Scheme::kRk4:
      return &StepRk4<0, F>;
    case Scheme::kGill:
      return &StepGill<0, F>;
    case Scheme::kTrapz:
      return &StepTrapz<F>;
    case Scheme::kEuler:
      return &StepEuler<F>;
  }
  return &StepRk4<0, F>;
}

// The public steppers: the same templates behind a DerivFn.
class SchemeStepper : public Stepper {
 public:
  explicit SchemeStepper(Scheme s) : scheme_(s) {}
  void Step(const DerivFn& f, double T, double h, std::vector<double>& x) override {
    auto g = [&f](double t, const std::vector<double>& xs, std::vector<double>& dx, bool) { f(t, xs, dx); };
    StepWith(scheme_, g, T, h, x, work_);
  }

 private:
  Scheme scheme_;
  StepWork work_;
};

std::string StateDump(const Scenario& s, const std::vector<double>& x) {
  std::ostringstream os;
  os.precision(10);
  for (std::size_t i = 0; i < x.size(); ++i) os << (i ? ", " : "") << s.state_names()[i] << "=" << x[i];
  return os.str();
}

}  // namespace

std::vector<std::string> KnownSteppers() { return {"euler", "rk4", "rk_gill", "trapz"}; }

std::unique_ptr<Stepper> MakeStepper(const std::string& name) {
  return std::make_unique<SchemeStepper>(ParseScheme(name));
}

std::vector<std::string> RecordColumns(const Scenario& s) {
  std::vector<std::string> c{"t_s", "T"};
  const auto& vs = s.vessels();
  for (const auto& v : vs) {
    for (const char* k : {"x_L", "y_L", "psi_deg", "u", "v", "r"}) c.push_back(v.name + "." + k);
    for (const auto& n : v.hull->RecordColumns().names) c.push_back(v.name + "." + n);
    c.push_back(v.name + ".speed_kt");
    for (const auto& cs : v.layout.commands) c.push_back(v.name + ".cmd." + cs.name);
    for (std::size_t k : v.recorded_signals) c.push_back(v.name + ".sig." + v.layout.signals[k].name);
    for (const auto& a : v.actuators) {
      for (const auto& sp : a.states.specs) c.push_back(v.name + "." + a.id + "." + sp.name);
      for (const auto& n : a.model->RecordColumns().names) c.push_back(v.name + "." + a.id + "." + n);
    }
    for (const auto& f : v.forces)
      for (const auto& n : f.model->RecordColumns().names) c.push_back(v.name + "." + f.id + "." + n);
    for (const auto& ch : v.channels) c.push_back(v.name + ".sensor." + ch);
  }
  for (const auto& in : s.interactions()) {
    for (std::size_t w : {in.a, in.b})
      for (const char* k : {"X", "Y", "N"}) c.push_back(in.id + "." + vs[w].name + "." + k);
  }
  for (std::size_t i = 1; i < vs.size(); ++i) {
    c.push_back("rel." + vs[0].name + "." + vs[i].name + ".ADX");
    c.push_back("rel." + vs[0].name + "." + vs[i].name + ".ADY");
  }
  for (const auto& g : s.guidance())
    for (const auto& n : g.model->RecordColumns().names) c.push_back(g.id + "." + n);
  return c;
}

namespace {

// The recorded row's layout, taken once at the start of a run: how many extra values each
// component writes (its RecordColumns() builds strings, so it is not asked per row).
struct RecordPlan {
  std::size_t width = 0;
  std::vector<std::size_t> hull;                   // [vessel]
  std::vector<std::vector<std::size_t>> actuator;  // [vessel][actuator]
  std::vector<std::vector<std::size_t>> force;     // [vessel][force]
  std::vector<std::size_t> guidance;               // [law]

  RecordPlan(const Scenario& s, std::size_t columns) : width(columns) {
    for (const auto& v : s.vessels()) {
      hull.push_back(v.hull->RecordColumns().names.size());
      actuator.emplace_back();
      for (const auto& a : v.actuators) actuator.back().push_back(a.model->RecordColumns().names.size());
      force.emplace_back();
      for (const auto& f : v.forces) force.back().push_back(f.model->RecordColumns().names.size());
    }
    for (const auto& g : s.guidance()) guidance.push_back(g.model->RecordColumns().names.size());
  }
};

// Fills `row` (already plan.width long) in place: no allocation per recorded row. Each
// component's extra values are written straight into their span, zeroed first.
void RecordRow(const Scenario& s, ScenarioData& d, const RecordPlan& plan, std::vector<double>& row) {
  double* o = row.data();
  auto span = [&o](std::size_t n) {
    double* p = o;
    for (std::size_t k = 0; k < n; ++k) p[k] = 0.0;
    o += n;
    return p;
  };
  *o++ = d.T * s.time_scale_s();
  *o++ = d.T;
  const auto& vs = s.vessels();
  for (std::size_t i = 0; i < vs.size(); ++i) {
    const Vessel& v = vs[i];
    const Kinematics& k = d.kin[i];
    *o++ = k.x;
    *o++ = k.y;
    *o++ = k.psi * kRadToDeg;
    *o++ = k.u;
    *o++ = k.v;
    *o++ = k.r;
    if (std::size_t n = plan.hull[i])
      v.hull->Record(d.x.data() + v.hull_states.offset, d.signals[i], span(n));
    *o++ = k.u * v.hull->speed_kt();
    for (double c : d.cmd[i].v) *o++ = c;
    for (std::size_t sk : v.recorded_signals) *o++ = d.signals[i].v[sk];
    for (std::size_t a = 0; a < v.actuators.size(); ++a) {
      const auto& slot = v.actuators[a];
      const double* ax = d.x.data() + slot.states.offset;
      for (std::size_t j = 0; j < slot.states.specs.size(); ++j) *o++ = ax[j];
      if (std::size_t n = plan.actuator[i][a]) {
        const ActuatorIO io{d.T, ax, d.actuator_memory[i][a].get(), d.cmd[i], k};
        slot.model->Record(io, span(n));
      }
    }
    for (std::size_t f = 0; f < v.forces.size(); ++f)
      if (std::size_t n = plan.force[i][f])
        v.forces[f].model->Record(d.T, k, d.force_memory[i][f].get(), span(n));
    for (double m : d.measurements[i]) *o++ = m;
  }
  const auto& ins = s.interactions();
  for (std::size_t j = 0; j < ins.size(); ++j) {
    const PairForces& p = d.held_interaction[j];
    for (double f : {p.Xa, p.Ya, p.Na, p.Xb, p.Yb, p.Nb}) *o++ = f;
  }
  for (std::size_t i = 1; i < vs.size(); ++i) {
    const RelativePosition rp = Relative(d.kin[0], d.kin[i]);
    *o++ = rp.ahead;
    *o++ = rp.starboard;
  }
  const auto& gs = s.guidance();
  for (std::size_t g = 0; g < gs.size(); ++g)
    if (std::size_t n = plan.guidance[g]) gs[g].model->Record(d.guidance_memory[g].get(), span(n));
  if (static_cast<std::size_t>(o - row.data()) != plan.width)
    throw InternalError("recorded row has " + std::to_string(o - row.data()) + " values for " +
                        std::to_string(plan.width) + " columns");
}

}  // namespace

// The step loop. Every evaluation of the outputs (EvaluateOutputs) is a pure function of
// (T, x, the held commands, the run memories, the held per-step interaction forces): models
// are immutable and carry state from one call to the next only in their RunMemory
// (model.hpp). So the loop keeps a flag `valid`: the outputs in `d` are what
// EvaluateOutputs(d.T, d.x) would give now.
//  * The evaluation at T_k is skipped when nothing reads it at this step (no record, no
//    guidance sample, no monitor, no per-step interaction, no force model with run memory),
//    and when `valid` says it would reproduce the outputs `d` holds; the integrator's first
//    stage at (T_k, x_k) reuses valid outputs too.
//  * After a guidance sample the outputs stay valid if the held commands are bitwise
//    unchanged and no sampled law has a continuous part (which reads the memory the sample
//    changed); else they are re-evaluated only if the record or BeginStep() reads them.
//  * BeginStep() and EndStep(), and the evaluation at T_k+1 that EndStep() needs, run only if
//    some actuator or force model has run memory (without it they could change nothing).
// The numbers are bitwise those of evaluating everything every time (every configs/
// scenario compared in full, and the golden regression).
RunResult Simulate(const Scenario& s, ScenarioData& d, Recorder* rec,
                   const std::function<void(double T)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const IntegratorConfig& ic = s.integrator();
  const Scheme scheme = ParseScheme(ic.scheme);
  const double h = ic.dt_T;
  const long nsteps = static_cast<long>(std::ceil(ic.t_end_T / h - 1e-9));
  const auto& vs = s.vessels();
  const auto& ins = s.interactions();
  const auto& gs = s.guidance();
  const auto& ms = s.monitors();

  // What this run has, decided once. BeginStep() and EndStep() can only change a model's
  // run memory (model objects are immutable, model.hpp): without any, they change nothing
  // and are not called, and neither is the evaluation at T_k+1 that EndStep() needs.
  bool memoryless = true, force_memory = false, per_step_interactions = false;
  for (std::size_t i = 0; i < vs.size(); ++i) {
    for (const auto& m : d.actuator_memory[i]) memoryless = memoryless && !m;
    for (const auto& m : d.force_memory[i]) force_memory = force_memory || m;
  }
  memoryless = memoryless && !force_memory;
  const bool has_forces = force_memory;  // force models whose BeginStep() must see T_k
  for (const auto& in : ins) per_step_interactions = per_step_interactions || in.per_step;
  std::vector<char> continuous(gs.size()), update_states_only(gs.size());
  for (std::size_t g = 0; g < gs.size(); ++g) {
    continuous[g] = gs[g].model->HasContinuousPart();
    update_states_only[g] = gs[g].model->ReadsStatesOnly();
  }
  // Whether the sensors and monitors read only the vessels' states (ReadsStatesOnly): with
  // such readers alone, a step that records nothing needs no evaluation at T_k for them.
  bool readers_states_only = !per_step_interactions && !has_forces;
  for (const auto& v : vs)
    for (const auto& sn : v.sensors) readers_states_only = readers_states_only && sn.model->ReadsStatesOnly();
  for (const auto& m : ms) readers_states_only = readers_states_only && m.model->ReadsStatesOnly();
  bool any_sensors = false;  // else Measure() has nothing to do (the world is refreshed per reader)
  for (const auto& v : vs) any_sensors = any_sensors || !v.sensors.empty();
  // Steps until each law's next sample (a countdown, not a division per law and step).
  std::vector<int> until_sample(gs.size(), 0);
  std::vector<Commands> held_before = gs.empty() ? std::vector<Commands>{} : d.held;

  std::unique_ptr<RecordPlan> plan;
  std::vector<double> row;
  if (rec) {
    std::vector<std::string> cols = RecordColumns(s);
    plan = std::make_unique<RecordPlan>(s, cols.size());
    row.assign(cols.size(), 0.0);
    rec->Begin(cols);
  }

  // progress() is for display: about a thousand calls per run, not one per step (a caller
  // that asks the terminal something in it would otherwise pay for a system call per step).
  const long progress_stride = std::max(1L, nsteps / 1000);
  const double blowup = std::min(ic.blowup_limit, std::numeric_limits<double>::max());
  bool valid = false;
  auto deriv = [&d, &valid](double T, const std::vector<double>& x, std::vector<double>& dx, bool first) {
    if (first && valid)
      d.DerivativesFromOutputs(T, x, dx);
    else
      d.StageDerivatives(T, x, dx);
  };
  StepWork work;
  const StepFn<decltype(deriv)> step = PickStep<decltype(deriv)>(scheme, d.x.size());
  RunResult res;
  d.ForgetStageCommands();  // the caller may have set held or cmd
  try {
    for (d.step = 0;; ++d.step) {
      d.T = d.step * h;
      const bool last = d.step == nsteps;
      const bool record = rec && (d.step % ic.record_every == 0 || last);
      bool due = false;
      for (int u : until_sample) due = due || u == 0;
      if (record || due || last || per_step_interactions || has_forces || !ms.empty()) {
        // Outputs, per-step models and guidance at T_k. If every reader now reads only the
        // vessels' states, they get those (kin.u = NaN) and the outputs stay invalid, so that
        // the integrator's first stage evaluates them once, with the commands of this sample.
        bool states_only = readers_states_only && !record && !last;
        for (std::size_t g = 0; g < gs.size(); ++g)
          states_only = states_only && (until_sample[g] != 0 || update_states_only[g]);
        if (!valid && states_only) {
          for (std::size_t i = 0; i < vs.size(); ++i) {
            const double* hx = d.x.data() + vs[i].hull_states.offset;
            d.kin[i] =
                Kinematics{hx[0], hx[1], hx[2], std::numeric_limits<double>::quiet_NaN(), hx[4], hx[5]};
          }
        } else if (!valid) {
          d.EvaluateOutputs(d.T, d.x);
          valid = true;
        }
        for (std::size_t j = 0; j < ins.size(); ++j) {
          if (!ins[j].per_step) continue;
          const auto& in = ins[j];
          d.held_interaction[j] = in.model->Calc(d.T, VesselInfo{vs[in.a].hull.get(), d.kin[in.a]},
                                                 VesselInfo{vs[in.b].hull.get(), d.kin[in.b]});
          valid = false;  // the signals hold the previous step's forces
        }
        if (any_sensors) d.Measure();
        if (!ms.empty()) {
          const WorldView& w = d.RefreshWorld(d.T);
          for (std::size_t m = 0; m < ms.size(); ++m)
            ms[m].model->Check(w, d.monitor_memory[m].get(), res.events);
        }
        bool sampled = false, changed = false;
        for (std::size_t g = 0; g < gs.size(); ++g) {
          if (until_sample[g] != 0) continue;
          const std::size_t vi = gs[g].vessel;
          const WorldView& w = d.RefreshWorld(d.T);
          GuidanceContext c{d.T, w, vi, d.measurements[vi], vs[vi].channels};
          gs[g].model->Update(c, d.guidance_memory[g].get(), d.held[vi]);
          sampled = true;
          changed = changed || continuous[g];  // its continuous part reads the memory just updated
        }
        if (sampled) {
          for (std::size_t i = 0; i < vs.size(); ++i) {
            if (SameCommands(d.held[i], held_before[i])) continue;
            changed = true;
            d.ForgetStageCommands();  // guidance changed the held commands
            std::copy(d.held[i].v.begin(), d.held[i].v.end(), held_before[i].v.begin());
          }
          if (changed) valid = false;
          // So that the recorded row (and the force models' BeginStep) see the new commands.
          if (!valid && (record || has_forces || last)) {
            d.EvaluateOutputs(d.T, d.x);
            valid = true;
          }
        }
        if (record) {
          RecordRow(s, d, *plan, row);
          rec->Row(row);
        }
      }
      if (last) break;
      for (std::size_t g = 0; g < gs.size(); ++g)
        until_sample[g] = until_sample[g] == 0 ? gs[g].period_steps - 1 : until_sample[g] - 1;
      if (progress && d.step % progress_stride == 0) progress(d.T);
      if (has_forces) {
        for (std::size_t i = 0; i < vs.size(); ++i)
          for (std::size_t f2 = 0; f2 < vs[i].forces.size(); ++f2)
            vs[i].forces[f2].model->BeginStep(d.T, d.kin[i], d.force_memory[i][f2].get());
        if (!memoryless) valid = false;
      }
      step(deriv, d.T, h, d.x, work);
      valid = false;
      const double Tn = (d.step + 1) * h;
      // NaN, Inf or blow-up: |x| <= limit is false for all three (with the limit capped at
      // the largest double, so that an infinite limit still catches Inf).
      bool bad = false;
      for (double xk : d.x) bad |= !(std::fabs(xk) <= blowup);  // no early exit: no branch per state
      for (std::size_t k = 0; bad && k < d.x.size(); ++k) {
        if (!std::isfinite(d.x[k]) || std::fabs(d.x[k]) > ic.blowup_limit) {
          std::ostringstream os;
          os.precision(10);
          os << s.file() << ": numerical error at T = " << Tn << " (t = " << Tn * s.time_scale_s()
             << " s), step " << d.step + 1 << ": state '" << s.state_names()[k] << "' = " << d.x[k]
             << (std::isfinite(d.x[k]) ? " exceeds the blow-up limit " + std::to_string(ic.blowup_limit)
                                       : std::string(" is not finite"))
             << "; reduce dt_T or check the model. State: " << StateDump(s, d.x);
          // Error path only: which component first reads or returns the non-finite value.
          const std::string first = std::isfinite(d.x[k]) ? "" : DiagnoseNonFinite(d, Tn, d.x);
          if (!first.empty()) os << ". First non-finite value: " << first;
          throw NumericalError(os.str());
        }
      }
      if (memoryless) continue;
      d.EvaluateOutputs(Tn, d.x);
      for (std::size_t i = 0; i < vs.size(); ++i) {
        const Vessel& v = vs[i];
        for (std::size_t a = 0; a < v.actuators.size(); ++a) {
          const ActuatorIO io{Tn, d.x.data() + v.actuators[a].states.offset, d.actuator_memory[i][a].get(),
                              d.cmd[i], d.kin[i]};
          v.actuators[a].model->EndStep(io);
        }
        // Force models see the motion without the offsets they add themselves (as in Apply).
        for (std::size_t f2 = 0; f2 < v.forces.size(); ++f2)
          v.forces[f2].model->EndStep(d.T, h, d.kin_before_forces[i], d.force_memory[i][f2].get());
      }
    }
  } catch (...) {
    if (rec) rec->Abort();
    throw;
  }
  if (rec) rec->End();
  res.steps = nsteps;
  res.T_end = d.T;
  res.final_state = d.x;
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace helmsman
