// A stand-alone channel layout for one component outside a Scenario (unit tests, tools that
// evaluate one model): slot i is the i-th declared command or signal.
//   StandaloneChannels ch({}, hull.SignalsRead());
//   hull.Connect(ch);
//   VesselSignals s = ch.MakeSignals();
//   s[ch.Signal("rudder_rad")] = 0.1;
#pragma once
#include <string>
#include <vector>

#include "helmsman/errors.hpp"
#include "helmsman/model.hpp"

namespace helmsman {

class StandaloneChannels : public ChannelMap {
 public:
  StandaloneChannels(std::vector<ChannelSpec> commands, std::vector<ChannelSpec> signals)
      : commands_(std::move(commands)), signals_(std::move(signals)) {}
  // Adds declarations (e.g. an actuator's beside the hull's); a name already there is kept.
  void Add(const std::vector<ChannelSpec>& commands, const std::vector<ChannelSpec>& signals) {
    for (const auto& c : commands)
      if (!HasCommand(c.name)) commands_.push_back(c);
    for (const auto& c : signals)
      if (!HasSignal(c.name)) signals_.push_back(c);
  }
  std::size_t Command(const std::string& name) const override { return Find(commands_, name, "command"); }
  std::size_t Signal(const std::string& name) const override { return Find(signals_, name, "signal"); }
  bool HasCommand(const std::string& name) const override {
    return Index(commands_, name) < commands_.size();
  }
  bool HasSignal(const std::string& name) const override { return Index(signals_, name) < signals_.size(); }
  // Commands and signals at their declared initial values.
  Commands MakeCommands() const {
    Commands c;
    for (const auto& s : commands_) c.v.push_back(s.initial);
    return c;
  }
  VesselSignals MakeSignals() const {
    VesselSignals s;
    for (const auto& c : signals_) s.v.push_back(c.initial);
    return s;
  }

 private:
  static std::size_t Index(const std::vector<ChannelSpec>& v, const std::string& name) {
    std::size_t i = 0;
    while (i < v.size() && v[i].name != name) ++i;
    return i;
  }
  static std::size_t Find(const std::vector<ChannelSpec>& v, const std::string& name, const char* what) {
    const std::size_t i = Index(v, name);
    if (i == v.size()) throw InternalError(std::string("no ") + what + " '" + name + "' declared");
    return i;
  }
  std::vector<ChannelSpec> commands_, signals_;
};

}  // namespace helmsman
