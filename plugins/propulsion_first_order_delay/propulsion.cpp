// Propulsion plant of Uhrin (1976) ch. II.C (seed lines 426-476): a first-order lag with
// a transport delay, from commanded speed (demand) to ship speed. Programs #3 and #8-#10
// (seed lines 6305-6330, 7173-7226). See README.md beside this file.
//
//   e      = demand - base                       (the part that goes through the delay)
//   SPDIN  = K * (e(T - P) + base)               (for T <= startup: e(T), SPINIT)
//   u'     = G * LUC * (SPDIN - u_eff)           (SPDERR*LUC integrated; u in units of u1)
//
// command_form "speed" (P#8-#10): demand = SPDDES/K and base = SPD01/K, so SPDIN is the
// delayed speed command itself (K cancels). command_form "demand" (P#3): demand = the
// command and base = base_demand; K scales it (UF/A = 21.73/22.0).
//
// Also here: constant_speed (the reference ship held at a fixed speed) and direct_speed
// (the speed equals its command, no dynamics).
#include <cmath>
#include <deque>

#include "helmsman/config.hpp"
#include "helmsman/plugin.hpp"
#include "hull_signals.hpp"  // plugins/linear_3dof: the signals this plant writes

namespace helmsman::propulsion {

struct DelayLine : RunMemory {
  std::deque<std::pair<double, double>> hist;  // (T, e) after each accepted step
};

// Channels: the speed command `speed` (units of u1, unset = NaN) and the thesis hulls'
// propulsion shortcut (plugins/linear_3dof/hull_signals.hpp): these plants set the surge
// speed directly.
constexpr const char* kSpeedCommand = "speed";
ChannelSpec SpeedCommand() { return {kSpeedCommand, "u1", std::nan("")}; }

class SpeedPlant : public Actuator {
 public:
  // Every plant's Outputs() is one SetSpeed() call, which assigns both signals.
  bool AssignsSignals() const override { return true; }

 protected:
  static std::vector<ChannelSpec> SpeedSignals() {
    return {{ThesisHullSignals::kSpeedSet, "1", 0.0}, {ThesisHullSignals::kSpeedU, "u1", 0.0}};
  }
  void ConnectSpeed(const ChannelMap& m) {
    set_ = m.Signal(ThesisHullSignals::kSpeedSet);
    u_ = m.Signal(ThesisHullSignals::kSpeedU);
  }
  void SetSpeed(VesselSignals& s, double u) const {
    s[set_] = 1.0;
    s[u_] = u;
  }
  std::size_t set_ = 0, u_ = 0;
};

class FirstOrderDelay : public SpeedPlant {
 public:
  struct Params {
    double K, G_per_T, delay_T, startup_T, base, initial_u;
    bool speed_form;
  };
  explicit FirstOrderDelay(Params p) : p_(p) {}

  std::vector<StateSpec> States() const override { return {{"speed", p_.initial_u, "u1"}}; }
  std::vector<ChannelSpec> CommandsRead() const override { return {SpeedCommand()}; }
  std::vector<ChannelSpec> SignalsWritten() const override { return SpeedSignals(); }
  void Connect(const ChannelMap& m) override {
    cmd_ = m.Command(kSpeedCommand);
    ConnectSpeed(m);
  }
  std::unique_ptr<RunMemory> AllocateMemory() const override { return std::make_unique<DelayLine>(); }

  void Outputs(const ActuatorIO& io, VesselSignals& s) const override { SetSpeed(s, io.x[0]); }

  // Demand minus base at time T, from the current command.
  double Excess(const Commands& c) const {
    const double cmd = std::isnan(c[cmd_]) ? (p_.speed_form ? p_.initial_u : p_.base) : c[cmd_];
    const double demand = p_.speed_form ? cmd / p_.K : cmd;
    return demand - p_.base;
  }

  double Delayed(const ActuatorIO& io) const {
    auto* m = static_cast<DelayLine*>(io.memory);
    const double now = Excess(io.cmd);
    if (io.T <= p_.startup_T || p_.delay_T <= 0) return now;  // SPINIT: undelayed at start-up
    if (m->hist.empty()) return now;
    const double q = io.T - p_.delay_T;
    const auto& h = m->hist;
    if (q <= h.front().first) return h.front().second;  // buffer preset with the first input
    if (q >= h.back().first) {                          // delay shorter than the step
      const double t0 = h.back().first, e0 = h.back().second;
      return io.T > t0 ? e0 + (now - e0) * (q - t0) / (io.T - t0) : now;
    }
    // linear interpolation in the time-stamped history
    std::size_t lo = 0, hi = h.size() - 1;
    while (hi - lo > 1) {
      std::size_t mid = (lo + hi) / 2;
      (h[mid].first <= q ? lo : hi) = mid;
    }
    const double w = (q - h[lo].first) / (h[hi].first - h[lo].first);
    return h[lo].second + w * (h[hi].second - h[lo].second);
  }

  double Spdin(const ActuatorIO& io) const { return p_.K * (Delayed(io) + p_.base); }

  void Derivatives(const ActuatorIO& io, const VesselSignals&, double* dx) const override {
    auto* m = static_cast<DelayLine*>(io.memory);
    if (m->hist.empty()) m->hist.emplace_back(io.T, Excess(io.cmd));
    dx[0] = p_.G_per_T * (Spdin(io) - io.kin.u);
  }

