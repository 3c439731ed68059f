// helmsman run (temporary adapter to tools/helmsman.cpp, until the verb moves to
// tools/app/run.{hpp,cpp}).
#include "verbs.hpp"

int CmdRun(const std::vector<std::string>& args, const std::vector<std::string>& plugin_dirs, bool quiet);

int CliRun(const std::vector<std::string>& args, const CliContext& ctx) {
  return CmdRun(args, ctx.plugin_dirs, ctx.quiet);
}
