// helmsman plugins (temporary adapter to tools/helmsman.cpp, until the verb moves to
// tools/app/plugins.{hpp,cpp}).
#include "verbs.hpp"

int CmdPlugins(const std::vector<std::string>& args, const std::vector<std::string>& plugin_dirs);

int CliPlugins(const std::vector<std::string>& args, const CliContext& ctx) {
  return CmdPlugins(args, ctx.plugin_dirs);
}
