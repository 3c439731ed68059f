// The helmsman CLI when a command fails: exit code 1, the file:line message, and nothing left
// behind: no output directory it created, no temporary file, also after Ctrl-C.
#include <sys/stat.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "support/test_support.hpp"

using namespace helmsman_test;

namespace {

const std::string kCli = ShellQuote(HELMSMAN_CLI);

// A two-ship scenario in `dir` whose SLOPES Y table is `y_csv`.
std::string SlopesScenario(const TempDir& dir, const std::string& y_csv) {
  const std::string f = dir / "slopes.yaml";
  WriteFile(f,
            "scenario: slopes_bad_table\n"
            "time: {integrator: rk4, dt_T: 0.04, t_end_T: 2.0}\n"
            "vessels:\n"
            "  - {name: A, hull: " +
                MarinerHull() +
                ", initial: {x_L: 5.0, u: 1.0}}\n"
                "  - {name: B, hull: " +
                MarinerHull() +
                ", initial: {x_L: 5.0, y_L: 0.2, u: 1.0}}\n"
                "interactions:\n"
                "  - {type: interaction_slopes, reference: A, other: B, y_table: " +
                y_csv + "}\n");
  return f;
}

// A bad data file read by a plugin during `run` is a clean error (it used to end in SIGSEGV:
// the exception's vtable lived in the plugin, unloaded before main's handler ran).
TEST(CliFailures, BadPluginDataFileIsAnErrorNotACrash) {
  TempDir cwd;
  std::string y = ReadFile(SourcePath("plugins/interaction_slopes/data/slopes_Y_force.csv"));
  std::vector<std::string> lines;
  {
    std::stringstream ss(y);
    std::string l;
    while (std::getline(ss, l)) lines.push_back(l);
  }
  ASSERT_GT(lines.size(), 7u);
  // line 7 is row I = 6; its fourth field (J02_Y0.12) becomes NaN
  std::vector<std::string> f;
  {
    std::stringstream ss(lines[6]);
    std::string x;
    while (std::getline(ss, x, ',')) f.push_back(x);
  }
  f[3] = "nan";
  lines[6].clear();
  for (std::size_t i = 0; i < f.size(); ++i) lines[6] += (i ? "," : "") + f[i];
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  const std::string bad = cwd / "bad_y.csv";
  WriteFile(bad, text);
  const std::string scen = SlopesScenario(cwd, bad);
  auto r = RunCommand(kCli + " run " + ShellQuote(scen) + " --out " + ShellQuote(cwd / "out"), cwd.str());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(
      Contains(r.err, bad +
                          ":7: J02_Y0.12: 'nan' is not finite (NaN or infinity); a cell must be a finite "
                          "decimal number (data for " +
                          scen + ":7:5)"))
      << r.err;
  EXPECT_FALSE(fs::exists(cwd / "out"));
}

// A run that blows up reports time and state and removes the output directory it created.
TEST(CliFailures, BlowUpLeavesNoOutputDirectory) {
  TempDir cwd;
  const std::string out = (fs::path(cwd / "new") / "out").string();
  auto r = RunCommand(kCli + " run " + ShellQuote(SourcePath("configs/uhrin1976/reference_turn.yaml")) +
                          " --out " + ShellQuote(out) + " --set time.blowup_limit=1e-6",
                      cwd.str());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(Contains(r.err, "numerical error at T = ")) << r.err;
  EXPECT_FALSE(fs::exists(cwd / "new")) << "the parents it created go too";
}

// --out naming an existing file is a configuration error (exit 1), not an internal error.
TEST(CliFailures, OutputPathThatIsAFile) {
  TempDir cwd;
  const std::string out = cwd / "a_file";
  WriteFile(out, "x\n");
  auto r = RunCommand(kCli + " run " + ShellQuote(SourcePath("configs/uhrin1976/reference_turn.yaml")) +
                          " --out " + ShellQuote(out) + " --set time.t_end_T=1",
                      cwd.str());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err, out +
                       ": error: output directory: the path exists and is not a directory; give a new or an "
                       "existing directory\n");
  EXPECT_EQ(ReadFile(out), "x\n");
}

