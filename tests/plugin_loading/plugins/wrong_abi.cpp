// A plugin built against a future plugin ABI (99): the loader must refuse it before reading
// anything else of the manifest.
#include "helmsman/plugin.hpp"

namespace {
void Register(helmsman::Registry&) {}
}  // namespace

extern "C" __attribute__((visibility("default"))) const helmsman::PluginManifest* helmsman_plugin_manifest() {
  static const helmsman::PluginManifest m{
      99, sizeof(helmsman::Registry), HELMSMAN_BUILD_FINGERPRINT, "test_wrong_abi", "0.0.1", &Register};
  return &m;
}
