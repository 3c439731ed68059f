// The verbs run, check, plugins and interaction (temporary: called by tools/cli/<verb>.cpp
// until they move to tools/app/<verb>.{hpp,cpp}).
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/filesystem.hpp>
#include <boost/program_options.hpp>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "cli/verbs.hpp"
#include "optimize.hpp"
#include "helmsman/output.hpp"
#include "helmsman/plugin.hpp"
#include "helmsman/scenario.hpp"
#include "helmsman/simulator.hpp"
#include "helmsman/units.hpp"

namespace po = boost::program_options;
namespace fs = boost::filesystem;
using namespace helmsman;

namespace {

std::string Num(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream os;
  os << std::setprecision(12) << v;
  return os.str();
}

std::string SummaryJson(const Scenario& s, const PluginHost& host, const RunResult& r, const ScenarioData& d,
                        const std::vector<std::string>& overrides) {
  std::ostringstream j;
  j << "{\n";
  j << "  \"scenario\": \"" << JsonEscape(s.name()) << "\",\n";
  j << "  \"description\": \"" << JsonEscape(s.description()) << "\",\n";
  j << "  \"file\": \"" << JsonEscape(s.file()) << "\",\n";
  j << "  \"overrides\": [";
  for (std::size_t i = 0; i < overrides.size(); ++i)
    j << (i ? ", " : "") << "\"" << JsonEscape(overrides[i]) << "\"";
  j << "],\n";
  j << "  \"plugins\": [\n";
  for (std::size_t i = 0; i < host.libraries().size(); ++i) {
    const auto& l = host.libraries()[i];
    j << "    {\"name\": \"" << JsonEscape(l.name) << "\", \"version\": \"" << JsonEscape(l.version)
      << "\", \"path\": \"" << JsonEscape(l.path) << "\"}" << (i + 1 < host.libraries().size() ? "," : "")
      << "\n";
  }
  j << "  ],\n";
  const auto& ic = s.integrator();
  j << "  \"integrator\": \"" << ic.scheme << "\",\n";
  j << "  \"dt_T\": " << Num(ic.dt_T) << ",\n  \"dt_s\": " << Num(ic.dt_T * s.time_scale_s()) << ",\n";
  j << "  \"t_end_T\": " << Num(r.T_end) << ",\n  \"t_end_s\": " << Num(r.T_end * s.time_scale_s()) << ",\n";
  j << "  \"time_scale_s\": " << Num(s.time_scale_s()) << ",\n";
  j << "  \"steps\": " << r.steps << ",\n";
  j << "  \"wall_time_s\": " << Num(r.wall_s) << ",\n";
  j << "  \"reference_vessel\": \"" << JsonEscape(s.vessels()[0].name) << "\",\n";
  j << "  \"vessels\": [\n";
  for (std::size_t i = 0; i < s.vessels().size(); ++i) {
    const Vessel& v = s.vessels()[i];
    const auto& g = v.hull->geometry();
    const Kinematics& k = d.kin[i];
    j << "    {\"name\": \"" << JsonEscape(v.name) << "\", \"hull\": \"" << JsonEscape(v.hull_file)
      << "\", \"hull_model\": \"" << JsonEscape(v.hull_type) << "\", \"length_ft\": " << Num(g.length_ft)
      << ", \"length_L\": 1.0, \"beam_L\": " << Num(g.beam_ft / g.length_ft) << ",\n";
    j << "     \"actuators\": [";
    for (std::size_t a = 0; a < v.actuators.size(); ++a)
      j << (a ? ", " : "") << "\"" << JsonEscape(v.actuators[a].type) << "\"";
    j << "],\n";
    j << "     \"final\": {\"x_L\": " << Num(k.x) << ", \"y_L\": " << Num(k.y)
      << ", \"psi_deg\": " << Num(k.psi * kRadToDeg) << ", \"u\": " << Num(k.u) << ", \"v\": " << Num(k.v)
      << ", \"r\": " << Num(k.r);
    // The hull's own recorded values (e.g. rudder_deg of the thesis hulls), then the commands.
    const auto hull_cols = v.hull->RecordColumns().names;
    std::vector<double> hull_vals(hull_cols.size(), 0.0);
    if (!hull_cols.empty())
      v.hull->Record(r.final_state.data() + v.hull_states.offset, d.signals[i], hull_vals.data());
    for (std::size_t c = 0; c < hull_cols.size(); ++c)
      j << ", \"" << JsonEscape(hull_cols[c]) << "\": " << Num(hull_vals[c]);
    j << ", \"commands\": {";
    for (std::size_t c = 0; c < v.layout.commands.size(); ++c)
      j << (c ? ", " : "") << "\"" << JsonEscape(v.layout.commands[c].name) << "\": " << Num(d.cmd[i][c]);
    j << "}}}" << (i + 1 < s.vessels().size() ? "," : "") << "\n";
  }
  j << "  ],\n";
  j << "  \"final_state\": {";
  for (std::size_t i = 0; i < r.final_state.size(); ++i)
    j << (i ? ", " : "") << "\"" << JsonEscape(s.state_names()[i]) << "\": " << Num(r.final_state[i]);
  j << "},\n";
  j << "  \"scripted_events\": [";
  for (std::size_t i = 0; i < s.events().size(); ++i)
    j << (i ? ", " : "") << "\"" << JsonEscape(s.events()[i].model->Describe()) << "\"";
  j << "],\n";
  j << "  \"events\": [";
  for (std::size_t i = 0; i < r.events.size(); ++i)
    j << (i ? ", " : "") << "{\"T\": " << Num(r.events[i].T)
      << ", \"t_s\": " << Num(r.events[i].T * s.time_scale_s()) << ", \"what\": \""
      << JsonEscape(r.events[i].what) << "\"}";
  j << "]\n}\n";
  return j.str();
}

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

// --columns 'A.*,t_s': the indices of the selected columns; a pattern that matches nothing
// is an error at its place in the option ("--columns:1:COL").
std::vector<std::size_t> ColumnsOption(const std::string& text, const std::vector<std::string>& columns) {
  std::vector<std::string> patterns;
  std::vector<std::size_t> at;
  for (std::size_t a = 0;;) {
    const std::size_t b = std::min(text.find(',', a), text.size());
    patterns.push_back(text.substr(a, b - a));
    at.push_back(a);
    if (b == text.size()) break;
    a = b + 1;
  }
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

}  // namespace

int CmdRun(const std::vector<std::string>& args, const std::vector<std::string>& plugin_dirs, bool quiet) {
  po::options_description od("run");
  std::string out, format = "csv", columns;
  std::vector<std::string> sets, files;
  od.add_options()("out", po::value(&out))("set", po::value(&sets)->composing())(
      "scenario", po::value(&files))("format", po::value(&format))("columns", po::value(&columns));
  po::positional_options_description pos;
  pos.add("scenario", -1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(od).positional(pos).run(), vm);
  po::notify(vm);
  if (files.size() != 1) throw UsageError("run needs exactly one SCENARIO.yaml");
  if (format != "csv" && format != "hdf5")
    throw UsageError("--format " + format + ": give csv (timeseries.csv) or hdf5 (timeseries.h5)");
  PluginHost& host = CliHost(CliContext{plugin_dirs, false});
  auto scenario = Scenario::Load(files[0], host, sets);
  std::vector<std::size_t> keep;
  if (vm.count("columns")) keep = ColumnsOption(columns, RecordColumns(*scenario));
  if (out.empty()) out = "out/" + scenario->name();
  auto data = scenario->AllocateData();
  // Run into temporary files in DIR; nothing appears under the final names unless the run
  // completes, and a DIR created for a run that fails is removed again.
  OutputDir dir(out);
  const std::string series_file = format == "hdf5" ? "timeseries.h5" : "timeseries.csv";
  std::unique_ptr<Recorder> file_rec;
  if (format == "hdf5") {
    std::ifstream in(scenario->file(), std::ios::binary);
    std::ostringstream yaml, joined;
    yaml << in.rdbuf();
    for (std::size_t i = 0; i < sets.size(); ++i) joined << (i ? "\n" : "") << sets[i];
    file_rec =
        std::make_unique<Hdf5Recorder>(dir.File(series_file),
                                       std::map<std::string, std::string>{{"scenario", scenario->name()},
                                                                          {"scenario_file", scenario->file()},
                                                                          {"scenario_yaml", yaml.str()},
                                                                          {"overrides", joined.str()}},
                                       DeclaredUnits(*scenario));
  } else {
    file_rec = std::make_unique<CsvRecorder>(dir.File(series_file));
  }
  std::unique_ptr<ColumnFilter> filter;
  if (vm.count("columns")) filter = std::make_unique<ColumnFilter>(*file_rec, keep);
  Recorder& csv = filter ? static_cast<Recorder&>(*filter) : *file_rec;
  double next_report = 0;
  const double t_end = scenario->integrator().t_end_T;
  auto progress = [&](double T) {
    if (quiet || !isatty(2) || T < next_report) return;
    std::cerr << "\r" << scenario->name() << ": T = " << std::fixed << std::setprecision(2) << T << " / "
              << t_end << std::flush;
    next_report = T + t_end / 20;
  };
  RunResult r = Simulate(*scenario, *data, &csv, progress);
  if (!quiet && isatty(2)) std::cerr << "\r" << std::string(60, ' ') << "\r";
  WriteFileAtomic(dir.File("summary.json"), SummaryJson(*scenario, host, r, *data, sets));
  dir.Keep();
  if (!quiet) {
    std::cout << scenario->name() << ": " << r.steps << " steps of " << scenario->integrator().scheme
              << " (dt_T = " << scenario->integrator().dt_T << ") in " << std::setprecision(3) << r.wall_s
              << " s; wrote " << out << "/" << series_file << " and " << out << "/summary.json\n";
  }
  return 0;
}

// An optimisation file (configs/optimize/README.md) has a top-level `optimizer:` map.
// (Read through ConfigNode: a FIFO, an oversized file or an alias cycle is refused there.)
namespace {
bool IsOptimisationFile(const std::string& f) {
  try {
    const ConfigNode root = ConfigNode::LoadFile(f);
    const YAML::Node& n = root.yaml();
    return n.IsMap() && n["optimizer"] && n["parameters"];
  } catch (const std::exception&) {
    return false;  // Scenario::Load reports the file's problem
  }
}

}  // namespace

int CmdCheck(const std::vector<std::string>& files, const std::vector<std::string>& plugin_dirs) {
  if (files.empty()) throw UsageError("check needs at least one FILE");
  PluginHost& host = CliHost(CliContext{plugin_dirs, false});
  int bad = 0;
  for (const auto& f : files) {
    try {
      if (IsOptimisationFile(f)) {  // configs/optimize: the spec, its optimiser and objective
        const optimize::Loaded L = optimize::LoadSpec(f, host);
        optimize::Objective obj(L.spec, host);
        std::cout << f << ": ok (optimisation of " << L.spec.scenario_file << ", " << L.spec.params.size()
                  << " parameters)\n";
        continue;
      }
      auto s = Scenario::Load(f, host);
      std::cout << f << ": ok (" << s->name() << ", " << s->vessels().size() << " vessels, "
                << s->state_size() << " states)\n";
    } catch (const Error& e) {
      std::cerr << e.what() << "\n";
      ++bad;
    }
  }
  return bad ? 1 : 0;
}

int CmdPlugins(const std::vector<std::string>& args, const std::vector<std::string>& plugin_dirs) {
  if (!args.empty())
    throw UsageError("plugins takes no arguments: unexpected argument '" + args.front() + "'");
  PluginHost& host = CliHost(CliContext{plugin_dirs, false});
  std::cout << "libraries:\n";
  for (const auto& l : host.libraries())
    std::cout << "  " << l.name << " " << l.version << "  " << l.path << "\n";
  std::cout << "types:\n";
  for (const auto& e : host.registry().entries()) {
    std::string lib = e.library == "built-in" ? "built-in" : fs::path(e.library).filename().string();
    std::cout << "  " << std::left << std::setw(17) << e.interface_name << std::setw(30) << e.type_name
              << std::setw(44) << lib << e.summary << "\n";
  }
  return 0;
}

// helmsman interaction: tabulates InteractionModel types over a grid of ADX (partner
// offsets along A's heading, ship lengths) and ADY (lateral separation), as the thesis's
// Figures II-11/II-12 (SLOPES) and C-1/C-2 (FAMIC), and compares the models.
int CmdInteraction(const std::vector<std::string>& args, const std::vector<std::string>& plugin_dirs) {
  po::options_description od("interaction");
  std::vector<std::string> models, params;
  std::string out = "out/interaction",
              dys = "0.0947,0.1137,0.1326,0.1516,0.1705,0.1895,0.2084,0.2274,0.2463,0.2653,0.2842";
  double dx_min = -1.2, dx_max = 1.2, dx_step = 0.01, cdot1 = 1.0, cdot2 = 1.0;
  od.add_options()("model", po::value(&models)->composing())("param", po::value(&params)->composing())(
      "dx-min", po::value(&dx_min))("dx-max", po::value(&dx_max))("dx-step", po::value(&dx_step))(
      "dy", po::value(&dys))("cdot1", po::value(&cdot1))("cdot2", po::value(&cdot2))("out", po::value(&out));
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(od).run(), vm);
  po::notify(vm);
  if (models.empty()) models = {"interaction_slopes", "interaction_famic"};
  for (const auto& [name, v] : {std::pair<const char*, double>{"dx-min", dx_min},
                                {"dx-max", dx_max},
                                {"dx-step", dx_step},
                                {"cdot1", cdot1},
                                {"cdot2", cdot2}})
    if (!std::isfinite(v)) throw UsageError(std::string("--") + name + " must be a finite number");
  if (!(dx_step > 0) || !(dx_max > dx_min)) throw UsageError("need dx-max > dx-min and dx-step > 0");
  // At most 1e6 ADX points per DY curve (the count is formed in double: no integer overflow).
  const double nx_d = std::floor((dx_max - dx_min) / dx_step + 1e-9) + 1;
  if (!(nx_d <= 1e6))
    throw UsageError("--dx-step " + Num(dx_step) + " gives " + Num(nx_d) +
                     " ADX points from --dx-min to --dx-max; "
                     "at most 1000000 are allowed: use a larger step");
  // --dy: a comma-separated list of numbers; an empty list or an empty entry is an error.
  std::vector<double> dy;
  {
    if (dys.find_first_not_of(" ") == std::string::npos)
      throw UsageError("--dy is empty; give one or more lateral separations in L, e.g. --dy 0.1,0.2");
    std::vector<std::string> toks;
    for (std::size_t a = 0;;) {
      const std::size_t b = dys.find(',', a);
      toks.push_back(dys.substr(a, b == std::string::npos ? std::string::npos : b - a));
      if (b == std::string::npos) break;
      a = b + 1;
    }
    for (const auto& tok : toks) {
      if (tok.find_first_not_of(" ") == std::string::npos)
        throw UsageError("--dy '" + dys + "' has an empty entry; give numbers separated by single commas");
      double v = NAN;
      try {
        std::size_t end = 0;
        v = std::stod(tok, &end);
        if (tok.find_first_not_of(" ", end) != std::string::npos) v = NAN;
      } catch (...) {
      }
      if (!std::isfinite(v)) throw UsageError("--dy: '" + tok + "' is not a finite number");
      dy.push_back(v);
    }
  }
  // Every --param names a selected model and a key: TYPE.key=value.
  for (const auto& p : params) {
    const auto dot = p.find('.'), eq = p.find('=');
    if (dot == std::string::npos || eq == std::string::npos || dot > eq || dot == 0 || eq == dot + 1)
      throw UsageError("--param " + p +
                       ": expected TYPE.key=value, e.g. --param interaction_famic.speed_factor=...");
    const std::string type = p.substr(0, dot);
    if (std::find(models.begin(), models.end(), type) == models.end()) {
      std::string list;
      for (const auto& m : models) list += (list.empty() ? "" : ", ") + m;
      throw UsageError("--param " + p + ": model '" + type + "' is not selected (selected: " + list +
                       "); add --model " + type + " or drop the --param");
    }
  }
  PluginHost& host = CliHost(CliContext{plugin_dirs, false});
  // Each model's parameters as a small YAML map (--param TYPE.key=value).
  std::vector<std::unique_ptr<InteractionModel>> built;
  for (const auto& m : models) {
    std::string yaml = "type: " + m + "\n";
    for (const auto& p : params) {
      if (p.rfind(m + ".", 0) != 0) continue;
      const auto eq = p.find('=');
      if (eq == std::string::npos) throw UsageError("--param " + p + ": expected TYPE.key=value");
      yaml += p.substr(m.size() + 1, eq - m.size() - 1) + ": " + p.substr(eq + 1) + "\n";
    }
    ConfigNode node = ConfigNode::LoadString(yaml, "--model " + m);
    node.Require<std::string>("type");
    BuildContext ctx;
    built.push_back(host.registry().Get<InteractionModel>(m, node.Child("type"))(node, ctx));
    node.CheckAllKeysUsed();
  }
  const HullGeometry none;
  std::ostringstream grid, cmp;
  grid << "model,ADX_L,ADY_L,YY1,YN1,YY2,YN2\n" << std::setprecision(10);
  // Force and moment on each ship, in units of 1e-5 (the tables' unit).
  std::vector<std::vector<std::array<double, 2>>> on_b(built.size());
  const long nx = static_cast<long>(nx_d);
  for (std::size_t k = 0; k < built.size(); ++k) {
    for (double y : dy) {
      for (long i = 0; i < nx; ++i) {
        const double x = dx_min + i * dx_step;
        VesselInfo a{nullptr, Kinematics{0, 0, 0, cdot1, 0, 0}};
        VesselInfo b{nullptr, Kinematics{x, y, 0, cdot2, 0, 0}};
        // Forces on both ships: ask for them by evaluating with apply_to as configured.
        const PairForces f = built[k]->Calc(0.0, a, b);
        grid << models[k] << "," << x << "," << y << "," << f.Ya * 1e5 << "," << f.Na * 1e5 << ","
             << f.Yb * 1e5 << "," << f.Nb * 1e5 << "\n";
        on_b[k].push_back({f.Yb * 1e5, f.Nb * 1e5});
      }
    }
  }
  // Differences of every model against the first, per DY curve.
  cmp << "model,reference_model,ADY_L,rms_dY,max_abs_dY,rms_dN,max_abs_dN\n" << std::setprecision(6);
  std::cout << "interaction: " << models.size() << " model(s), " << nx << " x " << dy.size() << " points\n";
  for (std::size_t k = 1; k < built.size(); ++k) {
    double tot_y = 0, tot_n = 0;
    for (std::size_t j = 0; j < dy.size(); ++j) {
      double sy = 0, sn = 0, my = 0, mn = 0;
      for (long i = 0; i < nx; ++i) {
        const auto& r0 = on_b[0][j * nx + i];
        const auto& r1 = on_b[k][j * nx + i];
        const double ey = r1[0] - r0[0], en = r1[1] - r0[1];
        sy += ey * ey;
        sn += en * en;
        my = std::max(my, std::fabs(ey));
        mn = std::max(mn, std::fabs(en));
      }
      tot_y += sy;
      tot_n += sn;
      cmp << models[k] << "," << models[0] << "," << dy[j] << "," << std::sqrt(sy / nx) << "," << my << ","
          << std::sqrt(sn / nx) << "," << mn << "\n";
    }
    const double n_all = static_cast<double>(nx * dy.size());
    std::cout << "  " << models[k] << " - " << models[0] << ": RMS difference on the control ship Y "
              << std::sqrt(tot_y / n_all) << "e-5, N " << std::sqrt(tot_n / n_all) << "e-5\n";
  }
  OutputDir dir(out);
  WriteFileAtomic(dir.File("interaction_grid.csv"), grid.str());
  WriteFileAtomic(dir.File("interaction_compare.csv"), cmp.str());
  dir.Keep();
  std::cout << "wrote " << out << "/interaction_grid.csv and " << out << "/interaction_compare.csv\n";
  return 0;
}
