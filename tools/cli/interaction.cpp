// helmsman interaction (temporary adapter to tools/helmsman.cpp, until the verb moves to
// tools/app/interaction.{hpp,cpp}).
#include "verbs.hpp"

int CmdInteraction(const std::vector<std::string>& args, const std::vector<std::string>& plugin_dirs);

int CliInteraction(const std::vector<std::string>& args, const CliContext& ctx) {
  return CmdInteraction(args, ctx.plugin_dirs);
}
