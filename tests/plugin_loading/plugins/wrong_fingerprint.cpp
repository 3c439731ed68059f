// A plugin built with another compiler / Eigen (a different build fingerprint).
#include "helmsman/plugin.hpp"

namespace {
void Register(helmsman::Registry&) {}
}  // namespace

extern "C" __attribute__((visibility("default"))) const helmsman::PluginManifest* helmsman_plugin_manifest() {
  static const helmsman::PluginManifest m{HELMSMAN_PLUGIN_ABI_VERSION,
                                          sizeof(helmsman::Registry),
                                          "gcc-0.0 cxx-199711L eigen-0.0.0 ptr-8",
                                          "test_wrong_fingerprint",
                                          "0.0.1",
                                          &Register};
  return &m;
}
