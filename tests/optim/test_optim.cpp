// Optimisation: tunables on one loaded scenario (serial == parallel, bit for bit), the
// objectives of configs/optimize at the published gains (FEA V03, FEB V05), a short BOXPLX
// run that lowers the cost, and `helmsman optimize` checkpoint/resume.
#include <gtest/gtest.h>

#include <boost/filesystem.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "helmsman/output.hpp"
#include "helmsman/scenario.hpp"
#include "helmsman/simulator.hpp"
#include "optimize.hpp"

using namespace helmsman;
namespace fs = boost::filesystem;

namespace {

const std::string kSrc = HELMSMAN_SOURCE_DIR;

struct Fixture {
  PluginHost host;
  Fixture() { host.LoadDirectory(HELMSMAN_PLUGIN_DIR); }
};

std::string Slurp(const std::string& p) {
  std::ifstream in(p);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// The optimisation file `name` of configs/optimize with its scenario path made absolute and
// `optimizer_extra` replacing the optimizer block; written to DIR/opt.yaml.
std::string WriteVariant(const std::string& name, const std::string& dir,
                         const std::string& optimizer_block) {
  std::string t = Slurp(kSrc + "/configs/optimize/" + name + ".yaml");
  const std::string key = "scenario: ../uhrin1976/";
  t.replace(t.find(key), key.size(), "scenario: " + kSrc + "/configs/uhrin1976/");
  const auto a = t.find("optimizer:\n"), b = t.find("threads:");
  t = t.substr(0, a) + optimizer_block + t.substr(b);
  fs::create_directories(dir);
  const std::string p = dir + "/opt.yaml";
  std::ofstream(p) << t;
  return p;
}

int RunCli(const std::string& args, std::string* out = nullptr) {
  const std::string cmd = std::string(HELMSMAN_CLI) + " " + args +
                          " > /tmp/helmsman_optim_cli.$$ 2>&1; rc=$?; cat /tmp/helmsman_optim_cli.$$; rm -f "
                          "/tmp/helmsman_optim_cli.$$; exit $rc";
  FILE* f = popen(cmd.c_str(), "r");
  std::string s;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, f)) s.append(buf, n);
  const int st = pclose(f);
  if (out) *out = s;
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

std::string JsonField(const std::string& json, const std::string& key) {
  const auto p = json.find("\"" + key + "\": ");
  if (p == std::string::npos) return "";
  const auto s = p + key.size() + 4;
  return json.substr(s, json.find('\n', s) - s);
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Tunables

TEST(Tunables, PathsAndErrors) {
  Fixture fx;
  auto s = Scenario::Load(kSrc + "/configs/uhrin1976/fea_approach.yaml", fx.host);
  auto d = s->AllocateData();
  const auto paths = d->TunablePaths();
  for (const char* p : {"guidance[0].DD", "guidance[0].gains.fixed.RSENS", "guidance[0].gains.approach.VFBG"})
    EXPECT_NE(std::find(paths.begin(), paths.end(), p), paths.end()) << p;
  d->SetTunable("guidance[0].gains.approach.RSENS", 1.5);
  d->SetTunable("guidance[hdgras_autopilot].DD", 0.25);  // by id
  try {
    d->SetTunable("guidance[0].gains.approach.RSENSE", 1.0);
    FAIL();
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("fea_approach.yaml: error: tunable 'guidance[0].gains.approach.RSENSE'"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("known tunables: guidance[0].DD, guidance[0].gains.fixed.RSENS"), std::string::npos)
        << m;
  }
  EXPECT_THROW(d->SetTunable("guidance[1].gains.approach.RSENS", 1.0), ConfigError);  // ras_speed: none
  EXPECT_THROW(d->SetTunable("guidance[7].DD", 1.0), ConfigError);
  EXPECT_THROW(d->SetTunable("vessels[0].DD", 1.0), ConfigError);
  // A scheduled law offers the three sets, not `fixed`.
  auto s6 = Scenario::Load(kSrc + "/configs/uhrin1976/program06_swtch.yaml", fx.host);
  auto d6 = s6->AllocateData();
  d6->SetTunable("guidance[0].gains.turn.RGN", 40.0);
  d6->SetTunable("guidance[0].gains.settling.RSENS", 3.0);
  EXPECT_THROW(d6->SetTunable("guidance[0].gains.fixed.RGN", 40.0), ConfigError);
}

TEST(Tunables, ChangeOneRunOnly) {
  // Run 1 with the scenario's gains, run 2 with a tuned RGN, run 3 again without: 1 == 3 != 2,
  // and the recorded active gain follows the tunable.
  Fixture fx;
  auto s = Scenario::Load(kSrc + "/configs/uhrin1976/fea_approach.yaml", fx.host);
  auto run = [&](double rgn) {
    auto d = s->AllocateData();
    if (rgn > 0) d->SetTunable("guidance[0].gains.approach.RGN", rgn);
    MemoryRecorder m;
    Simulate(*s, *d, &m);
    return std::make_pair(m.Column("rel.A.B.ADY").back(), m.Column("hdgras_autopilot.RGN").front());
  };
  const auto a = run(0), b = run(30.0), c = run(0);
  EXPECT_EQ(a.first, c.first);
  EXPECT_NE(a.first, b.first);
  EXPECT_EQ(a.second, 23.4185);
  EXPECT_EQ(b.second, 30.0);
}

TEST(Tunables, ParallelEqualsSerialBitForBit) {
  Fixture fx;
  optimize::Loaded L = optimize::LoadSpec(kSrc + "/configs/optimize/fea_approach.yaml", fx.host);
  optimize::Objective obj(L.spec, fx.host);
  const std::vector<std::vector<double>> xs = {{1.86642, 2.3869, 23.4185, 4.35162},
                                               {1.0, 1.0, 10.0, 1.0},
                                               {1.5, 3.0, 30.0, 3.0},
                                               {0.5, 5.0, 40.0, 6.0},
                                               {1.9, 0.5, 15.0, 2.0},
                                               {1.2, 2.0, 25.0, 4.0}};
  std::vector<double> serial, parallel, single;
  obj.set_threads(1);
  obj.EvaluateBatch(xs, serial);
  obj.set_threads(4);
  obj.EvaluateBatch(xs, parallel);
  for (std::size_t i = 0; i < xs.size(); ++i) {
    EXPECT_EQ(serial[i], parallel[i]) << i;
    EXPECT_EQ(serial[i], obj.Evaluate(xs[i])) << i;
  }
  EXPECT_NE(serial[0], serial[1]);
}

// ---------------------------------------------------------------------------------------
// FEA / FEB / FEC objectives

TEST(Objectives, FeaAtTableIII1Gains) {
  // V03: thesis OBJ = 60.7103 (seed 859). Calibration digest section 2: 60.719 with SLOPES
  // legacy/coded, everything from the current RK entry. Measured here: 60.7159 (trapezoidal
  // cost over the recorded steps instead of RK-Gill cost states; +0.0056 = 0.009 % from the
  // thesis). Tolerance 0.05 (0.08 %): the digest's per-step/per-stage interaction choice
  // alone moves V03 by 0.02; the regression pin is 1e-3.
  Fixture fx;
  optimize::Loaded L = optimize::LoadSpec(kSrc + "/configs/optimize/fea_approach.yaml", fx.host);
  optimize::Objective obj(L.spec, fx.host);
  const double f = obj.Evaluate({1.86642, 2.3869, 23.4185, 4.35162});  // timing: build/bin/bench_optimize
  std::printf("FEA at Table III-1 gains: OBJ = %.6f (thesis 60.7103)\n", f);
  EXPECT_NEAR(f, 60.7103, 0.05);
  EXPECT_NEAR(f, 60.7159, 1e-3);
  // The listing's 3-gain variant (VFBG = 0) is unstable (digest: 7941).
  EXPECT_GT(obj.Evaluate({1.86642, 2.3869, 23.4185, 0.0}), 1000.0);
}

TEST(Objectives, FebAtTableIII2Gains) {
  // V05: thesis OBJ = 0.009145 (seed 945) is NOT reproduced: the model gives 0.01373
  // (calibration digest: 0.01402, section 4 discusses why). Pinned to the model's value.
  Fixture fx;
  optimize::Loaded L = optimize::LoadSpec(kSrc + "/configs/optimize/feb_turn.yaml", fx.host);
  optimize::Objective obj(L.spec, fx.host);
  const double f = obj.Evaluate({1.99765, 0.7357, 49.9776, 0.084028});
  std::printf("FEB at Table III-2 gains: OBJ = %.6f (thesis 0.009145, digest 0.0140)\n", f);
  EXPECT_NEAR(f, 0.013731, 2e-5);  // the regression pin: 0.15 %, the pin's 5 printed figures plus margin
  EXPECT_GT(f / 0.009145, 1.4);    // documents the deviation
}

TEST(Objectives, FecPenaltyAndTableIII4) {
  Fixture fx;
  optimize::Loaded L = optimize::LoadSpec(kSrc + "/configs/optimize/fec_speed.yaml", fx.host);
  optimize::Objective obj(L.spec, fx.host);
  const double f = obj.Evaluate({0.729});
  std::printf("FEC at SW = 0.729: J = %.6f (Table III-4: 1.223071)\n", f);
  EXPECT_NEAR(f, 1.223071, 0.05 * 1.223071);  // digest: costs within ~3-6 %; measured 1.2484 (+2.1 %)
  // The limit: FEC's IF (ABS(ADX).GT.2.0) ... FE = 1.0E06, here with a limit of 1.0 L that the
  // start (ADX0 = -1.1) already violates.
  optimize::Loaded L2 = optimize::LoadSpec(kSrc + "/configs/optimize/fec_speed.yaml", fx.host);
  L2.spec.limits.at(0).max_abs = 1.0;
  optimize::Objective obj2(L2.spec, fx.host);
  EXPECT_EQ(obj2.Evaluate({0.729}), 1.0e6);
}

TEST(Objectives, ConfigErrors) {
  Fixture fx;
  const std::string dir = (fs::temp_directory_path() / fs::unique_path("helmsman_optim_%%%%%%")).string();
  fs::create_directories(dir);
  auto write = [&](const std::string& body) {
    std::ofstream(dir + "/o.yaml") << "optimization: t\nscenario: " << kSrc
                                   << "/configs/uhrin1976/fea_approach.yaml\n"
                                   << body;
    return dir + "/o.yaml";
  };
  const std::string ok_cost = "cost:\n  terms:\n    - {signal: rel.A.B.ADY, kind: iae, target: 0.2}\n";
  // unknown key
  try {
    optimize::LoadSpec(write("parameters:\n  - {name: a, tunable: \"guidance[0].DD\", lower: 0, upper: 1, "
                             "start: 0.2, typo: 1}\n" +
                             ok_cost + "optimizer: {type: box_complex}\n"),
                       fx.host);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("typo"), std::string::npos) << e.what();
  }
  // start outside the bounds
  EXPECT_THROW(
      optimize::LoadSpec(
          write("parameters:\n  - {name: a, tunable: \"guidance[0].DD\", lower: 0, upper: 1, start: 2}\n" +
                ok_cost + "optimizer: {type: box_complex}\n"),
          fx.host),
      ConfigError);
  // unknown optimizer
  EXPECT_THROW(
      optimize::LoadSpec(
          write("parameters:\n  - {name: a, tunable: \"guidance[0].DD\", lower: 0, upper: 1, start: 0.2}\n" +
                ok_cost + "optimizer: {type: simplex}\n"),
          fx.host),
      ConfigError);
  // unknown tunable and unknown signal: at Objective construction, before any optimisation
  {
    auto L = optimize::LoadSpec(
        write("parameters:\n  - {name: a, tunable: \"guidance[0].XX\", lower: 0, upper: 1, start: 0.2}\n" +
              ok_cost + "optimizer: {type: box_complex}\n"),
        fx.host);
    EXPECT_THROW(optimize::Objective(L.spec, fx.host), ConfigError);
  }
  {
    auto L = optimize::LoadSpec(
        write("parameters:\n  - {name: a, tunable: \"guidance[0].DD\", lower: 0, upper: 1, start: 0.2}\n"
              "cost:\n  terms:\n    - {signal: rel.A.B.ADZ}\noptimizer: {type: box_complex}\n"),
        fx.host);
    try {
      optimize::Objective o(L.spec, fx.host);
      FAIL();
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("no signal 'rel.A.B.ADZ'"), std::string::npos) << e.what();
    }
  }
  fs::remove_all(dir);
}

