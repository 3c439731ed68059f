// helmsman check (temporary adapter to tools/helmsman.cpp, until the verb moves to
// tools/app/check.{hpp,cpp}).
#include "verbs.hpp"

int CmdCheck(const std::vector<std::string>& args, const std::vector<std::string>& plugin_dirs);

int CliCheck(const std::vector<std::string>& args, const CliContext& ctx) {
  return CmdCheck(args, ctx.plugin_dirs);
}
