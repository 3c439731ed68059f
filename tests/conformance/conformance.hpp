// The plugin conformance suite (tests/conformance/README.md): the checks every registered
// type must pass, written once against the interfaces and applied to each entry of the
// registry. Each check returns "" when the type passes and otherwise says what failed, so
// that the tests can also show that a check fails for a deliberately broken plugin.
#pragma once
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "helmsman/config.hpp"
#include "helmsman/plugin.hpp"
#include "helmsman/scenario.hpp"

namespace helmsman_conformance {

// One registered type: its interface ("Hull", "Actuator"...), name and library.
struct TypeRef {
  std::string interface_name, type_name, library;
  std::string Describe() const;  // "Actuator rudder_servo (libhelmsman_plugin_rudder_servo.so)"
};
// For GoogleTest's messages.
inline void PrintTo(const TypeRef& t, std::ostream* os) { *os << t.Describe(); }

// Every entry of a registry, in registration order.
std::vector<TypeRef> TypesOf(const helmsman::Registry& r);

// The file holding the minimal configurations of the types a library registers:
// <root>/<name>/conformance.yaml for libhelmsman_plugin_<name>.so, with the first root that
// has it (the suite passes <source>/plugins, then <source>/tests/conformance); the built-in
// types' is <source>/tests/conformance/builtins.yaml. "" if there is none.
std::string ConformanceFileOf(const TypeRef& t, const std::string& source_dir);

// The minimal configuration of one type, loaded and ready for the checks.
struct Subject {
  TypeRef ref;
  std::string file;                                // its conformance.yaml
  std::unique_ptr<helmsman::Scenario> scenario;    // model types
  std::unique_ptr<helmsman::Optimizer> optimizer;  // optimisers
  std::string refused;  // a type this build refuses by design: the expected message part
};

// Check 1, "builds from its documented minimal configuration": finds the type's entry in its
// conformance.yaml and builds it (a scenario that uses the type, or the optimiser). A type
// without an entry fails. On success `out` holds the built subject.
std::string Build(const TypeRef& t, const std::string& source_dir, helmsman::PluginHost& host,
                  const std::string& work_dir, Subject& out);

// Check 2: the checked evaluation (helmsman/scenario.hpp) of every component is finite at
// rest (T = 0, the initial state) and at a perturbed state (T = 1, every state moved).
// Optimisers: Minimize() on a small problem returns a finite point and cost.
std::string FiniteDerivatives(const Subject& s);

// Check 3, "const methods leave no trace": two runs of the one loaded scenario (or optimiser)
// give bitwise identical records, final states and events.
std::string TwoRunsIdentical(const Subject& s);

// Check 4: the same run on two threads at once gives, on each, bitwise the serial results.
std::string ThreadsIdentical(const Subject& s);

// Check 5: a NaN input to each component of the type (a state, its kinematics, a command it
// reads, T) through its checked entry point is a NumericalError naming the vessel, the
// component and its type -- or, for a NaN command, finite outputs (NaN means "unset").
// Optimisers: a NaN start is a ConfigError naming the type.
std::string NanInputsNamed(const Subject& s);

}  // namespace helmsman_conformance
