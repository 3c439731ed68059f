// Configuration errors, matched on their full text including file:line:col (1-based), and
// --set overrides (ApplyOverride). The line/column each test expects is stated in the first
// line of the YAML in tests/data/.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>

#include "helmsman/config.hpp"
#include "helmsman/geometry.hpp"
#include "helmsman/plugin.hpp"
#include "helmsman/units.hpp"
#include "rudder_joint.hpp"  // plugins/rudder_servo
#include "support/test_support.hpp"

using helmsman::ConfigError;
using helmsman::Scenario;
using namespace helmsman_test;

namespace {

std::string LoadError(const std::string& file, const std::vector<std::string>& overrides = {}) {
  return MessageOf<ConfigError>([&] { Scenario::Load(file, Host(), overrides); });
}

TEST(ConfigErrors, MisspeltKey) {
  const std::string f = DataPath("bad_misspelt_key.yaml");
  EXPECT_EQ(LoadError(f), f + ":11:9: error: vessels[0].actuators[0]: key 'stops_dg' is not a parameter; "
                              "did you mean 'stops_deg'? known keys: command, error_limit_deg, gain_form, "
                              "id, initial_deg, joint, max_rate_deg_s, signal, stops_deg, type");
}

TEST(ConfigErrors, AllUnknownKeysReportedAtOnceInFileOrder) {
  const std::string f = DataPath("bad_two_unknown_keys.yaml");
  EXPECT_EQ(LoadError(f),
            f +
                ":3:1: error: (top level): key 'descripton' is not a parameter; did you mean 'description'? "
                "known keys: description, events, "
                "guidance, interactions, monitors, plugins, scenario, time, vessels\n" +
                f +
                ":7:3: error: time: key 'record_evry' is not a parameter; did you mean 'record_every'? known "
                "keys: blowup_limit, dt_T, dt_s, "
                "integrator, record_every, t_end_T, t_end_s");
}

TEST(ConfigErrors, MissingRequiredKey) {
  std::string f = DataPath("bad_missing_key.yaml");
  EXPECT_EQ(LoadError(f), f + ":4:3: error: time: missing t_end_T (or t_end_s); add it");
  f = DataPath("bad_missing_value.yaml");
  EXPECT_EQ(LoadError(f), f + ":8:5: error: events[0]: required key 'value' is missing; add 'value: ...'");
}

TEST(ConfigErrors, WrongType) {
  std::string f = DataPath("bad_wrong_type.yaml");
  EXPECT_EQ(LoadError(f),
            f + ":4:9: error: time.dt_T: 'fast' is not a number; write a decimal number such as 0.04");
  f = DataPath("bad_wrong_type_int.yaml");
  EXPECT_EQ(LoadError(f),
            f + ":6:17: error: time.record_every: '2.5' is not an integer; write an integer such as 5");
  f = DataPath("bad_wrong_type_map.yaml");
  EXPECT_EQ(
      LoadError(f),
      f + ":7:14: error: vessels[0].initial: expected a map holding 'x_L'; write it as 'key: value' pairs");
}

TEST(ConfigErrors, OutOfRange) {
  const std::string f = DataPath("bad_out_of_range.yaml");
  EXPECT_EQ(LoadError(f), f + ":11:25: error: vessels[0].actuators[0].max_rate_deg_s: value 0 is out of "
                              "range; must be in [1e-06, 100]");
}

TEST(ConfigErrors, UnknownTypeListsKnownTypes) {
  const std::string f = DataPath("bad_unknown_type.yaml");
  const auto known = Host().registry().Known("Actuator");
  // The real plugins' actuator types are all there (other plugins may add more).
  for (const char* t :
       {"constant_speed", "propulsion_first_order_delay", "rudder_ramp", "rudder_servo", "rudder_step"})
    EXPECT_NE(std::find(known.begin(), known.end(), t), known.end()) << t;
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  EXPECT_EQ(
      LoadError(f),
      f + ":8:15: error: vessels[0].actuators[0].type: unknown Actuator type 'rudder_servoo'; known types: " +
          list);
}

TEST(ConfigErrors, BadVesselReference) {
  const std::string f = DataPath("bad_vessel_ref.yaml");
  EXPECT_EQ(LoadError(f), f + ":9:13: error: events[0].vessel: no vessel named 'B'; vessels: A");
}

TEST(ConfigErrors, IntegratorName) {
  const std::string f = DataPath("bad_integrator.yaml");
  EXPECT_EQ(LoadError(f), f + ":5:15: error: time.integrator: unknown integrator 'rk5'; known integrators: "
                              "euler, rk4, rk_gill, trapz");
}

TEST(ConfigErrors, ErrorInHullFileNamesTheHullFile) {
  const std::string f = DataPath("bad_hull_scenario.yaml");
  const std::string hull = DataPath("bad_hull.yaml");
  EXPECT_EQ(LoadError(f),
            hull +
                ":24:3: error: coefficients: key 'Yvvv' is not a parameter; known keys: Ndelta, Nr, "
                "Nrdot_minus_Iz, Nv, Nvdot, Xdelta, Xu, Xudot_minus_m, Ydelta, Yr_minus_mu, Yrdot, Yv, "
                "Yvdot_minus_m, u0");
}

TEST(ConfigErrors, YamlSyntaxError) {
  const std::string f = DataPath("bad_syntax.yaml");
  const std::string m = LoadError(f);
  // The flow map opened on line 3 is never closed; yaml-cpp gives up at the ':' after
  // 'vessels' (line 4, column 8), which is still inside the open flow map.
  EXPECT_EQ(m, f + ":4:8: error: YAML syntax: end of map flow not found; fix the YAML syntax");
}

TEST(ConfigErrors, MissingFile) {
  const std::string f = DataPath("no_such_file.yaml");
  EXPECT_EQ(LoadError(f), f + ": error: cannot open file; check the path");
}

TEST(ConfigErrors, LoadStringNamesTheGivenName) {
  const std::string m = MessageOf<ConfigError>(
      [] { auto c = helmsman::ConfigNode::LoadString("a: 1\nb: [1, 2\n", "<inline>"); });
  EXPECT_EQ(m.rfind("<inline>:", 0), 0u) << m;
  auto c = helmsman::ConfigNode::LoadString("a: 1\nb: {c: x}\n", "<inline>");
  EXPECT_EQ(MessageOf<ConfigError>([&] { c.Child("b").Number("c"); }),
            "<inline>:2:8: error: b.c: 'x' is not a number; write a decimal number such as 0.04");
  EXPECT_EQ(MessageOf<ConfigError>([&] {
              c.Choice("a", {"p", "q"});
            }),
            "<inline>:1:4: error: a: '1' is not a valid choice; allowed: p, q");
  EXPECT_EQ(MessageOf<ConfigError>([&] { c.Number("a", 2.0, 3.0); }),
            "<inline>:1:4: error: a: value 1 is out of range; must be in [2, 3]");
}

// --- duplicate keys ---------------------------------------------------------------------
// yaml-cpp keeps both entries of a repeated key and finds the first: the file would silently
// run with the first value. A repeated key is an error when the file is loaded.

TEST(ConfigErrors, DuplicateKey) {
  const std::string f = DataPath("bad_duplicate_key.yaml");
  EXPECT_EQ(LoadError(f),
            f + ":7:3: error: time.dt_T: duplicate key (first at line 5); each key may appear once");
}

TEST(ConfigErrors, DuplicateKeysInFlowAndNestedMapsAllReported) {
  const std::string f = DataPath("bad_duplicate_keys_flow_nested.yaml");
  EXPECT_EQ(LoadError(f),
            f + ":3:34: error: time.dt_T: duplicate key (first at line 3); each key may appear once\n" + f +
                ":7:5: error: vessels[0].name: duplicate key (first at line 5); each key may appear once");
}

TEST(ConfigErrors, DuplicateKeyInHullFile) {
  const std::string f = DataPath("bad_hull_scenario.yaml");
  const std::string hull = DataPath("bad_hull_duplicate.yaml");
  EXPECT_EQ(
      LoadError(f, {"vessels[0].hull=bad_hull_duplicate.yaml"}),
      hull + ":24:3: error: coefficients.Nr: duplicate key (first at line 20); each key may appear once");
}

TEST(ConfigErrors, DuplicateKeyInLoadString) {
  EXPECT_EQ(MessageOf<ConfigError>([] { helmsman::ConfigNode::LoadString("a: {b: 1, b: 2}\n", "<inline>"); }),
            "<inline>:1:11: error: a.b: duplicate key (first at line 1); each key may appear once");
  // Equal keys in different maps, and a key equal to its own value, are fine.
  EXPECT_NO_THROW(helmsman::ConfigNode::LoadString("a: {b: 1}\nc: {b: 2}\nb: b\n", "<inline>"));
}

// --- misspelt keys ("did you mean") -----------------------------------------------------

// A misspelt required key used to be reported as "required key 'time' is missing" at the
// enclosing map, never naming the misspelling.
TEST(ConfigErrors, MisspeltRequiredKeyIsReportedWhereItIs) {
  std::string f = DataPath("bad_misspelt_required_key.yaml");
  EXPECT_EQ(LoadError(f),
            f + ":4:1: error: (top level): key 'tme' is not a parameter and required key 'time' is "
                "missing; did you mean 'time'?");
  f = DataPath("bad_misspelt_required_event_key.yaml");
  EXPECT_EQ(LoadError(f),
            f + ":9:5: error: events[0]: key 'valeu' is not a parameter and required key 'value' is "
                "missing; did you mean 'value'?");
  f = DataPath("bad_misspelt_t_end.yaml");
  EXPECT_EQ(LoadError(f),
            f + ":5:3: error: time: key 't_edn_T' is not a parameter and required key 't_end_T' is "
                "missing; did you mean 't_end_T'?");
  const std::string hull = DataPath("bad_hull_misspelt.yaml");
  EXPECT_EQ(
      LoadError(DataPath("bad_hull_scenario.yaml"), {"vessels[0].hull=bad_hull_misspelt.yaml"}),
      hull +
          ":22:3: error: coefficients: key 'Ndelt' is not a parameter and required key 'Ndelta' is missing; "
          "did you mean 'Ndelta'?");
}

TEST(ConfigErrors, MisspellingRules) {
  auto missing = [](const std::string& yaml, const std::string& key) {
    return MessageOf<ConfigError>([&] { helmsman::ConfigNode::LoadString(yaml, "<inline>").Child(key); });
  };
  // Only a different case.
  EXPECT_EQ(
      missing("Time: 1\n", "time"),
      "<inline>:1:1: error: (top level): key 'Time' is not a parameter and required key 'time' is missing; "
      "did you mean 'time'?");
  // Two letters swapped count as one edit.
  EXPECT_EQ(
      missing("a: 1\ntiem: 1\n", "time"),
      "<inline>:2:1: error: (top level): key 'tiem' is not a parameter and required key 'time' is missing; "
      "did you mean 'time'?");
  // Too far (3 edits), or a short name with one letter changed (Nr is not a misspelling of
  // Nv: both are hull coefficients), is not a misspelling.
  EXPECT_EQ(missing("tmxyz: 1\n", "time"),
            "<inline>:1:1: error: (top level): required key 'time' is missing; add 'time: ...'");
  EXPECT_EQ(missing("Nr: 1\n", "Nv"),
            "<inline>:1:1: error: (top level): required key 'Nv' is missing; add 'Nv: ...'");
  // A key that a reader has already asked for is known, not a misspelling.
  auto c = helmsman::ConfigNode::LoadString("dt_T: 1\n", "<inline>");
  c.Number("dt_T");
  EXPECT_EQ(MessageOf<ConfigError>([&] { c.Child("dt_s"); }),
            "<inline>:1:1: error: (top level): required key 'dt_s' is missing; add 'dt_s: ...'");
  // The unknown-key message names the closest known key if there is exactly one ('stat' is
  // one letter from both 'start' and 'state').
  auto u = helmsman::ConfigNode::LoadString("stat: 1\nstrat: 2\n", "<inline>");
  u.Optional<int>("start", 0);
  u.Optional<int>("state", 0);
  EXPECT_EQ(MessageOf<ConfigError>([&] { u.CheckAllKeysUsed(); }),
            "<inline>:1:1: error: (top level): key 'stat' is not a parameter; known keys: start, state\n"
            "<inline>:2:1: error: (top level): key 'strat' is not a parameter; did you mean 'start'? known "
            "keys: start, state");
}

// --- messages with their "; what is allowed" part ---------------------------------------

TEST(ConfigErrors, WrongTypeMessagesSayWhatIsAllowed) {
  std::string f = DataPath("bad_wrong_type_list.yaml");
  EXPECT_EQ(LoadError(f),
            f + ":4:9: error: time.dt_T: expected a number, not a list; write a decimal number such as 0.04");
  f = DataPath("bad_scenario_name_list.yaml");
  EXPECT_EQ(LoadError(f),
            f + ":2:11: error: scenario: expected a string, not a list; write a single text value such as A");
  f = DataPath("bad_number_overflow.yaml");
  EXPECT_EQ(LoadError(f),
            f + ":7:28: error: vessels[0].commands.rudder_deg: '1e400' is out of the range of a double; "
                "write a finite number, of magnitude at most 1.8e308");
  auto c = helmsman::ConfigNode::LoadString("a: {x: 1}\nb: ~\nc: 1e9999\nd: maybe\ne: 3000000000\nf: -1\n",
                                            "<inline>");
  EXPECT_EQ(MessageOf<ConfigError>([&] { c.Require<int>("a"); }),
            "<inline>:1:4: error: a: expected an integer, not a map; write an integer such as 5");
  EXPECT_EQ(MessageOf<ConfigError>([&] { c.Number("b"); }),
            "<inline>:2:4: error: b: expected a number, but the value is empty; write a decimal number such "
            "as 0.04");
  EXPECT_EQ(MessageOf<ConfigError>([&] { c.Number("c"); }),
            "<inline>:3:4: error: c: '1e9999' is out of the range of a double; write a finite number, of "
            "magnitude at most 1.8e308");
  EXPECT_EQ(MessageOf<ConfigError>([&] { c.Require<bool>("d"); }),
            "<inline>:4:4: error: d: 'maybe' is not true or false; write true or false");
  EXPECT_EQ(
      MessageOf<ConfigError>([&] { c.Require<int>("e"); }),
      "<inline>:5:4: error: e: '3000000000' is out of the range of an integer; write a whole number from "
      "-2147483648 to 2147483647");
  EXPECT_EQ(MessageOf<ConfigError>([&] { c.Require<unsigned>("f"); }),
            "<inline>:6:4: error: f: '-1' is out of the range of a non-negative integer; write a whole "
            "number from 0 "
            "to 4294967295");
}

// An empty document has no position in yaml-cpp; its errors point at the start of the file.
TEST(ConfigErrors, EmptyFileIsReportedAtItsStart) {
  const std::string f = DataPath("bad_empty.yaml");
  const std::string expected =
      ": error: (top level): expected a map holding 'scenario'; write it as 'key: value' pairs";
  EXPECT_EQ(LoadError(f), f + ":1:1" + expected);
  TempDir dir;
  for (const std::string text : {"", " \n\t\n", "\t"}) {
    const std::string g = dir / "empty.yaml";
    std::ofstream(g) << text;
    EXPECT_EQ(LoadError(g), g + ":1:1" + expected) << "file text '" << text << "'";
  }
}

// --- events, time, names ----------------------------------------------------------------

TEST(ConfigErrors, EventEndingBeforeItStartsIsReportedAtTheEndTime) {
  std::string f = DataPath("bad_event_end_before_start.yaml");
  EXPECT_EQ(LoadError(f),
            f + ":13:11: error: events[0].to_T: the end time to_T = 36.0 is not later than the start "
                "time from_T = 37.0; give an end time later than the start time");
  EXPECT_EQ(
      LoadError(f, {"events[0].to_T=-1"}),
      f + ": --set events[0].to_T: error: events[0].to_T: the end time to_T = -1 is not later than the start "
          "time from_T = 37.0; give an end time later than the start time");
  // In seconds the value is echoed in T too (the Mariner's T is 20.84765 s); a missing start
  // is the default 0.
  f = DataPath("bad_event_end_before_start_s.yaml");
  EXPECT_EQ(LoadError(f),
            f + ":12:11: error: events[0].to_s: the end time to_s = -10 (-0.47967 T) is not later "
                "than the start time from_T = 0 (the default); give an end time later than the start time");
}

// dt_T > t_end_T used to run one step past t_end_T.
TEST(ConfigErrors, StepLongerThanTheRun) {
  std::string f = DataPath("bad_step_longer_than_run.yaml");
  EXPECT_EQ(LoadError(f),
            f + ":3:14: error: time.dt_T: the step dt_T = 5 is longer than the run, t_end_T = 1.0; "
                "use a step no longer than t_end_T");
  EXPECT_NO_THROW(Scenario::Load(f, Host(), {"time.dt_T=1"}));  // one step of exactly the run is fine
  f = DataPath("bad_run_shorter_than_default_step.yaml");
  EXPECT_EQ(LoadError(f),
            f + ":3:17: error: time.t_end_s: the step dt_T = 0.04 (the default) is longer than the run, "
                "t_end_s = 0.5 (0.0239835 T); use a step no longer than t_end_T");
}

// An empty vessel name gave CSV columns ".x_L"; ',' or '"' broke the CSV header and '.'
// made column names ambiguous.
TEST(ConfigErrors, VesselNames) {
  const std::string allowed =
      "; use letters, digits, '_' and '-' only (the name prefixes the CSV columns, e.g. A.x_L)";
  std::string f = DataPath("bad_vessel_name_empty.yaml");
  EXPECT_EQ(LoadError(f), f + ":5:11: error: vessels[0].name: the vessel name is empty" + allowed);
  f = DataPath("bad_vessel_name_chars.yaml");
  EXPECT_EQ(LoadError(f), f + ":5:11: error: vessels[0].name: vessel name 'A,B' contains ','" + allowed);
  const std::string set = f + ": --set vessels[0].name: error: vessels[0].name: vessel name ";
  EXPECT_EQ(LoadError(f, {"vessels[0].name=A.B"}), set + "'A.B' contains '.'" + allowed);
  EXPECT_EQ(LoadError(f, {"vessels[0].name='A\"B'"}), set + "'A\"B' contains '\"'" + allowed);
  EXPECT_EQ(LoadError(f, {"vessels[0].name=A B"}), set + "'A B' contains a space" + allowed);
  EXPECT_EQ(LoadError(f, {"vessels[0].name=\xC3\x84"}),
            set + "'\xC3\x84' contains a control or non-ASCII character" + allowed);
  EXPECT_NO_THROW(Scenario::Load(f, Host(), {"vessels[0].name=Ship_2-b"}));
}

// The scenario name is the default output directory out/<scenario>: "../escape" wrote
// outside out/.
TEST(ConfigErrors, ScenarioNames) {
  const std::string allowed =
      "; the name is the default output directory out/<name>: give a name that is not '.' or '..' and has no "
      "'/' or '\\'";
  std::string f = DataPath("bad_scenario_name_path.yaml");
  EXPECT_EQ(LoadError(f), f + ":2:11: error: scenario: scenario name '../escape' contains '/'" + allowed);
  const std::string set = f + ": --set scenario: error: scenario: ";
  EXPECT_EQ(LoadError(f, {"scenario=''"}), set + "the scenario name is empty" + allowed);
  EXPECT_EQ(LoadError(f, {"scenario=."}), set + "'.' is not a scenario name" + allowed);
  EXPECT_EQ(LoadError(f, {"scenario=.."}), set + "'..' is not a scenario name" + allowed);
  EXPECT_EQ(LoadError(f, {"scenario=a\\b"}), set + "scenario name 'a\\b' contains '\\'" + allowed);
  EXPECT_NO_THROW(Scenario::Load(f, Host(), {"scenario=run.1 (a)"}));
}

// --- --set overrides --------------------------------------------------------------------

TEST(Overrides, AppliedToTheScenario) {
  const std::string f = SourcePath("configs/uhrin1976/reference_turn.yaml");
  auto s = Scenario::Load(
      f, Host(),
      {"time.t_end_T=2", "time.integrator=rk_gill", "vessels[0].initial.psi_deg=90", "events[0].value=-5",
       "vessels[0].actuators[0].initial_deg=3.5", "vessels[0].commands={rudder_deg: 1.5}"});
  EXPECT_EQ(s->integrator().t_end_T, 2.0);
  EXPECT_EQ(s->integrator().scheme, "rk_gill");
  const auto& names = s->state_names();
  auto idx = [&](const std::string& n) { return std::find(names.begin(), names.end(), n) - names.begin(); };
  EXPECT_NEAR(s->initial_state()[idx("A.psi_rad")], M_PI / 2, 1e-15);
  EXPECT_EQ(s->initial_state()[idx("A.rudder_servo.delta_deg")], 3.5);
  const auto& v0 = s->vessels()[0];
  const std::size_t rudder_cmd = v0.layout.CommandIndex("rudder_deg");
  ASSERT_NE(rudder_cmd, std::string::npos);
  EXPECT_EQ(v0.initial_commands[rudder_cmd], 1.5);
  ASSERT_EQ(s->events().size(), 1u);
  EXPECT_TRUE(Contains(s->events()[0].model->Describe(), "A.rudder_deg = -5"))
      << s->events()[0].model->Describe();
  // The file itself is unchanged: loading it again gives the original values.
  auto s0 = Scenario::Load(f, Host());
  EXPECT_EQ(s0->integrator().t_end_T, 45.0);
}

TEST(Overrides, ApplyOverrideOnATree) {
  YAML::Node root = YAML::Load("a: {b: 1, c: [10, 20]}\n");
  helmsman::ApplyOverride(root, "a.b=2", "f.yaml");
  helmsman::ApplyOverride(root, "a.c[1]=25", "f.yaml");
  helmsman::ApplyOverride(root, "a.d=new", "f.yaml");  // the last key may be new
  EXPECT_EQ(root["a"]["b"].as<int>(), 2);
  EXPECT_EQ(root["a"]["c"][1].as<int>(), 25);
  EXPECT_EQ(root["a"]["c"][0].as<int>(), 10);
  EXPECT_EQ(root["a"]["d"].as<std::string>(), "new");
}

TEST(Overrides, BadOnesAreRejected) {
  const std::string f = SourcePath("configs/uhrin1976/reference_turn.yaml");
  const std::string fix = "; write --set key.path=value, e.g. --set time.t_end_T=10";
  EXPECT_EQ(LoadError(f, {"time.t_end_T"}), f + ": error: --set time.t_end_T: missing '='" + fix);
  EXPECT_EQ(LoadError(f, {"=5"}), f + ": error: --set =5: the key path before '=' is empty" + fix);
  // A missing intermediate map is created, and the unknown key is then reported at the --set.
  EXPECT_EQ(
      LoadError(f, {"nosuch.key=1"})
          .rfind(f + ": --set nosuch.key: error: (top level): key 'nosuch' is not a parameter; known keys: ",
                 0),
      0u);
  EXPECT_EQ(LoadError(f, {"vessels[3].name=B"}),
            f + ": error: --set vessels[3].name=B: '[3]' does not exist" + fix);
  EXPECT_EQ(LoadError(f, {"scenario.name=x"}),
            f + ": error: --set scenario.name=x: 'name' is not inside a map" + fix);
  std::string m = LoadError(f, {"time.dt_T=[1,"});
  EXPECT_EQ(m.rfind(f + ": error: --set time.dt_T=[1,: value is not valid YAML (", 0), 0u) << m;
  // Overridden values are checked like file values (see the  test below for where
  // such an error points).
  m = LoadError(f, {"time.t_end_T=abc"});
  EXPECT_EQ(m.rfind(f + ":", 0), 0u) << m;
  EXPECT_TRUE(
      Contains(m, ": error: time.t_end_T: 'abc' is not a number; write a decimal number such as 0.04"))
      << m;
  // A new key that nobody reads is an unknown key like any other.
  m = LoadError(f, {"time.t_end_TT=3"});
  EXPECT_EQ(m.rfind(f + ": --set time.t_end_TT: error: time: key 't_end_TT' is not a parameter; did you mean "
                        "'t_end_T'? "
                        "known keys: blowup_limit, dt_T",
                    0),
            0u)
      << m;
  // Both forms of one time value are rejected.
  m = LoadError(f, {"time.t_end_s=100"});
  EXPECT_TRUE(Contains(m, "time.t_end_s: give either t_end_T or t_end_s; not both")) << m;
}

// Regression (fixed): an error in an overridden value used to point into the scenario file
// at line 1, column 1, because the value, parsed with YAML::Load, carried the mark of its
// position in the --set string. config.hpp promises "file: --set KEY" for such values.
TEST(Overrides, OverriddenValueErrorsNameTheSetOption) {
  const std::string f = SourcePath("configs/uhrin1976/reference_turn.yaml");
  const std::string m = LoadError(f, {"time.t_end_T=abc"});
  EXPECT_FALSE(Contains(m, f + ":1:1:")) << m;
  EXPECT_TRUE(Contains(m, "--set time.t_end_T")) << m;
}

// Regression (fixed): a non-numeric or unterminated index used to make std::stoul throw out
// of ApplyOverride ("helmsman: internal error: stoul", exit 3) instead of a ConfigError.
TEST(Overrides, NonNumericIndexIsAConfigError) {
  const std::string f = SourcePath("configs/uhrin1976/reference_turn.yaml");
  EXPECT_TRUE(Contains(LoadError(f, {"vessels[x].name=B"}), "--set vessels[x].name=B"));
  EXPECT_TRUE(Contains(LoadError(f, {"vessels[0.name=B"}), "--set vessels[0.name=B"));
}

// A plugin data file that is neither given nor found: the error is at the parameters and
// names the key to set and both places looked in (source tree, then install tree).
TEST(PluginData, MissingDataFileNamesKeyAndPlacesLookedIn) {
  const auto n = helmsman::ConfigNode::LoadString("type: interaction_slopes\n", "params.yaml");
  const std::string m = MessageOf<ConfigError>([&] {
    helmsman::FindPluginData(n, "y_table", "no_such.csv", "/nonexistent/data", "interaction_slopes");
  });
  EXPECT_EQ(m.rfind("params.yaml:1:1: error: ", 0), 0u) << m;
  EXPECT_TRUE(Contains(m, "cannot find the data file 'no_such.csv' (looked in /nonexistent/data and ")) << m;
  EXPECT_TRUE(Contains(m, "share/helmsman/interaction_slopes)")) << m;
  EXPECT_TRUE(Contains(m, "give its path as 'y_table:'")) << m;
  // Given explicitly, the path is taken relative to the file holding it and must exist.
  const auto g = helmsman::ConfigNode::LoadString("y_table: tables/y.csv\n", "/cfg/params.yaml");
  EXPECT_EQ(
      MessageOf<ConfigError>(
          [&] { helmsman::FindPluginData(g, "y_table", "no_such.csv", "/nonexistent", "x"); }),
      "/cfg/params.yaml:1:10: error: y_table: file '/cfg/tables/y.csv' does not exist; paths are relative to "
      "the directory of /cfg/params.yaml");
}

// --- URDF hull geometry ------------------------------------------------------------------
// Errors read "file:line:col: error: element.attribute: what; allowed" (TinyXML's positions,
// 1-based). kUrdf's lines: 3 particulars, 4 rudder_servo, 7 rudder_joint, 12 its <limit>.

const std::string kUrdf = R"(<?xml version="1.0"?>
<robot name="t" xmlns:helmsman="https://helmsman.invalid/urdf">
  <helmsman:particulars length_ft="527.8" beam_ft="76.0" draft_ft="29.75" displacement_lt="16800" block_coefficient="0.6"/>
  <helmsman:rudder_servo error_limit_deg="7.0" max_rate_deg_s="2.0"/>
  <link name="base_link"/>
  <link name="rudder"/>
  <joint name="rudder_joint" type="revolute">
    <parent link="base_link"/>
    <child link="rudder"/>
    <origin xyz="-80 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5235987756" upper="0.5235987756" velocity="0.03490658504" effort="1e6"/>
  </joint>
</robot>
)";

