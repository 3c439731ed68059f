// GuidanceLaw types for the standard definitive manoeuvres (IMO MSC.137(76), ITTC 7.5-04-02-01):
//   turning_circle  rudder to rudder_deg at start_T, held
//   zigzag          rudder to +delta, reversed whenever the heading change reaches the check
//                   angle, alternating, for a number of cycles; then amidships
//   pull_out        rudder to rudder_deg until the yaw rate is steady, then amidships
//   spiral          Dieudonne spiral: a stepped rudder sequence, dwell_T per step
// All laws are sampled (Update() once per period) and write one rudder command, or several:
// `command: rudder_deg` (the default) or `commands: [port_rudder_deg, stbd_rudder_deg]`.
// Every angle is relative to the trim rudder `trim_deg` (default 0), the rudder that holds
// the approach straight; before execute and "amidships" mean the trim rudder.
// Sign: Helmsman/thesis rudder, delta > 0 = left rudder = turn to PORT; `side: starboard`
// therefore commands negative delta. Heading change chi = s (psi - psi_execute), s = +1 for
// a starboard turn. See README.md beside this file.
#include <cmath>
#include <string>
#include <vector>

#include "helmsman/config.hpp"
#include "helmsman/plugin.hpp"
#include "helmsman/units.hpp"

namespace helmsman::manoeuvres {

namespace {

// +1: the ship turns to starboard (psi increases), -1: to port.
double SideSign(const ConfigNode& p) {
  return p.Choice("side", {"starboard", "port"}, "starboard") == "starboard" ? 1.0 : -1.0;
}

double Psi(const GuidanceContext& c) { return c.world.vessels[c.controlled].kin.psi; }
double YawRate(const GuidanceContext& c) { return c.world.vessels[c.controlled].kin.r; }

struct ManoeuvreMemory : RunMemory {
  bool executed = false;
  double psi0 = 0;           // heading at execute, rad
  double chi_deg = 0;        // heading change in the turn direction, deg
  double phase = 0;          // law-specific: 0 approach, 1.. manoeuvre phases
  double count = 0;          // law-specific counter (reversals, spiral step)
  double rudder_cmd = 0;     // the command written, deg
  double r_last = 0;         // pull_out: yaw rate at the last sample
  double steady_since = -1;  // pull_out: T since which the yaw rate has been steady
  double t_release = NAN;    // pull_out: T of the release to amidships
  double r_release = NAN;    // pull_out: yaw rate at the release
};

// Shared: execute detection and heading change.
void Track(const GuidanceContext& c, double start_T, double s, ManoeuvreMemory& m) {
  if (!m.executed && c.T >= start_T - 1e-9) {
    m.executed = true;
    m.psi0 = Psi(c);
  }
  m.chi_deg = m.executed ? s * (Psi(c) - m.psi0) * kRadToDeg : 0.0;
}

const std::vector<std::string> kBaseColumns = {"phase", "count", "heading_change_deg", "rudder_cmd_deg",
                                               "psi_execute_deg"};
void RecordBase(const ManoeuvreMemory& m, double* out) {
  out[0] = m.phase;
  out[1] = m.count;
  out[2] = m.chi_deg;
  out[3] = m.rudder_cmd;
  out[4] = m.psi0 * kRadToDeg;
}

// The rudder commands a law writes, and the trim they are relative to.
class RudderLaw : public GuidanceLaw {
 public:
  // Every manoeuvre law reads only the own heading and yaw rate (Psi, YawRate above).
  bool ReadsStatesOnly() const override { return true; }
  void Configure(const ConfigNode& p) {
    if (p.Has("command") && p.Has("commands"))
      p.Child("commands").Fail("give either 'command' or 'commands'", "not both");
    if (p.Has("commands")) {
      for (const auto& it : p.Child("commands").Items()) ports_.push_back({it.As<std::string>(), "deg"});
      if (ports_.empty()) p.Child("commands").Fail("must name at least one command", "e.g. [rudder_deg]");
    } else {
      ports_.push_back({p.Optional<std::string>("command", "rudder_deg"), "deg"});
    }
    trim_ = p.Number("trim_deg", 0.0, -90.0, 90.0);
  }
  std::vector<ChannelSpec> CommandsWritten() const override {
    std::vector<ChannelSpec> out;
    for (const auto& c : ports_) out.push_back(c.Spec());
    return out;
  }
  void Connect(const ChannelMap& m) override {
    for (auto& c : ports_) c.Connect(m);
  }

