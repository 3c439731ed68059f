#include "app/host.hpp"

namespace helmsman::app {

PluginHost& ProcessHost() {
  static PluginHost* host = new PluginHost();
  return *host;
}

void LoadPlugins(PluginHost& host, const std::vector<std::string>& extra) { host.LoadSearchPath(extra); }

}  // namespace helmsman::app
