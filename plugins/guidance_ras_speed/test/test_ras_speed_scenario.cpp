// End-to-end tests of `ras_speed` through helmsman::Scenario::Load / Simulate with the real
// plugins of this build tree: the 1-D longitudinal approach (B from 1.1 L astern of A, no
// interaction, zero rudder) with SPDREC+SWCL and the engine, with SPDCTR as the speed
// itself (direct_speed), own-sensor ADX, the offset switch (V30) and the reference-speed
// bias (V24-V26).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "helmsman/errors.hpp"
#include "helmsman/output.hpp"
#include "helmsman/plugin.hpp"
#include "helmsman/scenario.hpp"
#include "helmsman/simulator.hpp"
#include "speed_laws.hpp"

#ifndef HELMSMAN_PLUGIN_OUTPUT_DIR
#error "HELMSMAN_PLUGIN_OUTPUT_DIR must be defined by the CMakeLists"
#endif

namespace {

constexpr double kLft = 527.8;  // ft per L
// The digest's CHECK for SPDREC + engine (a scratch Python model, guidance digest 9 and
// validation-targets.csv V31): ADX -> "about -0.0004". It is given to one significant digit,
// so its own half-width is 0.00005 L. Measured here (rk4, dt_T 0.04, per_stage): -0.000365;
// it moves towards -0.0004 as the step shrinks (-0.000388 at dt_T 0.02, -0.000400 at 0.01;
// rk_gill gives -0.000365, trapz -0.000385), because where the ship stops inside the dead
// zone depends on the step at which it enters it. The per_sample evaluation ends at -0.00088
// (README, decision D9). So: -0.0004 +- 0.00005.
constexpr double kDigestFinalAdx = -0.0004, kDigestFinalAdxTol = 0.00005;
// V24-V26: the steady state SPD01 - ADX*dS = 1 + e is exact for the linear part, whatever the
// loop dynamics; at T = 80 the measured ADX is within 5e-12 L of -e/dS (the transient decays
// like exp(-0.5 T), what is left is round-off in the positions, ~80 L after 2000 steps).
// 1e-6 relative leaves room for other compilers and integrators.
constexpr double kBiasRelTol = 1e-6;

// One host per process with this build tree's plugins (and the test sensor), leaked on
// purpose: scenarios hold objects whose code lives in the libraries.
helmsman::PluginHost& Host() {
  static helmsman::PluginHost* host = [] {
    auto* h = new helmsman::PluginHost();
    h->LoadDirectory(HELMSMAN_PLUGIN_OUTPUT_DIR);
    h->LoadLibrary(RAS_SPEED_TEST_SENSOR);
    return h;
  }();
  return *host;
}

struct Run {
  std::unique_ptr<helmsman::Scenario> scenario;
  std::unique_ptr<helmsman::ScenarioData> data;
  helmsman::MemoryRecorder rec;
  std::vector<double> Col(const std::string& n) const { return rec.Column(n); }
};

std::unique_ptr<Run> Simulate(const std::string& file, const std::vector<std::string>& overrides = {}) {
  auto r = std::make_unique<Run>();
  r->scenario = helmsman::Scenario::Load(std::string(RAS_SPEED_TEST_DIR) + "/" + file, Host(), overrides);
  r->data = r->scenario->AllocateData();
  helmsman::Simulate(*r->scenario, *r->data, &r->rec);
  return r;
}

// Largest |x[i] - x.back()| over the rows with T >= from.
double SpreadAfter(const std::vector<double>& T, const std::vector<double>& x, double from) {
  double m = 0;
  for (std::size_t i = 0; i < T.size(); ++i)
    if (T[i] >= from) m = std::max(m, std::fabs(x[i] - x.back()));
  return m;
}

// ---------------------------------------------------------------------------------------
// SPDREC + SWCL + engine (Program #8's speed loop), per-stage evaluation.

TEST(RasSpeedScenario, SpdrecWithEngineSettlesInTheDeadZone) {
  auto r = Simulate("ras_speed_1d.yaml");
  const auto T = r->Col("T");
  const auto adx = r->Col("ras_speed.ADX");
  const auto rel = r->Col("rel.A.B.ADX");
  const auto sw = r->Col("ras_speed.SW");
  const auto cmd = r->Col("ras_speed.speed_cmd");
  const auto held = r->Col("B.cmd.speed");
  const auto u = r->Col("B.u");
  const auto xofs = r->Col("ras_speed.XOFS");
  ASSERT_EQ(T.size(), 751u);
  const double s = helmsman::ras_speed::Swcl(1.0, 1.5) * 0.5;  // switching |ADX| = 0.36344 L
  std::size_t i_switch = 0;
  for (std::size_t i = 0; i < T.size(); ++i) {
    EXPECT_NEAR(adx[i], rel[i], 1e-14);  // the law's TRANS = the framework's rel.A.B.ADX
    EXPECT_NEAR(sw[i], 0.7268880625, 1e-14);
    EXPECT_EQ(xofs[i], 0.0);
    EXPECT_EQ(cmd[i], held[i]) << "T = " << T[i];  // recorded sample = the stage value at T_k
    if (!i_switch && adx[i] >= -s) i_switch = i;
  }
  // Approach at SPD02 until the switch, then the deliberate drop to the linear part.
  ASSERT_GT(i_switch, 0u);
  EXPECT_EQ(cmd[i_switch - 1], 1.5);
  EXPECT_GT(cmd[i_switch], 1.17);
  EXPECT_LT(cmd[i_switch], 1.1818);  // SPD01 + s*dS at most
  // Closing at ~0.5 L per T from -1.1 (the engine holds 1.5 until the switch + delay):
  EXPECT_NEAR(T[i_switch], (1.1 - s) / 0.5, 0.05);

  // Settled: inside the dead zone, stationary, speed = SPD01 (seed line 1419).
  const double final_adx = adx.back();
  std::cout << "[ measured ] SPDREC+SWCL+engine, per_stage: final ADX = " << final_adx
            << " L = " << final_adx * kLft << " ft; min ADX after switch "
            << *std::min_element(adx.begin() + i_switch, adx.end()) << ", max "
            << *std::max_element(adx.begin() + i_switch, adx.end()) << "; final u = " << u.back() << "\n";
  ::testing::Test::RecordProperty("final_ADX", std::to_string(final_adx));
  EXPECT_LE(std::fabs(final_adx), 0.001);
  EXPECT_LT(SpreadAfter(T, adx, 25.0), 1e-9);
  EXPECT_NEAR(u.back(), 1.0, 1e-9);
  EXPECT_EQ(cmd.back(), 1.0);
  // The digest's CHECK (a scratch Python model): ADX -> about -0.0004. See the README for
  // the measured value and the tolerance.
  EXPECT_NEAR(final_adx, kDigestFinalAdx, kDigestFinalAdxTol);
}

// ---------------------------------------------------------------------------------------
// SPDCTR used directly as B's speed (FEA/FEB, Programs #5-#7).

TEST(RasSpeedScenario, SpdctrDirectSpeedStopsAtTheDeadZoneEdge) {
  for (const char* mode : {"per_stage", "per_sample"}) {
    auto r = Simulate("ras_speed_1d_direct.yaml", {std::string("guidance[0].evaluate=") + mode});
    const auto T = r->Col("T");
    const auto adx = r->Col("ras_speed.ADX");
    const auto u = r->Col("B.u");
    // Far astern: the fast speed; |ADX| < 1: u = 1 - 0.5 ADX, so ADX decays like exp(-0.5 T)
    // until it enters |ADX| < 0.001, where u = 1 and it stops.
    EXPECT_EQ(u[0], 1.5);
    const double final_adx = adx.back();
    std::cout << "[ measured ] SPDCTR+direct_speed, " << mode << ": final ADX = " << final_adx
              << " L = " << final_adx * kLft << " ft\n";
    EXPECT_GT(final_adx, -0.001) << mode;
    // It enters the dead zone within one step of motion at the edge speed 0.0005 (2e-5 L).
    EXPECT_LT(final_adx, -0.001 + 0.0005 * 0.04) << mode;
    EXPECT_LT(SpreadAfter(T, adx, 20.0), 1e-12) << mode;
    EXPECT_EQ(u.back(), 1.0) << mode;
    std::size_t i1 = 0;
    while (adx[i1] < -1.0) ++i1;
    if (std::string(mode) == "per_stage") {
      // The law at every RK4 stage: dADX/dT = -0.5 ADX for |ADX| < 1, solved by RK4 to
      // O(h^4): ADX(T) = -exp(-0.5 (T - T1)) from ADX = -1 at T1 (speed 1.5 before).
      const double T1 = T[i1] - (adx[i1] + 1.0) / 0.5;
      for (std::size_t i = i1 + 1; i < T.size() && adx[i] < -0.0011; ++i)
        EXPECT_NEAR(adx[i], -std::exp(-0.5 * (T[i] - T1)), 1e-4) << mode << " T = " << T[i];
    } else {
      // Held over each step: ADX_{k+1} = ADX_k + (u_k - 1) h = (1 - 0.5 h) ADX_k exactly.
      for (std::size_t i = i1 + 1; i < T.size() && adx[i - 1] < -0.001; ++i)
        EXPECT_NEAR(adx[i], (1 - 0.5 * 0.04) * adx[i - 1], 1e-14) << mode << " T = " << T[i];
    }
  }
}

// ---------------------------------------------------------------------------------------
// Per-sample evaluation with the engine and own-sensor ADX.

TEST(RasSpeedScenario, PerSampleAndSensorOptions) {
  auto stage = Simulate("ras_speed_1d.yaml");
  auto sample = Simulate("ras_speed_1d.yaml", {"guidance[0].evaluate=per_sample"});
  const double a = stage->Col("ras_speed.ADX").back(), b = sample->Col("ras_speed.ADX").back();
  std::cout << "[ measured ] SPDREC+SWCL+engine, per_sample: final ADX = " << b << " L (per_stage " << a
            << ")\n";
  EXPECT_LE(std::fabs(b), 0.001);
  EXPECT_NEAR(sample->Col("B.u").back(), 1.0, 1e-9);

  // adx_source: sensor with RBMEAS channels: equal headings, so -DA*cos(AA1) is exact.
  auto sensed =
      Simulate("ras_speed_1d.yaml", {"vessels[1].sensors=[{type: ras_speed_test_rbmeas, id: rb, target: A}]",
                                     "guidance[0].adx_source=sensor", "guidance[0].sensor=rb"});
  const auto s_adx = sensed->Col("ras_speed.ADX"), t_adx = stage->Col("ras_speed.ADX");
  ASSERT_EQ(s_adx.size(), t_adx.size());
  double worst = 0;
  for (std::size_t i = 0; i < s_adx.size(); ++i) worst = std::max(worst, std::fabs(s_adx[i] - t_adx[i]));
  EXPECT_LT(worst, 1e-12);
  EXPECT_NEAR(sensed->Col("rel.A.B.ADX").back(), a, 1e-12);
}

// ---------------------------------------------------------------------------------------
// V30 end to end: SPDOFC with XOFSD = +0.1: XOFS switches at T = 21.60 and B moves up.

TEST(RasSpeedScenario, V30OffsetStationAfter450s) {
  auto r =
      Simulate("ras_speed_1d.yaml", {"guidance[0].law=spdofc", "guidance[0].XOFSD=0.1", "time.t_end_T=45.0"});
  const auto T = r->Col("T");
  const auto xofs = r->Col("ras_speed.XOFS");
  const auto adx = r->Col("ras_speed.ADX");
  const double luc = r->scenario->time_scale_s();
  for (std::size_t i = 0; i < T.size(); ++i) {
    EXPECT_EQ(xofs[i], luc * T[i] > 450.0 ? 0.1 : 0.0) << "T = " << T[i];
  }
  EXPECT_EQ(xofs[539], 0.0);  // T = 21.56, ATIME 449.48 s
  EXPECT_EQ(xofs[540], 0.1);  // T = 21.60, ATIME 450.31 s
  EXPECT_NEAR(T[540], 21.6, 1e-12);
  // Settled alongside before the switch (as with spdrec), then on the new station.
  EXPECT_LE(std::fabs(adx[539]), 0.001);
  std::cout << "[ measured ] SPDOFC XOFSD 0.1: final ADX = " << adx.back() << " L\n";
  EXPECT_LE(std::fabs(adx.back() - 0.1), 0.001);
  EXPECT_LT(SpreadAfter(T, adx, 40.0), 1e-6);
}

// ---------------------------------------------------------------------------------------
// V24-V26: SPD01 = 1.0 held in the law while the reference ship runs at 1.0 + e.

TEST(RasSpeedScenario, V24toV26ReferenceSpeedBias) {
  const double ds = 0.5;  // SPD02 - SPD01
  const struct {
    const char* id;
    double e, thesis_ft;
  } cases[] = {{"V24", 0.1, 84.48}, {"V25", 0.02, 16.0}, {"V26", 0.002, 1.6}};
  for (const auto& c : cases) {
    auto r = Simulate("ras_speed_1d.yaml",
                      {"vessels[0].actuators[0].speed=" + std::to_string(1.0 + c.e), "time.t_end_T=80.0"});
    const auto T = r->Col("T");
    const auto adx = r->Col("ras_speed.ADX");
    const double analytic = -c.e / ds;  // SPD01 - ADX*dS = 1 + e
    std::cout << "[ measured ] " << c.id << " e = " << c.e << ": steady ADX = " << adx.back()
              << " L = " << adx.back() * kLft << " ft; linear law -e/dS = " << analytic
              << " L = " << analytic * kLft << " ft; thesis " << c.thesis_ft << " ft (ratio thesis/measured "
              << c.thesis_ft / std::fabs(adx.back() * kLft) << ")\n";
    ::testing::Test::RecordProperty(std::string(c.id) + "_ADX", std::to_string(adx.back()));
    EXPECT_NEAR(adx.back(), analytic, kBiasRelTol * std::fabs(analytic)) << c.id;
    EXPECT_LT(SpreadAfter(T, adx, 70.0), kBiasRelTol * std::fabs(analytic)) << c.id;
    EXPECT_NEAR(r->Col("B.u").back(), 1.0 + c.e, 1e-9) << c.id;
  }
}

}  // namespace

