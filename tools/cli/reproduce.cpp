// helmsman reproduce [--out DIR] [--source DIR] [--no-plots]: the thesis's
// validation targets (temporary: the verb's old implementation, until it moves
// to tools/app/reproduce.{hpp,cpp}).
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/filesystem.hpp>
#include <boost/program_options.hpp>
#include <unistd.h>

#include <iostream>

#include "helmsman/output.hpp"
#include "helmsman/plugin.hpp"
#include "reproduce.hpp"
#include "verbs.hpp"

namespace po = boost::program_options;
namespace fs = boost::filesystem;
using namespace helmsman;

namespace {

// The repository (configs/, tools/plot): --source, else the source tree this
// binary was built from, else <prefix>/share/helmsman.
std::string SourceDir(const std::string &given) {
  if (!given.empty())
    return given;
  if (fs::exists(fs::path(HELMSMAN_SOURCE_DIR) / "configs"))
    return HELMSMAN_SOURCE_DIR;
  auto exe = boost::dll::program_location();
  auto share = exe.parent_path().parent_path() / "share" / "helmsman";
  if (fs::exists(share / "configs"))
    return share.string();
  throw UsageError("cannot find the Helmsman configs; pass --source DIR");
}

} // namespace

int CliReproduce(const std::vector<std::string> &args, const CliContext &cli) {
  po::options_description od("reproduce");
  std::string out = "out/reproduce", source;
  bool no_plots = false;
  od.add_options()("out", po::value(&out))("source", po::value(&source))(
      "no-plots", po::bool_switch(&no_plots));
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(od).run(), vm);
  po::notify(vm);
  source = SourceDir(source);
  PluginHost &host = CliHost(cli);
  OutputDir dir(out);
  dir.Create();
  reproduce::Context ctx(host, source, out);
  // Targets on every hardware thread, figures plotted meanwhile
  // (tools/reproduce).
  const bool quiet = cli.quiet;
  auto rows =
      reproduce::WriteReport(ctx, !no_plots, [&](const std::string &id) {
        if (!quiet && isatty(2))
          std::cerr << "\rreproduce: " << id << "   " << std::flush;
      });
  if (!quiet && isatty(2))
    std::cerr << "\r" << std::string(40, ' ') << "\r";
  int pass = 0, dev = 0, ny = 0;
  for (const auto &r : rows)
    (r.status == "pass" ? pass : r.status == "deviates" ? dev : ny)++;
  std::cout << "reproduce: " << pass << " pass, " << dev << " deviate, " << ny
            << " not yet, of " << rows.size() << " targets; wrote " << out
            << "/reproduction.csv and " << out << "/reproduction.md\n";
  dir.Keep();
  return 0;
}