// Ctrl-C during a run: the process dies of SIGINT and its temporary CSV is removed.
TEST(CliFailures, InterruptLeavesNoTemporaryFile) {
  TempDir cwd;
  const std::string out = cwd / "out";
  // A long run (10^6 T at 0.04 with every step recorded); the shell waits for the
  // temporary file of that process (timeseries.csv.tmp.<pid>), then sends SIGINT.
  const std::string script = kCli + " -q run " +
                             ShellQuote(SourcePath("configs/uhrin1976/reference_turn.yaml")) + " --out " +
                             ShellQuote(out) +
                             " --set time.t_end_T=1000000 --set time.record_every=1 & pid=$!; n=0; "
                             "while [ ! -e " +
                             ShellQuote(out) +
                             "/timeseries.csv.tmp.$pid ] && [ $n -lt 400 ]; do sleep 0.05; n=$((n+1)); done; "
                             "kill -INT $pid; wait $pid; echo \"status $?\"";
  auto r = RunCommand("sh -c " + ShellQuote(script), cwd.str());
  EXPECT_TRUE(Contains(r.out, "status 130")) << r.out << r.err;  // 128 + SIGINT
  std::vector<std::string> left;
  if (fs::exists(out))
    for (fs::directory_iterator it(out), end; it != end; ++it) left.push_back(it->path().filename().string());
  EXPECT_TRUE(left.empty()) << left.front();
}

// helmsman manoeuvre: a missing hull file, and a hull with a bad coefficient, are file errors
// (exit 1) at the hull's own file, and the output directory is not left behind.
TEST(CliFailures, ManoeuvreBadHull) {
  TempDir cwd;
  auto r = RunCommand(kCli + " manoeuvre no_such_hull.yaml --type turning_circle --out out", cwd.str());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err,
            "no_such_hull.yaml: error: cannot read the hull file; give a hull YAML such as "
            "hulls/mariner/mariner.yaml\n");
  // A copy of the Mariner with Nr = .nan (the URDF beside it, as the YAML names it).
  const std::string dir = cwd / "hull";
  fs::create_directories(dir);
  fs::copy_file(SourcePath("hulls/mariner/mariner.urdf"), fs::path(dir) / "mariner.urdf");
  std::string y = ReadFile(MarinerHull());
  const auto at = y.find("Nr:");
  ASSERT_NE(at, std::string::npos);
  const auto eol = y.find('\n', at);
  y = y.substr(0, at) + "Nr: .nan" + y.substr(eol);
  WriteFile(dir + "/mariner.yaml", y);
  r = RunCommand(kCli + " manoeuvre hull/mariner.yaml --type turning_circle --out out", cwd.str());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(Contains(r.err, "/hull/mariner.yaml:")) << r.err;
  EXPECT_TRUE(Contains(r.err, ": error: coefficients.Nr: '.nan' is not finite; use a finite number"))
      << r.err;
  EXPECT_FALSE(fs::exists(cwd / "out"));
}

// A directory given where a CSV file is expected.
TEST(CliFailures, FitDataIsADirectory) {
  TempDir cwd;
  auto r =
      RunCommand(kCli + " fit switching-curve --data " + ShellQuote(cwd.str()) + " --out out", cwd.str());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err, cwd.str() + ": is a directory; give a CSV file\n");
  EXPECT_FALSE(fs::exists(cwd / "out"));
}

// A directory where a YAML file is expected, and a --set index too large for any list:
// configuration errors (exit 1), not internal errors (exit 3).
TEST(CliFailures, DirectoryAndHugeIndex) {
  TempDir cwd;
  auto r = RunCommand(kCli + " run " + ShellQuote(cwd.str()), cwd.str());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err, cwd.str() + ": error: is a directory; give a YAML file\n");
  const std::string turn = SourcePath("configs/uhrin1976/reference_turn.yaml");
  r = RunCommand(
      kCli + " run " + ShellQuote(turn) + " --out out --set 'vessels[99999999999999999999].initial.u=1'",
      cwd.str());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(Contains(r.err, turn + ": error: --set vessels[99999999999999999999].initial.u=1: index "
                                     "[99999999999999999999] is out of range"))
      << r.err;
  EXPECT_FALSE(fs::exists(cwd / "out"));
}

