// GuidanceLaw `heading_pid`: a heading autopilot that drives any number of rudder commands
// and, optionally, a thruster command, all named by configuration:
//   e = wrap(psi_ref - psi)                         (deg; psi_ref from a schedule)
//   delta = -LIMIT(+-limit, Kp e + Ki int e dt - Kd r)  -> every command in `rudder_commands`
//   thrust = LIMIT(+-100, K_thr e)                  -> `thruster_command` (if given)
// Helmsman sign: positive rudder turns to port, so a heading error to starboard (e > 0) gives
// negative rudder; positive thrust pushes the bow to starboard. Sampled every period_T.
// See README.md beside this file.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "helmsman/config.hpp"
#include "helmsman/plugin.hpp"
#include "helmsman/units.hpp"

namespace helmsman::heading_pid {
namespace {

struct Point {
  double t_s, psi_deg;
};

struct Memory : RunMemory {
  double integral = 0, last_t = NAN, psi_ref = 0, error = 0, rudder = 0, thrust = 0;
};

double Wrap180(double a) {
  a = std::fmod(a + 180.0, 360.0);
  return (a < 0 ? a + 360.0 : a) - 180.0;
}

class HeadingPid : public GuidanceLaw {
 public:
  struct Params {
    std::vector<Point> schedule;
    double Kp = 1, Ki_per_s = 0, Kd_s = 0, limit_deg = 35, K_thruster = 0, time_scale_s = 1;
    std::vector<CommandPort> rudders;
    CommandPort thruster;  // name "" = none
  };
  explicit HeadingPid(Params p) : p_(std::move(p)) {}
  std::vector<ChannelSpec> CommandsWritten() const override {
    std::vector<ChannelSpec> out;
    for (const auto& r : p_.rudders) out.push_back(r.Spec());
    if (!p_.thruster.name.empty()) out.push_back(p_.thruster.Spec());
    return out;
  }
  void Connect(const ChannelMap& m) override {
    for (auto& r : p_.rudders) r.Connect(m);
    if (!p_.thruster.name.empty()) p_.thruster.Connect(m);
  }
  std::unique_ptr<RunMemory> AllocateMemory() const override { return std::make_unique<Memory>(); }
  double Reference(double t_s) const {
    double ref = p_.schedule.front().psi_deg;
    for (const auto& pt : p_.schedule)
      if (t_s >= pt.t_s) ref = pt.psi_deg;
    return ref;
  }
  // Update(): the own heading and yaw rate only.
  bool ReadsStatesOnly() const override { return true; }
  void Update(const GuidanceContext& c, RunMemory* mem, Commands& out) const override {
    auto& m = *static_cast<Memory*>(mem);
    const Kinematics& k = c.world.vessels[c.controlled].kin;
    const double t_s = c.T * p_.time_scale_s;
    const double dt = std::isnan(m.last_t) ? 0.0 : t_s - m.last_t;
    m.last_t = t_s;
    m.psi_ref = Reference(t_s);
    m.error = Wrap180(m.psi_ref - k.psi * kRadToDeg);
    const double r_deg_s = k.r * kRadToDeg / p_.time_scale_s;
    const double u = p_.Kp * m.error + p_.Ki_per_s * m.integral - p_.Kd_s * r_deg_s;
    if (std::fabs(u) < p_.limit_deg) m.integral += m.error * dt;  // no wind-up while saturated
    m.rudder = -Limit(-p_.limit_deg, p_.limit_deg, u);
    for (const auto& r : p_.rudders) out[r.slot] = m.rudder;
    m.thrust = Limit(-100.0, 100.0, p_.K_thruster * m.error);
    if (!p_.thruster.name.empty()) out[p_.thruster.slot] = m.thrust;
  }
  Columns RecordColumns() const override {
    return {{"psi_ref_deg", "error_deg", "rudder_cmd_deg", "thruster_cmd_percent"}};
  }
  void Record(const RunMemory* mem, double* out) const override {
    const auto& m = *static_cast<const Memory*>(mem);
    out[0] = m.psi_ref;
    out[1] = m.error;
    out[2] = m.rudder;
    out[3] = m.thrust;
  }

 private:
  Params p_;
};

std::unique_ptr<GuidanceLaw> Make(const ConfigNode& c, const BuildContext& ctx) {
  HeadingPid::Params p;
  ConfigNode s = c.Child("schedule");
  for (const auto& it : s.Items()) {
    Point pt{it.Number("t_s", 0.0, 0.0, 1e9), it.Number("psi_ref_deg", -360.0, 360.0)};
    if (!p.schedule.empty() && pt.t_s <= p.schedule.back().t_s)
      it.Child("t_s").Fail("must be later than the previous point's t_s", "list the points in time order");
    p.schedule.push_back(pt);
  }
  if (p.schedule.empty()) s.Fail("is empty", "at least one {t_s, psi_ref_deg} point");
  p.Kp = c.Number("Kp", 1.0, 0.0, 1e3);
  p.Ki_per_s = c.Number("Ki_per_s", 0.0, 0.0, 1e3);
  p.Kd_s = c.Number("Kd_s", 0.0, 0.0, 1e5);
  p.limit_deg = c.Number("rudder_limit_deg", 35.0, 0.0, 90.0);
  p.time_scale_s = ctx.time_scale_s;
  if (c.Has("rudder_commands")) {
    for (const auto& it : c.Child("rudder_commands").Items())
      p.rudders.push_back({it.As<std::string>(), "deg"});
  } else {
    p.rudders.push_back({"rudder_deg", "deg"});
  }
  if (c.Has("thruster_command")) {
    p.thruster = {c.Require<std::string>("thruster_command"), "%"};
    p.K_thruster = c.Number("thruster_gain_percent_per_deg", 10.0, 0.0, 1e4);
  } else if (c.Has("thruster_gain_percent_per_deg")) {
    c.Child("thruster_gain_percent_per_deg")
        .Fail("given without a thruster_command", "name the thruster's command");
  }
  return std::make_unique<HeadingPid>(p);
}

void Register(Registry& r) {
  r.Add<GuidanceLaw>(
      "heading_pid", &Make,
      "heading autopilot (PID) driving named rudder commands and an optional thruster command");
}

}  // namespace
}  // namespace helmsman::heading_pid

HELMSMAN_PLUGIN("guidance_heading_pid", "1.0.0", helmsman::heading_pid::Register)
