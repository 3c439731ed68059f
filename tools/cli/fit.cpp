// helmsman fit (temporary adapter to the verb's old implementation, until it moves to
// tools/app/fit.{hpp,cpp}).
#include "fit_cmd.hpp"
#include "verbs.hpp"

int CliFit(const std::vector<std::string>& args, const CliContext& ctx) {
  return CmdFit(args, ctx.plugin_dirs, ctx.quiet);
}
