#include "app/plugins.hpp"

namespace helmsman::app {

PluginsResult Plugins(const PluginsOptions&, PluginHost& host) {
  PluginsResult r;
  r.libraries = host.libraries();
  for (const auto& e : host.registry().entries())
    r.types.push_back({e.interface_name, e.type_name, e.library, e.summary});
  return r;
}

}  // namespace helmsman::app
