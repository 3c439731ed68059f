// A good test plugin: an Actuator holding the rudder at a fixed angle, and a ForceModel
// adding a constant yaw moment.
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

std::unique_ptr<helmsman::Actuator> MakeFixedRudder(const helmsman::ConfigNode& p, const helmsman::BuildContext&) {
  return std::make_unique<FixedRudder>(p.Number("angle_deg", -90, 90) * helmsman::kDegToRad);
}

class YawMoment : public helmsman::ForceModel {
 public:
  explicit YawMoment(double n) : n_(n) {}
  void Apply(double, const helmsman::Kinematics&, const helmsman::RunMemory*, helmsman::VesselSignals& s) const override {
    s.N += n_;
  }
  helmsman::Columns RecordColumns() const override { return {{"N"}}; }
  void Record(double, const helmsman::Kinematics&, const helmsman::RunMemory*, double* out) const override {
    out[0] = n_;
  }

 private:
  double n_;
};

std::unique_ptr<helmsman::ForceModel> MakeYawMoment(const helmsman::ConfigNode& p, const helmsman::BuildContext&) {
  return std::make_unique<YawMoment>(p.Number("N", -1, 1));
}

void Register(helmsman::Registry& r) {
  r.Add<helmsman::Actuator>("test_fixed_rudder", &MakeFixedRudder, "test plugin: rudder held at angle_deg");
  r.Add<helmsman::ForceModel>("test_yaw_moment", &MakeYawMoment, "test plugin: constant yaw moment N");
}

}  // namespace

HELMSMAN_PLUGIN("test_good", "2.5.0", Register)
