#include "app/check.hpp"

#include <yaml-cpp/yaml.h>

#include "helmsman/config.hpp"
#include "helmsman/scenario.hpp"
#include "optimize/optimize.hpp"

namespace helmsman::app {

namespace {

// An optimisation file (configs/optimize/README.md) has a top-level `optimizer:` map.
// (Read through ConfigNode: a FIFO, an oversized file or an alias cycle is refused there.)
bool IsOptimisationFile(const std::string& f) {
  try {
    const ConfigNode root = ConfigNode::LoadFile(f);
    const YAML::Node& n = root.yaml();
    return n.IsMap() && n["optimizer"] && n["parameters"];
  } catch (const std::exception&) {
    return false;  // Scenario::Load reports the file's problem
  }
}

}  // namespace

CheckResult Check(const CheckOptions& options, PluginHost& host) {
  CheckResult res;
  for (const auto& f : options.files) {
    CheckedFile c;
    c.file = f;
    try {
      if (IsOptimisationFile(f)) {  // configs/optimize: the spec, its optimiser and objective
        const optimize::Loaded L = optimize::LoadSpec(f, host);
        optimize::Objective obj(L.spec, host);
        c.optimisation = true;
        c.optimised_scenario = L.spec.scenario_file;
        c.parameters = L.spec.params.size();
      } else {
        auto s = Scenario::Load(f, host);
        c.scenario = s->name();
        c.vessels = s->vessels().size();
        c.states = s->state_size();
      }
      c.ok = true;
    } catch (const Error& e) {
      c.error = e.what();
      ++res.failed;
    }
    res.files.push_back(std::move(c));
  }
  return res;
}

}  // namespace helmsman::app
