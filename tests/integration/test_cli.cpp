// The helmsman CLI (tools/cli), run as a separate process: outputs, exit codes and
// the guarantee that a failed run or check writes nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "support/test_support.hpp"

using namespace helmsman_test;

namespace {

const std::string kCli = ShellQuote(HELMSMAN_CLI);
std::string Turn() { return SourcePath("configs/uhrin1976/reference_turn.yaml"); }

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::stringstream ss(s);
  while (std::getline(ss, cur, sep)) out.push_back(cur);
  return out;
}

TEST(Cli, RunWritesTimeseriesAndSummary) {
  TempDir cwd;
  const std::string out = cwd / "out";
  auto r = RunCommand(
      kCli + " run " + ShellQuote(Turn()) + " --out " + ShellQuote(out) + " --set time.t_end_T=2", cwd.str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // stderr is not a terminal: no progress output
  EXPECT_TRUE(Contains(r.out, "reference_turn: 50 steps of rk4 (dt_T = 0.04) in ")) << r.out;
  EXPECT_TRUE(Contains(r.out, "wrote " + out + "/timeseries.csv and " + out + "/summary.json")) << r.out;
  // Exactly the two files, no temporary files left.
  EXPECT_EQ(cwd.Entries(), (std::vector<std::string>{"out", "out/summary.json", "out/timeseries.csv"}));

  const auto lines = Split(ReadFile(out + "/timeseries.csv"), '\n');
  ASSERT_GE(lines.size(), 2u);
  const auto header = Split(lines[0], ',');
  for (const char* c : {"t_s", "T", "A.x_L", "A.y_L", "A.psi_deg", "A.u", "A.v", "A.r", "A.rudder_deg"})
    EXPECT_NE(std::find(header.begin(), header.end(), c), header.end()) << c << " not in " << lines[0];
  // Commands some component reads (the servo's rudder_deg) and signals with a writer (its
  // rudder_rad) are recorded; the speed command, which nothing on A reads, is not.
  for (const char* c : {"A.cmd.rudder_deg", "A.sig.rudder_rad"})
    EXPECT_NE(std::find(header.begin(), header.end(), c), header.end()) << c << " not in " << lines[0];
  EXPECT_EQ(std::find(header.begin(), header.end(), "A.cmd.speed"), header.end()) << lines[0];
  // record_every 5 over 50 steps: rows at steps 0, 5, ..., 50.
  EXPECT_EQ(lines.size(), 1u + 11u);
  const auto last = Split(lines.back(), ',');
  ASSERT_EQ(last.size(), header.size());
  auto col = [&](const std::string& name) {
    return std::stod(last[std::find(header.begin(), header.end(), name) - header.begin()]);
  };
  EXPECT_NEAR(col("T"), 2.0, 1e-12);
  EXPECT_NEAR(col("t_s"), 2.0 * 20.84765, 1e-8);  // 10 significant digits in the CSV
  // The file holds what the library computes (10 significant digits).
  auto run = RunScenario(Turn(), {"time.t_end_T=2"});
  EXPECT_NEAR(col("A.x_L"), run->Col("A.x_L").back(), 1e-9 * 7.0);
  EXPECT_NEAR(col("A.u"), 1.0, 1e-12);

  const std::string summary = out + "/summary.json";
  EXPECT_EQ(JsonFields(summary, "d['scenario'], d['steps'], d['integrator'], d['t_end_T'], d['overrides']"),
            "reference_turn 50 rk4 2 ['time.t_end_T=2']\n");
  EXPECT_EQ(JsonFields(summary,
                       "all(n in [p['name'] for p in d['plugins']] for n in "
                       "['linear_3dof','rudder_servo','propulsion_first_order_delay'])"),
            "True\n");
  EXPECT_EQ(JsonFields(summary,
                       "d['vessels'][0]['name'], d['vessels'][0]['actuators'], d['vessels'][0]['length_ft']"),
            "A ['rudder_servo'] 527.8\n");
  EXPECT_EQ(JsonFields(summary, "d['scripted_events']"),
            "['command_pulse: A.rudder_deg = 5 for 35 <= T < 36']\n");
  EXPECT_EQ(JsonFields(summary,
                       "abs(d['vessels'][0]['final']['x_L'] - " + std::to_string(col("A.x_L")) + ") < 1e-6"),
            "True\n");
  // The final held commands, by name (the pulse starts at T = 35).
  EXPECT_EQ(JsonFields(summary, "d['vessels'][0]['final']['commands']"), "{'rudder_deg': 0}\n");
}

TEST(Cli, RunDefaultOutputDirectory) {
  TempDir cwd;
  auto r = RunCommand(kCli + " -q run " + ShellQuote(Turn()) + " --set time.t_end_T=0.2", cwd.str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");  // -q
  EXPECT_EQ(cwd.Entries(),
            (std::vector<std::string>{"out", "out/reference_turn", "out/reference_turn/summary.json",
                                      "out/reference_turn/timeseries.csv"}));
}

TEST(Cli, CheckMisspeltKeyExits1AndWritesNothing) {
  TempDir cwd;
  const std::string f = DataPath("bad_misspelt_key.yaml");
  auto r = RunCommand(kCli + " check " + ShellQuote(f), cwd.str());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err,
            f + ":11:9: error: vessels[0].actuators[0]: key 'stops_dg' is not a parameter; did you mean "
                "'stops_deg'? known keys: "
                "command, error_limit_deg, gain_form, id, initial_deg, joint, max_rate_deg_s, signal, "
                "stops_deg, type\n");
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(cwd.Entries().empty());
}

TEST(Cli, CheckReportsEachFile) {
  TempDir cwd;
  const std::string bad = DataPath("bad_vessel_ref.yaml");
  auto r = RunCommand(kCli + " check " + ShellQuote(Turn()) + " " + ShellQuote(bad), cwd.str());
  EXPECT_EQ(r.exit_code, 1);  // one bad file is enough
  // 6 hull states + 1 rudder servo state.
  EXPECT_EQ(r.out, Turn() + ": ok (reference_turn, 1 vessels, 7 states)\n");
  EXPECT_EQ(r.err, bad + ":9:13: error: events[0].vessel: no vessel named 'B'; vessels: A\n");
  auto ok = RunCommand(kCli + " check " + ShellQuote(Turn()), cwd.str());
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_TRUE(cwd.Entries().empty());
}

// A misspelt <helmsman:NAME> element in the URDF: the servo asks for <helmsman:rudder_servo>,
// finds none and takes the thesis's defaults, and <helmsman:rudder_srvo> is read by nothing.
// `check` passes (exit 0) but notes the element at its position, once for both vessels. The
// same scenario on the Mariner's own URDF gives no note, and neither does a scenario without
// the servo (an element unused by the scenario is not a misspelling).
TEST(Cli, CheckNotesAMisspeltExtensionElement) {
  TempDir dir;
  std::string urdf = ReadFile(SourcePath("hulls/mariner/mariner.urdf"));
  const std::size_t at = urdf.find("<helmsman:rudder_servo ");
  ASSERT_NE(at, std::string::npos);
  urdf.replace(at, 23, "<helmsman:rudder_srvo ");
  WriteFile(dir / "m.urdf", urdf);
  std::string hull = ReadFile(SourcePath("hulls/mariner/mariner.yaml"));
  hull.replace(hull.find("geometry: mariner.urdf"), 22, "geometry: m.urdf");
  WriteFile(dir / "m.yaml", hull);
  auto scenario = [&](const std::string& name, const std::string& hull_file, const std::string& actuators) {
    WriteFile(dir / name,
              "scenario: typo\ntime: {integrator: rk4, dt_T: 0.04, t_end_T: 1.0}\nvessels:\n"
              "  - name: A\n    hull: " +
                  hull_file + "\n    actuators: [" + actuators +
                  "]\n"
                  "  - name: B\n    hull: " +
                  hull_file + "\n    initial: {y_L: 3}\n    actuators: [" + actuators + "]\n");
    return dir / name;
  };
  const std::string typo = scenario("typo.yaml", "m.yaml", "{type: rudder_servo}");
  auto r = RunCommand(kCli + " check " + ShellQuote(typo), dir.str());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, typo + ": ok (typo, 2 vessels, 14 states)\n");
  // Line 19, column 3 of the Mariner's URDF: the element's own position.
  EXPECT_EQ(
      r.err,
      dir / "m.urdf" +
          ":19:3: note: <helmsman:rudder_srvo> is read by no component of vessels "
          "'A', 'B'; they ask for <helmsman:rudder_servo>, which the URDF does not have: a misspelt name?\n");
  // `run` prints the same note on stderr and runs (the servo with its defaults).
  auto run = RunCommand(kCli + " run " + ShellQuote(typo) + " --out " + ShellQuote(dir / "out"), dir.str());
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(Contains(run.err, r.err)) << run.err;
  EXPECT_FALSE(ReadFile(dir / "out/summary.json").empty());
  const std::string right =
      scenario("right.yaml", "\"" + SourcePath("hulls/mariner/mariner.yaml") + "\"", "{type: rudder_servo}");
  auto ok = RunCommand(kCli + " check " + ShellQuote(right), dir.str());
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(ok.err, "");
  const std::string unused = scenario("unused.yaml", "m.yaml", "{type: rudder_step}");
  auto quiet = RunCommand(kCli + " check " + ShellQuote(unused), dir.str());
  EXPECT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
}