// kUrdf with each `from` replaced by its `to`, in a temporary file.
using Edits = std::vector<std::pair<std::string, std::string>>;
struct Urdf {
  TempDir dir;
  std::string file = dir / "hull.urdf";
  explicit Urdf(const Edits& edits) {
    std::string t = kUrdf;
    for (const auto& [from, to] : edits) {
      const auto p = t.find(from);
      EXPECT_NE(p, std::string::npos) << from;
      if (p != std::string::npos) t.replace(p, from.size(), to);
    }
    WriteFile(file, t);
  }
  Urdf(const std::string& from, const std::string& to) : Urdf(Edits{{from, to}}) {}
  std::string Error() const {
    return MessageOf<ConfigError>([&] { helmsman::LoadHullGeometry(file); });
  }
};

TEST(UrdfErrors, TheTemplateLoads) {
  Urdf u("", "");
  const auto g = helmsman::LoadHullGeometry(u.file);
  EXPECT_EQ(g.length_ft, 527.8);
  // The core reads URDF terms: the joint's limit as written, its child's frame, and the
  // extension element's attributes with their positions, for the component that reads them.
  ASSERT_EQ(g.joints.size(), 1u);
  const helmsman::JointLimit* j = g.Joint("rudder_joint");
  ASSERT_NE(j, nullptr);
  EXPECT_EQ(j->type, "revolute");
  EXPECT_EQ(j->lower, -0.5235987756);
  EXPECT_EQ(j->upper, 0.5235987756);
  EXPECT_EQ(j->velocity, 0.03490658504);
  EXPECT_EQ(j->effort, 1e6);
  EXPECT_EQ(j->origin.x_m, -80.0);
  EXPECT_EQ(j->where, u.file + ":7:3");
  EXPECT_EQ(j->limit.where, u.file + ":12:5");
  EXPECT_EQ(j->limit.attributes.at("upper").where, u.file + ":12:34");
  EXPECT_EQ(g.frames.at("rudder").x_m, -80.0);
  const helmsman::XmlElement* e = g.Extension("helmsman:rudder_servo");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->where, u.file + ":4:3");
  EXPECT_EQ(e->attributes.at("error_limit_deg").value, "7.0");
  EXPECT_EQ(e->Number("max_rate_deg_s"), 2.0);
  EXPECT_EQ(g.Joint("no_such_joint"), nullptr);
  EXPECT_EQ(g.Extension("helmsman:particulars"), nullptr);  // read by the core itself
  // What it means for the rudder (plugins/rudder_servo/rudder_joint.hpp): 30 deg, 2 deg/s, 7 deg.
  const helmsman::rudder::RudderJoint r = helmsman::rudder::ReadRudderJoint(g, "rudder_joint");
  EXPECT_TRUE(r.found);
  EXPECT_NEAR(r.stops_deg, 30.0, 1e-8);  // 0.5235987756 rad has 10 digits: 30.0000000004 deg
  EXPECT_NEAR(r.max_rate_deg_s, 2.0, 1e-9);
  EXPECT_EQ(r.error_limit_deg, 7.0);
  EXPECT_FALSE(helmsman::rudder::ReadRudderJoint(g, "other_joint").found);
}

