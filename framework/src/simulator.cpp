#include "helmsman/simulator.hpp"

#include <boost/numeric/odeint.hpp>
#include <chrono>
#include <cmath>
#include <sstream>

#include "helmsman/units.hpp"

namespace helmsman {
namespace {

// Classical fourth-order Runge-Kutta from Boost.odeint.
class Rk4Stepper : public Stepper {
 public:
  void Step(const DerivFn& f, double T, double h, std::vector<double>& x) override {
    stepper_.do_step([&](const std::vector<double>& xs, std::vector<double>& dx, double t) { f(t, xs, dx); },
                     x, T, h);
  }

 private:
  boost::numeric::odeint::runge_kutta4<std::vector<double>> stepper_;
};

// Runge-Kutta-Gill exactly as the thesis's RKLDEQ (seed lines 3930-4160), including its
// Q registers (Gill's round-off compensation). Derivatives at x, x+h/2, x+h/2, x+h.
class GillStepper : public Stepper {
 public:
  void Step(const DerivFn& f, double T, double h, std::vector<double>& y) override {
    const std::size_t n = y.size();
    q_.assign(n, 0.0);
    k_.resize(n);
    const double h2 = h / 2, h3 = 2 * h, h6 = h / 6;
    const double a[3] = {0.5, 0.2928932188134525, 1.7071067811865475};
    const double xs[3] = {T, T + h2, T + h2};
    for (int stage = 0; stage < 3; ++stage) {
      f(xs[stage], y, k_);
      const double A = a[stage];
      for (std::size_t l = 0; l < n; ++l) {  // label 5 of RKLDEQ
        y[l] += A * (h * k_[l] - q_[l]);
        q_[l] = h3 * A * k_[l] + (1 - 3 * A) * q_[l];
      }
    }
    f(T + h, y, k_);
    for (std::size_t i = 0; i < n; ++i) y[i] += h6 * k_[i] - q_[i] / 3;  // label 4
  }

 private:
  std::vector<double> q_, k_;
};

// DSL "INTEG TRAPZ" (Program #1, seed line 6088): the trapezoidal predictor-corrector
// (Heun's method), second order.
class TrapzStepper : public Stepper {
 public:
  void Step(const DerivFn& f, double T, double h, std::vector<double>& x) override {
    const std::size_t n = x.size();
    k1_.resize(n); k2_.resize(n); xp_.resize(n);
    f(T, x, k1_);
    for (std::size_t i = 0; i < n; ++i) xp_[i] = x[i] + h * k1_[i];
    f(T + h, xp_, k2_);
    for (std::size_t i = 0; i < n; ++i) x[i] += 0.5 * h * (k1_[i] + k2_[i]);
  }

 private:
  std::vector<double> k1_, k2_, xp_;
};

class EulerStepper : public Stepper {
 public:
  void Step(const DerivFn& f, double T, double h, std::vector<double>& x) override {
    k_.resize(x.size());
    f(T, x, k_);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += h * k_[i];
  }