TEST(Cli, RunOnABadFileLeavesNoOutput) {
  TempDir cwd;
  const std::string f = DataPath("bad_misspelt_key.yaml");
  auto r = RunCommand(kCli + " run " + ShellQuote(f) + " --out " + ShellQuote(cwd / "out"), cwd.str());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(Contains(r.err, f + ":11:9: error: ")) << r.err;
  EXPECT_TRUE(cwd.Entries().empty()) << cwd.Entries()[0];
  // A bad --set is a configuration error too: a path that does not exist ...
  auto s = RunCommand(
      kCli + " run " + ShellQuote(Turn()) + " --out " + ShellQuote(cwd / "out") + " --set nosuch.key=1",
      cwd.str());
  EXPECT_EQ(s.exit_code, 1);
  EXPECT_EQ(
      s.err.rfind(
          Turn() + ": --set nosuch.key: error: (top level): key 'nosuch' is not a parameter; known keys: ",
          0),
      0u)
      << s.err;
  // ... and a new key nobody reads (the last key of a --set path may be new).
  auto k = RunCommand(
      kCli + " run " + ShellQuote(Turn()) + " --out " + ShellQuote(cwd / "out") + " --set nosuch=1",
      cwd.str());
  EXPECT_EQ(k.exit_code, 1);
  EXPECT_TRUE(Contains(
      k.err, Turn() + ": --set nosuch: error: (top level): key 'nosuch' is not a parameter; known keys: "))
      << k.err;
  EXPECT_TRUE(cwd.Entries().empty());
}