// Regression (fixed): an unknown tunable or --set path was blamed on the scenario file (no
// line:col; a bad `set:` path only at the first evaluation, after the output directory was
// made), an unknown signal on the whole optimisation file; a cost window beyond the run was
// accepted; 'eror' for numerical_error_cost did not mention the keyword. Each error is now
// at its key of the optimisation file, before any optimisation.
TEST(Objectives, ErrorsPointIntoTheOptimisationFile) {
  Fixture fx;
  const std::string dir = (fs::temp_directory_path() / fs::unique_path("helmsman_optim_%%%%%%")).string();
  fs::create_directories(dir);
  const std::string scen = kSrc + "/configs/uhrin1976/fea_approach.yaml";
  const std::string f = dir + "/o.yaml";
  // Line 1 optimization, 2 scenario, 3 parameters, 4 the parameter, 5 cost, 6...
  auto error = [&](const std::string& body) -> std::string {
    std::ofstream(f) << "optimization: t\nscenario: " << scen << "\nparameters:\n"
                     << body << "optimizer: {type: box_complex}\n";
    try {
      optimize::Loaded L = optimize::LoadSpec(f, fx.host);
      optimize::Objective o(L.spec, fx.host);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "(no error)";
  };
  const std::string dd = "  - {name: a, tunable: \"guidance[0].DD\", lower: 0, upper: 1, start: 0.2}\n";
  const std::string cost = "cost:\n  terms:\n    - {signal: rel.A.B.ADY, kind: iae, target: 0.2}\n";
  const std::string tunables = "; known tunables: guidance[0].DD, guidance[0].gains.fixed.RSENS, ";
  auto starts = [](const std::string& m, const std::string& prefix) { return m.rfind(prefix, 0) == 0; };

  std::string m =
      error("  - {name: a, tunable: \"guidance[0].XX\", lower: 0, upper: 1, start: 0.2}\n" + cost);
  EXPECT_TRUE(starts(
      m, f + ":4:24: error: parameters[0].tunable: 'guidance[0].XX' is not a tunable of " + scen +
             ": guidance law 'hdgras_autopilot' (type hdgras_autopilot) has no tunable 'XX'" + tunables))
      << m;
  m = error("  - {name: a, tunable: \"guidance[7].DD\", lower: 0, upper: 1, start: 0.2}\n" + cost);
  EXPECT_TRUE(starts(m, f + ":4:24: error: parameters[0].tunable: 'guidance[7].DD' is not a tunable of " +
                            scen + ": no guidance law '7' (the scenario has 2)" + tunables))
      << m;
  m = error("  - {name: a, set: \"time.dt_TT\", lower: 0.02, upper: 0.08, start: 0.04}\n" + cost);
  EXPECT_EQ(m, f + ":4:20: error: parameters[0].set: the scenario " + scen +
                   " rejects --set time.dt_TT (at the start "
                   "value 0.04): time: key 'dt_TT' is not a parameter; did you mean 'dt_T'? known keys: "
                   "blowup_limit, dt_T, dt_s, integrator, "
                   "record_every, t_end_T, t_end_s");
  m = error(dd + "cost:\n  terms:\n    - {signal: rel.A.B.ADZ}\n");
  EXPECT_TRUE(
      starts(m, f + ":7:16: error: cost.terms[0].signal: the scenario records no signal 'rel.A.B.ADZ'; "
                    "recorded signals: t_s, T, A.x_L, "))
      << m;
  // ...also with a `set:` parameter (the scenario at the start point), and for a limit.
  m = error("  - {name: a, set: \"time.dt_T\", lower: 0.02, upper: 0.08, start: 0.04}\n" + cost +
            "  limits:\n    - {signal: rel.A.B.ADZ, max_abs: 2}\n");
  EXPECT_TRUE(
      starts(m, f + ":9:16: error: cost.limits[0].signal: the scenario records no signal 'rel.A.B.ADZ'; "
                    "recorded signals: t_s, T, A.x_L, "))
      << m;
  m = error(dd + "cost:\n  window_T: [0.0, 500.0]\n  terms:\n    - {signal: rel.A.B.ADY}\n");
  EXPECT_EQ(m, f + ":6:13: error: cost.window_T: [0, 500] is not within the run (the scenario " + scen +
                   " runs from T = 0 to t_end_T = 20); allowed: 0 <= T0 < T1 <= 20");
  m = error(dd + "cost:\n  window_T: [-1.0, 10.0]\n  terms:\n    - {signal: rel.A.B.ADY}\n");
  EXPECT_TRUE(starts(m, f + ":6:13: error: cost.window_T: [-1, 10] is not within the run")) << m;
  EXPECT_EQ(error(dd + "cost:\n  window_T: [5.0, 20.0]\n  terms:\n    - {signal: rel.A.B.ADY}\n"),
            "(no error)");
  const std::string word =
      "; write a finite decimal number (the cost of a run that blows up, e.g. 1.0e6) or 'error' "
      "(stop the optimisation at the first numerical error)";
  EXPECT_EQ(
      error(dd + cost + "  numerical_error_cost: eror\n"),
      f + ":8:25: error: cost.numerical_error_cost: 'eror' is neither a finite number nor the word 'error'" +
          word);
  EXPECT_EQ(
      error(dd + cost + "  numerical_error_cost: .nan\n"),
      f + ":8:25: error: cost.numerical_error_cost: '.nan' is neither a finite number nor the word 'error'" +
          word);
  EXPECT_EQ(error(dd + cost + "  numerical_error_cost: error\n"), "(no error)");
  EXPECT_EQ(error(dd + cost + "  numerical_error_cost: 1.0e6\n"), "(no error)");

  // The CLI: exit 1, the message, and no output directory.
  std::ofstream(f) << "optimization: t\nscenario: " << scen << "\nparameters:\n"
                   << "  - {name: a, set: \"time.dt_TT\", lower: 0.02, upper: 0.08, start: 0.04}\n"
                   << cost << "optimizer: {type: box_complex}\n";
  std::string out;
  EXPECT_EQ(RunCli("optimize " + f + " --out " + dir + "/out -q", &out), 1) << out;
  EXPECT_NE(out.find(f + ":4:20: error: parameters[0].set: "), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir + "/out"));
  fs::remove_all(dir);
}

