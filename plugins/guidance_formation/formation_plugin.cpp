// GuidanceLaw `formation_station`: keeps the controlled ship on a station relative to a
// guide ship from own-ship sensing only (a range_bearing sensor targeting the guide, own
// heading, yaw rate and speed). Kernel: formation_station.hpp; decisions: README.md.
#include <algorithm>
#include <cmath>
#include <string>

#include "formation_station.hpp"
#include "helmsman/config.hpp"
#include "helmsman/errors.hpp"
#include "helmsman/plugin.hpp"

namespace helmsman::formation {
namespace {

struct Memory : RunMemory {
  Params p;  // per-run copy (tunables)
  State s;
};

// name -> member of Params, for the tunables.
struct TunableDef {
  const char* name;
  double Params::*field;
};
const TunableDef kTunables[] = {
    {"cross_gain", &Params::cross_gain},
    {"max_correction_deg", &Params::max_correction_deg},
    {"guide_rate_ff", &Params::guide_rate_ff},
    {"heading_gain", &Params::heading_gain},
    {"rate_gain", &Params::rate_gain},
    {"rudder_limit_deg", &Params::rudder_limit_deg},
    {"nominal_speed", &Params::nominal_speed},
    {"along_gain", &Params::along_gain},
    {"along_rate_gain", &Params::along_rate_gain},
    {"dead_zone_L", &Params::dead_zone_L},
    {"min_speed", &Params::min_speed},
    {"max_speed", &Params::max_speed},
    {"along_L", &Params::along_L},
    {"across_L", &Params::across_L},
};

class FormationStation : public GuidanceLaw {
 public:
  FormationStation(Params p, std::string sensor, std::string guide_name, CommandPort rudder,
                   CommandPort speed)
      : p_(p),
        sensor_(std::move(sensor)),
        guide_(std::move(guide_name)),
        rudder_(std::move(rudder)),
        speed_(std::move(speed)) {}
  std::vector<ChannelSpec> CommandsWritten() const override { return {rudder_.Spec(), speed_.Spec()}; }
  void Connect(const ChannelMap& m) override {
    rudder_.Connect(m);
    speed_.Connect(m);
  }

  std::unique_ptr<RunMemory> AllocateMemory() const override {
    auto m = std::make_unique<Memory>();
    m->p = p_;
    return m;
  }

  void Update(const GuidanceContext& c, RunMemory* mem, Commands& out) const override {
    auto* m = static_cast<Memory*>(mem);
    const std::string pre = sensor_ + ".";
    Rb rb;
    rb.R1 = c.measurements[Channel(c, pre + "R1")];
    rb.BB1 = c.measurements[Channel(c, pre + "BB1")];
    rb.R2 = c.measurements[Channel(c, pre + "R2")];
    rb.BB2 = c.measurements[Channel(c, pre + "BB2")];
    const Kinematics& k = c.world.vessels[c.controlled].kin;  // own ship only
    Step(m->p, c.T, rb, Own{k.psi, k.r, k.u}, m->s);
    out[rudder_.slot] = m->s.rudder_cmd;
    out[speed_.slot] = m->s.speed_cmd;
  }

  Columns RecordColumns() const override {
    return {{"along_L", "across_L", "along_err_L", "cross_err_L", "psi_guide_est_deg", "psi_des_deg",
             "rudder_cmd_deg", "speed_cmd"}};
  }
  void Record(const RunMemory* mem, double* out) const override {
    const auto* m = static_cast<const Memory*>(mem);
    const State& s = m->s;
    out[0] = s.along;
    out[1] = s.across;
    out[2] = s.e_along;
    out[3] = s.e_cross;
    out[4] = s.psi_guide * kRadToDeg;
    out[5] = s.psi_des * kRadToDeg;
    out[6] = s.rudder_cmd;
    out[7] = s.speed_cmd;
  }

  std::vector<std::string> Tunables() const override {
    std::vector<std::string> v;
    for (const auto& t : kTunables) v.push_back(t.name);
    return v;
  }
  bool SetTunable(RunMemory* mem, const std::string& name, double v) const override {
    for (const auto& t : kTunables)
      if (name == t.name) {
        static_cast<Memory*>(mem)->p.*(t.field) = v;
        return true;
      }
    return false;
  }