// Extension() records each name asked for, in a set that the copies of a geometry share (the
// hull's own and the one its components see): UnaskedExtensions() then gives the elements
// nobody asked for (helmsman check's misspelling note).
TEST(UrdfErrors, ExtensionsRecordWhatWasAskedFor) {
  Urdf u("", "");
  const auto g = helmsman::LoadHullGeometry(u.file);
  ASSERT_EQ(g.UnaskedExtensions().size(), 1u);
  EXPECT_EQ(g.UnaskedExtensions()[0]->name, "helmsman:rudder_servo");
  const helmsman::HullGeometry copy = g;
  EXPECT_EQ(copy.Extension("helmsman:rudder_srvo"), nullptr);  // asked, absent
  EXPECT_EQ(g.UnaskedExtensions().size(), 1u);
  EXPECT_NE(copy.Extension("helmsman:rudder_servo"), nullptr);
  EXPECT_TRUE(g.UnaskedExtensions().empty());  // asked through the copy
  EXPECT_EQ(*g.extensions_asked, (std::set<std::string>{"helmsman:rudder_servo", "helmsman:rudder_srvo"}));
  // A geometry loaded anew starts with nothing asked.
  EXPECT_EQ(helmsman::LoadHullGeometry(u.file).UnaskedExtensions().size(), 1u);
}

