#include "writers.hpp"

#include <boost/filesystem.hpp>

#include <chrono>
#include <cstdlib>
#include <map>
#include <memory>
#include <sstream>

#include "figures.hpp"
#include "helmsman/config.hpp"
#include "helmsman/csv.hpp"
#include "helmsman/json.hpp"

namespace helmsman::reproduce {
namespace fs = boost::filesystem;

void WriteRunFiles(const Run& run, const std::string& dir) {
  fs::create_directories(dir);
  // The numbers as CsvRecorder writes them (shortest round trip), without a stream.
  std::string csv;
  const auto& cols = run.rec.columns();
  for (std::size_t i = 0; i < cols.size(); ++i) csv += (i ? "," : "") + cols[i];
  csv += "\n";
  char buf[40];
  for (const auto& row : run.rec.rows()) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      char* p = buf;
      if (i) *p++ = ',';
      p = FormatShortest(p, row[i]);
      csv.append(buf, p);
    }
    csv += "\n";
  }
  WriteFileAtomic(dir + "/timeseries.csv", csv);
  JsonWriter j;
  j.BeginObject();
  j.Field("scenario", run.scenario->name()).Field("reference_vessel", run.scenario->vessels()[0].name);
  j.Key("vessels").BeginArray();
  for (const auto& v : run.scenario->vessels()) {
    const auto& g = v.hull->geometry();
    j.BeginObject(JsonWriter::kInline)
        .Field("name", v.name)
        .Field("length_L", 1.0)
        .Field("beam_L", g.beam_ft / g.length_ft)
        .Field("length_ft", g.length_ft)
        .EndObject();
  }
  j.EndArray().EndObject();
  WriteFileAtomic(dir + "/summary.json", j.str());
}

std::string CompareOptimizers(Context& c, long budget) {
  std::ostringstream tab;
  std::string csv = "problem,algorithm,evaluations,best_cost,cost_at_start,wall_s,code,reason\n";
  std::string hist = "problem,algorithm,evaluations,best_cost\n";
  tab << "\n## Optimisers compared (FEA and FEB, " << budget << " evaluations each)\n\n"
      << "| problem | algorithm | evaluations | best cost | wall time (s) | termination "
         "|\n|---|---|---|---|---|---|\n";
  for (const ComparedOptimisation& co : ComparedOptimisations()) {
    const OptRun& o = c.Optimize(co.file, co.optimizer_yaml, budget);
    csv += co.problem + "," + CsvQuote(co.algorithm) + "," + std::to_string(o.result.evaluations) + "," +
           FormatNumber(o.result.f, 10) + "," + FormatNumber(o.cost_at_start, 10) + "," +
           FormatNumber(o.wall_s, 10) + "," + std::to_string(o.result.code) + "," +
           CsvQuote(o.result.reason) + "\n";
    for (const auto& h : o.best_history)
      hist += co.problem + "," + CsvQuote(co.algorithm) + "," + std::to_string(h.first) + "," +
              FormatNumber(h.second) + "\n";
    tab << "| " << co.problem << " | " << co.algorithm << " | " << o.result.evaluations << " | "
        << FormatNumber(o.result.f, 6) << " | " << FormatNumber(o.wall_s, 3) << " | " << o.result.reason
        << " |\n";
  }
  tab << "\nThe published optimum costs are 60.7103 (FEA, Table III-1) and 0.009145 (FEB, Table III-2); "
         "the model's costs at the published gains are in rows V03 and V05. The "
         "best-cost-against-evaluations "
         "curves are in optimizer_comparison.png.\n";
  if (!c.out_dir().empty()) {
    WriteFileAtomic((fs::path(c.out_dir()) / "optimizer_comparison.csv").string(), csv);
    WriteFileAtomic((fs::path(c.out_dir()) / "optimizer_history.csv").string(), hist);
  }
  return tab.str();
}

