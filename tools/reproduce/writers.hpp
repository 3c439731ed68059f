// The report of `helmsman reproduce`: reproduction.csv and reproduction.md, the optimiser
// comparison (optimizer_comparison.csv, optimizer_history.csv, a Markdown section), the run
// directories of the runs it plots (runs/<name>/timeseries.csv and summary.json), and
// WriteReport, which measures everything and writes it all.
#pragma once
#include <string>
#include <vector>

#include "runner.hpp"
#include "targets.hpp"

namespace helmsman::reproduce {

std::string ToCsv(const std::vector<Row>& rows);
std::string ToMarkdown(const std::vector<Row>& rows, const std::vector<std::string>& figures);

// Box's complex method against NLopt algorithms on FEA and FEB (ComparedOptimisations),
// each with `budget` evaluations: writes DIR/optimizer_comparison.csv and
// DIR/optimizer_history.csv (if the context has an output directory) and returns the
// report section (Markdown).
std::string CompareOptimizers(Context& c, long budget = kComparisonBudget);

// A run as a run directory `dir` (created): timeseries.csv (numbers as CsvRecorder writes
// them) and the summary.json that tools/plot reads (scenario, reference vessel, vessels).
void WriteRunFiles(const Run& run, const std::string& dir);

// What WriteReport wrote.
struct Report {
  std::vector<Row> rows;              // every target, sorted by id
  std::vector<std::string> figures;   // the figures reproduction.md shows (relative to the out dir)
  std::vector<std::string> warnings;  // e.g. "plotting DIR failed; the report has no figures for it"
  std::string csv_path, markdown_path;
};

// What `helmsman reproduce` writes into c.out_dir(): every target (ReproduceAll), the
// optimiser comparison, the figures (plotted by background Python processes with
// tools/plot's library while the rest is computed; none if `plots` is false; a run whose
// plot fails has no figures and a warning), reproduction.csv and reproduction.md.
Report WriteReport(Context& c, bool plots, const ProgressFn& progress = {});

}  // namespace helmsman::reproduce
