// helmsman: the command-line tool. The verbs and their options are in the verb table
// (verbs.cpp, printed by `helmsman --help`); each verb is one file tools/cli/<verb>.cpp over
// the application library (tools/app).
// Exit codes: 0 ok, 1 error in input/model (message on stderr), 2 usage error,
// 3 internal error, 130 interrupted (optimize, sweep).
#include <boost/program_options/errors.hpp>

#include <iostream>

#include "app/host.hpp"
#include "app/option_error.hpp"
#include "helmsman/errors.hpp"
#include "helmsman/output.hpp"
#include "verbs.hpp"

using namespace helmsman;

helmsman::PluginHost& CliHost(const CliContext& ctx) {
  PluginHost& host = app::ProcessHost();
  app::LoadPlugins(host, ctx.plugin_dirs);
  for (const auto& w : host.warnings()) std::cerr << "helmsman: warning: " << w << "\n";
  return host;
}

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  InstallInterruptCleanup();  // Ctrl-C leaves no temporary files
  try {
    // Global options anywhere on the line.
    std::vector<std::string> rest;
    CliContext ctx;
    for (std::size_t i = 0; i < args.size(); ++i) {
      if (args[i] == "--plugin-dir") {
        if (i + 1 >= args.size()) throw UsageError("--plugin-dir needs a directory");
        ctx.plugin_dirs.push_back(args[++i]);
      } else if (args[i] == "-q" || args[i] == "--quiet") {
        ctx.quiet = true;
      } else if (args[i] == "-h" || args[i] == "--help") {
        std::cout << Usage();
        return 0;
      } else {
        rest.push_back(args[i]);
      }
    }
    if (rest.empty()) throw UsageError("no command given");
    const std::string cmd = rest.front();
    rest.erase(rest.begin());
    std::string names;
    for (const Verb& v : Verbs()) {
      if (cmd == v.name) return v.function(rest, ctx);
      names += (names.empty() ? "" : ", ") + std::string(v.name);
    }
    throw UsageError("unknown command '" + cmd + "'; commands: " + names);
  } catch (const UsageError& e) {
    std::cerr << "helmsman: " << e.what() << "\n" << Usage();
    return 2;
  } catch (const app::OptionError& e) {  // an option the library found wrong for its input
    std::cerr << "helmsman: " << e.what() << "\n" << Usage();
    return 2;
  } catch (const boost::program_options::error& e) {
    std::cerr << "helmsman: " << e.what() << "\n" << Usage();
    return 2;
  } catch (const Error& e) {
    std::cerr << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "helmsman: internal error: " << e.what() << "\n";
    return 3;
  }
}