// `check` validates optimisation files too (their spec, optimiser and objective), and a bad
// tunable is reported at its key in the optimisation file.
TEST(CliFailures, CheckValidatesOptimisationFiles) {
  TempDir cwd;
  const std::string good = SourcePath("configs/optimize/fea_approach.yaml");
  auto r = RunCommand(kCli + " check " + ShellQuote(good), cwd.str());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, good + ": ok (optimisation of ")) << r.out;
  std::string text = ReadFile(good);
  const auto at = text.find("gains.approach.RSENS\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("gains.approach.RSENS").size(), "gains.approach.RSENZ");
  const std::string rel = "scenario: ../uhrin1976/fea_approach.yaml";
  const auto sc = text.find(rel);
  ASSERT_NE(sc, std::string::npos);
  text.replace(sc, rel.size(), "scenario: " + SourcePath("configs/uhrin1976/fea_approach.yaml"));
  const std::string bad = cwd / "bad_fea.yaml";
  WriteFile(bad, text);
  r = RunCommand(kCli + " check " + ShellQuote(bad), cwd.str());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(Contains(
      r.err, bad + ":12:29: error: parameters[0].tunable: 'guidance[0].gains.approach.RSENZ' is not a "
                   "tunable of "))
      << r.err;
}

// --- hostile inputs at the CLI (issue 10): an error and its exit status within seconds,
// never a crash or a hang (`timeout` turns a hang into exit 137). Unit tests of the same
// classes: tests/unit/test_robustness.cpp.

CommandResult RunWithDeadline(const std::string& args, const std::string& cwd, int seconds = 30) {
  return RunCommand("timeout -s KILL " + std::to_string(seconds) + " " + kCli + " " + args, cwd);
}

// fea_approach.yaml copied into `dir` (its scenario path made absolute), with `edit` applied.
std::string OptimisationCopy(const TempDir& dir, const std::function<void(std::string&)>& edit) {
  std::string text = ReadFile(SourcePath("configs/optimize/fea_approach.yaml"));
  const std::string rel = "scenario: ../uhrin1976/fea_approach.yaml";
  const auto sc = text.find(rel);
  EXPECT_NE(sc, std::string::npos);
  if (sc != std::string::npos)
    text.replace(sc, rel.size(), "scenario: " + SourcePath("configs/uhrin1976/fea_approach.yaml"));
  edit(text);
  const std::string f = dir / "opt.yaml";
  WriteFile(f, text);
  return f;
}

TEST(CliRobustness, AliasCycleInOptimisationFile) {
  TempDir cwd;
  const std::string f = OptimisationCopy(cwd, [](std::string& t) { t += "extra: &o {x: *o}\n"; });
  const std::string text = ReadFile(f);
  const auto line = std::to_string(std::count(text.begin(), text.end(), '\n'));  // the last line
  const std::string want = f + ":" + line +
                           ":15: error: extra.x: alias '*o' is inside the node of its own anchor '&o' "
                           "(a cycle); an alias may only repeat a complete node written before it\n";
  for (const std::string& cmd : {"check " + ShellQuote(f), "optimize " + ShellQuote(f) + " --out out"}) {
    auto r = RunWithDeadline(cmd, cwd.str());
    EXPECT_EQ(r.exit_code, 1) << cmd << r.err;
    EXPECT_EQ(r.err, want) << cmd;
  }
  EXPECT_FALSE(fs::exists(cwd / "out"));
}

TEST(CliRobustness, HugeTunableIndexIsAConfigError) {
  TempDir cwd;
  const std::string f = OptimisationCopy(cwd, [](std::string& t) {
    const std::string from = "guidance[0].gains.approach.RSENS\"";
    t.replace(t.find(from), from.size(), "guidance[99999999999999999999].gains.approach.RSENS\"");
  });
  auto r = RunWithDeadline("check " + ShellQuote(f), cwd.str());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(Contains(
      r.err, f + ":12:29: error: parameters[0].tunable: 'guidance[99999999999999999999].gains.approach."
                 "RSENS' is not a tunable of "))
      << r.err;
  EXPECT_FALSE(Contains(r.err, "internal error")) << r.err;
}

