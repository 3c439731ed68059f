// A deliberately broken test plugin: it shows that the conformance suite can fail
// (tests/conformance/test_conformance_proof.cpp). Never loaded by the generated suite, which
// reads only the plugin directory of the build.
//   hidden_state_rudder  an Actuator that counts its calls in a mutable member and lets the
//                        count into its output: a second run of one loaded scenario differs;
//   nan_when_turning     a ForceModel whose force is sqrt(1e-4 - r^2): finite at rest
//                        (r = 0), NaN once |r| > 0.01 (the perturbed state has r = -0.05);
//   kinematics_liar      an Actuator whose state follows the vessel's surge speed (it reads
//                        io.kin.u) but which declares ReadsKinematics() false;
//   signal_accumulator   an Actuator that adds its rudder angle to its signal (s[k] += ...)
//                        but declares AssignsSignals();
//   undocumented_monitor a Monitor without an entry in conformance.yaml.
#include <cmath>

#include "helmsman/plugin.hpp"

namespace {

using namespace helmsman;

constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

// A rudder from rudder_deg to rudder_rad: the channels of the two rudders below.
class RudderChannels : public Actuator {
 public:
  std::vector<ChannelSpec> CommandsRead() const override { return {{"rudder_deg", "deg", 0.0}}; }
  std::vector<ChannelSpec> SignalsWritten() const override { return {{"rudder_rad", "rad", 0.0}}; }
  void Connect(const ChannelMap& m) override {
    cmd_ = m.Command("rudder_deg");
    sig_ = m.Signal("rudder_rad");
  }

 protected:
  std::size_t cmd_ = 0, sig_ = 0;
};

class HiddenStateRudder : public RudderChannels {
 public:
  void Outputs(const ActuatorIO& io, VesselSignals& s) const override {
    s[sig_] = io.cmd[cmd_] * kRadPerDeg + 1e-9 * static_cast<double>(calls_++);  // the defect
  }

 private:
  mutable long calls_ = 0;
};

class KinematicsLiar : public Actuator {
 public:
  std::vector<StateSpec> States() const override { return {{"lagged_u", 1.0, "u1"}}; }
  bool ReadsKinematics() const override { return false; }  // the defect
  void Outputs(const ActuatorIO&, VesselSignals&) const override {}
  void Derivatives(const ActuatorIO& io, const VesselSignals&, double* dx) const override {
    dx[0] = io.kin.u - io.x[0];
  }
};

class SignalAccumulator : public RudderChannels {
 public:
  bool AssignsSignals() const override { return true; }  // the defect
  void Outputs(const ActuatorIO& io, VesselSignals& s) const override {
    s[sig_] += io.cmd[cmd_] * kRadPerDeg;  // right only on a signal reset to 0 before
  }
};

class NanWhenTurning : public ForceModel {
 public:
  void Apply(double, const Kinematics& kin, const RunMemory*, VesselSignals& s) const override {
    s.Y += 1e-4 * std::sqrt(1e-4 - kin.r * kin.r);  // the defect: NaN for |r| > 0.01
  }
};

class UndocumentedMonitor : public Monitor {
 public:
  void Check(const WorldView&, RunMemory*, std::vector<MonitorEvent>&) const override {}
};

void Register(Registry& r) {
  r.Add<Actuator>("hidden_state_rudder", [](const ConfigNode&, const BuildContext&) {
    return std::make_unique<HiddenStateRudder>();
  });
  r.Add<Actuator>("kinematics_liar",
                  [](const ConfigNode&, const BuildContext&) { return std::make_unique<KinematicsLiar>(); });
  r.Add<Actuator>("signal_accumulator", [](const ConfigNode&, const BuildContext&) {
    return std::make_unique<SignalAccumulator>();
  });
  r.Add<ForceModel>("nan_when_turning", [](const ConfigNode&, const BuildContext&) {
    return std::make_unique<NanWhenTurning>();
  });
  r.Add<Monitor>("undocumented_monitor", [](const ConfigNode&, const BuildContext&) {
    return std::make_unique<UndocumentedMonitor>();
  });
}

}  // namespace

HELMSMAN_PLUGIN("conformance_bad", "1.0.0", Register)