// A run that blows up with numerical_error_cost: error stops the optimisation (exit 1) and,
// at the first batch, leaves no output directory behind (it used to leave an empty one).
TEST(OptimizeCli, NumericalErrorAtTheFirstBatchWritesNothing) {
  const std::string dir = (fs::temp_directory_path() / fs::unique_path("helmsman_optim_%%%%%%")).string();
  fs::create_directories(dir);
  // dt_T = 30 (the start point) blows the turn up at T = 60.
  std::ofstream(dir + "/s.yaml") << "scenario: blowup\ntime: {integrator: rk4, dt_T: 0.04, t_end_T: 2000.0}\n"
                                    "vessels:\n  - name: A\n    hull: "
                                 << kSrc
                                 << "/hulls/mariner/mariner.yaml\n"
                                    "    initial: {x_L: 5.0, y_L: 0.0, psi_deg: 0.0, u: 1.0, v: 0.1}\n"
                                    "    actuators:\n      - type: rudder_servo\n";
  std::ofstream(dir + "/o.yaml")
      << "optimization: blowup\nscenario: s.yaml\nparameters:\n"
         "  - {name: DT, set: \"time.dt_T\", lower: 20.0, upper: 40.0, start: 30.0}\n"
         "cost:\n  terms:\n    - {signal: A.y_L}\n  numerical_error_cost: error\n"
         "optimizer: {type: box_complex, NTA: 10}\nthreads: 1\n";
  std::string out;
  EXPECT_EQ(RunCli("optimize " + dir + "/o.yaml --out " + dir + "/out -q", &out), 1) << out;
  EXPECT_NE(out.find("numerical error at T = 60"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir + "/out"));
  fs::remove_all(dir);
}

