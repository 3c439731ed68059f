// The signals the thesis-style hulls read (linear_3dof here, nonlinear_3dof too): the
// rudder angle, the propulsion shortcut of the thesis (a plant that sets the surge speed
// directly, digest 2.3) and the waves that enter through the rudder coefficients
// (IF12 = KA1*D2 + KA1*WY, ch. II.D.2). None is a core notion: they are channels that
// the actuator and wave plugins write and these hulls read, each unset by default.
#pragma once
#include <vector>

#include "helmsman/model.hpp"

namespace helmsman {

struct ThesisHullSignals {
  static constexpr const char* kRudder = "rudder_rad";               // rad, delta fed to the hull
  static constexpr const char* kSpeedSet = "surge_speed_set";        // 1 when a plant sets the speed
  static constexpr const char* kSpeedU = "surge_speed_u";            // u1, the speed it sets
  static constexpr const char* kSpeedOffset = "surge_speed_offset";  // u1, added to the surge speed
  static constexpr const char* kEqX = "rudder_equivalent_X";         // rad, times the hull's X_delta
  static constexpr const char* kEqY = "rudder_equivalent_Y";         // rad, times Y_delta
  static constexpr const char* kEqN = "rudder_equivalent_N";         // rad, times N_delta

  static std::vector<ChannelSpec> Specs() {
    return {{kRudder, "rad", 0.0}, {kSpeedSet, "1", 0.0}, {kSpeedU, "u1", 0.0}, {kSpeedOffset, "u1", 0.0},
            {kEqX, "rad", 0.0},    {kEqY, "rad", 0.0},    {kEqN, "rad", 0.0}};
  }
  void Connect(const ChannelMap& m) {
    rudder = m.Signal(kRudder);
    speed_set = m.Signal(kSpeedSet);
    speed_u = m.Signal(kSpeedU);
    speed_offset = m.Signal(kSpeedOffset);
    eq_X = m.Signal(kEqX);
    eq_Y = m.Signal(kEqY);
    eq_N = m.Signal(kEqN);
  }
  bool SpeedSet(const VesselSignals& s) const { return s[speed_set] != 0.0; }
  // The hydrodynamic surge speed: the plant's, if one sets it, else the state.
  double WaterSpeed(const double* x, const VesselSignals& s) const { return SpeedSet(s) ? s[speed_u] : x[3]; }
  // The kinematic surge speed the world sees: plus the offset (waves after the integrator).
  double Effective(const double* x, const VesselSignals& s) const {
    return WaterSpeed(x, s) + s[speed_offset];
  }

  std::size_t rudder = 0, speed_set = 0, speed_u = 0, speed_offset = 0, eq_X = 0, eq_Y = 0, eq_N = 0;
};

// What the thesis-style hulls share around their own Derivatives(): they read these
// signals, their surge speed may be set by a plant, and they record the rudder angle.
class ThesisHull : public Hull {
 public:
  std::vector<ChannelSpec> SignalsRead() const override { return ThesisHullSignals::Specs(); }
  void Connect(const ChannelMap& m) override { sig_.Connect(m); }
  double EffectiveSpeed(const double* x, const VesselSignals& s) const override {
    return sig_.Effective(x, s);
  }
  Columns RecordColumns() const override { return {{"rudder_deg"}}; }
  void Record(const double*, const VesselSignals& s, double* out) const override {
    out[0] = s[sig_.rudder] * (180.0 / 3.14159265358979323846);
  }
  const ThesisHullSignals& signals() const { return sig_; }

 protected:
  ThesisHullSignals sig_;
};

}  // namespace helmsman
