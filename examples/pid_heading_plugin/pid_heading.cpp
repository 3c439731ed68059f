// GuidanceLaw `pid_heading`: a PID heading autopilot, the example of an out-of-tree
// Helmsman plugin (README.md beside this file).
//
//   e      = wrap180(psi_ref - psi)                              deg
//   I     += e * dt  (only while the rudder is not saturated)    deg s
//   u      = Kp * e + Ki_per_s * I - Kd_s * r                    deg  (r in deg/s)
//   rudder = clamp(-u, +-rudder_limit_deg)  -> Commands::rudder_deg
//
// The derivative acts on the measured yaw rate (no kick at a change of the reference).
// The minus sign: in Helmsman a positive rudder angle turns the ship to port (the heading
// decreases; hulls/mariner/README.md), so a positive heading error needs a negative rudder.
// Sampled law: Update() runs every period_T and the command is held in between.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "helmsman/config.hpp"
#include "helmsman/plugin.hpp"

namespace pid_heading {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadToDeg = 180.0 / kPi;

double Wrap180(double deg) {
  double d = std::fmod(deg + 180.0, 360.0);
  if (d < 0) d += 360.0;
  return d - 180.0;
}

struct Gains {
  double Kp = 0, Ki_per_s = 0, Kd_s = 0;
};

// One point of the heading schedule: psi_ref_deg from t_s on.
struct SchedulePoint {
  double t_s = 0, psi_ref_deg = 0;
};

// Per-run memory: the integrator, the last sample time, the tunable gains and diagnostics.
struct PidMemory : helmsman::RunMemory {
  Gains g;
  double integral_deg_s = 0;
  double last_t_s = std::numeric_limits<double>::quiet_NaN();
  double psi_ref_deg = 0, error_deg = 0, rudder_cmd_deg = 0;
  bool saturated = false;
};

class PidHeading : public helmsman::GuidanceLaw {
 public:
  struct Params {
    std::vector<SchedulePoint> schedule;  // sorted by t_s; at least one point
    Gains gains;
    double rudder_limit_deg = 30;
    double time_scale_s = 1;  // seconds per unit T
    helmsman::CommandPort rudder{"rudder_deg", "deg"};
  };
  explicit PidHeading(Params p) : p_(std::move(p)) {}
  // The rudder command it writes (`command:`, default rudder_deg), resolved at load.
  std::vector<helmsman::ChannelSpec> CommandsWritten() const override { return {p_.rudder.Spec()}; }
  void Connect(const helmsman::ChannelMap& m) override { p_.rudder.Connect(m); }

  std::unique_ptr<helmsman::RunMemory> AllocateMemory() const override {
    auto m = std::make_unique<PidMemory>();
    m->g = p_.gains;
    m->psi_ref_deg = p_.schedule.front().psi_ref_deg;
    return m;
  }

  void Update(const helmsman::GuidanceContext& c, helmsman::RunMemory* mem,
              helmsman::Commands& out) const override {
    auto* m = static_cast<PidMemory*>(mem);
    const helmsman::Kinematics& k = c.world.vessels.at(c.controlled).kin;
    const double t_s = c.T * p_.time_scale_s;
    const double dt_s = std::isnan(m->last_t_s) ? 0.0 : t_s - m->last_t_s;
    m->last_t_s = t_s;

    m->psi_ref_deg = Reference(t_s);
    const double e = Wrap180(m->psi_ref_deg - k.psi * kRadToDeg);
    const double r_deg_s = k.r * kRadToDeg / p_.time_scale_s;  // r is dpsi/dT, rad per T
    // Conditional integration (anti-windup): hold the integral while the last command was
    // saturated in the direction the error would push it further.
    if (!(m->saturated && (m->rudder_cmd_deg < 0) == (e > 0))) m->integral_deg_s += e * dt_s;
    const double u = m->g.Kp * e + m->g.Ki_per_s * m->integral_deg_s - m->g.Kd_s * r_deg_s;
    const double cmd = std::clamp(-u, -p_.rudder_limit_deg, p_.rudder_limit_deg);
    m->saturated = std::fabs(-u) > p_.rudder_limit_deg;
    m->error_deg = e;
    m->rudder_cmd_deg = cmd;
    out[p_.rudder.slot] = cmd;
  }

