// The plugin host that the verbs of one process share (the CLI's, tools/cli).
#pragma once
#include <string>
#include <vector>

#include "helmsman/plugin.hpp"

namespace helmsman::app {

// The plugin host of this process, never destroyed: the plugin libraries stay loaded until
// exit, so nothing that came from them (an exception in flight to main's handlers, a
// scenario object) can outlive its code.
PluginHost& ProcessHost();

// Loads the tools' plugin search path into `host` (PluginHost::LoadSearchPath: the default
// directory, HELMSMAN_PLUGIN_PATH, then `extra`, e.g. --plugin-dir). What the loader skipped
// (e.g. a FIFO named like a plugin) is in host.warnings(); the caller reports it.
void LoadPlugins(PluginHost& host, const std::vector<std::string>& extra);

}  // namespace helmsman::app
