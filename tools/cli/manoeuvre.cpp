// helmsman manoeuvre (temporary adapter to the verb's old implementation, until it moves to
// tools/app/manoeuvre.{hpp,cpp}).
#include "manoeuvre_cmd.hpp"
#include "verbs.hpp"

int CliManoeuvre(const std::vector<std::string>& args, const CliContext& ctx) {
  return CmdManoeuvre(args, ctx.plugin_dirs, ctx.quiet);
}
