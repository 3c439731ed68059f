// helmsman optimize (temporary adapter to the verb's old implementation, until it moves to
// tools/app/optimize.{hpp,cpp}).
#include "commands.hpp"
#include "verbs.hpp"

int CliOptimize(const std::vector<std::string>& args, const CliContext& ctx) {
  return CmdOptimize(args, ctx.plugin_dirs, ctx.quiet);
}