 protected:
  // Writes trim + value (deg) to every rudder command.
  void Write(Commands& out, double value) const {
    for (const auto& c : ports_) out[c.slot] = trim_ + value;
  }
  std::vector<CommandPort> ports_;
  double trim_ = 0;
};

class LawBase : public RudderLaw {
 public:
  std::unique_ptr<RunMemory> AllocateMemory() const override { return std::make_unique<ManoeuvreMemory>(); }
  Columns RecordColumns() const override { return {kBaseColumns}; }
  void Record(const RunMemory* mem, double* out) const override {
    RecordBase(*static_cast<const ManoeuvreMemory*>(mem), out);
  }
};

// ---------------------------------------------------------------------------------------
class TurningCircle : public LawBase {
 public:
  TurningCircle(double delta, double s, double start) : delta_(delta), s_(s), start_(start) {}
  void Update(const GuidanceContext& c, RunMemory* mem, Commands& out) const override {
    auto& m = *static_cast<ManoeuvreMemory*>(mem);
    Track(c, start_, s_, m);
    m.phase = m.executed ? 1 : 0;
    m.rudder_cmd = m.executed ? -s_ * delta_ : 0.0;
    Write(out, m.rudder_cmd);
  }

 private:
  double delta_, s_, start_;
};

// ---------------------------------------------------------------------------------------
// Zig-zag delta/psi: execute -s*delta at start_T (phase +1: turning in direction s). When
// dir*chi >= psi_check the rudder is reversed (count = number of reversals). After
// 2*cycles reversals the last rudder is held until the heading change reaches the check
// angle once more, then amidships (phase 2).
class Zigzag : public LawBase {
 public:
  Zigzag(double delta, double check, double s, double start, int cycles)
      : delta_(delta), check_(check), s_(s), start_(start), cycles_(cycles) {}
  void Update(const GuidanceContext& c, RunMemory* mem, Commands& out) const override {
    auto& m = *static_cast<ManoeuvreMemory*>(mem);
    Track(c, start_, s_, m);
    if (!m.executed) {
      m.phase = 0;
      m.rudder_cmd = 0;
    } else if (m.phase == 0) {
      m.phase = 1;  // dir = +1
      m.rudder_cmd = -s_ * delta_;
    } else if (m.phase == 1 || m.phase == -1) {
      const double dir = m.phase;
      if (dir * m.chi_deg >= check_) {
        if (m.count >= 2 * cycles_) {
          m.phase = 2;
          m.rudder_cmd = 0;
        } else {
          m.phase = -dir;
          m.count += 1;
          m.rudder_cmd = s_ * dir * delta_;  // reversed: -s * (-dir) * delta
        }
      }
    }
    Write(out, m.rudder_cmd);
  }

 private:
  double delta_, check_, s_, start_;
  int cycles_;
};

// ---------------------------------------------------------------------------------------
// Pull-out: rudder -s*delta from start_T; released to amidships once the yaw rate has been
// steady (|dr/dT| <= steady_tol * max(|r|, 1e-3)) for steady_window_T, not before
// min_hold_T after execute, and at the latest hold_T after execute.
class PullOut : public RudderLaw {
 public:
  PullOut(double delta, double s, double start, double min_hold, double hold, double tol, double window)
      : delta_(delta), s_(s), start_(start), min_hold_(min_hold), hold_(hold), tol_(tol), window_(window) {}
  std::unique_ptr<RunMemory> AllocateMemory() const override { return std::make_unique<ManoeuvreMemory>(); }
  void Update(const GuidanceContext& c, RunMemory* mem, Commands& out) const override {
    auto& m = *static_cast<ManoeuvreMemory*>(mem);
    const bool was = m.executed;
    Track(c, start_, s_, m);
    const double r = YawRate(c);
    if (!m.executed) {
      m.rudder_cmd = 0;
    } else if (m.phase <= 1) {
      m.phase = 1;
      m.rudder_cmd = -s_ * delta_;
      const double t_since = c.T - start_;
      if (was) {
        const double dt = c.T - m.count;  // count holds the T of the last sample
        const double drdT = dt > 0 ? (r - m.r_last) / dt : INFINITY;
        if (std::fabs(drdT) <= tol_ * std::max(std::fabs(r), 1e-3)) {
          if (m.steady_since < 0) m.steady_since = c.T;
        } else {
          m.steady_since = -1;
        }
      }
      const bool steady = m.steady_since >= 0 && c.T - m.steady_since >= window_ - 1e-9;
      if ((t_since >= min_hold_ - 1e-9 && steady) || t_since >= hold_ - 1e-9) {
        m.phase = 2;
        m.rudder_cmd = 0;
        m.t_release = c.T;
        m.r_release = r;
      }
    }
    m.r_last = r;
    m.count = c.T;
    Write(out, m.rudder_cmd);
  }
  Columns RecordColumns() const override {
    return {{"phase", "heading_change_deg", "rudder_cmd_deg", "T_release", "r_release"}};
  }
  void Record(const RunMemory* mem, double* out) const override {
    const auto& m = *static_cast<const ManoeuvreMemory*>(mem);
    out[0] = m.phase;
    out[1] = m.chi_deg;
    out[2] = m.rudder_cmd;
    out[3] = m.t_release;
    out[4] = m.r_release;
  }