namespace {

// Configuration errors through the scenario loader carry the file and line.
TEST(RasSpeedScenario, ConfigErrorsNameFileAndLine) {
  auto message = [](const std::vector<std::string>& ov) -> std::string {
    try {
      Simulate("ras_speed_1d.yaml", ov);
    } catch (const helmsman::ConfigError& e) {
      return e.what();
    }
    return "";
  };
  const std::string bad_ref = message({"guidance[0].reference=Z"});
  EXPECT_NE(bad_ref.find("ras_speed_1d.yaml"), std::string::npos) << bad_ref;
  EXPECT_NE(bad_ref.find("guidance[0].reference: no vessel named 'Z'; vessels: A, B"), std::string::npos)
      << bad_ref;
  const std::string unknown = message({"guidance[0].SW0=0.7"});
  EXPECT_NE(unknown.find("key 'SW0' is not a parameter; did you mean 'SW'? known keys:"), std::string::npos)
      << unknown;
  EXPECT_NE(unknown.find("upper_branch"), std::string::npos) << unknown;
  // adx_source sensor without the channels: a run-time ConfigError naming the channels.
  const std::string no_sensor = message({"guidance[0].adx_source=sensor"});
  EXPECT_NE(no_sensor.find("needs the channel 'range_bearing.R1'"), std::string::npos) << no_sensor;
}

}  // namespace
