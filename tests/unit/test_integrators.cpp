// The fixed-step schemes of helmsman::MakeStepper on the RKLDEQ sample problem
// (V45; guidance-control-optimisation.md §6.2; seed lines 4067-4088):
//   y1' = x y1 - y2^2,  y2' = y1 + sqrt(x),  y(1) = (0, 1),  h = 0.01,  integrate to x = 2.5.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "helmsman/output.hpp"
#include "helmsman/scenario.hpp"
#include "helmsman/simulator.hpp"
#include "support/test_support.hpp"

using namespace helmsman_test;

namespace {

void Rhs(double x, const std::vector<double>& y, std::vector<double>& dy) {
  dy[0] = x * y[0] - y[1] * y[1];
  dy[1] = y[0] + std::sqrt(x);
}

// Integrates from x = 1 to x = 1 + n h with the named scheme.
std::vector<double> Integrate(const std::string& scheme, double h, long n) {
  auto st = helmsman::MakeStepper(scheme);
  std::vector<double> y{0.0, 1.0};
  helmsman::DerivFn f = [](double x, const std::vector<double>& yy, std::vector<double>& d) {
    d.resize(yy.size());
    Rhs(x, yy, d);
  };
  for (long k = 0; k < n; ++k) st->Step(f, 1.0 + k * h, h, y);
  return y;
}

TEST(Integrators, KnownSchemes) {
  EXPECT_EQ(helmsman::KnownSteppers(), (std::vector<std::string>{"euler", "rk4", "rk_gill", "trapz"}));
}

TEST(Integrators, RkldeqSampleProblemV45) {
  // V45 prints 7 decimals: rounding allows 5e-8. Both 4th-order schemes are within it.
  for (const char* scheme : {"rk_gill", "rk4"}) {
    auto y = Integrate(scheme, 0.01, 150);
    EXPECT_NEAR(y[0], -12.0717714, 5e-8) << scheme;
    EXPECT_NEAR(y[1], -1.8108156, 5e-8) << scheme;
  }
  // rk_gill must be Gill's scheme with the Q registers, not classical RK4: the two differ by
  // 2.6e-8 in y1 here. Reference values from an independent transcription of RKLDEQ
  // (labels 1-5 of the listing) in Python double precision; agreement to round-off
  // (150 steps of values ~10: 1e-11) separates the schemes by three orders of magnitude.
  auto g = Integrate("rk_gill", 0.01, 150);
  EXPECT_NEAR(g[0], -12.071771390961052, 1e-11);
  EXPECT_NEAR(g[1], -1.810815633043735, 1e-11);
  auto r = Integrate("rk4", 0.01, 150);
  EXPECT_NEAR(r[0], -12.071771416680898, 1e-11);
  EXPECT_NEAR(r[1], -1.810815637582279, 1e-11);
}

// Observed order of convergence p = log2(e(h)/e(h/2)) against a reference solution
// (rk4 with h = 1/3200, error ~1e-15). Step sizes are chosen so that the error is far above
// round-off and in the asymptotic range for each scheme.
double ObservedOrder(const std::string& scheme, double h) {
  const auto ref = Integrate("rk4", 1.5 / 4800, 4800);
  const long n = std::lround(1.5 / h);
  auto e = [&](double hh, long nn) {
    auto y = Integrate(scheme, hh, nn);
    return std::hypot(y[0] - ref[0], y[1] - ref[1]);
  };
  return std::log2(e(h, n) / e(h / 2, 2 * n));
}

TEST(Integrators, ObservedOrders) {
  // Tolerance 0.15 on the order: the leading error term dominates to within ~10 % at these
  // steps (higher-order terms scale with an extra factor h * |d/dx| ~ 0.1); a scheme of the
  // wrong order would be off by at least 1.
  EXPECT_NEAR(ObservedOrder("rk4", 0.025), 4.0, 0.15);
  EXPECT_NEAR(ObservedOrder("rk_gill", 0.025), 4.0, 0.15);
  EXPECT_NEAR(ObservedOrder("trapz", 0.01), 2.0, 0.15);
  EXPECT_NEAR(ObservedOrder("euler", 0.0025), 1.0, 0.15);
}

// Each scheme evaluates the right-hand side at the right abscissae: y' = x^3 integrates
// exactly (to round-off) with Simpson-type weights (rk4, rk_gill), trapz is exact for x,
// and euler for a constant.
TEST(Integrators, ExactForPolynomialsOfTheirOrder) {
  helmsman::DerivFn cubic = [](double x, const std::vector<double>&, std::vector<double>& d) {
    d.assign(1, x * x * x);
  };
  helmsman::DerivFn linear = [](double x, const std::vector<double>&, std::vector<double>& d) {
    d.assign(1, x);
  };
  for (const char* s : {"rk4", "rk_gill"}) {
    auto st = helmsman::MakeStepper(s);
    std::vector<double> y{0.0};
    st->Step(cubic, 1.0, 0.5, y);  // int_1^1.5 x^3 = (1.5^4 - 1)/4
    EXPECT_NEAR(y[0], (std::pow(1.5, 4) - 1) / 4, 1e-15) << s;
  }
  auto tz = helmsman::MakeStepper("trapz");
  std::vector<double> y{0.0};
  tz->Step(linear, 1.0, 0.5, y);
  EXPECT_NEAR(y[0], (1.5 * 1.5 - 1) / 2, 1e-15);
  auto eu = helmsman::MakeStepper("euler");
  y = {0.0};
  eu->Step(linear, 1.0, 0.5, y);
  EXPECT_NEAR(y[0], 0.5, 1e-15);  // left-point rule: h * f(x0)
}

TEST(Integrators, UnknownNameListsKnownOnes) {
  const std::string m = MessageOf<helmsman::ConfigError>([] { helmsman::MakeStepper("rk5"); });
  EXPECT_EQ(m, "unknown integrator 'rk5'; known integrators: euler, rk4, rk_gill, trapz");
}

TEST(Integrators, UnknownNameInScenarioHasFileLineCol) {
  const std::string f = DataPath("bad_integrator.yaml");
  const std::string m = MessageOf<helmsman::ConfigError>([&] { helmsman::Scenario::Load(f, Host()); });
  EXPECT_EQ(m, f + ":5:15: error: time.integrator: unknown integrator 'rk5'; known integrators: euler, rk4, "
                   "rk_gill, trapz");
}

// Every scheme runs a scenario; the rudder-servo rate-limited phase is linear in T, which all
// four integrate exactly (the right-hand side is constant).
TEST(Integrators, EverySchemeRunsAScenario) {
  for (const auto& s : helmsman::KnownSteppers()) {
    auto run = RunScenario(DataPath("rudder_servo_step.yaml"), {"time.integrator=" + s, "time.t_end_T=0.4"});
    EXPECT_EQ(run->scenario->integrator().scheme, s);
    const auto T = run->Col("T");
    const auto d = run->Col("A.rudder_servo.delta_deg");
    // -30 + 41.6953 T while the error exceeds 7 deg (until T = 1.27). Tolerance 1e-10: the
    // URDF's 10-digit rad/s rate limit (0.03490658504) is 2 deg/s to 3e-12 relative.
    for (std::size_t i = 0; i < T.size(); ++i) EXPECT_NEAR(d[i], -30 + 2.0 * 20.84765 * T[i], 1e-10) << s;
  }
}

// A Mariner with its servo, the rudder command 10 deg, and a pulse to -10 deg for
// 0.5 <= T < 0.75, followed by `more_events` (YAML lines), in dir/pulse.yaml.
std::string PulseScenario(const TempDir& dir, const std::string& more_events) {
  const std::string path = dir / "pulse.yaml";
  WriteFile(
      path,
      "scenario: pulse\ntime: {integrator: rk4, dt_T: 0.04, t_end_T: 1.0}\nvessels:\n"
      "  - name: A\n    hull: \"" +
          SourcePath("hulls/mariner/mariner.yaml") +
          "\"\n    commands: {rudder_deg: 10.0}\n    actuators:\n      - {type: rudder_servo}\n"
          "events:\n"
          "  - {type: command_pulse, vessel: A, command: rudder_deg, value: -10, from_T: 0.5, to_T: 0.75}\n" +
          more_events);
  return path;
}

}  // namespace