// ---------------------------------------------------------------------------------------
// Short optimisation runs

TEST(ShortRun, BoxLowersFeaCost) {
  Fixture fx;
  const std::string dir = (fs::temp_directory_path() / fs::unique_path("helmsman_optim_%%%%%%")).string();
  const std::string file = WriteVariant(
      "fea_approach", dir, "optimizer:\n  type: box_complex\n  R: 2.0\n  NTA: 400\n  max_evaluations: 40\n");
  optimize::Loaded L = optimize::LoadSpec(file, fx.host);
  optimize::Objective obj(L.spec, fx.host);
  obj.set_threads(2);
  OptimProblem p = obj.Problem();
  const double f0 = obj.Evaluate(p.start);
  const OptimResult r = L.optimizer->Minimize(p);
  std::printf(
      "short BOXPLX on FEA: start cost %.4f -> %.4f at (%.5f, %.5f, %.5f, %.5f), %ld evaluations, %s\n", f0,
      r.f, r.x[0], r.x[1], r.x[2], r.x[3], r.evaluations, r.reason.c_str());
  EXPECT_LT(r.f, f0);
  EXPECT_LE(r.evaluations, 40 + 12);  // the budget is checked per trial
  EXPECT_EQ(r.code, 4);
  EXPECT_EQ(obj.Evaluate(r.x), r.f);
  fs::remove_all(dir);
}

