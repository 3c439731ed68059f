// Harness: the YAML configuration layer through its real loaders. The input is written to a
// YAML file; its first line chooses the loader:
//   "# fuzz: hull"          a hull file, loaded by Scenario::Load of a fixed scenario whose one
//                           vessel uses it (hull/fuzz_scenario.yaml below; no actuators given,
//                           so the hull's `equipment:` is built as well);
//   "# fuzz: optimization"  an optimisation file: optimize::LoadSpec, then the checks of the
//                           Objective against its scenario (tunable and set: paths, signals,
//                           window), as `helmsman optimize` does before it optimises;
//   anything else           a scenario file (Scenario::Load).
// The first line is a YAML comment, so the file is the real file the line was put on.
//
// The files are written where the tree's relative paths resolve (tests/fuzz/make_corpus.py
// takes the seeds from configs/ and hulls/ as they are):
//   WORK/configs/fuzz/input.yaml  beside WORK/configs/<dir> -> configs/<dir> and
//                                 WORK/hulls -> hulls/ (a scenario's ../../hulls/..., an
//                                 optimisation file's ../uhrin1976/...)
//   WORK/hull/input.yaml          beside links to every file of hulls/*/ (a hull's URDF)
// Nothing is run: a run is not loading.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>

#include "fuzz_support.hpp"
#include "helmsman/scenario.hpp"
#include "optimize.hpp"

namespace {
namespace fs = std::filesystem;
using helmsman_fuzz::Host;

struct Paths {
  std::string scenario, hull, hull_scenario;
};

const Paths& Setup() {
  static const Paths p = [] {
    const std::string src = helmsman_fuzz::SourceDir();
    const std::string configs = helmsman_fuzz::MakeDir("configs");
    for (const auto& d : fs::directory_iterator(src + "/configs"))
      if (d.is_directory())
        helmsman_fuzz::Link(d.path().string(), configs + "/" + d.path().filename().string());
    helmsman_fuzz::Link(src + "/hulls", helmsman_fuzz::WorkDir() + "/hulls");
    const std::string hull = helmsman_fuzz::MakeDir("hull");
    for (const auto& d : fs::directory_iterator(src + "/hulls")) {
      if (!d.is_directory()) continue;
      for (const auto& f : fs::directory_iterator(d.path())) {
        const std::string name = f.path().filename().string();
        if (name == "README.md" || !f.is_regular_file()) continue;
        helmsman_fuzz::Link(f.path().string(), hull + "/" + name);
      }
    }
    Paths out;
    out.scenario = helmsman_fuzz::MakeDir("configs/fuzz") + "/input.yaml";
    out.hull = hull + "/input.yaml";
    out.hull_scenario = hull + "/fuzz_scenario.yaml";
    const std::string scenario =
        "scenario: fuzz_hull\n"
        "time: {integrator: rk4, dt_T: 0.04, t_end_T: 1.0}\n"
        "vessels:\n"
        "  - name: A\n"
        "    hull: input.yaml\n";
    helmsman_fuzz::WriteFile(out.hull_scenario, reinterpret_cast<const std::uint8_t*>(scenario.data()),
                             scenario.size());
    return out;
  }();
  return p;
}

bool StartsWith(const std::uint8_t* data, std::size_t size, const char* prefix) {
  const std::size_t n = std::strlen(prefix);
  return size >= n && std::memcmp(data, prefix, n) == 0;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  Setup();
  Host();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  helmsman_fuzz::LeakIfSelfTest();
  const Paths& p = Setup();
  if (StartsWith(data, size, "# fuzz: hull")) {
    helmsman_fuzz::WriteFile(p.hull, data, size);
    helmsman_fuzz::Expect([&] { helmsman::Scenario::Load(p.hull_scenario, Host()); });
  } else if (StartsWith(data, size, "# fuzz: optimization")) {
    helmsman_fuzz::WriteFile(p.scenario, data, size);
    helmsman_fuzz::Expect([&] {
      const auto loaded = helmsman::optimize::LoadSpec(p.scenario, Host());
      const helmsman::optimize::Objective objective(loaded.spec, Host());
    });
  } else {
    helmsman_fuzz::WriteFile(p.scenario, data, size);
    helmsman_fuzz::Expect([&] { helmsman::Scenario::Load(p.scenario, Host()); });
  }
  return 0;
}