// Events are called only inside [ActiveFrom(), ActiveTo()) (Event, model.hpp): a command
// pulse reports its own interval (from_s converted to T with the scenario's L/U), and the
// evaluation gives the held command outside it and the pulse's inside, with the interval
// closed at its start and open at its end, as the pulse's own test (T < from || T >= to).
TEST(Events, PulseWindowAndTheCommandsAroundIt) {
  TempDir dir;
  const std::string path =
      PulseScenario(dir,
                    "  - {type: command_pulse, vessel: A, command: rudder_deg, value: 5, mode: add, from_s: "
                    "10.4238250, to_s: 20.847650}\n");
  auto s = helmsman::Scenario::Load(path, Host());
  ASSERT_EQ(s->events().size(), 2u);
  EXPECT_EQ(s->events()[0].model->ActiveFrom(), 0.5);
  EXPECT_EQ(s->events()[0].model->ActiveTo(), 0.75);
  // The Mariner's L/U is 20.84765 s: 10.423825 s = 0.5 T and 20.84765 s = 1 T (to 1 ulp).
  EXPECT_NEAR(s->events()[1].model->ActiveFrom(), 0.5, 1e-15);
  EXPECT_NEAR(s->events()[1].model->ActiveTo(), 1.0, 1e-15);
  auto d = s->AllocateData();
  std::vector<double> dx(s->state_size());
  // (T, rudder command): before both, at the first's start (both: -10 then +5), inside,
  // at the first's end (only the second: 10 + 5), and after both.
  const double cases[][2] = {{0.25, 10.0}, {0.5, -5.0}, {0.7, -5.0}, {0.75, 15.0}, {1.0, 10.0}};
  for (const auto& c : cases) {
    d->Derivatives(c[0], d->x, dx);
    EXPECT_EQ(d->cmd[0][0], c[1]) << "T = " << c[0];
    EXPECT_EQ(d->held[0][0], 10.0) << "T = " << c[0];  // events never touch the held command
  }
}

