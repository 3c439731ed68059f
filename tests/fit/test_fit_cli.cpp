// `helmsman fit` as a separate process: the files it writes, and bad input CSVs rejected
// with file:line: column: what; allowed (exit 1) and nothing written.
#include <gtest/gtest.h>

#include "support/test_support.hpp"

using namespace helmsman_test;

namespace {

const std::string kCli = ShellQuote(HELMSMAN_CLI);

TEST(FitCli, SwitchingCurveWritesFiles) {
  TempDir cwd;
  const std::string out = cwd / "out";
  auto r = RunCommand(kCli + " fit switching-curve --out " + ShellQuote(out), cwd.str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(cwd.Entries(),
            (std::vector<std::string>{"out", "out/fit_switching_coefficients.csv",
                                      "out/fit_switching_curve.csv", "out/fit_switching_orders.csv",
                                      "out/fit_switching_points.csv", "out/fit_switching_summary.json"}));
  const std::string coef = ReadFile(out + "/fit_switching_coefficients.csv");
  EXPECT_TRUE(Contains(coef, "order,power,coefficient,table_III_5,abs_diff,rel_diff\n")) << coef;
  EXPECT_TRUE(Contains(coef, "\n5,5,-2.24871794")) << coef;
  EXPECT_EQ(JsonFields(out + "/fit_switching_summary.json", "len(d['fits']), d['n_fit'], d['n_check']"),
            "5 10 3\n");
  EXPECT_EQ(JsonFields(out + "/fit_switching_summary.json", "'%.4g' % d['fits'][4]['sse']"), "6.573e-05\n");
  EXPECT_EQ(JsonFields(out + "/fit_switching_summary.json", "'%.3f' % d['fits'][0]['avg_error_ft']"),
            "7.989\n");
}

TEST(FitCli, InteractionWritesFiles) {
  TempDir cwd;
  const std::string out = cwd / "o";
  auto r =
      RunCommand(kCli + " -q fit interaction --table y --orders 8,14 --out " + ShellQuote(out), cwd.str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(cwd.Entries(),
            (std::vector<std::string>{"o", "o/fit_interaction_coefficients.csv",
                                      "o/fit_interaction_curves.csv", "o/fit_interaction_dense.csv",
                                      "o/fit_interaction_points.csv", "o/fit_interaction_summary.json"}));
  const std::string js = out + "/fit_interaction_summary.json";
  EXPECT_EQ(JsonFields(js, "[c['curve'] for c in d['curves']]"), "['Y50', 'Y60']\n");
  EXPECT_EQ(JsonFields(js, "[c['order'] for c in d['curves']]"), "[8, 14]\n");
  EXPECT_EQ(JsonFields(js, "abs(d['curves'][0]['ebar']**2*23 / d['curves'][0]['sse'] - 1) < 1e-8"), "True\n");
  EXPECT_EQ(JsonFields(js, "d['curves'][1]['table_C_2']['mod_ebar']"), "0.307\n");
}

TEST(FitCli, InteractionEndRowsDrop) {
  TempDir cwd;
  const std::string out = cwd / "o";
  auto r = RunCommand(
      kCli + " -q fit interaction --table n --orders 16 --end-rows drop --out " + ShellQuote(out), cwd.str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string js = out + "/fit_interaction_summary.json";
  EXPECT_EQ(JsonFields(js, "d['n_points'], len(d['curves']), d['curves'][0]['curve']"), "21 16 N50\n");
  EXPECT_EQ(JsonFields(js, "abs(d['curves'][0]['ebar']**2*21 / d['curves'][0]['sse'] - 1) < 1e-8"), "True\n");
}

// tools/plot draws the fits of a fit directory (matplotlib is a dependency: tools/setup
// installs python3-matplotlib, so its absence is a failure, as in plot_selftest).
TEST(FitCli, PlotDrawsFitFiles) {
  TempDir cwd;
  ASSERT_EQ(RunCommand("/usr/bin/python3 -c 'import matplotlib'", cwd.str()).exit_code, 0)
      << "python3-matplotlib is not installed; run tools/setup";
  const std::string out = cwd / "o";
  ASSERT_EQ(RunCommand(kCli + " -q fit switching-curve --out " + ShellQuote(out), cwd.str()).exit_code, 0);
  ASSERT_EQ(
      RunCommand(kCli + " -q fit interaction --orders 10 --out " + ShellQuote(out), cwd.str()).exit_code, 0);
  auto r = RunCommand(ShellQuote(SourcePath("tools/plot")) + " " + ShellQuote(out), cwd.str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"fit_switching_curve.png", "fit_interaction_Y.png", "fit_interaction_N.png"}) {
    EXPECT_TRUE(Contains(r.out, "wrote " + out + "/" + f)) << r.out;
    EXPECT_GT(fs::file_size(out + "/" + f), 10000u) << f;
  }
}

TEST(FitCli, RejectsBadCsvWithFileAndLine) {
  TempDir cwd;
  const std::string bad = cwd / "bad.csv";
  WriteFile(bad, "# comment\ndS,SW\n0.1,0.545\n0.2,abc\n0.3,0.626\n");
  auto r = RunCommand(
      kCli + " fit switching-curve --data " + ShellQuote(bad) + " --out " + ShellQuote(cwd / "out"),
      cwd.str());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(Contains(r.err, bad + ":4: SW: 'abc' is not a number; a cell must be a finite decimal number"))
      << r.err;
  EXPECT_FALSE(fs::exists(cwd / "out"));

  WriteFile(bad, "dS,SWX\n0.1,0.545\n");
  r = RunCommand(
      kCli + " fit switching-curve --data " + ShellQuote(bad) + " --out " + ShellQuote(cwd / "out"),
      cwd.str());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(Contains(r.err, bad + ":1: SW: missing column; the header needs columns dS and SW")) << r.err;

  WriteFile(bad, "dS,SW,set\n0.1,0.5,fit\n0.2,0.6\n");
  r = RunCommand(
      kCli + " fit switching-curve --data " + ShellQuote(bad) + " --out " + ShellQuote(cwd / "out"),
      cwd.str());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(Contains(r.err, bad + ":3: set: ragged row: 2 fields, the header has 3; every row needs "
                                    "exactly one field per header column"))
      << r.err;

  WriteFile(bad, "dS,SW,set\n0.1,0.5,fit\n0.2,0.6,maybe\n");
  r = RunCommand(
      kCli + " fit switching-curve --data " + ShellQuote(bad) + " --out " + ShellQuote(cwd / "out"),
      cwd.str());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(Contains(r.err, bad + ":3: set: 'maybe' is not a point set; allowed: fit, check")) << r.err;
  EXPECT_FALSE(fs::exists(cwd / "out"));
}

TEST(FitCli, RejectsBadSlopesTable) {
  TempDir cwd;
  const std::string src = ReadFile(SourcePath("plugins/interaction_slopes/data/slopes_Y_force.csv"));
  std::string text = src;
  // Corrupt the 5th data row (file line 6), column J03.
  std::size_t pos = 0;
  for (int l = 0; l < 5; ++l) pos = text.find('\n', pos) + 1;
  std::size_t c = pos;
  for (int k = 0; k < 4; ++k) c = text.find(',', c) + 1;
  text.insert(c, "x");
  const std::string bad = cwd / "slopes.csv";
  WriteFile(bad, text);
  auto r = RunCommand(
      kCli + " fit interaction --table y --y-data " + ShellQuote(bad) + " --out " + ShellQuote(cwd / "out"),
      cwd.str());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(Contains(r.err, bad + ":6: J03_Y0.14: 'x")) << r.err;
  EXPECT_TRUE(Contains(r.err, "is not a number; a finite number (units of 1e-5)")) << r.err;
  EXPECT_FALSE(fs::exists(cwd / "out"));
}

TEST(FitCli, UsageErrors) {
  TempDir cwd;
  auto r = RunCommand(kCli + " fit switching-curve --orders 3-x", cwd.str());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "--orders: 'x' is not an integer")) << r.err;
  r = RunCommand(kCli + " fit interaction --table z", cwd.str());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "--table: 'z' is not a table; allowed: y, n, both")) << r.err;
  r = RunCommand(kCli + " fit switching-curve --orders 10", cwd.str());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "order 10 needs at least 11 fit points")) << r.err;
  EXPECT_EQ(cwd.Entries(), std::vector<std::string>{});
}

}  // namespace
