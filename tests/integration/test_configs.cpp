// Every YAML scenario under configs/ (globbed when the test runs, so new files are picked up
// without re-running CMake) loads and runs a short horizon.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "support/test_support.hpp"

using namespace helmsman_test;

namespace {

// Every scenario file under configs/ (configs/optimize/ and configs/sweeps/ hold optimisation and sweep
// files, which name scenarios and are tested by the optimisation tests).
std::vector<std::string> ConfigFiles() {
  std::vector<std::string> out;
  const fs::path root(SourcePath("configs"));
  if (!fs::is_directory(root)) return out;
  for (fs::recursive_directory_iterator it(root), end; it != end; ++it) {
    if (fs::is_directory(it->path()) &&
        (it->path().filename() == "optimize" || it->path().filename() == "sweeps")) {
      it.disable_recursion_pending();
      continue;
    }
    const auto ext = it->path().extension().string();
    if (fs::is_regular_file(it->path()) && (ext == ".yaml" || ext == ".yml"))
      out.push_back(it->path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Short horizon: 2 T (50 steps at the thesis's DELT 0.04), in whichever form the file uses.
std::vector<std::string> ShortHorizon(const std::string& file) {
  YAML::Node y = YAML::LoadFile(file);
  if (y["time"] && y["time"]["t_end_s"]) {
    // 2 T in seconds of this scenario's time scale (41.6953 s for the Mariner)
    auto s = helmsman::Scenario::Load(file, Host());
    std::ostringstream os;
    os.precision(17);
    os << "time.t_end_s=" << 2.0 * s->time_scale_s();
    return {os.str()};
  }
  return {"time.t_end_T=2.0"};
}

// A vessel's rudder stops (deg): the rudder servo's stops_deg in the file, else the hull
// URDF's rudder joint limits (the servo's default), else the thesis's 30 deg.
double RudderStopsDeg(const std::string& file, const helmsman::Vessel& v, std::size_t index) {
  const YAML::Node acts = YAML::LoadFile(file)["vessels"][index]["actuators"];
  if (acts && acts.IsSequence())
    for (const auto& a : acts)
      if (a["type"] && a["type"].as<std::string>() == "rudder_servo" && a["stops_deg"])
        return a["stops_deg"].as<double>();
  if (const helmsman::JointLimit* j = v.hull->geometry().Joint("rudder_joint"))
    return std::max(-j->lower, j->upper) * 180.0 / M_PI;
  return 30.0;
}

TEST(Configs, EveryConfigLoadsAndRunsAShortHorizon) {
  const auto files = ConfigFiles();
  ASSERT_FALSE(files.empty()) << "no YAML under " << SourcePath("configs");
  // reference_turn.yaml is there from the start.
  EXPECT_NE(std::find(files.begin(), files.end(), SourcePath("configs/uhrin1976/reference_turn.yaml")),
            files.end());
  for (const auto& f : files) {
    SCOPED_TRACE(f);
    std::unique_ptr<RunOutput> run;
    try {
      run = RunScenario(f, ShortHorizon(f));
    } catch (const helmsman::Error& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    const auto& s = *run->scenario;
    EXPECT_LE(run->result.T_end, 2.0 + s.integrator().dt_T + 1e-9);
    EXPECT_GT(run->result.steps, 0);
    for (double v : run->result.final_state) EXPECT_TRUE(std::isfinite(v));
    // The recorded columns every tool relies on, for every vessel.
    const auto& cols = run->rec.columns();
    for (const char* c : {"t_s", "T"}) EXPECT_NE(std::find(cols.begin(), cols.end(), c), cols.end()) << c;
    // rudder_deg is the thesis hulls' own column (a hull's RecordColumns); the MMG and 4-DOF
    // hulls record their rudder as a steering gear's state or signal instead.
    auto has = [&](const std::string& c) { return std::find(cols.begin(), cols.end(), c) != cols.end(); };
    for (const auto& v : s.vessels()) {
      for (const char* k : {"x_L", "y_L", "psi_deg", "u", "v", "r", "speed_kt"})
        EXPECT_TRUE(has(v.name + "." + k)) << v.name << "." << k;
      const bool thesis_hull = v.hull_type == "linear_3dof" || v.hull_type == "nonlinear_3dof";
      if (thesis_hull) {
        EXPECT_TRUE(has(v.name + ".rudder_deg")) << v.name;
      }
    }
    // Rows: every record_every-th step and the last one.
    const long n = run->result.steps, k = s.integrator().record_every;
    EXPECT_EQ(static_cast<long>(run->rec.rows().size()), n / k + 1 + (n % k ? 1 : 0));
    for (const auto& row : run->rec.rows()) EXPECT_EQ(row.size(), cols.size());
    // V47 on every config: no rudder beyond that vessel's stops (1e-9: rounding only, the
    // servo clips its state to the stops exactly).
    for (std::size_t i = 0; i < s.vessels().size(); ++i) {
      const auto& v = s.vessels()[i];
      if (!has(v.name + ".rudder_deg")) continue;  // checked by the steering gear's own tests
      const double stops = RudderStopsDeg(f, v, i);
      for (double d : run->Col(v.name + ".rudder_deg")) EXPECT_LE(std::fabs(d), stops + 1e-9) << v.name;
    }
  }
}

// The same files pass `helmsman check` (CLI path, exit code 0).
TEST(Configs, EveryConfigPassesHelmsmanCheck) {
  const auto files = ConfigFiles();
  ASSERT_FALSE(files.empty());
  std::string args;
  for (const auto& f : files) args += " " + ShellQuote(f);
  TempDir cwd;
  auto r = RunCommand(ShellQuote(HELMSMAN_CLI) + " check" + args, cwd.str());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const auto& f : files) EXPECT_TRUE(Contains(r.out, f + ": ok (")) << f << "\n" << r.out;
  EXPECT_TRUE(cwd.Entries().empty());
}

}  // namespace
