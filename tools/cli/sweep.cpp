// helmsman sweep (temporary adapter to the verb's old implementation, until it moves to
// tools/app/sweep.{hpp,cpp}).
#include "commands.hpp"
#include "verbs.hpp"

int CliSweep(const std::vector<std::string>& args, const CliContext& ctx) {
  return CmdSweep(args, ctx.plugin_dirs, ctx.quiet);
}
