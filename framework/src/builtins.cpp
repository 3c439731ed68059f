// Built-in types, registered exactly like plugin types.
#include <cmath>
#include <sstream>

#include "helmsman/config.hpp"
#include "helmsman/plugin.hpp"

namespace helmsman {
namespace {

// command_pulse: sets (or adds to) one vessel's command while from_T <= T < to_T.
// DSL form: D1DES = 5.0*STEP(35.0) - 5.0*STEP(36.0) (thesis seed lines 6637, 6687) is
//   {type: command_pulse, vessel: A, command: rudder_deg, value: 5, from_T: 35, to_T: 36}
class CommandPulse : public Event {
 public:
  CommandPulse(std::size_t vessel, std::string vname, std::string command, double value, double from,
               double to, bool add)
      : vessel_(vessel),
        vname_(std::move(vname)),
        command_(std::move(command)),
        value_(value),
        from_(from),
        to_(to),
        add_(add) {}
  std::vector<ChannelSpec> CommandsWritten() const override { return {{command_, "", 0}}; }
  void Connect(const ChannelMap& m) override { slot_ = m.Command(command_); }
  void Apply(double T, std::vector<Commands>& cmds) const override {
    if (T < from_ || T >= to_) return;
    double& target = cmds[vessel_][slot_];
    target = add_ ? target + value_ : value_;
  }
  double ActiveFrom() const override { return from_; }
  double ActiveTo() const override { return to_; }
  bool ConstantWhileActive() const override { return true; }  // value_ (set) or + value_ (add)
  std::string Describe() const override {
    std::ostringstream os;
    os << "command_pulse: " << vname_ << "." << command_ << (add_ ? " += " : " = ") << value_ << " for "
       << from_ << " <= T < " << to_;
    return os.str();
  }

 private:
  std::size_t vessel_;
  std::string vname_, command_;
  double value_, from_, to_;
  bool add_;
  std::size_t slot_ = 0;
};

std::unique_ptr<Event> MakeCommandPulse(const ConfigNode& p, const BuildContext& ctx) {
  // Any command channel of the vessel (checked when the scenario connects the channels).
  const std::string cmd = p.Require<std::string>("command");
  if (cmd.empty())
    p.Child("command").Fail("empty command name", "name a command of the vessel, e.g. rudder_deg");
  double value = p.Number("value");
  // Times in T (from_T/to_T) or in real seconds (from_s/to_s).
  auto time = [&](const char* kT, const char* ks, double fallback) {
    if (p.Has(kT) && p.Has(ks)) p.Child(ks).Fail(std::string("give either ") + kT + " or " + ks, "not both");
    if (p.Has(ks)) return p.Number(ks) / ctx.time_scale_s;
    return p.Number(kT, fallback, -INFINITY, INFINITY);
  };
  double from = time("from_T", "from_s", 0.0);
  double to = time("to_T", "to_s", INFINITY);
  if (!(to > from)) {
    p.Child(p.Has("to_s") ? "to_s" : "to_T")
        .Fail("the end time " + TimeAsWritten(p, "to_T", "to_s", to) + " is not later than the start time " +
                  TimeAsWritten(p, "from_T", "from_s", from),
              "give an end time later than the start time");
  }
  // Events act at the integrator's evaluation times (DSL STEP), which are up to one step
  // apart: a pulse shorter than the step could fall between them unseen.
  if (ctx.dt_T > 0 && to - from < ctx.dt_T * (1 - 1e-9)) {
    p.Child(p.Has("to_s") ? "to_s" : "to_T")
        .Fail("the pulse lasts " + FormatNumber(to - from) + " T, less than the step dt_T = " +
                  FormatNumber(ctx.dt_T) + ", so it could fall between the integrator's evaluation times",
              "use a step no longer than the pulse");
  }
  std::string mode = p.Choice("mode", {"set", "add"}, "set");
  return std::make_unique<CommandPulse>(ctx.vessel_index, ctx.vessel, cmd, value, from, to, mode == "add");
}

}  // namespace

void RegisterBuiltins(Registry& r) {
  r.Add<Event>("command_pulse", &MakeCommandPulse,
               "set or add a command of one vessel for from_T <= T < to_T (DSL STEP pair)");
}

}  // namespace helmsman
