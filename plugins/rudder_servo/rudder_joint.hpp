// The rudder of a hull URDF for the steering actuators (rudder_servo, steering_machine) and
// tools/manoeuvre: a revolute joint on base_link whose <limit> gives the stops (lower < 0 <
// upper, rad) and the maximum rate (velocity > 0, rad/s), and the optional extension element
// <helmsman:rudder_servo joint="..." error_limit_deg="..." max_rate_deg_s="..."/> (the
// thesis's servo: its pump-stroke limit, and its rate, which must agree with the joint's).
// The core reads these as URDF only (framework/include/helmsman/geometry.hpp); what they mean
// for a rudder is checked here, with the URDF's positions. See README.md beside this file.
#pragma once
#include <algorithm>
#include <cmath>
#include <string>

#include "helmsman/config.hpp"
#include "helmsman/errors.hpp"
#include "helmsman/geometry.hpp"
#include "helmsman/units.hpp"

namespace helmsman::rudder {

inline constexpr const char* kDefaultJoint = "rudder_joint";

struct RudderJoint {
  bool found = false;          // the URDF has the joint
  double stops_deg = 0;        // min(-lower, upper)
  double max_rate_deg_s = 0;   // velocity
  double error_limit_deg = 0;  // <helmsman:rudder_servo error_limit_deg> for this joint, 0 if none
};

// The rudder joint `joint` of `g`. A joint that is not there gives found = false (the
// actuators' own defaults then apply); one that is there must have lower < 0 < upper and
// 0 < velocity (else the servo runs the rudder the wrong way), and a <helmsman:rudder_servo>
// for it (its `joint` attribute, default rudder_joint) a positive error_limit_deg and a
// max_rate_deg_s, if given, equal to the joint's velocity. ConfigError at the URDF otherwise.
inline RudderJoint ReadRudderJoint(const HullGeometry& g, const std::string& joint) {
  RudderJoint r;
  const XmlElement* servo = g.Extension("helmsman:rudder_servo");
  // It describes the servo of its `joint` (default rudder_joint), not of every rudder.
  if (servo && (servo->Has("joint") ? servo->attributes.at("joint").value : kDefaultJoint) != joint)
    servo = nullptr;
  const JointLimit* j = g.Joint(joint);
  if (j) {
    if (j->type != "revolute")
      throw ConfigError(j->where + ": error: " + joint + ": the rudder joint is " + j->type +
                        "; allowed: a revolute joint (its limits are the stops in rad)");
    const XmlElement& l = j->limit;
    const std::string label = joint + ".limit";
    const std::string stops = "; allowed: lower < 0 < upper (the stops, rad)";
    for (const char* a : {"lower", "upper"})
      if (!l.Has(a))
        throw ConfigError(l.where + ": error: " + label + ": attribute '" + a + "' is missing; add " + a +
                          "=\"...\" (a rudder's stops are on both sides of amidships)");
    if (!(j->lower < 0))
      throw ConfigError(l.ErrorAt("lower", label) + "value " + l.attributes.at("lower").value +
                        " is not < 0" + stops);
    if (!(j->upper > 0))
      throw ConfigError(l.ErrorAt("upper", label) + "value " + l.attributes.at("upper").value +
                        " is not > 0" + stops);
    if (!(j->velocity > 0))
      throw ConfigError(l.ErrorAt("velocity", label) + "value " + l.attributes.at("velocity").value +
                        " is not > 0; allowed: 0 < velocity (the maximum rudder rate, rad/s)");
    r.found = true;
    r.stops_deg = std::min(-j->lower, j->upper) * kRadToDeg;
    r.max_rate_deg_s = j->velocity * kRadToDeg;
  }
  if (servo) {
    if (servo->Has("error_limit_deg")) {
      r.error_limit_deg = servo->Number("error_limit_deg");
      if (!(r.error_limit_deg > 0))
        throw ConfigError(servo->ErrorAt("error_limit_deg") + "value " +
                          servo->attributes.at("error_limit_deg").value +
                          " is not > 0; allowed: a maximum error input in degrees > 0");
    }
    if (servo->Has("max_rate_deg_s")) {
      const double rate = servo->Number("max_rate_deg_s");
      const std::string at = servo->ErrorAt("max_rate_deg_s");
      if (!j)
        throw ConfigError(at + FormatNumber(rate, 10) + " deg/s has no " + joint +
                          " <limit velocity> to agree with (the URDF has no joint '" + joint +
                          "' on base_link); add the " + joint + " or drop the attribute");
      if (std::fabs(rate - r.max_rate_deg_s) > 1e-6 * std::max(1.0, r.max_rate_deg_s))
        throw ConfigError(at + FormatNumber(rate, 10) + " deg/s disagrees with " + joint +
                          " <limit velocity> (" + FormatNumber(r.max_rate_deg_s, 10) +
                          " deg/s); make them equal or drop the attribute");
    }
  }
  return r;
}

// The joint an actuator's parameters name (`joint:`, default rudder_joint). One named
// explicitly must be a joint of the URDF; the default may be absent.
inline RudderJoint ReadRudderJoint(const HullGeometry& g, const ConfigNode& params) {
  const std::string joint = params.Optional<std::string>("joint", kDefaultJoint);
  if (params.Has("joint") && !g.Joint(joint)) {
    std::string known;
    for (const auto& kv : g.joints) known += (known.empty() ? "" : ", ") + kv.first;
    params.Child("joint").Fail("the hull's URDF (" +
                                   (g.urdf_file.empty() ? std::string("none") : g.urdf_file) +
                                   ") has no revolute or prismatic joint '" + joint + "' on base_link",
                               "joints there: " + (known.empty() ? std::string("(none)") : known));
  }
  return ReadRudderJoint(g, joint);
}

}  // namespace helmsman::rudder
