// helmsman manoeuvre as a function (app/manoeuvre.hpp).
#include "app/manoeuvre.hpp"

#include <boost/filesystem.hpp>

#include <cmath>
#include <cstdlib>

#include "helmsman/output.hpp"

namespace fs = boost::filesystem;

namespace helmsman::app {

ManoeuvreResult Manoeuvre(const ManoeuvreOptions& o, PluginHost& host) {
  const std::vector<std::string>& types = o.types.empty() ? manoeuvre::ManoeuvreTypes() : o.types;
  ManoeuvreResult res;
  res.out = o.out.empty() ? "out/manoeuvre/" + fs::path(o.hull).stem().string() : o.out;
  res.hull = manoeuvre::ProbeHull(host, o.hull, o.trimmed, o.propeller_speed);
  const manoeuvre::HullInfo& h = res.hull;
  if (std::isfinite(o.propeller_speed) && h.approach.command.empty())
    throw OptionError("--propeller-speed: hull " + o.hull +
                      " has no approach command (equipment.approach_command)");
  OutputDir outdir(res.out);  // removed again if no manoeuvre completes
  outdir.Create();
  std::vector<std::string> figures;
  // (type, side, directory): with side both, the turning circle and the zig-zags run to
  // starboard (in <type>/) and to port (in <type>_port/); pull-out runs both sides anyway.
  struct Job {
    std::string type, side, name;
  };
  std::vector<Job> jobs;
  for (const auto& t : types) {
    const bool sided = t != "pull_out" && t != "spiral";
    if (o.side == "both" && sided) {
      jobs.push_back({t, "starboard", t});
      jobs.push_back({t, "port", t + "_port"});
    } else {
      jobs.push_back({t, o.side == "both" ? "starboard" : o.side, t});
    }
  }
  res.runs.reserve(jobs.size());  // the progress holds pointers into it
  for (const auto& job : jobs) {
    const std::string dir = (fs::path(res.out) / job.name).string();
    res.runs.push_back(
        manoeuvre::RunManoeuvre(host, h, job.type, o.dt_T, dir, job.side, manoeuvre::kNaN, o.sample_T));
    res.dirs.push_back(dir);
    for (const auto& c : res.runs.back().imo) res.imo_failed += c.pass ? 0 : 1;
    ManoeuvreProgress p;
    p.hull = &h;
    p.run = &res.runs.back();
    p.name = job.name;
    p.dir = dir;
    if (o.progress) o.progress(p);
    if (!o.plot_script.empty() && fs::exists(o.plot_script)) {
      const std::string cmd = "'" + o.plot_script + "' '" + dir + "' > '" + dir + "/plot.log' 2>&1";
      if (std::system(cmd.c_str()) != 0) {
        p.kind = ManoeuvreProgress::kPlotFailed;
        if (o.progress) o.progress(p);
      } else {
        for (const char* f : {"geographic.png", "yaw.png", "rudder.png", "speed.png"})
          if (fs::exists(fs::path(dir) / f)) figures.push_back(job.name + "/" + f);
      }
    }
  }
  res.report = outdir.File("report.md");
  WriteFileAtomic(res.report, manoeuvre::ReportMarkdown(h, res.runs, o.dt_T, figures));
  outdir.Keep();
  return res;
}

}  // namespace helmsman::app