TEST(Cli, RunThatBlowsUpLeavesNoOutputFiles) {
  TempDir cwd;
  const std::string out = cwd / "out";
  auto r = RunCommand(
      kCli + " run " + ShellQuote(Turn()) + " --out " + ShellQuote(out) + " --set time.blowup_limit=1e-3",
      cwd.str());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(Contains(r.err, ": numerical error at T = 0.04")) << r.err;
  // The output directory may have been created, but holds no file (no partial CSV, no
  // temporary file, no summary).
  for (const auto& e : cwd.Entries()) EXPECT_EQ(e, "out") << "left behind: " << e;
}

TEST(Cli, PluginsListsTheThreeLibraries) {
  TempDir cwd;
  auto r = RunCommand(kCli + " plugins", cwd.str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string dir = HELMSMAN_PLUGIN_DIR;
  EXPECT_EQ(r.out.rfind("libraries:\n", 0), 0u) << r.out;
  for (const char* n : {"linear_3dof", "propulsion_first_order_delay", "rudder_servo"})
    EXPECT_TRUE(
        Contains(r.out, std::string("  ") + n + " 1.0.0  " + dir + "/libhelmsman_plugin_" + n + ".so\n"))
        << n << "\n"
        << r.out;
  EXPECT_TRUE(Contains(r.out, "\ntypes:\n")) << r.out;
  for (const char* t : {"linear_3dof", "rudder_servo", "rudder_step", "rudder_ramp",
                        "propulsion_first_order_delay", "constant_speed", "command_pulse"})
    EXPECT_TRUE(Contains(r.out, std::string(" ") + t + " ")) << t;
  EXPECT_FALSE(Contains(r.out, "test_good")) << "test plugins leaked into the real plugin directory";
  EXPECT_TRUE(cwd.Entries().empty());
}

TEST(Cli, ExtraPluginDirectories) {
  TempDir cwd;
  auto r = RunCommand(kCli + " plugins --plugin-dir " + ShellQuote(TEST_PLUGIN_GOOD_DIR), cwd.str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "  test_good 2.5.0  ")) << r.out;
  // HELMSMAN_PLUGIN_PATH does the same.
  auto e = RunCommand("HELMSMAN_PLUGIN_PATH=" + ShellQuote(TEST_PLUGIN_GOOD_DIR) + " " + kCli + " plugins",
                      cwd.str());
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_TRUE(Contains(e.out, "  test_good 2.5.0  ")) << e.out;
  // A missing directory is an error naming it.
  auto m = RunCommand(kCli + " plugins --plugin-dir /nonexistent/helmsman", cwd.str());
  EXPECT_EQ(m.exit_code, 1);
  EXPECT_TRUE(Contains(m.err, "/nonexistent/helmsman: plugin directory does not exist")) << m.err;
}