 private:
  double delta_, s_, start_, min_hold_, hold_, tol_, window_;
};

// ---------------------------------------------------------------------------------------
// Spiral: steps_deg[k] (signed rudder commands, Helmsman sign: delta > 0 turns to port) for
// start_T + k dwell_T <= T < start_T + (k+1) dwell_T; then the last step is held.
class Spiral : public LawBase {
 public:
  Spiral(std::vector<double> steps, double dwell, double start)
      : steps_(std::move(steps)), dwell_(dwell), start_(start) {}
  void Update(const GuidanceContext& c, RunMemory* mem, Commands& out) const override {
    auto& m = *static_cast<ManoeuvreMemory*>(mem);
    Track(c, start_, 1.0, m);
    if (!m.executed) {
      m.rudder_cmd = 0;
    } else {
      long k = static_cast<long>(std::floor((c.T - start_) / dwell_ + 1e-9));
      if (k >= static_cast<long>(steps_.size())) {
        k = static_cast<long>(steps_.size()) - 1;
        m.phase = 2;
      } else {
        m.phase = 1;
      }
      m.count = static_cast<double>(k);
      m.rudder_cmd = steps_[static_cast<std::size_t>(k)];
    }
    Write(out, m.rudder_cmd);
  }

 private:
  std::vector<double> steps_;
  double dwell_, start_;
};

std::unique_ptr<GuidanceLaw> MakeTurning(const ConfigNode& p, const BuildContext&) {
  auto law = std::make_unique<TurningCircle>(p.Number("rudder_deg", 35.0, 0.0, 90.0), SideSign(p),
                                             p.Number("start_T", 2.0, 0.0, INFINITY));
  law->Configure(p);
  return law;
}

std::unique_ptr<GuidanceLaw> MakeZigzag(const ConfigNode& p, const BuildContext&) {
  const double delta = p.Number("rudder_deg", 10.0, 1e-6, 90.0);
  const double check = p.Number("heading_deg", delta, 1e-6, 180.0);
  const double cycles = p.Number("cycles", 2.0, 1.0, 1000.0);
  if (cycles != std::floor(cycles)) p.Child("cycles").Fail("must be a whole number", "1, 2, 3, ...");
  auto law = std::make_unique<Zigzag>(delta, check, SideSign(p), p.Number("start_T", 2.0, 0.0, INFINITY),
                                      static_cast<int>(cycles));
  law->Configure(p);
  return law;
}

std::unique_ptr<GuidanceLaw> MakePullOut(const ConfigNode& p, const BuildContext&) {
  const double min_hold = p.Number("min_hold_T", 10.0, 0.0, INFINITY);
  const double hold = p.Number("hold_T", 40.0, 0.0, INFINITY);
  if (hold < min_hold) p.Child("hold_T").Fail("must be >= min_hold_T", "");
  auto law = std::make_unique<PullOut>(
      p.Number("rudder_deg", 20.0, 0.0, 90.0), SideSign(p), p.Number("start_T", 2.0, 0.0, INFINITY), min_hold,
      hold, p.Number("steady_tol", 0.002, 0.0, 1.0), p.Number("steady_window_T", 2.0, 0.0, INFINITY));
  law->Configure(p);
  return law;
}

std::unique_ptr<GuidanceLaw> MakeSpiral(const ConfigNode& p, const BuildContext&) {
  std::vector<double> steps;
  ConfigNode sn = p.OptionalChild("steps_deg");
  if (sn.IsNull()) {
    // Dieudonne: from large port-turning rudder down to large starboard-turning rudder and back.
    const double half[] = {25, 20, 15, 10, 5, 3, 2, 1, 0.5, 0, -0.5, -1, -2, -3, -5, -10, -15, -20, -25};
    for (double d : half) steps.push_back(d);
    for (int i = static_cast<int>(sizeof(half) / sizeof(half[0])) - 2; i >= 0; --i) steps.push_back(half[i]);
  } else {
    for (const auto& it : sn.Items()) {
      const double d = it.As<double>();
      if (!std::isfinite(d) || std::fabs(d) > 90.0) it.Fail("must be a rudder angle in [-90, 90] deg", "");
      steps.push_back(d);
    }
    if (steps.empty()) sn.Fail("must list at least one rudder angle", "");
  }
  auto law = std::make_unique<Spiral>(steps, p.Number("dwell_T", 20.0, 1e-6, INFINITY),
                                      p.Number("start_T", 2.0, 0.0, INFINITY));
  law->Configure(p);
  return law;
}

}  // namespace

void Register(Registry& r) {
  r.Add<GuidanceLaw>("turning_circle", &MakeTurning, "turning circle: rudder to rudder_deg at start_T, held");
  r.Add<GuidanceLaw>("zigzag", &MakeZigzag, "zig-zag rudder_deg/heading_deg (Kempf), cycles, side");
  r.Add<GuidanceLaw>("pull_out", &MakePullOut, "pull-out: rudder until steady yaw rate, then amidships");
  r.Add<GuidanceLaw>("spiral", &MakeSpiral, "Dieudonne spiral: stepped rudder sequence, dwell_T per step");
}

}  // namespace helmsman::manoeuvres

HELMSMAN_PLUGIN("manoeuvres", "1.0.0", helmsman::manoeuvres::Register)
