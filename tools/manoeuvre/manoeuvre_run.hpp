// The standard manoeuvre scenarios for any hull (helmsman manoeuvre; tests/manoeuvres).
#pragma once
#include <string>
#include <vector>

#include "helmsman/plugin.hpp"
#include "approach.hpp"
#include "manoeuvre_metrics.hpp"

namespace helmsman::manoeuvre {

struct HullInfo {
  std::string path, name;                 // absolute hull YAML path; the hull's `name:`
  double stops_deg = 30, rate_deg_s = 2;  // rudder servo limits (from the hull's URDF)
  double u0 = 1.0;                        // service speed, units of u1 (coefficients.u0 / conventions.u0)
  double length_ft = 0, beam_L = 0.144, speed_kt = 0, time_scale_s = 1;
  // The hull file's default equipment (its actuators and approach command), if it has one;
  // else the vessel gets a rudder_servo.
  bool equipped = false;
  std::vector<std::string> actuator_types;
  std::string approach_mode = "trimmed";  // or "zero_rudder" (the rudder held at 0 from the start)
  Approach approach;                      // the steady approach the manoeuvres start from
  double length_m() const { return length_ft * 0.3048; }
  double speed_m_s() const { return u0 * speed_kt * 1852.0 / 3600.0; }
  double L_over_V_s() const { return length_m() / speed_m_s(); }
};

// Reads the hull: loads it through a one-vessel probe scenario in a temporary directory
// (errors point at the hull files); ConfigError if the file cannot be read.
// The approach: with `trim` (the default) the rudder that holds the straight run steady is
// found first and every manoeuvre angle is taken from it; the approach command (a propeller
// speed) is found for the approach speed unless `command_value` is given (ApproachOptions).
HullInfo ProbeHull(PluginHost& host, const std::string& hull_yaml, bool trim = true,
                   double command_value = std::numeric_limits<double>::quiet_NaN());

// Known types: turning_circle, zigzag_10_10, zigzag_20_20, pull_out, spiral.
const std::vector<std::string>& ManoeuvreTypes();

// The scenario YAML of one standard manoeuvre (hull path absolute): the vessel "ship" with a
// rudder_servo (URDF limits), initial u = service speed, the manoeuvres GuidanceLaw sampled
// every step, rk4 at dt_T. turning_circle: min(35 deg, stops); zig-zags 10/10 and 20/20;
// pull_out 20 deg; spiral +-25 deg Dieudonne sequence.
// sample_T: the guidance sample period (default dt_T; a multiple of dt_T).
// rudder_deg (turning_circle, zig-zags, pull_out): overrides the standard angle when finite.
std::string ScenarioYaml(const HullInfo& h, const std::string& type, double dt_T,
                         const std::string& side = "starboard", double rudder_deg = kNaN,
                         double sample_T = kNaN);

struct ManoeuvreRun {
  std::string type;
  std::string side;  // starboard or port (turning circle and zig-zags)
  Track track;
  std::string metrics_json, imo_json;  // JSON documents (WriteMetricsJson, WriteJson of imo)
  std::vector<ImoCheck> imo;
  TurningMetrics turning;
  ZigzagMetrics zigzag;
  PullOutMetrics pull_out;        // starboard (or `side`) pull-out
  PullOutMetrics pull_out_other;  // the opposite side (vessel ship_other)
  bool pull_out_stable = false;   // both residual rates agree within 10 % of the release rate
  SpiralMetrics spiral;
  double wall_s = 0;
};

// Runs one manoeuvre. run_dir: writes run_dir/scenario.yaml, timeseries.csv, summary.json;
// "" runs from a temporary scenario file and writes nothing else.
ManoeuvreRun RunManoeuvre(PluginHost& host, const HullInfo& h, const std::string& type, double dt_T,
                          const std::string& run_dir, const std::string& side = "starboard",
                          double rudder_deg = kNaN, double sample_T = kNaN);

// The metrics and the IMO checks of a run of ScenarioYaml(h, out.type, ..., side, ...) recorded in
// `mem` (RunManoeuvre; helmsman sweep with a manoeuvre base). Rudder angles are read relative to
// the approach's trim rudder. check_deg: the zig-zag's heading check (NaN: 10 or 20 by type).
void Measure(ManoeuvreRun& out, const HullInfo& h, const MemoryRecorder& mem, double time_scale_s,
             const std::string& side, double check_deg = kNaN);

// The metrics of a measured run as a JSON object (summary.json "metrics"); `side` as given
// to Measure() (the pull-out's first side).
void WriteMetricsJson(JsonWriter& j, const ManoeuvreRun& r, const std::string& side);

// The markdown report of a set of runs of one hull.
std::string ReportMarkdown(const HullInfo& h, const std::vector<ManoeuvreRun>& runs, double dt_T,
                           const std::vector<std::string>& figures);

}  // namespace helmsman::manoeuvre
