#include "app/check.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>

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

// One note per element, naming every vessel of the scenario that has it so.
std::vector<std::string> UnreadExtensionNotes(const Scenario& s) {
  struct Note {
    std::string where, name, missing, vessels;
  };
  std::vector<Note> found;
  for (const auto& v : s.vessels()) {
    const HullGeometry& g = v.hull->geometry();
    if (!g.extensions_asked) continue;
    std::string missing;
    for (const auto& n : *g.extensions_asked)
      if (!g.extensions.count(n)) missing += (missing.empty() ? "<" : ", <") + n + ">";
    if (missing.empty()) continue;
    for (const XmlElement* e : g.UnaskedExtensions()) {
      auto same = [&](const Note& n) {
        return n.where == e->where && n.name == e->name && n.missing == missing;
      };
      auto it = std::find_if(found.begin(), found.end(), same);
      if (it == found.end()) it = found.insert(found.end(), Note{e->where, e->name, missing, ""});
      it->vessels += (it->vessels.empty() ? "'" : ", '") + v.name + "'";
    }
  }
  std::vector<std::string> notes;
  for (const Note& n : found)
    notes.push_back(n.where + ": note: <" + n.name + "> is read by no component of " +
                    (n.vessels.find("', '") == std::string::npos ? "vessel " : "vessels ") + n.vessels +
                    "; they ask for " + n.missing + ", which the URDF does not have: a misspelt name?");
  return notes;
}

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
        c.notes = UnreadExtensionNotes(*s);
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