  helmsman::Columns RecordColumns() const override {
    return {{"psi_ref_deg", "error_deg", "integral_deg_s", "rudder_cmd_deg"}};
  }
  void Record(const helmsman::RunMemory* mem, double* out) const override {
    const auto* m = static_cast<const PidMemory*>(mem);
    out[0] = m->psi_ref_deg;
    out[1] = m->error_deg;
    out[2] = m->integral_deg_s;
    out[3] = m->rudder_cmd_deg;
  }

  // The gains can be changed per run (e.g. by `helmsman optimize`).
  std::vector<std::string> Tunables() const override { return {"Kp", "Ki_per_s", "Kd_s"}; }
  bool SetTunable(helmsman::RunMemory* mem, const std::string& name, double v) const override {
    auto* m = static_cast<PidMemory*>(mem);
    if (name == "Kp")
      m->g.Kp = v;
    else if (name == "Ki_per_s")
      m->g.Ki_per_s = v;
    else if (name == "Kd_s")
      m->g.Kd_s = v;
    else
      return false;
    return true;
  }

 private:
  double Reference(double t_s) const {
    double ref = p_.schedule.front().psi_ref_deg;
    for (const auto& pt : p_.schedule)
      if (t_s >= pt.t_s) ref = pt.psi_ref_deg;
    return ref;
  }
  Params p_;
};

// YAML (besides type, vessel, period_T, id which the framework reads):
//   psi_ref_deg: 20                     a constant reference heading, deg; or
//   heading_schedule:                   a piecewise-constant reference
//     - {t_s: 0,   psi_ref_deg: 20}
//     - {t_s: 400, psi_ref_deg: -10}
//   Kp: 2.0          deg rudder per deg heading error
//   Ki_per_s: 0.0005 deg rudder per (deg s) of integrated error
//   Kd_s: 50.0       deg rudder per (deg/s) of yaw rate
//   rudder_limit_deg: 20   (default 30)
std::unique_ptr<helmsman::GuidanceLaw> Make(const helmsman::ConfigNode& c,
                                            const helmsman::BuildContext& ctx) {
  PidHeading::Params p;
  const bool has_const = c.Has("psi_ref_deg"), has_sched = c.Has("heading_schedule");
  if (has_const == has_sched)
    c.Fail("give exactly one of 'psi_ref_deg' and 'heading_schedule'",
           "psi_ref_deg: DEG, or heading_schedule: [{t_s: S, psi_ref_deg: DEG}, ...]");
  if (has_const) {
    p.schedule.push_back({0.0, c.Number("psi_ref_deg", -360.0, 360.0)});
  } else {
    const helmsman::ConfigNode s = c.Child("heading_schedule");
    for (const auto& item : s.Items()) {
      SchedulePoint pt{item.Number("t_s", -1e12, 1e12), item.Number("psi_ref_deg", -360.0, 360.0)};
      if (!p.schedule.empty() && pt.t_s <= p.schedule.back().t_s)
        item.Child("t_s").Fail("must be later than the previous point's t_s", "");
      p.schedule.push_back(pt);
    }
    if (p.schedule.empty()) s.Fail("is empty", "at least one {t_s, psi_ref_deg} point");
  }
  p.gains.Kp = c.Number("Kp", 0.0, 1e3);
  p.gains.Ki_per_s = c.Number("Ki_per_s", 0.0, 0.0, 1e3);
  p.gains.Kd_s = c.Number("Kd_s", 0.0, 0.0, 1e5);
  p.rudder_limit_deg = c.Number("rudder_limit_deg", 30.0, 0.0, 90.0);
  if (!(ctx.time_scale_s > 0)) c.Fail("the scenario has no time scale (seconds per unit T)", "");
  p.time_scale_s = ctx.time_scale_s;
  p.rudder.name = c.Optional<std::string>("command", p.rudder.name);
  return std::make_unique<PidHeading>(std::move(p));
}

void Register(helmsman::Registry& r) {
  r.Add<helmsman::GuidanceLaw>("pid_heading", &Make, "PID heading autopilot (out-of-tree example plugin)");
}

}  // namespace pid_heading

HELMSMAN_PLUGIN("pid_heading", "1.0.0", pid_heading::Register)
