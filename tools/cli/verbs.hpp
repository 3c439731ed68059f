// The verbs of the helmsman CLI: one function per verb (tools/cli/<verb>.cpp) that parses
// its arguments into the verb's options, calls the application library (tools/app) and
// prints. The verb table (verbs.cpp) names them; the usage text is generated from it.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace helmsman {
class PluginHost;
}

// What every verb gets from the global options (main.cpp).
struct CliContext {
  std::vector<std::string> plugin_dirs;  // --plugin-dir DIR (repeatable)
  bool quiet = false;                    // -q, --quiet: no progress output
};

// A bad command line: main prints "helmsman: WHAT", then the usage, and exits 2.
// (A boost::program_options error is treated the same.)
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The process's plugin host (app/host.hpp) with the plugin search path and ctx.plugin_dirs
// loaded; what the loader skipped is printed to stderr as "helmsman: warning: ...".
helmsman::PluginHost& CliHost(const CliContext& ctx);

// args: everything after the verb, global options removed. Each returns the exit code:
// 0 ok, 1 error in input or model (thrown as a helmsman::Error, printed by main),
// 2 usage error (thrown as UsageError), 130 interrupted (optimize, sweep).
int CliRun(const std::vector<std::string>& args, const CliContext& ctx);
int CliCheck(const std::vector<std::string>& args, const CliContext& ctx);
int CliPlugins(const std::vector<std::string>& args, const CliContext& ctx);
int CliInteraction(const std::vector<std::string>& args, const CliContext& ctx);
int CliReproduce(const std::vector<std::string>& args, const CliContext& ctx);
int CliOptimize(const std::vector<std::string>& args, const CliContext& ctx);
int CliFit(const std::vector<std::string>& args, const CliContext& ctx);
int CliManoeuvre(const std::vector<std::string>& args, const CliContext& ctx);
int CliSweep(const std::vector<std::string>& args, const CliContext& ctx);

// One row of the verb table.
struct Verb {
  const char* name;      // "run"
  const char* synopsis;  // the command line after "helmsman", one or more lines ('\n')
  const char* summary;   // what the verb does, one line
  const char* details;   // further option help, zero or more lines ('\n'), or ""
  int (*function)(const std::vector<std::string>& args, const CliContext& ctx);
};

// The verbs, in the order the usage lists them.
const std::vector<Verb>& Verbs();

// The usage text (helmsman --help), generated from Verbs().
std::string Usage();
