// Harness: the `--set key.path=value` override parser: helmsman::ApplyOverride, as
// ConfigNode::LoadFile applies it for Scenario::Load (`helmsman run SCENARIO --set ...`).
// The input is split at NUL bytes into up to 8 arguments -- a NUL is the one byte a
// command-line argument cannot hold -- and applied, in order, to a fixed two-ship scenario
// with guidance laws and an interaction model (configs/uhrin1976/program05_approach.yaml).
//
// The scenario is loaded once, by ConfigNode::LoadFile (its checks: UTF-8, structure,
// duplicate keys), and every input gets a deep copy (YAML::Clone) of that tree to apply its
// overrides to -- the steps LoadFile takes after reading the file, on the same tree. Reading
// and parsing the unchanging file again for every input took most of the time and tested
// nothing new: fuzz_config feeds files to the parser.
//
// The components' checks of the overridden values are not repeated here: whatever an
// override can put into the tree, a scenario file can hold too, and fuzz_config feeds those
// to the whole loader (a full load per input would make this harness 10 times slower).
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "helmsman/config.hpp"

namespace {

const std::string& Scenario() {
  static const std::string s = helmsman_fuzz::SourceDir() + "/configs/uhrin1976/program05_approach.yaml";
  return s;
}

// The scenario's tree as ConfigNode::LoadFile reads it (never modified: inputs get copies).
const YAML::Node& Base() {
  static const YAML::Node base = helmsman::ConfigNode::LoadFile(Scenario()).yaml();
  return base;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  Base();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  helmsman_fuzz::LeakIfSelfTest();
  std::vector<std::string> sets(1);
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] != 0) {
      sets.back() += static_cast<char>(data[i]);
    } else if (sets.size() < 8) {
      sets.emplace_back();
    } else {
      break;
    }
  }
  helmsman_fuzz::Expect([&] {
    YAML::Node root = YAML::Clone(Base());
    for (const auto& s : sets) helmsman::ApplyOverride(root, s, Scenario());
  });
  return 0;
}
