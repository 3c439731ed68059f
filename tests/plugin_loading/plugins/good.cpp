// A good test plugin: an Actuator holding the rudder at a fixed angle, a ForceModel adding a
// constant yaw moment, and two actuators for the channel checks: one writing a signal
// `test_level`, and one that must be connected (it reads a required command `test_demand`
// and a required signal `test_level`) and writes their product as the signal `test_echo`.
#include <cmath>

#include "helmsman/config.hpp"
#include "helmsman/plugin.hpp"
#include "helmsman/units.hpp"

namespace {

class FixedRudder : public helmsman::Actuator {
 public:
  explicit FixedRudder(double rad) : rad_(rad) {}
  std::vector<helmsman::ChannelSpec> SignalsWritten() const override { return {{"rudder_rad", "rad", 0.0}}; }
  void Connect(const helmsman::ChannelMap& m) override { slot_ = m.Signal("rudder_rad"); }
  void Outputs(const helmsman::ActuatorIO&, helmsman::VesselSignals& s) const override { s[slot_] = rad_; }

 private:
  double rad_;
  std::size_t slot_ = 0;
};

std::unique_ptr<helmsman::Actuator> MakeFixedRudder(const helmsman::ConfigNode& p,
                                                    const helmsman::BuildContext&) {
  return std::make_unique<FixedRudder>(p.Number("angle_deg", -90, 90) * helmsman::kDegToRad);
}

class YawMoment : public helmsman::ForceModel {
 public:
  explicit YawMoment(double n) : n_(n) {}
  void Apply(double, const helmsman::Kinematics&, const helmsman::RunMemory*,
             helmsman::VesselSignals& s) const override {
    s.N += n_;
  }
  helmsman::Columns RecordColumns() const override { return {{"N"}}; }
  void Record(double, const helmsman::Kinematics&, const helmsman::RunMemory*, double* out) const override {
    out[0] = n_;
  }

 private:
  double n_;
};

std::unique_ptr<helmsman::ForceModel> MakeYawMoment(const helmsman::ConfigNode& p,
                                                    const helmsman::BuildContext&) {
  return std::make_unique<YawMoment>(p.Number("N", -1, 1));
}

// Writes the signal test_level = level.
class LevelSource : public helmsman::Actuator {
 public:
  explicit LevelSource(double level) : level_(level) {}
  std::vector<helmsman::ChannelSpec> SignalsWritten() const override { return {{"test_level", "1", 0.0}}; }
  void Connect(const helmsman::ChannelMap& m) override { slot_ = m.Signal("test_level"); }
  void Outputs(const helmsman::ActuatorIO&, helmsman::VesselSignals& s) const override { s[slot_] = level_; }

 private:
  double level_;
  std::size_t slot_ = 0;
};

std::unique_ptr<helmsman::Actuator> MakeLevelSource(const helmsman::ConfigNode& p,
                                                    const helmsman::BuildContext&) {
  return std::make_unique<LevelSource>(p.Number("level", 0.0, -1e6, 1e6));
}

// Reads a required command and a required signal; writes their product as test_echo.
class RequiredReader : public helmsman::Actuator {
 public:
  std::vector<helmsman::ChannelSpec> CommandsRead() const override {
    return {{"test_demand", "1", std::nan(""), true}};
  }
  std::vector<helmsman::ChannelSpec> SignalsRead() const override { return {{"test_level", "1", 0.0, true}}; }
  std::vector<helmsman::ChannelSpec> SignalsWritten() const override { return {{"test_echo", "1", 0.0}}; }
  void Connect(const helmsman::ChannelMap& m) override {
    demand_ = m.Command("test_demand");
    level_ = m.Signal("test_level");
    echo_ = m.Signal("test_echo");
  }
  void Outputs(const helmsman::ActuatorIO& io, helmsman::VesselSignals& s) const override {
    s[echo_] = io.cmd[demand_] * s[level_];
  }

 private:
  std::size_t demand_ = 0, level_ = 0, echo_ = 0;
};

std::unique_ptr<helmsman::Actuator> MakeRequiredReader(const helmsman::ConfigNode&,
                                                       const helmsman::BuildContext&) {
  return std::make_unique<RequiredReader>();
}

void Register(helmsman::Registry& r) {
  r.Add<helmsman::Actuator>("test_fixed_rudder", &MakeFixedRudder, "test plugin: rudder held at angle_deg");
  r.Add<helmsman::ForceModel>("test_yaw_moment", &MakeYawMoment, "test plugin: constant yaw moment N");
  r.Add<helmsman::Actuator>("test_level_source", &MakeLevelSource,
                            "test plugin: writes the signal test_level");
  r.Add<helmsman::Actuator>("test_required_reader", &MakeRequiredReader,
                            "test plugin: reads the required command test_demand and signal test_level");
}

}  // namespace

HELMSMAN_PLUGIN("test_good", "2.5.0", Register)
