#include "app/run.hpp"

#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "app/check.hpp"
#include "helmsman/json.hpp"
#include "helmsman/output.hpp"
#include "helmsman/units.hpp"

namespace helmsman::app {

namespace {

// The declared units of a scenario's command, signal and actuator-state columns, by column
// name (the HDF5 "units" attributes; ColumnUnit() infers the rest from the names).
std::map<std::string, std::string> DeclaredUnits(const Scenario& s) {
  std::map<std::string, std::string> u;
  for (const auto& v : s.vessels()) {
    for (const auto& c : v.layout.commands) u[v.name + ".cmd." + c.name] = c.unit;
    for (const auto& c : v.layout.signals) u[v.name + ".sig." + c.name] = c.unit;
    for (const auto& a : v.actuators)
      for (const auto& sp : a.states.specs) u[v.name + "." + a.id + "." + sp.name] = sp.unit;
  }
  return u;
}

// The indices of the columns the patterns select; a pattern that matches nothing is an error
// at its place in the comma-joined list ("--columns:1:COL").
std::vector<std::size_t> SelectedColumns(const std::vector<std::string>& patterns,
                                         const std::vector<std::string>& columns) {
  std::vector<std::size_t> at;
  for (std::size_t p = 0, a = 0; p < patterns.size(); a += patterns[p].size() + 1, ++p) at.push_back(a);
  std::vector<std::size_t> unmatched;
  const auto keep = SelectColumns(columns, patterns, &unmatched);
  for (std::size_t p = 0; p < patterns.size(); ++p)
    if (patterns[p].empty())
      throw ConfigError("--columns:1:" + std::to_string(at[p] + 1) +
                        ": error: columns: an empty pattern; give glob patterns separated by single "
                        "commas, e.g. 'A.*,t_s'");
  if (!unmatched.empty()) {
    const std::size_t p = unmatched.front();
    throw ConfigError("--columns:1:" + std::to_string(at[p] + 1) + ": error: columns: '" + patterns[p] +
                      "' matches no recorded column; glob patterns (* ? [...]) over the columns " +
                      ListColumns(columns));
  }
  return keep;
}

// The recorder of the time series: CSV, or HDF5 with the scenario's text and the overrides as
// attributes.
std::unique_ptr<Recorder> SeriesRecorder(const RunOptions& o, const Scenario& s, const std::string& path) {
  if (o.format == SeriesFormat::kCsv) return std::make_unique<CsvRecorder>(path);
  std::ifstream in(s.file(), std::ios::binary);
  std::ostringstream yaml, joined;
  yaml << in.rdbuf();
  for (std::size_t i = 0; i < o.overrides.size(); ++i) joined << (i ? "\n" : "") << o.overrides[i];
  return std::make_unique<Hdf5Recorder>(path,
                                        std::map<std::string, std::string>{{"scenario", s.name()},
                                                                           {"scenario_file", s.file()},
                                                                           {"scenario_yaml", yaml.str()},
                                                                           {"overrides", joined.str()}},
                                        DeclaredUnits(s));
}

}  // namespace

std::string SummaryJson(const Scenario& s, const PluginHost& host, const helmsman::RunResult& r,
                        const ScenarioData& d, const std::vector<std::string>& overrides) {
  JsonWriter j;
  j.BeginObject();
  j.Field("scenario", s.name()).Field("description", s.description()).Field("file", s.file());
  j.Key("overrides").Array(overrides);
  j.Key("plugins").BeginArray();
  for (const auto& l : host.libraries())
    j.BeginObject(JsonWriter::kInline)
        .Field("name", l.name)
        .Field("version", l.version)
        .Field("path", l.path)
        .EndObject();
  j.EndArray();
  const auto& ic = s.integrator();
  j.Field("integrator", ic.scheme).Field("dt_T", ic.dt_T).Field("dt_s", ic.dt_T * s.time_scale_s());
  j.Field("t_end_T", r.T_end).Field("t_end_s", r.T_end * s.time_scale_s());
  j.Field("time_scale_s", s.time_scale_s()).Field("steps", r.steps).Field("wall_time_s", r.wall_s);
  j.Field("reference_vessel", s.vessels()[0].name);
  j.Key("vessels").BeginArray();
  for (std::size_t i = 0; i < s.vessels().size(); ++i) {
    const Vessel& v = s.vessels()[i];
    const auto& g = v.hull->geometry();
    const Kinematics& k = d.kin[i];
    j.BeginObject();
    j.Field("name", v.name).Field("hull", v.hull_file).Field("hull_model", v.hull_type);
    j.Field("length_ft", g.length_ft).Field("length_L", 1.0).Field("beam_L", g.beam_ft / g.length_ft);
    j.Key("actuators").BeginArray(JsonWriter::kInline);
    for (const auto& a : v.actuators) j.Value(a.type);
    j.EndArray();
    j.Key("final").BeginObject(JsonWriter::kInline);
    j.Field("x_L", k.x).Field("y_L", k.y).Field("psi_deg", k.psi * kRadToDeg);
    j.Field("u", k.u).Field("v", k.v).Field("r", k.r);
    // The hull's own recorded values (e.g. rudder_deg of the thesis hulls), then the commands.
    const auto hull_cols = v.hull->RecordColumns().names;
    std::vector<double> hull_vals(hull_cols.size(), 0.0);
    if (!hull_cols.empty())
      v.hull->Record(r.final_state.data() + v.hull_states.offset, d.signals[i], hull_vals.data());
    for (std::size_t c = 0; c < hull_cols.size(); ++c) j.Field(hull_cols[c], hull_vals[c]);
    j.Key("commands").BeginObject();
    for (std::size_t c = 0; c < v.layout.commands.size(); ++c)
      j.Field(v.layout.commands[c].name, d.cmd[i][c]);
    j.EndObject().EndObject().EndObject();
  }
  j.EndArray();
  j.Key("final_state").BeginObject(JsonWriter::kInline);
  for (std::size_t i = 0; i < r.final_state.size(); ++i) j.Field(s.state_names()[i], r.final_state[i]);
  j.EndObject();
  j.Key("scripted_events").BeginArray(JsonWriter::kInline);
  for (const auto& e : s.events()) j.Value(e.model->Describe());
  j.EndArray();
  j.Key("events").BeginArray();
  for (const auto& e : r.events)
    j.BeginObject(JsonWriter::kInline)
        .Field("T", e.T)
        .Field("t_s", e.T * s.time_scale_s())
        .Field("what", e.what)
        .EndObject();
  j.EndArray();
  j.EndObject();
  return j.str();
}

RunResult Run(const RunOptions& o, PluginHost& host) {
  auto scenario = Scenario::Load(o.scenario_file, host, o.overrides);
  std::vector<std::size_t> keep;
  if (!o.columns.empty()) keep = SelectedColumns(o.columns, RecordColumns(*scenario));
  RunResult res;
  res.scenario = scenario->name();
  res.integrator = scenario->integrator().scheme;
  res.dt_T = scenario->integrator().dt_T;
  res.out_dir = o.out_dir.empty() ? "out/" + scenario->name() : o.out_dir;
  res.series_file = o.format == SeriesFormat::kHdf5 ? "timeseries.h5" : "timeseries.csv";
  res.notes = UnreadExtensionNotes(*scenario);
  auto data = scenario->AllocateData();
  // Run into temporary files in DIR; nothing appears under the final names unless the run
  // completes, and a DIR created for a run that fails is removed again.
  OutputDir dir(res.out_dir);
  std::unique_ptr<Recorder> file_rec = SeriesRecorder(o, *scenario, dir.File(res.series_file));
  std::unique_ptr<ColumnFilter> filter;
  if (!o.columns.empty()) filter = std::make_unique<ColumnFilter>(*file_rec, keep);
  Recorder& rec = filter ? static_cast<Recorder&>(*filter) : *file_rec;
  std::function<void(double)> progress;
  if (o.progress) {
    RunProgress p{res.scenario, 0.0, scenario->integrator().t_end_T};
    progress = [&o, p](double T) mutable {
      p.T = T;
      o.progress(p);
    };
  }
  res.run = Simulate(*scenario, *data, &rec, progress);
  WriteFileAtomic(dir.File("summary.json"), SummaryJson(*scenario, host, res.run, *data, o.overrides));
  dir.Keep();
  return res;
}

}  // namespace helmsman::app