// StageDerivatives() (Simulate's stages) keeps the commands of its last call while they
// hold: with command pulses only (ConstantWhileActive), up to the next pulse edge. In the
// same order of calls it must give bitwise the derivatives and commands of Derivatives(),
// across the pulse's edges, at a T repeated as RK4's second and third stages are, at a new
// T between two edges, and after the held command changes (with ForgetStageCommands(), as
// Simulate() calls it after a guidance sample changed it). Without the forgetting, the
// commands stay until the next edge: the test shows what the call is for.
TEST(Events, StageDerivativesKeepCommandsBetweenPulseEdges) {
  TempDir dir;
  const std::string path = PulseScenario(dir, "");
  auto s = helmsman::Scenario::Load(path, Host());
  auto stage = s->AllocateData();
  auto fresh = s->AllocateData();
  std::vector<double> x = stage->x;
  x[6] = 3.0;  // the servo's angle, away from every command: its derivative shows the command
  std::vector<double> a(s->state_size()), b(s->state_size());
  // (T, the command Derivatives gives there): the same T twice, an edge, back before it.
  const double cases[][2] = {{0.25, 10.0}, {0.5, -10.0}, {0.5, -10.0}, {0.74, -10.0},
                             {0.75, 10.0}, {0.75, 10.0}, {0.25, 10.0}};
  for (const auto& c : cases) {
    stage->StageDerivatives(c[0], x, a);
    fresh->Derivatives(c[0], x, b);
    EXPECT_EQ(stage->cmd[0][0], c[1]) << "T = " << c[0];
    EXPECT_EQ(fresh->cmd[0][0], c[1]) << "T = " << c[0];
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0) << "T = " << c[0];
  }
  // A new held command: without the forgetting, the last call's commands (held 10) stay at
  // its T and at any T before the pulse's start, T < 0.5...
  stage->held[0][0] = 20.0;
  fresh->held[0][0] = 20.0;
  stage->StageDerivatives(0.25, x, a);
  EXPECT_EQ(stage->cmd[0][0], 10.0);
  stage->StageDerivatives(0.49, x, a);
  EXPECT_EQ(stage->cmd[0][0], 10.0);
  // ...and are computed again past an edge: after the pulse, the new held command.
  stage->StageDerivatives(0.8, x, a);
  EXPECT_EQ(stage->cmd[0][0], 20.0);
  // With the forgetting, taken at once, as Derivatives() takes it.
  stage->held[0][0] = 25.0;
  fresh->held[0][0] = 25.0;
  stage->ForgetStageCommands();
  stage->StageDerivatives(0.9, x, a);
  fresh->Derivatives(0.9, x, b);
  EXPECT_EQ(stage->cmd[0][0], 25.0);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  // Derivatives() forgets them too: a stage call after it recomputes.
  stage->held[0][0] = 15.0;
  stage->Derivatives(0.3, x, b);
  stage->StageDerivatives(0.9, x, a);
  EXPECT_EQ(stage->cmd[0][0], 15.0);
}