// A plugin named by the scenario that the loader refuses: exit 1, the message names the
// library and the reason, nothing is written.
TEST(Cli, ScenarioPluginWithWrongAbi) {
  TempDir cwd;
  const std::string f = cwd / "abi.yaml";
  WriteFile(f, ReadFile(Turn()) + "plugins: [" + std::string(TEST_PLUGIN_WRONG_ABI) + "]\n");
  auto r = RunCommand(kCli + " run " + ShellQuote(f) + " --out " + ShellQuote(cwd / "out"), cwd.str());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, std::string(TEST_PLUGIN_WRONG_ABI) +
                       ": built against plugin ABI 99, framework is ABI 7; rebuild the plugin\n");
  EXPECT_EQ(cwd.Entries(), std::vector<std::string>{"abi.yaml"});
}

// Regression (fixed): a library whose registration fails after it registered some types
// (here: test_dup_extra, then the duplicate rudder_servo) used to leave those types in the
// registry while the library was unloaded; the CLI then died with SIGSEGV (exit 139)
// without printing the PluginError.
TEST(Cli, FailedPluginRegistrationIsAnErrorNotACrash) {
  TempDir cwd;
  auto r = RunCommand(kCli + " plugins --plugin-dir " + ShellQuote(TEST_PLUGIN_BAD_DIR), cwd.str());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(
      Contains(r.err, "libhelmsman_plugin_test_duplicate_type.so: duplicate type: Actuator 'rudder_servo'"))
      << r.err;
}

// Regression (fixed): a non-numeric --set index used to escape ApplyOverride as
// std::invalid_argument: "helmsman: internal error: stoul", exit 3 instead of 1.
TEST(Cli, NonNumericSetIndexIsAConfigError) {
  TempDir cwd;
  auto r = RunCommand(kCli + " run " + ShellQuote(Turn()) + " --out " + ShellQuote(cwd / "out") +
                          " --set 'vessels[x].name=B'",
                      cwd.str());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(Contains(r.err, "--set vessels[x].name=B")) << r.err;
}

TEST(Cli, UsageErrorsExit2) {
  TempDir cwd;
  auto none = RunCommand(kCli, cwd.str());
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_EQ(none.err.rfind("helmsman: no command given\nusage: helmsman <command>", 0), 0u) << none.err;
  auto bad = RunCommand(kCli + " frobnicate", cwd.str());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(Contains(bad.err, "unknown command 'frobnicate'; commands: run, check, plugins")) << bad.err;
  auto two = RunCommand(kCli + " run a.yaml b.yaml", cwd.str());
  EXPECT_EQ(two.exit_code, 2);
  EXPECT_TRUE(Contains(two.err, "run needs exactly one SCENARIO.yaml")) << two.err;
  auto check = RunCommand(kCli + " check", cwd.str());
  EXPECT_EQ(check.exit_code, 2);
  auto help = RunCommand(kCli + " --help", cwd.str());
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_TRUE(Contains(help.out, "usage: helmsman <command> [options]")) << help.out;
  EXPECT_TRUE(cwd.Entries().empty());
}

// Regression (fixed): --dx-step 1e-300 overflowed the point count (-9223372036854775807 x 11
// points, empty CSVs, exit 0); non-finite options were accepted. They are usage errors (exit 2)
// and write nothing.
TEST(Cli, InteractionOptionsAreChecked) {
  TempDir cwd;
  auto usage = [&](const std::string& opts, const std::string& msg) {
    auto r = RunCommand(kCli + " interaction " + opts + " --out out", cwd.str());
    EXPECT_EQ(r.exit_code, 2) << opts << ": " << r.err;
    EXPECT_EQ(r.err.rfind("helmsman: " + msg + "\nusage: helmsman <command>", 0), 0u)
        << opts << ": " << r.err;
  };
  usage("--dx-step 1e-300",
        "--dx-step 1e-300 gives 2.4e+300 ADX points from --dx-min to --dx-max; at most 1000000 "
        "are allowed: use a larger step");
  usage("--dx-step 2.4e-6",
        "--dx-step 2.4e-06 gives 1000001 ADX points from --dx-min to --dx-max; at most 1000000 "
        "are allowed: use a larger step");
  usage("--cdot1 nan", "--cdot1 must be a finite number");
  usage("--cdot2 inf", "--cdot2 must be a finite number");
  usage("--dx-step inf", "--dx-step must be a finite number");
  usage("--dy 0.1,nan", "--dy: 'nan' is not a finite number");
  EXPECT_TRUE(cwd.Entries().empty());
}

}  // namespace