// The URDF rules for every revolute or prismatic joint, checked by the core with positions:
// a <limit>, finite numbers, lower <= upper, velocity and effort not negative.
TEST(UrdfErrors, JointLimits) {
  Urdf inverted("lower=\"-0.5235987756\" upper=\"0.5235987756\"",
                "lower=\"0.5235987756\" upper=\"-0.5235987756\"");
  EXPECT_EQ(inverted.Error(), inverted.file +
                                  ":12:5: error: rudder_joint.limit: lower 0.5235987756 is above upper "
                                  "-0.5235987756 (the limits are inverted); allowed: lower <= upper");
  Urdf negative("velocity=\"0.03490658504\"", "velocity=\"-0.03490658504\"");
  EXPECT_EQ(negative.Error(), negative.file +
                                  ":12:55: error: rudder_joint.limit.velocity: value -0.03490658504 is "
                                  "negative; allowed: 0 <= velocity (the joint's maximum speed)");
  Urdf effort("effort=\"1e6\"", "effort=\"-1\"");
  EXPECT_EQ(effort.Error(), effort.file +
                                ":12:80: error: rudder_joint.limit.effort: value -1 is negative; allowed: 0 "
                                "<= effort (the joint's maximum effort)");
  Urdf nan("upper=\"0.5235987756\"", "upper=\"nan\"");
  EXPECT_EQ(
      nan.Error(),
      nan.file +
          ":12:34: error: rudder_joint.limit.upper: 'nan' is not a finite number; write a decimal number");
  Urdf no_velocity("velocity=\"0.03490658504\" ", "");
  EXPECT_EQ(no_velocity.Error(), no_velocity.file +
                                     ":12:5: error: rudder_joint.limit: attribute 'velocity' is missing; add "
                                     "velocity=\"...\"");
  Urdf no_limit(
      "<limit lower=\"-0.5235987756\" upper=\"0.5235987756\" velocity=\"0.03490658504\" effort=\"1e6\"/>",
      "");
  EXPECT_EQ(no_limit.Error(),
            no_limit.file +
                ":7:3: error: rudder_joint: no <limit>; add <limit lower=\"...\" upper=\"...\" "
                "velocity=\"...\" effort=\"...\"/> (URDF: a revolute joint has one)");
  // Regression (fuzz_urdf, regressions/urdf/limit_lower_without_upper.urdf): an absent
  // limit is URDF's 0 and was read as a null string for the message (a crash).
  Urdf positive_lower_only(
      Edits{{"upper=\"0.5235987756\" ", ""}, {"lower=\"-0.5235987756\"", "lower=\"0.5\""}});
  EXPECT_EQ(positive_lower_only.Error(),
            positive_lower_only.file +
                ":12:5: error: rudder_joint.limit: lower 0.5 is above upper 0 (absent) (the limits are "
                "inverted); allowed: lower <= upper");
  Urdf upper_only(Edits{{"lower=\"-0.5235987756\" ", ""}, {"upper=\"0.5235987756\"", "upper=\"-0.5\""}});
  EXPECT_EQ(upper_only.Error(),
            upper_only.file +
                ":12:5: error: rudder_joint.limit: lower 0 (absent) is above upper -0.5 (the "
                "limits are inverted); allowed: lower <= upper");
  // URDF's defaults: lower and upper 0. The core accepts them; a rudder does not (below).
  Urdf no_upper("upper=\"0.5235987756\" ", "");
  EXPECT_EQ(helmsman::LoadHullGeometry(no_upper.file).Joint("rudder_joint")->upper, 0.0);
  Urdf twice("<link name=\"base_link\"/>",
             "<helmsman:rudder_servo error_limit_deg=\"5.0\"/>\n  <link name=\"base_link\"/>");
  EXPECT_EQ(twice.Error(), twice.file +
                               ":5:3: error: helmsman:rudder_servo: the element is given twice (first at " +
                               twice.file + ":4:3); give it once");
}

