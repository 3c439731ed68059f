// A plugin that saw a different sizeof(Registry) (as if built against other headers).
#include "helmsman/plugin.hpp"

namespace {
void Register(helmsman::Registry&) {}
}  // namespace

extern "C" __attribute__((visibility("default"))) const helmsman::PluginManifest* helmsman_plugin_manifest() {
  static const helmsman::PluginManifest m{HELMSMAN_PLUGIN_ABI_VERSION,
                                          sizeof(helmsman::Registry) + 8,
                                          HELMSMAN_BUILD_FINGERPRINT,
                                          "test_wrong_registry_size",
                                          "0.0.1",
                                          &Register};
  return &m;
}
