// helmsman plugins: one line per library, then one per registered type.
#include <boost/filesystem.hpp>

#include <iomanip>
#include <iostream>

#include "app/plugins.hpp"
#include "verbs.hpp"

using namespace helmsman;

int CliPlugins(const std::vector<std::string>& args, const CliContext& ctx) {
  if (!args.empty())
    throw UsageError("plugins takes no arguments: unexpected argument '" + args.front() + "'");
  const app::PluginsResult r = app::Plugins({}, CliHost(ctx));
  std::cout << "libraries:\n";
  for (const auto& l : r.libraries) std::cout << "  " << l.name << " " << l.version << "  " << l.path << "\n";
  std::cout << "types:\n";
  for (const auto& t : r.types) {
    const std::string lib =
        t.library == "built-in" ? "built-in" : boost::filesystem::path(t.library).filename().string();
    std::cout << "  " << std::left << std::setw(17) << t.interface_name << std::setw(30) << t.type_name
              << std::setw(44) << lib << t.summary << "\n";
  }
  return 0;
}