// Regression (fixed): inverted or one-sided stops and a non-positive rate were accepted, and
// the rudder then ran the wrong way (to -208 deg). A rudder's rules are the steering
// actuators' (plugins/rudder_servo/rudder_joint.hpp), at the URDF's positions.
TEST(UrdfErrors, RudderLimits) {
  auto rudder_error = [](const Urdf& u) {
    return MessageOf<ConfigError>(
        [&] { helmsman::rudder::ReadRudderJoint(helmsman::LoadHullGeometry(u.file), "rudder_joint"); });
  };
  const std::string stops = "; allowed: lower < 0 < upper (the stops, rad)";
  Urdf lower("lower=\"-0.5235987756\"", "lower=\"0\"");
  EXPECT_EQ(rudder_error(lower),
            lower.file + ":12:12: error: rudder_joint.limit.lower: value 0 is not < 0" + stops);
  Urdf upper("upper=\"0.5235987756\"", "upper=\"-0.1\"");
  EXPECT_EQ(rudder_error(upper),
            upper.file + ":12:34: error: rudder_joint.limit.upper: value -0.1 is not > 0" + stops);
  Urdf upper_zero("upper=\"0.5235987756\"", "upper=\"0\"");
  EXPECT_EQ(rudder_error(upper_zero),
            upper_zero.file + ":12:34: error: rudder_joint.limit.upper: value 0 is not > 0" + stops);
  const std::string rate = " is not > 0; allowed: 0 < velocity (the maximum rudder rate, rad/s)";
  Urdf zero("velocity=\"0.03490658504\"", "velocity=\"0\"");
  EXPECT_EQ(rudder_error(zero), zero.file + ":12:55: error: rudder_joint.limit.velocity: value 0" + rate);
  // Also without max_rate_deg_s (which used to be the only check of the joint's velocity).
  Urdf zero_noattr(Edits{{" max_rate_deg_s=\"2.0\"", ""}, {"velocity=\"0.03490658504\"", "velocity=\"0\""}});
  EXPECT_EQ(rudder_error(zero_noattr),
            zero_noattr.file + ":12:55: error: rudder_joint.limit.velocity: value 0" + rate);
  Urdf missing("upper=\"0.5235987756\" ", "");
  EXPECT_EQ(rudder_error(missing), missing.file +
                                       ":12:5: error: rudder_joint.limit: attribute 'upper' is missing; add "
                                       "upper=\"...\" (a rudder's stops are on both sides of amidships)");
  Urdf prismatic("type=\"revolute\"", "type=\"prismatic\"");
  EXPECT_EQ(rudder_error(prismatic),
            prismatic.file +
                ":7:3: error: rudder_joint: the rudder joint is prismatic; allowed: a "
                "revolute joint (its limits are the stops in rad)");
  Urdf word("error_limit_deg=\"7.0\"", "error_limit_deg=\"seven\"");
  EXPECT_EQ(rudder_error(word),
            word.file +
                ":4:26: error: helmsman:rudder_servo.error_limit_deg: 'seven' is not a finite number; "
                "write a decimal number");
  Urdf no_joint("name=\"rudder_joint\"", "name=\"rud_joint\"");
  EXPECT_EQ(rudder_error(no_joint),
            no_joint.file +
                ":4:48: error: helmsman:rudder_servo.max_rate_deg_s: 2 deg/s has no rudder_joint "
                "<limit velocity> to agree with (the URDF has no joint 'rudder_joint' on "
                "base_link); add the rudder_joint or drop the attribute");
  Urdf other_rate("max_rate_deg_s=\"2.0\"", "max_rate_deg_s=\"3.0\"");
  EXPECT_EQ(rudder_error(other_rate),
            other_rate.file +
                ":4:48: error: helmsman:rudder_servo.max_rate_deg_s: 3 deg/s disagrees with "
                "rudder_joint <limit velocity> (2 deg/s); make them equal or drop the attribute");
  // A <helmsman:rudder_servo> for another joint does not apply to this one.
  Urdf other_joint("<helmsman:rudder_servo ", "<helmsman:rudder_servo joint=\"aft_joint\" ");
  EXPECT_EQ(helmsman::rudder::ReadRudderJoint(helmsman::LoadHullGeometry(other_joint.file), "rudder_joint")
                .error_limit_deg,
            0.0);
}

