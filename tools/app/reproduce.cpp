#include "app/reproduce.hpp"

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/filesystem.hpp>

#include "app/option_error.hpp"
#include "helmsman/output.hpp"

namespace helmsman::app {
namespace fs = boost::filesystem;

namespace {
// The repository: `given`, else the source tree this was built from, else
// <prefix>/share/helmsman.
std::string SourceDir(const std::string& given) {
  if (!given.empty()) return given;
  if (fs::exists(fs::path(HELMSMAN_SOURCE_DIR) / "configs")) return HELMSMAN_SOURCE_DIR;
  const auto share = boost::dll::program_location().parent_path().parent_path() / "share" / "helmsman";
  if (fs::exists(share / "configs")) return share.string();
  throw OptionError("cannot find the Helmsman configs; pass --source DIR");
}
}  // namespace

ReproduceResult Reproduce(const ReproduceOptions& o, PluginHost& host) {
  ReproduceResult res;
  res.source = SourceDir(o.source);
  res.out = o.out;
  OutputDir dir(o.out);
  dir.Create();
  reproduce::Context ctx(host, res.source, o.out);
  ctx.set_threads(o.threads);
  reproduce::Report report = reproduce::WriteReport(ctx, o.plots, o.progress);
  res.rows = std::move(report.rows);
  for (const auto& r : res.rows)
    (r.status == "pass" ? res.pass : r.status == "deviates" ? res.deviate : res.not_yet)++;
  res.csv = report.csv_path;
  res.markdown = report.markdown_path;
  res.figures = std::move(report.figures);
  res.warnings = std::move(report.warnings);
  dir.Keep();
  return res;
}

}  // namespace helmsman::app