namespace {
// An event whose value changes while it is active (it does not declare ConstantWhileActive):
// rudder_deg += 100 (T - 0.5) for T >= 0.5.
class RampEvent : public helmsman::Event {
 public:
  std::vector<helmsman::ChannelSpec> CommandsWritten() const override { return {{"rudder_deg", "deg", 0}}; }
  void Connect(const helmsman::ChannelMap& m) override { slot_ = m.Command("rudder_deg"); }
  void Apply(double T, std::vector<helmsman::Commands>& cmds) const override {
    if (T >= 0.5) cmds[0][slot_] += 100 * (T - 0.5);
  }
  std::string Describe() const override { return "test ramp"; }
  double ActiveFrom() const override { return 0.5; }

 private:
  std::size_t slot_ = 0;
};
}  // namespace

// With an event that is not constant while active, StageDerivatives() keeps the commands for
// the same T alone: each new T gets the event's value there, bitwise as Derivatives().
TEST(Events, StageDerivativesKeepCommandsOnlyForTheSameTWithAnyOtherEvent) {
  helmsman::PluginHost host;
  host.LoadDirectory(HELMSMAN_PLUGIN_DIR);
  host.registry().Add<helmsman::Event>("test_ramp",
                                       [](const helmsman::ConfigNode&, const helmsman::BuildContext&) {
                                         return std::make_unique<RampEvent>();
                                       });
  TempDir dir;
  const std::string path = PulseScenario(dir, "  - {type: test_ramp, vessel: A}\n");
  auto s = helmsman::Scenario::Load(path, host);
  auto stage = s->AllocateData();
  auto fresh = s->AllocateData();
  std::vector<double> x = stage->x;
  x[6] = 3.0;
  std::vector<double> a(s->state_size()), b(s->state_size());
  // The pulse (-10) and the ramp: -10 + 100 (T - 0.5) in the pulse, 10 + 100 (T - 0.5) after.
  const double cases[][2] = {{0.25, 10.0},
                             {0.6, -10.0 + 100 * (0.6 - 0.5)},
                             {0.6, -10.0 + 100 * (0.6 - 0.5)},
                             {0.7, -10.0 + 100 * (0.7 - 0.5)},
                             {0.8, 10.0 + 100 * (0.8 - 0.5)},
                             {0.9, 10.0 + 100 * (0.9 - 0.5)}};
  for (const auto& c : cases) {
    stage->StageDerivatives(c[0], x, a);
    fresh->Derivatives(c[0], x, b);
    EXPECT_EQ(stage->cmd[0][0], c[1]) << "T = " << c[0];
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0) << "T = " << c[0];
  }
  // At the same T the last call's commands stay (held changed, not forgotten).
  stage->held[0][0] = 20.0;
  stage->StageDerivatives(0.9, x, a);
  EXPECT_EQ(stage->cmd[0][0], 10.0 + 100 * (0.9 - 0.5));
}

