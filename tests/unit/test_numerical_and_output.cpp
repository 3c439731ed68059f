// NaN/Inf/blow-up detection (NumericalError with the time and the state) and atomic output
// (WriteFileAtomic, CsvRecorder: nothing under the final name unless the run completes).
#include <gtest/gtest.h>
#include <unistd.h>

#include "support/test_support.hpp"

using helmsman::CsvRecorder;
using helmsman::NumericalError;
using namespace helmsman_test;

namespace {

const std::string kTurn = "configs/uhrin1976/reference_turn.yaml";

std::string RunError(const std::vector<std::string>& overrides, helmsman::Recorder* rec = nullptr) {
  auto s = helmsman::Scenario::Load(SourcePath(kTurn), Host(), overrides);
  auto d = s->AllocateData();
  return MessageOf<NumericalError>([&] { helmsman::Simulate(*s, *d, rec); });
}

TEST(Numerical, BlowupLimitGivesTimeAndState) {
  // x_L starts at 5 L, far above a limit of 1e-3: caught after the very first step.
  const std::string m = RunError({"time.blowup_limit=1e-3"});
  EXPECT_EQ(
      m.rfind(SourcePath(kTurn) + ": numerical error at T = 0.04 (t = 0.833906 s), step 1: state 'A.x_L' = ",
              0),
      0u)
      << m;
  EXPECT_TRUE(Contains(m, "exceeds the blow-up limit 0.001")) << m;
  EXPECT_TRUE(Contains(m, "; reduce dt_T or check the model. State: A.x_L=")) << m;
  for (const char* n : {"A.y_L=", "A.psi_rad=", "A.u=", "A.v=", "A.r=", "A.rudder_servo.delta_deg="})
    EXPECT_TRUE(Contains(m, n)) << n << " missing in: " << m;
}

TEST(Numerical, HugeStepBlowsUp) {
  // dt_T = 10: the fast sway-yaw mode (-3.72/T) gives an RK4 amplification factor
  // R(-37.2) ~ 7e4 per step, so |v|, |r| pass 1e6 within a few steps once the rudder moves.
  const std::string m =
      RunError({"time.dt_T=10", "time.t_end_T=400", "events[0].from_T=0", "events[0].to_T=10"});
  EXPECT_TRUE(Contains(m, "numerical error at T = ")) << m;
  EXPECT_TRUE(Contains(m, "exceeds the blow-up limit 1000000")) << m;
  EXPECT_TRUE(Contains(m, "State: A.x_L=")) << m;
}

TEST(Numerical, InfinityIsReportedAsNotFinite) {
  // With the blow-up limit out of the way the state overflows to inf/nan.
  const std::string m = RunError({"time.dt_T=10", "time.t_end_T=4000", "time.blowup_limit=1e308",
                                  "events[0].from_T=0", "events[0].to_T=10"});
  EXPECT_TRUE(Contains(m, "numerical error at T = ")) << m;
  EXPECT_TRUE(Contains(m, " is not finite; reduce dt_T or check the model")) << m;
}

TEST(Numerical, BlowupAbortsTheCsvRecorder) {
  TempDir dir;
  const std::string path = dir / "timeseries.csv";
  CsvRecorder csv(path);
  RunError({"time.blowup_limit=1e-3"}, &csv);
  EXPECT_TRUE(dir.Entries().empty()) << "left behind: " << (dir.Entries().empty() ? "" : dir.Entries()[0]);
}

// --- atomic output ----------------------------------------------------------------------

std::string TmpOf(const std::string& path) { return path + ".tmp." + std::to_string(::getpid()); }

TEST(AtomicOutput, WriteFileAtomic) {
  TempDir dir;
  const std::string p = dir / "summary.json";
  helmsman::WriteFileAtomic(p, "{\"a\": 1}\n");
  EXPECT_EQ(ReadFile(p), "{\"a\": 1}\n");
  helmsman::WriteFileAtomic(p, "{}\n");  // replaces
  EXPECT_EQ(ReadFile(p), "{}\n");
  EXPECT_EQ(dir.Entries(), std::vector<std::string>{"summary.json"});
  // An unwritable target: an Error naming the path, and nothing created.
  const std::string bad = dir / "no_such_dir/summary.json";
  std::string m = MessageOf<helmsman::Error>([&] { helmsman::WriteFileAtomic(bad, "x"); });
  EXPECT_EQ(m.rfind(bad + ": cannot write", 0), 0u) << m;
  EXPECT_EQ(dir.Entries(), std::vector<std::string>{"summary.json"});
}

TEST(AtomicOutput, CsvRecorderEndCommits) {
  TempDir dir;
  const std::string p = dir / "timeseries.csv";
  {
    CsvRecorder csv(p);
    csv.Begin({"t_s", "A.x_L"});
    csv.Row({0.0, 5.0});
    // While running, only the temporary file exists.
    EXPECT_FALSE(boost::filesystem::exists(p));
    EXPECT_TRUE(boost::filesystem::exists(TmpOf(p)));
    csv.Row({0.5, 1.0 / 3.0});
    csv.End();
  }
  // shortest round-trip (std::to_chars): 1/3 reads back as the same double
  EXPECT_EQ(ReadFile(p), "t_s,A.x_L\n0,5\n0.5,0.3333333333333333\n");
  EXPECT_EQ(dir.Entries(), std::vector<std::string>{"timeseries.csv"});
}

TEST(AtomicOutput, CsvRecorderAbortLeavesNothing) {
  TempDir dir;
  const std::string p = dir / "timeseries.csv";
  CsvRecorder csv(p);
  csv.Begin({"t_s"});
  csv.Row({1.0});
  csv.Abort();
  EXPECT_FALSE(boost::filesystem::exists(p));
  EXPECT_FALSE(boost::filesystem::exists(TmpOf(p)));
  EXPECT_TRUE(dir.Entries().empty());
}

TEST(AtomicOutput, CsvRecorderDestroyedWithoutEndAborts) {
  TempDir dir;
  const std::string p = dir / "timeseries.csv";
  {
    CsvRecorder csv(p);
    csv.Begin({"t_s"});
    csv.Row({1.0});
  }
  EXPECT_TRUE(dir.Entries().empty());
}

TEST(AtomicOutput, AbortKeepsThePreviousFile) {
  TempDir dir;
  const std::string p = dir / "timeseries.csv";
  WriteFile(p, "old run\n");
  CsvRecorder csv(p);
  csv.Begin({"t_s"});
  csv.Row({1.0});
  csv.Abort();
  EXPECT_EQ(ReadFile(p), "old run\n");  // an interrupted run never clobbers the last good one
  EXPECT_EQ(dir.Entries(), std::vector<std::string>{"timeseries.csv"});
}

TEST(AtomicOutput, JsonEscape) {
  EXPECT_EQ(helmsman::JsonEscape("a\"b\\c\nd\te\x01"), "a\\\"b\\\\c\\nd\\te\\u0001");
}

}  // namespace