 private:
  std::size_t Channel(const GuidanceContext& c, const std::string& name) const {
    for (std::size_t i = 0; i < c.channels.size(); ++i)
      if (c.channels[i] == name) return i;
    std::string known;
    for (const auto& ch : c.channels) known += (known.empty() ? "" : ", ") + ch;
    throw ConfigError(
        "guidance formation_station (vessel '" + c.world.names[c.controlled] + "', guide '" + guide_ +
        "'): needs the channel '" + name + "' of a range_bearing sensor with id '" + sensor_ +
        "' targeting the guide; the vessel's channels are: " + (known.empty() ? "(none)" : known));
  }
  Params p_;
  std::string sensor_, guide_;
  CommandPort rudder_, speed_;
};

std::unique_ptr<GuidanceLaw> Make(const ConfigNode& c, const BuildContext& ctx) {
  Params p;
  // guide: documentation and messages; the geometry comes from the sensor, which must
  // target this vessel (checked against the sensor's `target:` by the scenario author).
  const std::string guide = c.Require<std::string>("guide");
  bool found = false;
  for (const auto& n : ctx.vessel_names) found = found || n == guide;
  if (!found) c.Child("guide").Fail("no vessel named '" + guide + "'", "name the guide ship");
  if (guide == ctx.vessel)
    c.Child("guide").Fail("the guide must be another vessel than '" + ctx.vessel + "'", "");
  const std::string sensor = c.Optional<std::string>("sensor", "range_bearing");
  // The four channels Channel() looks up must exist on the vessel: a configuration error at
  // load (at 'sensor:' when given), not at the first sample.
  if (ctx.sensor_channels) {
    const auto& have = *ctx.sensor_channels;
    for (const char* ch : {"R1", "BB1", "R2", "BB2"}) {
      const std::string name = sensor + "." + ch;
      if (std::find(have.begin(), have.end(), name) != have.end()) continue;
      std::string known;
      for (const auto& k : have) known += (known.empty() ? "" : ", ") + k;
      const ConfigNode at = c.Has("sensor") ? c.Child("sensor") : c;
      at.Fail("vessel '" + ctx.vessel + "' has no sensor channel '" + name + "'",
              "give it a range_bearing sensor with id '" + sensor + "' targeting the guide '" + guide +
                  "', or set 'sensor:' to its id (the vessel's channels: " +
                  (known.empty() ? std::string("none") : known) + ")");
    }
  }
  // station: along/across offsets, or bearing/distance (not both)
  ConfigNode st = c.Child("station");
  const bool xy = st.Has("along_L") || st.Has("across_L");
  const bool polar = st.Has("bearing_deg") || st.Has("distance_L");
  if (xy == polar)
    st.Fail(xy ? "give either along_L/across_L or bearing_deg/distance_L, not both" : "no station given",
            "along_L (+ ahead of the guide), across_L (+ to its starboard) in guide lengths, or bearing_deg "
            "(relative to the guide's bow, + to starboard) and distance_L");
  if (xy) {
    p.along_L = st.Number("along_L", 0.0, -100.0, 100.0);
    p.across_L = st.Number("across_L", 0.0, -100.0, 100.0);
  } else {
    const double b = st.Number("bearing_deg", -360.0, 360.0) * kDegToRad;
    const double d = st.Number("distance_L", 0.0, 100.0);
    p.along_L = d * std::cos(b);
    p.across_L = d * std::sin(b);
  }
  if (std::hypot(p.along_L, p.across_L) < 0.1)
    st.Fail("the station is within 0.1 L of the guide's centre", "keep the ships apart");
  p.sensor_spacing_L = c.Number("sensor_spacing_L", 1.0, 1e-6, 100.0);
  p.target_spacing_L = c.Number("target_spacing_L", p.sensor_spacing_L, 1e-6, 100.0);
  ConfigNode h = c.OptionalChild("heading");
  p.cross_gain = h.Number("cross_gain", p.cross_gain, 0.0, 100.0);
  p.max_correction_deg = h.Number("max_correction_deg", p.max_correction_deg, 0.0, 90.0);
  p.guide_rate_ff = h.Number("guide_rate_ff", p.guide_rate_ff, 0.0, 2.0);
  p.guide_rate_tau_T = h.Number("guide_rate_tau_T", p.guide_rate_tau_T, 0.0, 100.0);
  p.heading_gain = h.Number("heading_gain", p.heading_gain, 0.0, 1000.0);
  p.rate_gain = h.Number("rate_gain", p.rate_gain, 0.0, 1000.0);
  p.rudder_limit_deg = h.Number("rudder_limit_deg", p.rudder_limit_deg, 0.0, 90.0);
  ConfigNode s = c.OptionalChild("speed");
  p.nominal_speed = s.Number("nominal_speed", p.nominal_speed, 0.0, 10.0);
  p.along_gain = s.Number("along_gain", p.along_gain, 0.0, 100.0);
  p.along_rate_gain = s.Number("along_rate_gain", p.along_rate_gain, 0.0, 100.0);
  p.along_rate_tau_T = s.Number("along_rate_tau_T", p.along_rate_tau_T, 0.0, 100.0);
  p.dead_zone_L = s.Number("dead_zone_L", p.dead_zone_L, 0.0, 10.0);
  p.min_speed = s.Number("min_speed", p.min_speed, 0.0, 10.0);
  p.max_speed = s.Number("max_speed", p.max_speed, 0.0, 10.0);
  if (p.min_speed > p.max_speed) s.Child("min_speed").Fail("exceeds max_speed", "min_speed <= max_speed");
  CommandPort rudder{c.Optional<std::string>("rudder_command", "rudder_deg"), "deg"};
  CommandPort speed{c.Optional<std::string>("speed_command", "speed"), "u1"};
  return std::make_unique<FormationStation>(p, sensor, guide, rudder, speed);
}

void Register(Registry& r) {
  r.Add<GuidanceLaw>("formation_station", &Make,
                     "station keeping on a guide ship from own range/bearing sensing (heading + speed)");
}

}  // namespace
}  // namespace helmsman::formation

HELMSMAN_PLUGIN("guidance_formation", "1.0.0", helmsman::formation::Register)