// Simulate() steps RK4 and RK-Gill with a copy of the scheme per state size up to 16 (the
// size a constant) and the general loop beyond. Both must be the public steppers' arithmetic
// bit for bit: 1, 2 and 3 Mariners with their servos (7, 14 and 21 states: two fixed sizes and
// the general loop), each with its own rudder command, 50 steps against MakeStepper's scheme
// on ScenarioData::Derivatives.
TEST(Integrators, SimulateStepsAreThePublicSteppersBitForBit) {
  TempDir dir;
  for (int n = 1; n <= 3; ++n) {
    std::string yaml = "scenario: sizes\ntime: {integrator: rk4, dt_T: 0.04, t_end_T: 2.0}\nvessels:\n";
    for (int i = 0; i < n; ++i)
      yaml += "  - name: V" + std::to_string(i) + "\n    hull: \"" +
              SourcePath("hulls/mariner/mariner.yaml") + "\"\n    initial: {y_L: " + std::to_string(3 * i) +
              "}\n    commands: {rudder_deg: " + std::to_string(5 + 10 * i) +
              "}\n    actuators:\n      - {type: rudder_servo}\n";
    const std::string path = dir / ("sizes" + std::to_string(n) + ".yaml");
    WriteFile(path, yaml);
    for (const char* scheme : {"rk4", "rk_gill"}) {
      auto s = helmsman::Scenario::Load(path, Host(), {std::string("time.integrator=") + scheme});
      ASSERT_EQ(s->state_size(), static_cast<std::size_t>(7 * n));
      auto sim = s->AllocateData();
      const helmsman::RunResult r = helmsman::Simulate(*s, *sim, nullptr);
      ASSERT_EQ(r.steps, 50);
      auto ref = s->AllocateData();
      auto st = helmsman::MakeStepper(scheme);
      std::vector<double> x = ref->x;
      const helmsman::DerivFn f = [&](double T, const std::vector<double>& xs, std::vector<double>& dx) {
        ref->Derivatives(T, xs, dx);
      };
      for (long k = 0; k < r.steps; ++k) st->Step(f, k * 0.04, 0.04, x);
      ASSERT_EQ(r.final_state.size(), x.size());
      EXPECT_EQ(std::memcmp(r.final_state.data(), x.data(), x.size() * sizeof(double)), 0)
          << n << " vessels, " << scheme;
      EXPECT_NE(x[5], 0.0);  // the ship turned: the comparison is not of two initial states
    }
  }
}

// Readers that read only the vessels' states (ReadsStatesOnly, model.hpp) let Simulate()
// skip the evaluation at T_k of a step it does not record. Skipping must change no number:
// a run without a recorder (the evaluation at T_k skipped at every step but the last) ends
// bitwise where the run recording every step (evaluated at every T_k) ends, with the same
// monitor events. The range-bearing sensor, HDGRAS, SPDCTR, the collision monitor, the
// manoeuvre laws and the heading PID all declare it. A declaration that lied would show here
// (kin.u = NaN in its world) or as a different final state.
TEST(ReadsStatesOnly, RunWithoutRecorderEqualsRunRecordingEveryStep) {
  // Per-stage HDGRAS (FEA, FEB), HDGRAS sampled and held (Program #5, #6 SWTCH: the held
  // command steers), the zigzag (the rudder switches on the sampled heading) and the
  // heading PID on the KVLCC2 (sampled, held).
  for (const char* file :
       {"configs/uhrin1976/fea_approach.yaml", "configs/uhrin1976/feb_turn.yaml",
        "configs/uhrin1976/program05_approach.yaml", "configs/uhrin1976/program06_swtch.yaml",
        "configs/manoeuvres/mariner_nonlinear_zigzag_10_10.yaml",
        "configs/mmg/kvlcc2_twin_rudder_thruster.yaml"}) {
    auto s = helmsman::Scenario::Load(SourcePath(file), Host(), {"time.record_every=1"});
    auto d1 = s->AllocateData();
    helmsman::MemoryRecorder rec;
    const helmsman::RunResult every = helmsman::Simulate(*s, *d1, &rec);
    auto d2 = s->AllocateData();
    const helmsman::RunResult none = helmsman::Simulate(*s, *d2, nullptr);
    ASSERT_EQ(every.final_state.size(), none.final_state.size()) << file;
    ASSERT_GT(every.steps, 100) << file;
    for (std::size_t k = 0; k < none.final_state.size(); ++k)
      EXPECT_EQ(std::memcmp(&every.final_state[k], &none.final_state[k], sizeof(double)), 0)
          << file << ": " << s->state_names()[k] << " " << every.final_state[k] << " vs "
          << none.final_state[k];
    ASSERT_EQ(every.events.size(), none.events.size()) << file;
    for (std::size_t e = 0; e < none.events.size(); ++e) {
      EXPECT_EQ(every.events[e].T, none.events[e].T) << file;
      EXPECT_EQ(every.events[e].what, none.events[e].what) << file;
    }
  }
}