Report WriteReport(Context& c, bool plots, const ProgressFn& progress) {
  const std::string& out = c.out_dir();
  const std::string& source = c.source_dir();
  const std::string script = (fs::path(source) / "tools" / "reproduce" / "plot_runs.py").string();
  std::unique_ptr<FigurePlotter> plotter;
  if (plots && !out.empty() && fs::exists(script) && fs::exists("/usr/bin/python3")) {
    plotter = std::make_unique<FigurePlotter>(script, out, c.threads());
    plotter->Start();
    c.on_figure_run = [&plotter](const Run& r) { plotter->Submit("run " + r.run_dir); };
  }
  struct Reset {
    Context& c;
    ~Reset() { c.on_figure_run = nullptr; }
  } reset{c};
  const auto t0 = std::chrono::steady_clock::now();
  auto stage = [&](const char* what) {
    if (progress)
      progress({Progress::kStageDone, what,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()});
  };
  Report report;
  report.rows = ReproduceAll(c, progress);
  const std::string comparison = CompareOptimizers(c);
  stage("targets and optimisations");
  report.csv_path = (fs::path(out) / "reproduction.csv").string();
  report.markdown_path = (fs::path(out) / "reproduction.md").string();
  WriteFileAtomic(report.csv_path, ToCsv(report.rows));
  if (plots) {
    std::map<std::string, bool> ok;
    if (plotter) {
      plotter->Submit("optim " + out);
      ok = plotter->Finish();
      stage("figures");
    } else {  // no plot_runs.py (an installed copy without it): one tools/plot per run
      const std::string plot = (fs::path(source) / "tools" / "plot").string();
      for (const Run* r : c.runs()) {
        if (r->run_dir.empty() || !r->figures) continue;
        const std::string cmd = "'" + plot + "' '" + r->run_dir + "' > '" + r->run_dir + "/plot.log' 2>&1";
        ok[r->run_dir] = std::system(cmd.c_str()) == 0;
      }
      const std::string cmd = "/usr/bin/python3 '" +
                              (fs::path(source) / "tools/plot_lib/optim_compare.py").string() + "' '" + out +
                              "' > '" + out + "/optim_plot.log' 2>&1";
      ok[out] = std::system(cmd.c_str()) == 0;
    }
    for (const Run* r : c.runs()) {
      if (r->run_dir.empty() || !r->figures) continue;
      if (!ok[r->run_dir]) {
        report.warnings.push_back("plotting " + r->run_dir + " failed; the report has no figures for it");
        continue;
      }
      for (const char* f :
           {"geographic.png", "relative_track.png", "separation.png", "yaw.png", "rudder.png", "speed.png"}) {
        fs::path p = fs::path(r->run_dir) / f;
        if (fs::exists(p)) report.figures.push_back(fs::relative(p, out).string());
      }
    }
    if (ok[out])
      report.figures.insert(report.figures.begin(), "optimizer_comparison.png");
    else
      report.warnings.push_back("the optimiser comparison plot failed (" + out + "/optim_plot.log)");
  }
  WriteFileAtomic(report.markdown_path, ToMarkdown(report.rows, report.figures) + comparison);
  return report;
}

std::string ToCsv(const std::vector<Row>& rows) {
  std::string o = "id,quantity,thesis_value,measured_value,unit,tolerance,status,note\n";
  for (const auto& r : rows)
    o += CsvQuote(r.id) + "," + CsvQuote(r.quantity) + "," + CsvQuote(r.thesis_value) + "," +
         CsvQuote(r.measured_value) + "," + CsvQuote(r.unit) + "," + CsvQuote(r.tolerance) + "," +
         CsvQuote(r.status) + "," + CsvQuote(r.note) + "\n";
  return o;
}

std::string ToMarkdown(const std::vector<Row>& rows, const std::vector<std::string>& figures) {
  std::ostringstream o;
  int pass = 0, dev = 0, ny = 0;
  for (const auto& r : rows) (r.status == "pass" ? pass : r.status == "deviates" ? dev : ny)++;
  o << "# Reproduction of Uhrin (1976): validation targets\n\n";
  o << pass << " pass, " << dev << " deviate, " << ny << " not yet measured, of " << rows.size()
    << " targets (configs/uhrin1976/validation-targets.csv). `deviates` rows explain why in their note.\n\n";
  o << "| id | quantity | thesis | measured | tolerance | status | note |\n|---|---|---|---|---|---|---|\n";
  auto cell = [](std::string s) {
    std::string out;
    for (char ch : s)
      out += ch == '|' ? std::string("\\|") : (ch == '\n' ? std::string(" ") : std::string(1, ch));
    return out;
  };
  // The thesis value with its unit, unless the value already names it ("55.419 ft") or the
  // quantity has none ("-").
  auto with_unit = [](const std::string& v, const std::string& u) {
    const bool names_it = v.size() >= u.size() && v.compare(v.size() - u.size(), u.size(), u) == 0;
    return (u.empty() || u == "-" || names_it) ? v : v + " " + u;
  };
  for (const auto& r : rows)
    o << "| " << r.id << " | " << cell(r.quantity) << " | " << cell(with_unit(r.thesis_value, r.unit))
      << " | " << cell(r.measured_value) << " | " << cell(r.tolerance) << " | **" << r.status << "** | "
      << cell(r.note) << " |\n";
  if (!figures.empty()) {
    o << "\n## Figures\n\n";
    o << "Approach and turn runs: geographic plot, separation (longitudinal DX, lateral DY), yaw and yaw "
         "difference, rudder and speed, one set per run directory under runs/.\n\n";
    for (const auto& f : figures) o << "![" << f << "](" << f << ")\n\n";
  }
  return o.str();
}

}  // namespace helmsman::reproduce