TEST(ShortRun, NloptLowersFebCost) {
  Fixture fx;
  const std::string dir = (fs::temp_directory_path() / fs::unique_path("helmsman_optim_%%%%%%")).string();
  const std::string file =
      WriteVariant("feb_turn", dir, "optimizer:\n  type: nlopt:LN_SBPLX\n  max_evaluations: 25\n");
  optimize::Loaded L = optimize::LoadSpec(file, fx.host);
  optimize::Objective obj(L.spec, fx.host);
  OptimProblem p = obj.Problem();
  const double f0 = obj.Evaluate(p.start);
  const OptimResult r = L.optimizer->Minimize(p);
  std::printf("short LN_SBPLX on FEB: %.6f -> %.6f, %ld evaluations, %s\n", f0, r.f, r.evaluations,
              r.reason.c_str());
  EXPECT_LT(r.f, f0);
  EXPECT_EQ(r.evaluations, 25);
  fs::remove_all(dir);
}

// ---------------------------------------------------------------------------------------
// CLI: checkpoint / resume

TEST(OptimizeCli, ResumeGivesTheUninterruptedResult) {
  const std::string dir = (fs::temp_directory_path() / fs::unique_path("helmsman_optim_%%%%%%")).string();
  const std::string file =
      WriteVariant("fea_approach", dir, "optimizer:\n  type: box_complex\n  R: 2.0\n  NTA: 15\n");
  const std::string pd;  // the CLI of the build tree loads its own plugin directory
  std::string out;
  ASSERT_EQ(RunCli("optimize " + file + " --out " + dir + "/full --threads 2" + pd, &out), 0) << out;
  // Interrupted after 5 new evaluations (inside the initial complex's batch of 7), then after
  // 6 more, then resumed to the end.
  EXPECT_EQ(RunCli("optimize " + file + " --out " + dir + "/part --threads 2 --stop-after 5" + pd, &out), 130)
      << out;
  EXPECT_NE(out.find("interrupted"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(dir + "/part/checkpoint"));
  EXPECT_FALSE(fs::exists(dir + "/part/best.json"));
  EXPECT_EQ(RunCli("optimize " + file + " --out " + dir + "/part --threads 1 --stop-after 6" + pd, &out), 130)
      << out;
  ASSERT_EQ(RunCli("optimize " + file + " --out " + dir + "/part --threads 2" + pd, &out), 0) << out;
  EXPECT_NE(out.find("replayed"), std::string::npos) << out;
  const std::string a = Slurp(dir + "/full/best.json"), b = Slurp(dir + "/part/best.json");
  for (const char* k : {"best", "cost", "evaluations", "trials", "code", "termination"})
    EXPECT_EQ(JsonField(a, k), JsonField(b, k)) << k;
  EXPECT_EQ(Slurp(dir + "/full/history.csv"), Slurp(dir + "/part/history.csv"));
  EXPECT_NE(JsonField(b, "replayed_evaluations"), "0");
  // A different configuration does not resume from this checkpoint.
  std::ofstream(file, std::ios::app) << "# changed\n";
  EXPECT_EQ(RunCli("optimize " + file + " --out " + dir + "/part" + pd, &out), 1) << out;
  EXPECT_NE(out.find("different optimisation file"), std::string::npos) << out;
  fs::remove_all(dir);
}
