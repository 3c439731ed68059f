// The conformance checks can fail: each is run on a deliberately broken test plugin
// (conformance_bad/) and must report it. And the simulator's diagnosis of a non-finite state
// names the vessel, the component and its type (Simulate -> DiagnoseNonFinite).
#include <gtest/gtest.h>

#include <boost/filesystem.hpp>
#include <limits>

#include "conformance.hpp"
#include "support/test_support.hpp"

#ifndef CONFORMANCE_BAD_PLUGIN
#error "CONFORMANCE_BAD_PLUGIN must be defined by tests/conformance/CMakeLists.txt"
#endif

namespace {

using helmsman_conformance::Subject;
using helmsman_conformance::TypeRef;
using helmsman_test::Contains;
using helmsman_test::MessageOf;
namespace fs = boost::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A host with the real plugins and the broken one (leaked like helmsman_test::Host()).
helmsman::PluginHost& BadHost() {
  static helmsman::PluginHost* host = [] {
    auto* h = new helmsman::PluginHost();
    h->LoadDirectory(HELMSMAN_PLUGIN_DIR);
    h->LoadLibrary(CONFORMANCE_BAD_PLUGIN);
    return h;
  }();
  return *host;
}

TypeRef BadType(const std::string& name) {
  for (const TypeRef& t : helmsman_conformance::TypesOf(BadHost().registry()))
    if (t.type_name == name) return t;
  ADD_FAILURE() << "the test plugin registers no " << name;
  return {};
}

struct Work {
  helmsman_test::TempDir dir;
};

// The Subject of one type of the broken plugin, in w's directory ("" when it was built).
std::string BuildBad(const std::string& type, const Work& w, Subject& s) {
  return helmsman_conformance::Build(BadType(type), HELMSMAN_SOURCE_DIR, BadHost(), w.dir.str(), s);
}

TEST(ConformanceProof, HiddenMutableStateFailsTwoRunsIdentical) {
  Work w;
  Subject s;
  ASSERT_EQ(BuildBad("hidden_state_rudder", w, s), "");
  // The counter reaches the rudder signal at 1e-9 rad per call, and so the sway and yaw of
  // the second run: the very first recorded row after T = 0 differs somewhere.
  const std::string m = helmsman_conformance::TwoRunsIdentical(s);
  EXPECT_TRUE(Contains(m, "the second run differs at row ")) << m;
  const std::string t = helmsman_conformance::ThreadsIdentical(s);
  EXPECT_TRUE(Contains(t, "differs")) << t;
  // It breaks nothing else: its outputs are finite and its NaN inputs are named.
  EXPECT_EQ(helmsman_conformance::FiniteDerivatives(s), "");
  EXPECT_EQ(helmsman_conformance::NanInputsNamed(s), "");
}

// An actuator that reads io.kin.u but declares ReadsKinematics() false: Simulate() would
// leave its kinematics stale in the integrator's stages. Check 5 gives it NaN kinematics
// and finds that its derivative changed (lagged_u' = u - lagged_u: 1 - 1 = 0 at rest, NaN
// with NaN kinematics). The honest rudder_servo beside it passes.
TEST(ConformanceProof, FalseReadsKinematicsDeclarationFailsNanInputsNamed) {
  Work w;
  Subject s;
  ASSERT_EQ(BuildBad("kinematics_liar", w, s), "");
  EXPECT_EQ(helmsman_conformance::NanInputsNamed(s),
            "vessel 'A', actuator 'kinematics_liar' (type kinematics_liar) declares ReadsKinematics() false, "
            "but its derivatives change when its kinematics are NaN");
  EXPECT_EQ(helmsman_conformance::FiniteDerivatives(s), "");
}

// An actuator that adds to its signal but declares AssignsSignals(): Simulate() would not
// reset the signal between evaluations, so the angle would grow at every stage. Check 5 sets
// the signal NaN before Outputs() and finds the NaN still there (NaN + d = NaN).
TEST(ConformanceProof, FalseAssignsSignalsDeclarationFailsNanInputsNamed) {
  Work w;
  Subject s;
  ASSERT_EQ(BuildBad("signal_accumulator", w, s), "");
  EXPECT_EQ(helmsman_conformance::NanInputsNamed(s),
            "vessel 'A', actuator 'signal_accumulator' (type signal_accumulator) declares AssignsSignals(), "
            "but its signal 'rudder_rad' depends on what it held before Outputs(): nan with NaN beforehand, "
            "0 without");
}

TEST(ConformanceProof, NanFromFiniteInputsFailsAtThePerturbedState) {
  Work w;
  Subject s;
  ASSERT_EQ(BuildBad("nan_when_turning", w, s), "");
  const std::string m = helmsman_conformance::FiniteDerivatives(s);
  // Finite at rest (r = 0); at the perturbed state r = 0 - 0.05 and sqrt(1e-4 - 0.0025) is NaN.
  EXPECT_EQ(
      m.rfind("at a perturbed state (T = 1, every state moved): vessel 'A', force model 'nan_when_turning' "
              "(type nan_when_turning): Apply: returned force Y = ",
              0),
      0u)
      << m;
  EXPECT_TRUE(Contains(m, "from finite inputs")) << m;
}

TEST(ConformanceProof, TypeWithoutMinimalConfigurationFailsToBuild) {
  Work w;
  Subject s;
  const std::string m = BuildBad("undocumented_monitor", w, s);
  EXPECT_TRUE(Contains(m,
                       "Monitor undocumented_monitor (libhelmsman_plugin_conformance_bad.so) has no minimal "
                       "configuration: "))
      << m;
  EXPECT_TRUE(Contains(m, "has no entry 'undocumented_monitor'")) << m;
}

TEST(ConformanceProof, TypeOfALibraryWithoutConformanceFileFailsToBuild) {
  Work w;
  Subject s;
  const TypeRef t{"Actuator", "some_actuator", "/elsewhere/libhelmsman_plugin_not_in_tree.so"};
  const std::string m = helmsman_conformance::Build(t, HELMSMAN_SOURCE_DIR, BadHost(), w.dir.str(), s);
  EXPECT_EQ(
      m.rfind("Actuator some_actuator (libhelmsman_plugin_not_in_tree.so) has no minimal configuration: add "
              "plugins/<plugin>/conformance.yaml",
              0),
      0u)
      << m;
}

// --- the simulator's diagnosis ------------------------------------------------------------

std::string RunError(const std::function<void(helmsman::Scenario&, helmsman::ScenarioData&)>& poison,
                     const std::vector<std::string>& overrides = {}) {
  auto s = helmsman::Scenario::Load(helmsman_test::SourcePath("configs/uhrin1976/reference_turn.yaml"),
                                    helmsman_test::Host(), overrides);
  auto d = s->AllocateData();
  poison(*s, *d);
  return MessageOf<helmsman::NumericalError>([&] { helmsman::Simulate(*s, *d, nullptr); });
}

TEST(Diagnosis, NanInTheMarinersStateNamesVesselHullAndType) {
  const std::string m = RunError([](helmsman::Scenario& s, helmsman::ScenarioData& d) {
    d.x[s.vessels()[0].hull_states.offset + 3] = kNaN;  // A.u
  });
  // After the first step A.u is NaN, and so are x_L and y_L, which integrate it (psi, v and r
  // do not depend on u in the linear hull). The diagnosis names the first component that
  // reads a NaN: the hull, in EffectiveSpeed. The rudder servo's outputs come before it, but
  // they read only the servo's own state and command.
  EXPECT_TRUE(Contains(m, "numerical error at T = 0.04 (t = 0.833906 s), step 1: state 'A.")) << m;
  EXPECT_TRUE(
      Contains(m,
               ". First non-finite value: vessel 'A', hull 'mariner' (type linear_3dof): "
               "EffectiveSpeed: input state 'x_L' = nan, state 'y_L' = nan, state 'u' = nan are not finite"))
      << m;
}

TEST(Diagnosis, NanCommandNamesTheActuatorAndTheCommand) {
  const std::string m = RunError([](helmsman::Scenario& s, helmsman::ScenarioData& d) {
    d.held[0][s.vessels()[0].layout.CommandIndex("rudder_deg")] = kNaN;
  });
  // The servo integrates the NaN command into its angle: the first reader of a NaN is the
  // servo itself, and the message names the NaN command beside its state.
  EXPECT_TRUE(
      Contains(m,
               ". First non-finite value: vessel 'A', actuator 'rudder_servo' (type rudder_servo): "
               "Outputs: input state 'delta_deg' = nan is not finite (with command 'rudder_deg' = nan)"))
      << m;
}

TEST(Diagnosis, FiniteBlowUpHasNoDiagnosis) {
  // A state above the blow-up limit is finite: nothing to diagnose, the message is unchanged.
  const std::string m =
      RunError([](helmsman::Scenario&, helmsman::ScenarioData&) {}, {"time.blowup_limit=1e-3"});
  EXPECT_TRUE(Contains(m, "exceeds the blow-up limit 0.001")) << m;
  EXPECT_FALSE(Contains(m, "First non-finite value")) << m;
}

}  // namespace