// Regression (fixed): no line, an embedded newline, unnamed attributes.
TEST(UrdfErrors, MessagesNameThePlaceAndTheAttribute) {
  Urdf malformed("</robot>", "");
  EXPECT_EQ(malformed.Error(), malformed.file +
                                   ":15:1: error: XML: Error reading end tag; write well-formed XML (every "
                                   "element closed, attribute values quoted)");
  Urdf empty(kUrdf, "\n");
  EXPECT_EQ(
      empty.Error(),
      empty.file + ":1:1: error: XML: the file is empty; a URDF has one <robot name=\"...\"> root element");
  Urdf length("length_ft=\"527.8\"", "length_ft=\"-527.8\"");
  EXPECT_EQ(length.Error(),
            length.file +
                ":3:25: error: helmsman:particulars.length_ft: value -527.8 is not > 0; allowed: "
                "a length in feet > 0");
  Urdf draft("draft_ft=\"29.75\"", "draft_ft=\"0\"");
  EXPECT_EQ(draft.Error(), draft.file +
                               ":3:58: error: helmsman:particulars.draft_ft: value 0 is not > 0; allowed: "
                               "a draft in feet > 0");
  Urdf no_particulars("<helmsman:particulars", "<helmsman:particularz");
  EXPECT_EQ(no_particulars.Error(), no_particulars.file +
                                        ":2:1: error: robot: <helmsman:particulars> is missing; add "
                                        "<helmsman:particulars length_ft=... beam_ft=... draft_ft=... "
                                        "displacement_lt=... block_coefficient=.../>");
  // urdfdom gives no positions: its message is on one line, at the <robot> element.
  Urdf no_child("<child link=\"rudder\"/>", "");
  EXPECT_EQ(no_child.Error(),
            no_child.file +
                ":2:1: error: robot: URDF is not valid: Failed to build tree: Joint "
                "[rudder_joint] is missing a parent and/or child link specification; see the "
                "URDF specification (links, joints, <limit effort velocity>)");
}

