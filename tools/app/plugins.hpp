// helmsman plugins: the plugin libraries loaded and the types they register.
#pragma once
#include <string>
#include <vector>

#include "helmsman/plugin.hpp"

namespace helmsman::app {

struct PluginsOptions {};  // the plugins are those loaded into the host

struct PluginType {
  std::string interface_name;  // e.g. HullModel
  std::string type_name;       // the `type:` of a scenario
  std::string library;         // the path of the library that registered it, or "built-in"
  std::string summary;
};

struct PluginsResult {
  std::vector<PluginHost::LibraryInfo> libraries;  // path, name, version; in load order
  std::vector<PluginType> types;                   // in registration order
};

PluginsResult Plugins(const PluginsOptions& options, PluginHost& host);

}  // namespace helmsman::app