  void EndStep(const ActuatorIO& io) const override {
    auto* m = static_cast<DelayLine*>(io.memory);
    m->hist.emplace_back(io.T, Excess(io.cmd));
    // keep what the delay can still reach (plus a margin of a few samples)
    while (m->hist.size() > 4 && m->hist[2].first < io.T - p_.delay_T) m->hist.pop_front();
  }

  Columns RecordColumns() const override { return {{"spdin", "demand_excess"}}; }
  void Record(const ActuatorIO& io, double* out) const override {
    out[0] = static_cast<DelayLine*>(io.memory)->hist.empty() ? p_.K * (Excess(io.cmd) + p_.base) : Spdin(io);
    out[1] = Excess(io.cmd);
  }

 private:
  Params p_;
  std::size_t cmd_ = 0;
};

std::unique_ptr<Actuator> MakeFirstOrderDelay(const ConfigNode& c, const BuildContext& ctx) {
  FirstOrderDelay::Params p{};
  p.K =
      c.Number("K", 21.73 / 22.0, 1e-6, 1e6);  // K = UF/A = 21.73/22.0 as coded (seed 6309-6315); text 0.9877
  p.G_per_T = c.Number("G_per_s", 0.092, 1e-9, 1e6) * ctx.time_scale_s;  // seed 472-476
  p.delay_T = c.Number("delay_s", 4.88, 0.0, 1e6) / ctx.time_scale_s;    // T = 4.88 s
  const std::string form = c.Choice("command_form", {"speed", "demand"}, "speed");
  p.speed_form = form == "speed";
  p.initial_u = c.Number("initial_u", ctx.initial_u, -10, 10);
  if (p.speed_form) {
    // SPDDER = SPD01/K: the reference speed (P#8-#10), default the initial speed command.
    p.base = c.Number("base_speed", ctx.initial_u, -10, 10) / p.K;
  } else {
    p.base = c.Number("base_demand", -10, 10);  // P#3: SPDDER = 20.25 kt
  }
  // SPINIT switch: undelayed for T <= startup (P#8-#10: T 0.5; P#3: TIME 9 s, seed 6327, 5075-5080)
  if (c.Has("startup_s") && c.Has("startup_T"))
    c.Child("startup_s").Fail("give startup_T or startup_s", "not both");
  p.startup_T = c.Has("startup_s") ? c.Number("startup_s", 0, 1e6) / ctx.time_scale_s
                                   : c.Number("startup_T", 0.5, 0.0, 1e6);
  return std::make_unique<FirstOrderDelay>(p);
}

// The reference ship at constant speed: u = speed (default its initial speed).
class ConstantSpeed : public SpeedPlant {
 public:
  explicit ConstantSpeed(double u) : speed_(u) {}
  std::vector<ChannelSpec> SignalsWritten() const override { return SpeedSignals(); }
  void Connect(const ChannelMap& m) override { ConnectSpeed(m); }
  void Outputs(const ActuatorIO&, VesselSignals& s) const override { SetSpeed(s, speed_); }

 private:
  double speed_;
};

std::unique_ptr<Actuator> MakeConstantSpeed(const ConfigNode& c, const BuildContext& ctx) {
  return std::make_unique<ConstantSpeed>(c.Number("speed", ctx.initial_u, -10, 10));
}

// The speed follows its command with no dynamics: the thesis's CDOT2 = SPDCTR(ADX, U01, U02)
// in FEA/FEB and Programs #5-#7 (seed lines 3125, 6496, 6735, 6981). Without a command
// (no speed guidance), the initial speed is held.
class DirectSpeed : public SpeedPlant {
 public:
  explicit DirectSpeed(double u0) : u0_(u0) {}
  std::vector<ChannelSpec> CommandsRead() const override { return {SpeedCommand()}; }
  std::vector<ChannelSpec> SignalsWritten() const override { return SpeedSignals(); }
  void Connect(const ChannelMap& m) override {
    cmd_ = m.Command(kSpeedCommand);
    ConnectSpeed(m);
  }
  void Outputs(const ActuatorIO& io, VesselSignals& s) const override {
    SetSpeed(s, std::isnan(io.cmd[cmd_]) ? u0_ : io.cmd[cmd_]);
  }

 private:
  double u0_;
  std::size_t cmd_ = 0;
};

std::unique_ptr<Actuator> MakeDirectSpeed(const ConfigNode&, const BuildContext& ctx) {
  return std::make_unique<DirectSpeed>(ctx.initial_u);
}

void Register(Registry& r) {
  r.Add<Actuator>("direct_speed", &MakeDirectSpeed,
                  "surge speed equals the speed command (algebraic speed law, Programs #5-#7)");
  r.Add<Actuator>("propulsion_first_order_delay", &MakeFirstOrderDelay,
                  "engine low-order model: delay + first-order lag (ch. II.C, Programs #3, #8-#10)");
  r.Add<Actuator>("constant_speed", &MakeConstantSpeed, "holds the surge speed constant");
}

}  // namespace helmsman::propulsion

HELMSMAN_PLUGIN("propulsion_first_order_delay", "1.0.0", helmsman::propulsion::Register)
