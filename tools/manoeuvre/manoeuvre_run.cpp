// The standard manoeuvre scenarios, their runs and the report (tools/manoeuvre/README.md).
#include "manoeuvre_run.hpp"

#include <yaml-cpp/yaml.h>

#include <boost/filesystem.hpp>
#include <iomanip>
#include <sstream>

#include "helmsman/output.hpp"
#include "helmsman/scenario.hpp"
#include "helmsman/simulator.hpp"
#include "rudder_joint.hpp"  // plugins/rudder_servo

namespace fs = boost::filesystem;

namespace helmsman::manoeuvre {

namespace {

// Forwards rows to two recorders (the CSV file and memory).
class TeeRecorder : public Recorder {
 public:
  TeeRecorder(Recorder* a, Recorder* b) : a_(a), b_(b) {}
  void Begin(const std::vector<std::string>& c) override {
    for (auto* r : {a_, b_})
      if (r) r->Begin(c);
  }
  void Row(const std::vector<double>& v) override {
    for (auto* r : {a_, b_})
      if (r) r->Row(v);
  }
  void End() override {
    for (auto* r : {a_, b_})
      if (r) r->End();
  }
  void Abort() override {
    for (auto* r : {a_, b_})
      if (r) r->Abort();
  }

 private:
  Recorder *a_, *b_;
};

std::string Fmt(double v, int prec = 3) {
  if (!std::isfinite(v)) return "n/a";
  std::ostringstream os;
  os << std::fixed << std::setprecision(prec) << v;
  return os.str();
}

// One vessel of the hull at the steady approach: its equipment (or a rudder servo), the
// approach command held, and every state at rest (initial_states).
std::string OneVessel(const HullInfo& h, const std::string& name, double y_L) {
  std::ostringstream y;
  y << std::setprecision(17);
  y << "  - name: " << name << "\n    hull: \"" << h.path << "\"\n    initial: {x_L: 0.0, y_L: " << y_L
    << ", psi_deg: 0.0, u: " << h.approach.u << "}\n";
  if (!h.equipped) y << "    actuators:\n      - type: rudder_servo   # stops and rate from the hull URDF\n";
  if (!h.approach.command.empty())
    y << "    commands: {" << h.approach.command << ": " << h.approach.command_value
      << "}   # held through the manoeuvre\n";
  if (!h.approach.states.empty()) {
    y << "    initial_states: {";
    for (std::size_t i = 0; i < h.approach.states.size(); ++i)
      y << (i ? ", " : "") << h.approach.states[i].first << ": " << h.approach.states[i].second;
    y << "}   # the steady approach\n";
  }
  return y.str();
}

std::string VesselYaml(const HullInfo& h) { return "vessels:\n" + OneVessel(h, "ship", 0.0); }

}  // namespace

const std::vector<std::string>& ManoeuvreTypes() {
  static const std::vector<std::string> t{"turning_circle", "zigzag_10_10", "zigzag_20_20", "pull_out",
                                          "spiral"};
  return t;
}

HullInfo ProbeHull(PluginHost& host, const std::string& hull_yaml, bool trim, double command_value) {
  HullInfo h;
  h.approach_mode = trim ? "trimmed" : "zero_rudder";
  h.path = fs::absolute(hull_yaml).lexically_normal().string();
  if (!fs::is_regular_file(h.path))
    throw ConfigError(hull_yaml +
                      ": error: cannot read the hull file; give a hull YAML such as "
                      "hulls/mariner/mariner.yaml");
  // The hull is loaded (and checked, with file:line errors) through a one-vessel scenario
  // in a temporary directory; it names the hull by its absolute path.
  const fs::path tmp = fs::temp_directory_path() / fs::unique_path("helmsman-probe-%%%%%%%%");
  fs::create_directories(tmp);
  struct RemoveTmp {
    fs::path p;
    ~RemoveTmp() {
      boost::system::error_code ec;
      fs::remove_all(p, ec);
    }
  } guard{tmp};
  const std::string probe = (tmp / "hull_probe.yaml").string();
  // A hull with default equipment names its approach command; the probe holds its guess.
  try {
    YAML::Node n = YAML::LoadFile(h.path);
    if (n.IsMap() && n["equipment"]) {
      h.equipped = true;
      YAML::Node ac = n["equipment"]["approach_command"];
      if (ac && ac["name"]) {
        h.approach.command = ac["name"].as<std::string>();
        h.approach.command_value = ac["guess"] ? ac["guess"].as<double>() : 1.0;
      }
    }
  } catch (const std::exception&) {
    // the scenario loader reports what is wrong with the file, at its line
  }
  WriteFileAtomic(
      probe, "scenario: hull_probe\ntime: {integrator: rk4, dt_T: 0.01, t_end_T: 0.1}\n" + VesselYaml(h));
  auto s = Scenario::Load(probe, host);
  for (const auto& a : s->vessels()[0].actuators) h.actuator_types.push_back(a.type);
  {  // name and service speed (the loader has accepted the file)
    YAML::Node n = YAML::LoadFile(h.path);
    h.name = n["name"] ? n["name"].as<std::string>() : fs::path(h.path).stem().string();
    if (n["coefficients"] && n["coefficients"]["u0"])
      h.u0 = n["coefficients"]["u0"].as<double>();
    else if (n["conventions"] && n["conventions"]["u0"])
      h.u0 = n["conventions"]["u0"].as<double>();
  }
  const Hull& hull = *s->vessels()[0].hull;
  const HullGeometry& g = hull.geometry();
  const rudder::RudderJoint rj = rudder::ReadRudderJoint(g, rudder::kDefaultJoint);
  if (rj.found) {
    h.stops_deg = rj.stops_deg;
    h.rate_deg_s = rj.max_rate_deg_s;
  }
  {  // stops and rate of a steering gear given in the hull file
    YAML::Node n = YAML::LoadFile(h.path);
    if (n["steering"] && n["steering"]["stops_deg"]) h.stops_deg = n["steering"]["stops_deg"].as<double>();
    if (n["steering"] && n["steering"]["rate_deg_s"]) h.rate_deg_s = n["steering"]["rate_deg_s"].as<double>();
  }
  ApproachOptions ao;
  ao.trim_rudder = trim;
  ao.u = h.u0;
  ao.command_value = command_value;
  h.approach = FindSteadyApproach(*s, 0, ao);
  h.length_ft = hull.length_ft();
  h.beam_L = g.length_ft > 0 ? g.beam_ft / g.length_ft : 0.144;
  h.speed_kt = hull.speed_kt();
  h.time_scale_s = hull.time_scale_s();
  return h;
}

std::string ScenarioYaml(const HullInfo& h, const std::string& type, double dt_T, const std::string& side,
                         double rudder_deg, double sample_T) {
  const double per = std::isfinite(sample_T) ? sample_T : dt_T;
  std::ostringstream trim;
  trim << std::setprecision(17) << "    trim_deg: " << h.approach.rudder_deg
       << "   # the rudder of the steady approach\n";
  std::ostringstream y;
  y << std::setprecision(12);
  const double tc_rudder = std::isfinite(rudder_deg) ? rudder_deg : std::min(35.0, h.stops_deg);
  double t_end = 100;
  std::string law;
  std::ostringstream g;
  g << std::setprecision(12);
  if (type == "turning_circle") {
    t_end = 100;
    g << "  - type: turning_circle\n    vessel: ship\n    period_T: " << per
      << "\n    rudder_deg: " << tc_rudder
      << "   # 35 deg, or the rudder stops if smaller\n    side: " << side << "\n    start_T: 2.0\n"
      << trim.str();
  } else if (type == "zigzag_10_10" || type == "zigzag_20_20") {
    const double d = std::isfinite(rudder_deg) ? rudder_deg : type == "zigzag_10_10" ? 10.0 : 20.0;
    t_end = 40;  // 4 reversals + the last check crossing end by T ~ 25 for both Mariners
    g << "  - type: zigzag\n    vessel: ship\n    period_T: " << per << "\n    rudder_deg: " << d
      << "\n    heading_deg: " << d << "\n    cycles: 2\n    side: " << side << "\n    start_T: 2.0\n"
      << trim.str();
  } else if (type == "pull_out") {
    // Both sides: vessel "ship" turns to `side`, "ship_other" (20 L away) to the other side.
    t_end = 95;
    const std::string other = side == "starboard" ? "port" : "starboard";
    for (const auto& v :
         {std::make_pair(std::string("ship"), side), std::make_pair(std::string("ship_other"), other)})
      g << "  - type: pull_out\n    id: pull_out_" << v.first << "\n    vessel: " << v.first
        << "\n    period_T: " << per
        << "\n    rudder_deg: " << (std::isfinite(rudder_deg) ? rudder_deg : std::min(20.0, h.stops_deg))
        << "\n    side: " << v.second
        << "\n    start_T: 2.0\n    min_hold_T: 10.0\n    hold_T: 40.0\n    steady_tol: 0.002\n"
        << "    steady_window_T: 2.0\n"
        << trim.str();
  } else if (type == "spiral") {
    const double dwell = 25.0;
    const int nsteps = 37;  // the default sequence of the spiral law: 25 .. -25 .. 25
    t_end = 2.0 + dwell * nsteps;
    g << "  - type: spiral\n    vessel: ship\n    period_T: " << per << "\n    dwell_T: " << dwell
      << "\n    start_T: 2.0\n"
      << trim.str();
  } else {
    throw ConfigError("unknown manoeuvre type '" + type +
                      "'; known: turning_circle, zigzag_10_10, zigzag_20_20, pull_out, spiral, all");
  }
  y << "# Standard manoeuvre '" << type << "' for " << h.name << " (generated by helmsman manoeuvre;\n"
    << "# plugins/manoeuvres/README.md). Rudder sign: delta > 0 turns to port.\n"
    << "scenario: " << h.name << "_" << type << "\n"
    << "description: \"" << type << " of " << h.name << " after a steady approach at u = " << h.approach.u
    << " u1 (" << h.approach_mode << ", rudder " << h.approach.rudder_deg << " deg"
    << (h.approach.command.empty()
            ? std::string()
            : ", " + h.approach.command + " " + std::to_string(h.approach.command_value))
    << ")\"\n"
    << "time:\n  integrator: rk4\n  dt_T: " << dt_T << "\n  t_end_T: " << t_end << "\n"
    << VesselYaml(h);
  if (type == "pull_out") y << OneVessel(h, "ship_other", 20.0);
  y << "guidance:\n" << g.str();
  return y.str();
}

void Measure(ManoeuvreRun& out, const HullInfo& h, const MemoryRecorder& mem, double time_scale_s,
             const std::string& side, double check_deg) {
  const std::string& type = out.type;
  // The metrics read rudder angles relative to the trim rudder of the approach (the laws
  // command trim + their standard angles), so that execute is the first non-zero command.
  auto relative_to_trim = [&](Track& t) {
    for (auto& d : t.rudder_deg) d -= h.approach.rudder_deg;
    for (auto& d : t.cmd_rudder_deg) d -= h.approach.rudder_deg;
  };
  out.track = TrackFromRecorder(mem, "ship");
  out.track.time_scale_s = time_scale_s;
  relative_to_trim(out.track);
  if (type == "turning_circle") {
    out.turning = Turning(out.track);
    out.imo = ImoTurning(out.turning);
  } else if (type == "zigzag_10_10" || type == "zigzag_20_20") {
    const bool ten = type == "zigzag_10_10";
    out.zigzag = Zigzag(out.track, std::isfinite(check_deg) ? check_deg : ten ? 10.0 : 20.0);
    out.imo = ten ? ImoZigzag10(out.zigzag, h.L_over_V_s()) : ImoZigzag20(out.zigzag);
  } else if (type == "pull_out") {
    out.pull_out = PullOut(out.track);
    Track o = TrackFromRecorder(mem, "ship_other");
    o.time_scale_s = time_scale_s;
    relative_to_trim(o);
    out.pull_out_other = PullOut(o);
    const double dr = std::fabs(out.pull_out.r_residual - out.pull_out_other.r_residual);
    out.pull_out_stable = dr < 0.1 * std::fabs(out.pull_out.r_release);
  } else if (type == "spiral") {
    out.spiral = Spiral(out.track);
  }
  JsonWriter metrics;
  WriteMetricsJson(metrics, out, side);
  out.metrics_json = metrics.str();
  JsonWriter imo;
  WriteJson(imo, out.imo);
  out.imo_json = imo.str();
}

void WriteMetricsJson(JsonWriter& j, const ManoeuvreRun& r, const std::string& side) {
  if (r.type == "turning_circle") {
    WriteJson(j, r.turning, r.track.time_scale_s);
  } else if (r.type == "zigzag_10_10" || r.type == "zigzag_20_20") {
    WriteJson(j, r.zigzag);
  } else if (r.type == "pull_out") {
    j.BeginObject();
    j.Key(side);
    WriteJson(j, r.pull_out);
    j.Key(side == "starboard" ? "port" : "starboard");
    WriteJson(j, r.pull_out_other);
    j.Field("residual_difference_per_T", std::fabs(r.pull_out.r_residual - r.pull_out_other.r_residual));
    j.Field("directionally_stable", r.pull_out_stable);
    j.EndObject();
  } else if (r.type == "spiral") {
    WriteJson(j, r.spiral);
  } else {
    j.BeginObject().EndObject();
  }
}

ManoeuvreRun RunManoeuvre(PluginHost& host, const HullInfo& h, const std::string& type, double dt_T,
                          const std::string& run_dir, const std::string& side, double rudder_deg,
                          double sample_T) {
  ManoeuvreRun out;
  out.type = type;
  if (type != "pull_out" && type != "spiral") out.side = side;
  const std::string text = ScenarioYaml(h, type, dt_T, side, rudder_deg, sample_T);
  fs::path dir = run_dir.empty() ? fs::temp_directory_path() / fs::unique_path("helmsman-manoeuvre-%%%%%%%%")
                                 : fs::path(run_dir);
  OutputDir od(dir.string());  // removed again (with the generated scenario) if the run fails
  od.Create();
  const std::string file = od.File("scenario.yaml");
  struct RemoveOnFailure {
    std::string f;
    bool keep = false;
    ~RemoveOnFailure() {
      if (!keep) std::remove(f.c_str());
    }
  } generated{file};
  WriteFileAtomic(file, text);
  auto s = Scenario::Load(file, host);
  auto d = s->AllocateData();
  MemoryRecorder mem;
  std::unique_ptr<CsvRecorder> csv;
  if (!run_dir.empty()) csv = std::make_unique<CsvRecorder>((dir / "timeseries.csv").string());
  TeeRecorder tee(csv.get(), &mem);
  RunResult r = Simulate(*s, *d, &tee);
  if (run_dir.empty()) fs::remove_all(dir);
  out.wall_s = r.wall_s;
  Measure(out, h, mem, s->time_scale_s(), side);
  if (!run_dir.empty()) {
    JsonWriter j;
    j.BeginObject();
    j.Field("scenario", s->name()).Field("description", s->description()).Field("file", file);
    j.Field("manoeuvre", type).Field("integrator", s->integrator().scheme);
    j.Field("dt_T", dt_T).Field("dt_s", dt_T * s->time_scale_s());
    j.Field("t_end_T", r.T_end).Field("t_end_s", r.T_end * s->time_scale_s());
    j.Field("time_scale_s", s->time_scale_s()).Field("steps", r.steps).Field("wall_time_s", r.wall_s);
    j.Field("reference_vessel", "ship");
    j.Key("vessels").BeginArray();
    j.BeginObject(JsonWriter::kInline);
    j.Field("name", "ship").Field("hull", h.path).Field("length_ft", h.length_ft).Field("length_L", 1.0);
    j.Field("beam_L", h.beam_L).Key("actuators").Array(h.actuator_types);
    j.EndObject();
    j.EndArray();
    j.Key("approach").BeginObject(JsonWriter::kInline);
    j.Field("mode", h.approach_mode).Field("rudder_trim_deg", h.approach.rudder_deg);
    j.Field("speed_u1", h.approach.u).Field("speed_m_s", h.approach.u * h.speed_kt * 1852.0 / 3600.0);
    j.Field("command", h.approach.command).Key("command_value");
    if (h.approach.command.empty())
      j.Null();
    else
      j.Value(h.approach.command_value);
    j.Field("residual", h.approach.residual);
    j.EndObject();
    j.Key("hull").BeginObject(JsonWriter::kInline);
    j.Field("name", h.name).Field("rudder_stops_deg", h.stops_deg).Field("rudder_rate_deg_s", h.rate_deg_s);
    j.Field("service_speed_u1", h.u0).Field("length_m", h.length_m()).Field("speed_m_s", h.speed_m_s());
    j.Field("L_over_V_s", h.L_over_V_s());
    j.EndObject();
    j.Key("metrics");
    WriteMetricsJson(j, out, side);
    j.Key("imo");
    WriteJson(j, out.imo);
    j.EndObject();
    WriteFileAtomic((dir / "summary.json").string(), j.str());
  }
  generated.keep = !run_dir.empty();
  od.Keep();
  return out;
}

std::string ReportMarkdown(const HullInfo& h, const std::vector<ManoeuvreRun>& runs, double dt_T,
                           const std::vector<std::string>& figures) {
  std::ostringstream md;
  md << "# Standard manoeuvres: " << h.name << "\n\n"
     << "Hull `" << h.path << "`. L = " << Fmt(h.length_m(), 2) << " m, service speed "
     << Fmt(h.u0 * h.speed_kt, 2) << " kt (V = " << Fmt(h.speed_m_s(), 3)
     << " m/s), L/V = " << Fmt(h.L_over_V_s(), 2) << " s. Rudder stops +-" << Fmt(h.stops_deg, 1)
     << " deg, rate " << Fmt(h.rate_deg_s, 1) << " deg/s. RK4, dt_T = " << dt_T
     << ". Lengths in L, times in s.\n\n"
     << "**Approach** (" << h.approach_mode << "): steady straight run at u = " << Fmt(h.approach.u, 4)
     << " u1 (" << Fmt(h.approach.u * h.speed_m_s() / h.u0, 4) << " m/s), trim rudder "
     << Fmt(h.approach.rudder_deg, 4) << " deg"
     << (h.approach.command.empty()
             ? std::string("")
             : ", " + h.approach.command + " = " + Fmt(h.approach.command_value, 4) + " (held)")
     << "; every manoeuvre angle is taken from the trim rudder. Largest residual d/dT "
     << Fmt(h.approach.residual * 1e12, 3) << "e-12.\n\n";
  for (const auto& r : runs) {
    md << "## " << r.type << (r.side.empty() ? "" : " (" + r.side + ")") << "\n\n";
    if (r.type == "turning_circle") {
      const auto& m = r.turning;
      md << "| metric | value |\n|---|---|\n"
         << "| rudder (steady) | " << Fmt(m.rudder_deg, 2) << " deg |\n"
         << "| advance at 90 deg | " << Fmt(m.advance_L) << " L |\n| transfer at 90 deg | "
         << Fmt(m.transfer_L) << " L |\n"
         << "| tactical diameter (transfer at 180 deg) | " << Fmt(m.tactical_diameter_L) << " L |\n"
         << "| steady turning diameter (circle fit) | " << Fmt(m.steady_diameter_L) << " L |\n"
         << "| steady turning diameter (2U/r) | " << Fmt(m.steady_diameter_rate_L) << " L |\n"
         << "| steady yaw rate | " << Fmt(m.steady_r_deg_s, 4) << " deg/s (r' = " << Fmt(m.steady_r_prime, 4)
         << ") |\n"
         << "| speed loss (1 - U/U0, U = sqrt(u^2+v^2)) | " << Fmt(100 * m.speed_loss, 2) << " % |\n"
         << "| surge speed loss (1 - u/u0) | " << Fmt(100 * (1 - m.u_steady / m.U0), 2) << " % |\n"
         << "| drift angle | " << Fmt(m.drift_deg, 2) << " deg |\n"
         << "| time to 90 / 180 deg | " << Fmt(m.t90_s, 1) << " / " << Fmt(m.t180_s, 1) << " s |\n\n";
    } else if (r.type.rfind("zigzag", 0) == 0) {
      const auto& m = r.zigzag;
      md << "| metric | value |\n|---|---|\n"
         << "| first overshoot | " << Fmt(m.first_overshoot_deg, 2) << " deg |\n"
         << "| second overshoot | " << Fmt(m.second_overshoot_deg, 2) << " deg |\n"
         << "| time execute -> first reversal | " << Fmt(m.time_to_first_reversal_s, 1) << " s |\n"
         << "| period (reversal 1 -> 3) | " << Fmt(m.period_s, 1) << " s |\n"
         << "| path travelled to the check heading | " << Fmt(m.reach_at_check_L) << " L |\n\n";
    } else if (r.type == "pull_out") {
      md << "| side | release T | r at release (rad/T) | residual r (rad/T) | residual r (deg/s) "
            "|\n|---|---|---|---|---|\n";
      for (const auto* m : {&r.pull_out, &r.pull_out_other})
        md << "| " << (m == &r.pull_out ? "first" : "opposite") << " | " << Fmt(m->release_T, 2) << " | "
           << Fmt(m->r_release, 4) << " | " << Fmt(m->r_residual, 5) << " | " << Fmt(m->r_residual_deg_s, 4)
           << " |\n";
      md << "\nDirectionally stable (both residual rates agree within 10 % of the release rate): "
         << (r.pull_out_stable ? "yes" : "no") << ".\n\n";
    } else if (r.type == "spiral") {
      const auto& m = r.spiral;
      md << "Loop width " << Fmt(m.loop_width_deg, 2) << " deg (r' = 0 at " << Fmt(m.zero_first_leg_deg, 2)
         << " deg on the first leg, " << Fmt(m.zero_return_leg_deg, 2)
         << " deg on the return leg); loop height " << Fmt(m.loop_height_r_prime, 4) << " in r'. "
         << (m.has_loop ? "Hysteresis loop: directionally unstable." : "No loop.") << "\n\n"
         << "| leg | rudder deg | r' | r deg/s |\n|---|---|---|---|\n";
      for (const auto& p : m.points)
        md << "| " << p.leg << " | " << Fmt(p.rudder_deg, 1) << " | " << Fmt(p.r_prime, 4) << " | "
           << Fmt(p.r_deg_s, 4) << " |\n";
      md << "\n";
    }
    if (!r.imo.empty()) {
      md << "| IMO MSC.137(76) criterion | limit | value | result |\n|---|---|---|---|\n";
      for (const auto& c : r.imo)
        md << "| " << c.criterion << " | " << Fmt(c.limit, 2) << " " << c.unit << " | " << Fmt(c.value, 3)
           << " " << c.unit << " | " << (c.pass ? "pass" : "**fail**") << " |\n";
      md << "\n";
    }
    const std::string dir = r.type + (r.side == "port" ? "_port" : "");
    for (const auto& f : figures)
      if (f.rfind(dir + "/", 0) == 0) md << "![" << f << "](" << f << ")\n";
    md << "\n";
  }
  md << "IMO criteria: Resolution MSC.137(76), Standards for ship manoeuvrability, Annex 5.3 (stopping "
        "ability not assessed).\n";
  return md.str();
}

}  // namespace helmsman::manoeuvre