// A command_pulse shorter than the step could fall between the evaluation times: rejected at
// its end time (reference_turn.yaml: the 5 deg pulse for 35 <= T < 36 at line 26).
TEST(ConfigErrors, PulseShorterThanTheStep) {
  const std::string f = SourcePath("configs/uhrin1976/reference_turn.yaml");
  EXPECT_EQ(
      LoadError(f, {"time.dt_T=2"}),
      f + ":26:11: error: events[0].to_T: the pulse lasts 1 T, less than the step dt_T = 2, so it could fall "
          "between the integrator's evaluation times; use a step no longer than the pulse");
  EXPECT_NO_THROW(Scenario::Load(f, Host(), {"time.dt_T=1"}));  // exactly one step: seen
}

// --- channels: commands and signals connected at load -----------------------------------
// Each component declares the commands it reads or writes and the signals it writes or reads
// (helmsman/model.hpp); the loader connects them per vessel and rejects what cannot connect.

// (1) A `commands:` entry must name a command some component of the vessel reads.
TEST(ChannelErrors, UnknownCommandUnderCommandsListsTheVesselsCommands) {
  const std::string f = DataPath("bad_channel_unknown_command.yaml");
  EXPECT_EQ(LoadError(f),
            f + ":8:29: error: vessels[0].commands.rudderr_deg: no component of vessel 'A' reads a "
                "command 'rudderr_deg'; commands read on A: rudder_deg, speed");
  // Spelt right it loads, and the value is the held command's initial value.
  auto s = Scenario::Load(f, Host(), {"vessels[0].commands={rudder_deg: 1.0}"});
  const auto& v = s->vessels()[0];
  ASSERT_EQ(v.layout.commands.size(), 2u);
  EXPECT_EQ(v.layout.commands[0].name, "rudder_deg");
  EXPECT_EQ(v.layout.commands[1].name, "speed");
  EXPECT_EQ(v.initial_commands[0], 1.0);
  EXPECT_TRUE(std::isnan(v.initial_commands[1]));  // the speed command: unset until written
}