 private:
  std::vector<double> k_;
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
  if (name == "rk4") return std::make_unique<Rk4Stepper>();
  if (name == "rk_gill") return std::make_unique<GillStepper>();
  if (name == "trapz") return std::make_unique<TrapzStepper>();
  if (name == "euler") return std::make_unique<EulerStepper>();
  std::string list;
  for (const auto& k : KnownSteppers()) list += (list.empty() ? "" : ", ") + k;
  throw ConfigError("unknown integrator '" + name + "'; known integrators: " + list);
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

void RecordRow(const Scenario& s, ScenarioData& d, std::vector<double>& row) {
  row.clear();
  row.push_back(d.T * s.time_scale_s());
  row.push_back(d.T);
  const auto& vs = s.vessels();
  for (std::size_t i = 0; i < vs.size(); ++i) {
    const Vessel& v = vs[i];
    const Kinematics& k = d.kin[i];
    row.insert(row.end(), {k.x, k.y, k.psi * kRadToDeg, k.u, k.v, k.r});
    if (std::size_t n = v.hull->RecordColumns().names.size()) {
      std::vector<double> extra(n, 0.0);
      v.hull->Record(d.x.data() + v.hull_states.offset, d.signals[i], extra.data());
      row.insert(row.end(), extra.begin(), extra.end());
    }
    row.push_back(k.u * v.hull->speed_kt());
    row.insert(row.end(), d.cmd[i].v.begin(), d.cmd[i].v.end());
    for (std::size_t sk : v.recorded_signals) row.push_back(d.signals[i].v[sk]);
    for (std::size_t a = 0; a < v.actuators.size(); ++a) {
      const auto& slot = v.actuators[a];
      const double* ax = d.x.data() + slot.states.offset;
      row.insert(row.end(), ax, ax + slot.states.specs.size());
      std::size_t n = slot.model->RecordColumns().names.size();
      if (n) {
        std::vector<double> extra(n, 0.0);
        ActuatorIO io{d.T, ax, d.actuator_memory[i][a].get(), d.cmd[i], k};
        slot.model->Record(io, extra.data());
        row.insert(row.end(), extra.begin(), extra.end());
      }
    }
    for (std::size_t f = 0; f < v.forces.size(); ++f) {
      std::size_t n = v.forces[f].model->RecordColumns().names.size();
      if (n) {
        std::vector<double> extra(n, 0.0);
        v.forces[f].model->Record(d.T, k, d.force_memory[i][f].get(), extra.data());
        row.insert(row.end(), extra.begin(), extra.end());
      }
    }
    row.insert(row.end(), d.measurements[i].begin(), d.measurements[i].end());
  }
  const auto& ins = s.interactions();
  for (std::size_t j = 0; j < ins.size(); ++j) {
    const PairForces& p = d.held_interaction[j];
    row.insert(row.end(), {p.Xa, p.Ya, p.Na, p.Xb, p.Yb, p.Nb});
  }
  for (std::size_t i = 1; i < vs.size(); ++i) {
    const RelativePosition rp = Relative(d.kin[0], d.kin[i]);
    row.push_back(rp.ahead);
    row.push_back(rp.starboard);
  }
  const auto& gs = s.guidance();
  for (std::size_t g = 0; g < gs.size(); ++g) {
    std::size_t n = gs[g].model->RecordColumns().names.size();
    if (n) {
      std::vector<double> extra(n, 0.0);
      gs[g].model->Record(d.guidance_memory[g].get(), extra.data());
      row.insert(row.end(), extra.begin(), extra.end());
    }
  }
}

}  // namespace

RunResult Simulate(const Scenario& s, ScenarioData& d, Recorder* rec,
                   const std::function<void(double T)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const IntegratorConfig& ic = s.integrator();
  auto stepper = MakeStepper(ic.scheme);
  const double h = ic.dt_T;
  const long nsteps = static_cast<long>(std::ceil(ic.t_end_T / h - 1e-9));
  DerivFn f = [&d](double T, const std::vector<double>& x, std::vector<double>& dx) {
    d.Derivatives(T, x, dx);
  };
  std::vector<double> row;
  RunResult res;
  if (rec) rec->Begin(RecordColumns(s));
  try {
    for (d.step = 0;; ++d.step) {
      d.T = d.step * h;
      // Outputs, per-step models and guidance at T_k.
      d.EvaluateOutputs(d.T, d.x);
      const auto& ins = s.interactions();
      for (std::size_t j = 0; j < ins.size(); ++j) {
        if (!ins[j].per_step) continue;
        const auto& in = ins[j];
        d.held_interaction[j] = in.model->Calc(d.T, VesselInfo{s.vessels()[in.a].hull.get(), d.kin[in.a]},
                                               VesselInfo{s.vessels()[in.b].hull.get(), d.kin[in.b]});
      }
      d.Measure();
      if (!s.monitors().empty()) {
        const WorldView w = d.World();
        for (std::size_t m = 0; m < s.monitors().size(); ++m)
          s.monitors()[m].model->Check(w, d.monitor_memory[m].get(), res.events);
      }
      const auto& gs = s.guidance();
      bool sampled = false;
      for (std::size_t g = 0; g < gs.size(); ++g) {
        if (d.step % gs[g].period_steps != 0) continue;
        const std::size_t vi = gs[g].vessel;
        WorldView w = d.World();
        GuidanceContext c{d.T, w, vi, d.measurements[vi], s.vessels()[vi].channels};
        gs[g].model->Update(c, d.guidance_memory[g].get(), d.held[vi]);
        sampled = true;
      }
      if (sampled) d.EvaluateOutputs(d.T, d.x);  // so that the recorded row shows the new commands
      if (rec && (d.step % ic.record_every == 0 || d.step == nsteps)) {
        RecordRow(s, d, row);
        rec->Row(row);
      }
      if (d.step == nsteps) break;
      if (progress) progress(d.T);
      for (std::size_t i = 0; i < s.vessels().size(); ++i)
        for (std::size_t f2 = 0; f2 < s.vessels()[i].forces.size(); ++f2)
          s.vessels()[i].forces[f2].model->BeginStep(d.T, d.kin[i], d.force_memory[i][f2].get());
      stepper->Step(f, d.T, h, d.x);
      const double Tn = (d.step + 1) * h;
      for (std::size_t k = 0; k < d.x.size(); ++k) {
        if (!std::isfinite(d.x[k]) || std::fabs(d.x[k]) > ic.blowup_limit) {
          std::ostringstream os;
          os.precision(10);
          os << s.file() << ": numerical error at T = " << Tn << " (t = " << Tn * s.time_scale_s()
             << " s), step " << d.step + 1 << ": state '" << s.state_names()[k] << "' = " << d.x[k]
             << (std::isfinite(d.x[k]) ? " exceeds the blow-up limit " + std::to_string(ic.blowup_limit)
                                       : std::string(" is not finite"))
             << "; reduce dt_T or check the model. State: " << StateDump(s, d.x);
          throw NumericalError(os.str());
        }
      }
      d.EvaluateOutputs(Tn, d.x);
      for (std::size_t i = 0; i < s.vessels().size(); ++i) {
        const Vessel& v = s.vessels()[i];
        for (std::size_t a = 0; a < v.actuators.size(); ++a) {
          ActuatorIO io{Tn, d.x.data() + v.actuators[a].states.offset, d.actuator_memory[i][a].get(),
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
