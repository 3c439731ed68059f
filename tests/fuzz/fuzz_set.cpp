// Harness: the `--set key.path=value` override parser: helmsman::ApplyOverride as
// ConfigNode::LoadFile applies it for Scenario::Load (`helmsman run SCENARIO --set ...`).
// The input is split at NUL bytes into up to 8 arguments -- a NUL is the one byte a
// command-line argument cannot hold -- and applied to a fixed two-ship scenario with guidance
// laws and an interaction model (configs/uhrin1976/program05_approach.yaml). The components'
// checks of the overridden values are not repeated here: whatever an override can put into
// the tree, a scenario file can hold too, and fuzz_config feeds those to the whole loader
// (a full load per input would make this harness 10 times slower).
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

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) { return 0; }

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
  helmsman_fuzz::Expect([&] { helmsman::ConfigNode::LoadFile(Scenario(), sets); });
  return 0;
}