// (2) A guidance law or an event writing a command that no actuator of its vessel reads.
TEST(ChannelErrors, GuidanceLawWritingACommandNobodyReads) {
  std::string f = DataPath("bad_channel_unread_guidance_command.yaml");
  const std::string hint = " (name one of them in its parameters, or add the actuator that reads it)";
  EXPECT_EQ(LoadError(f),
            f +
                ":12:11: error: guidance[0].type: guidance law 'turning_circle' writes command 'nosuch' "
                "[deg], which no component of vessel 'A' reads; commands read on A: rudder_deg" +
                hint);
  EXPECT_NO_THROW(Scenario::Load(f, Host(), {"guidance[0].command=rudder_deg"}));
  // The law's default command, rudder_deg, on a vessel without a rudder servo.
  f = DataPath("bad_channel_no_rudder_actuator.yaml");
  EXPECT_EQ(LoadError(f),
            f +
                ":19:11: error: guidance[0].type: guidance law 'hdgras_autopilot' writes command "
                "'rudder_deg' [deg], which no component of vessel 'B' reads; commands read on B: speed" +
                hint);
}

// command_pulse's `command:` may be any command of its vessel (it was a choice of rudder_deg
// and speed); one no actuator reads is rejected when the channels are connected.
TEST(ChannelErrors, EventWritingACommandNobodyReads) {
  const std::string f = DataPath("bad_channel_event_command.yaml");
  EXPECT_EQ(LoadError(f),
            f + ":11:11: error: events[0].type: event 'command_pulse' writes command 'speed', which no "
                "component of vessel 'A' reads; commands read on A: rudder_deg (name one of them in its "
                "parameters, or add the actuator that reads it)");
  auto s = Scenario::Load(f, Host(), {"events[0].command=rudder_deg"});
  ASSERT_EQ(s->events().size(), 1u);
  EXPECT_EQ(s->events()[0].model->Describe(), "command_pulse: A.rudder_deg = 1.5 for 0 <= T < inf");
}

// (3) One writer per signal: two rudder servos both writing rudder_rad.
TEST(ChannelErrors, TwoWritersOfOneSignal) {
  const std::string f = DataPath("bad_channel_two_writers.yaml");
  EXPECT_EQ(LoadError(f),
            f + ":10:15: error: vessels[0].actuators[1].type: signal 'rudder_rad' of vessel 'A' is written "
                "by both actuator 'rudder_servo' (rudder_servo) and actuator 'second_servo' (rudder_servo); "
                "one writer per signal: give one of them another output name, or remove one");
  // With its own output name the second servo loads; its signal is recorded, unread.
  auto s = Scenario::Load(f, Host(), {"vessels[0].actuators[1].signal=second_rudder_rad"});
  const auto& L = s->vessels()[0].layout;
  const std::size_t k = L.SignalIndex("second_rudder_rad");
  ASSERT_NE(k, std::string::npos);
  EXPECT_EQ(L.signal_writer[k], "actuator 'second_servo' (rudder_servo)");
  EXPECT_EQ(L.signal_writer[L.SignalIndex("rudder_rad")], "actuator 'rudder_servo' (rudder_servo)");
}

// (5) The built-in collision warning moved to the Monitor plugin collision_warning. The core
// names no thesis component, so the old top-level key is an unknown key like any other; the
// error lists `monitors`, and plugins/monitor_collision/README.md says what to write.
TEST(ChannelErrors, OldCollisionWarningKeyPointsAtMonitors) {
  const std::string f = DataPath("bad_channel_collision_warning_key.yaml");
  EXPECT_EQ(LoadError(f),
            f + ":7:1: error: (top level): key 'collision_warning' is not a parameter; known keys: "
                "description, events, guidance, interactions, monitors, plugins, scenario, time, vessels");
  // What the message says to write loads, with the monitor and its parameters; without the
  // key there is no monitor (the warning is no longer on by default).
  std::string text = ReadFile(f);
  const std::string hull = "../../hulls/mariner/mariner.yaml", key = "collision_warning: {enabled: false}";
  ASSERT_NE(text.find(hull), std::string::npos);
  ASSERT_NE(text.find(key), std::string::npos);
  text.replace(text.find(hull), hull.size(), MarinerHull());
  TempDir dir;
  const std::string without = dir / "without.yaml", with = dir / "with.yaml";
  WriteFile(without, std::string(text).replace(text.find(key), key.size(), ""));
  WriteFile(with,
            std::string(text).replace(text.find(key), key.size(),
                                      "monitors: [{type: collision_warning, ady_L: 0.05, adx_L: 1.0}]"));
  EXPECT_TRUE(Scenario::Load(without, Host())->monitors().empty());
  auto s = Scenario::Load(with, Host());
  ASSERT_EQ(s->monitors().size(), 1u);
  EXPECT_EQ(s->monitors()[0].type, "collision_warning");
}

}  // namespace
