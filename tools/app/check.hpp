// helmsman check: loads and validates scenario and optimisation files without running them.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "helmsman/plugin.hpp"
#include "helmsman/scenario.hpp"

namespace helmsman::app {

struct CheckOptions {
  std::vector<std::string> files;  // scenarios or optimisation files (configs/optimize)
};

struct CheckedFile {
  std::string file;
  bool ok = false;
  std::string error;  // if not ok: the complete message (file:line:col: error: ...)
  // An optimisation file (a top-level `optimizer:` and `parameters:`): the scenario it
  // optimises and the number of parameters; its objective is built too.
  bool optimisation = false;
  std::string optimised_scenario;
  std::size_t parameters = 0;
  // A scenario: its name, vessels and states.
  std::string scenario;
  std::size_t vessels = 0, states = 0;
  // Notes that do not fail the check, each a complete line "file:line:col: note: ...": the
  // <helmsman:NAME> elements of a vessel's URDF that no component of the scenario read.
  std::vector<std::string> notes;
};

struct CheckResult {
  std::vector<CheckedFile> files;  // in the order given
  std::size_t failed = 0;          // how many are not ok
};

// Checks every file; a file's helmsman::Error is recorded in its CheckedFile, not thrown.
CheckResult Check(const CheckOptions& options, PluginHost& host);

// The likely misspellings among the vessels' URDF extension elements, one complete line
// "file:line:col: note: ..." each: an element that no component asked for, in a URDF that
// lacks an element some component asked for (which then took its defaults). An element that
// is merely unused (a servo's element in a scenario without the servo) gives none. `check`
// and `run` print them on stderr; neither fails for them.
std::vector<std::string> UnreadExtensionNotes(const Scenario& s);

}  // namespace helmsman::app