TEST(CliRobustness, FifoAsScenario) {
  TempDir cwd;
  const std::string fifo = cwd / "fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string want = fifo + ": error: is a FIFO (named pipe), not a regular file; give a YAML file\n";
  for (const std::string& cmd : {"run " + ShellQuote(fifo) + " --out out", "check " + ShellQuote(fifo)}) {
    auto r = RunWithDeadline(cmd, cwd.str());
    EXPECT_EQ(r.exit_code, 1) << cmd << r.err;
    EXPECT_EQ(r.err, want) << cmd;
  }
  EXPECT_FALSE(fs::exists(cwd / "out"));
}

TEST(CliRobustness, AbsurdStepCountAndLongName) {
  TempDir cwd;
  const std::string turn = SourcePath("configs/uhrin1976/reference_turn.yaml");
  auto r = RunWithDeadline("run " + ShellQuote(turn) + " --set time.t_end_T=1e12 --out out", cwd.str());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(
      r.err,
      turn +
          ": --set time.t_end_T: error: time.t_end_T: the run would take 2.5e+13 steps (t_end_T = 1e12 / "
          "dt_T = 0.04); at most 100000000 steps are allowed: use a larger step or a shorter run, or "
          "raise time.max_steps\n");
  // a name too long for the default output directory out/<name>
  r = RunWithDeadline("run " + ShellQuote(turn) + " --set scenario=" + std::string(256, 'n'), cwd.str());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(
      r.err,
      turn +
          ": --set scenario: error: scenario: the scenario name has 256 bytes, longer than the file-name "
          "limit; the name is the default output directory out/<name>: at most 255 bytes\n");
  EXPECT_FALSE(fs::exists(cwd / "out"));
}

TEST(CliRobustness, PluginDirectoryWithFifoAndTruncatedLibrary) {
  TempDir cwd;
  const std::string dir = cwd / "plugins";
  fs::create_directories(dir);
  const std::string fifo = dir + "/libhelmsman_plugin_fifo.so";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto r = RunWithDeadline("plugins --plugin-dir " + ShellQuote(dir), cwd.str());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err,
            "helmsman: warning: " + fifo + ": skipped: it is a FIFO (named pipe), not a regular file\n");
  EXPECT_TRUE(Contains(r.out, "rudder_servo")) << r.out;
  // a truncated copy of a real plugin: a plugin error naming the file, not SIGBUS
  const std::string text = ReadFile(std::string(HELMSMAN_PLUGIN_DIR) + "/libhelmsman_plugin_rudder_servo.so");
  const std::string cut = dir + "/libhelmsman_plugin_cut.so";
  WriteFile(cut, text.substr(0, text.size() * 2 / 3));
  r = RunWithDeadline("plugins --plugin-dir " + ShellQuote(dir), cwd.str());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(Contains(r.err, cut + ": cannot load library: its ")) << r.err;
  EXPECT_TRUE(
      Contains(r.err,
               "the file is truncated; check that it was built for this Helmsman (rebuild or reinstall "
               "it)\n"))
      << r.err;
}

TEST(CliRobustness, UnexpectedArguments) {
  TempDir cwd;
  auto r = RunWithDeadline("plugins extra-arg", cwd.str());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "helmsman: plugins takes no arguments: unexpected argument 'extra-arg'\n"))
      << r.err;
  r = RunWithDeadline("interaction --dy '' --out out", cwd.str());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(
      r.err, "helmsman: --dy is empty; give one or more lateral separations in L, e.g. --dy 0.1,0.2\n"))
      << r.err;
  r = RunWithDeadline("interaction --dy 0.1, --out out", cwd.str());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(
      Contains(r.err, "helmsman: --dy '0.1,' has an empty entry; give numbers separated by single commas\n"))
      << r.err;
  r = RunWithDeadline(
      "interaction --model interaction_slopes --param interaction_famic.speed_factor=reference_speed_squared"
      " --out out",
      cwd.str());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err,
                       "helmsman: --param interaction_famic.speed_factor=reference_speed_squared: model "
                       "'interaction_famic' is not selected (selected: interaction_slopes); add --model "
                       "interaction_famic or drop the --param\n"))
      << r.err;
  r = RunWithDeadline("interaction --param interaction_famic --out out", cwd.str());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "helmsman: --param interaction_famic: expected TYPE.key=value")) << r.err;
  EXPECT_FALSE(fs::exists(cwd / "out"));
}

}  // namespace
