// Hull geometry read from a URDF file (urdfdom) plus Helmsman extension elements
// (<helmsman:particulars>, and any other <helmsman:NAME .../> for the component that reads
// it) read with TinyXML so that errors keep their line numbers. The core reads URDF terms
// only (links, joints, limits, frames); what a joint or an extension element means to a
// ship (a rudder's stops, a servo's error limit) is for the plugin that uses it.
#pragma once
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace helmsman {

struct Frame {
  double x_m = 0, y_m = 0, z_m = 0;  // position in the hull frame (x forward, y starboard)
};

// An XML element as written, with the positions a component needs for its own messages.
struct XmlElement {
  struct Attribute {
    std::string value;
    std::string where;  // "file:line:col" of the attribute
  };
  std::string name;   // e.g. "helmsman:rudder_servo", "limit"
  std::string where;  // "file:line:col" of the element
  std::map<std::string, Attribute> attributes;

  bool Has(const std::string& attribute) const { return attributes.count(attribute) != 0; }
  // "file:line:col: error: <label>.<attribute>: " at the attribute (at the element if it is
  // absent); `label` defaults to the element's name.
  std::string ErrorAt(const std::string& attribute, const std::string& label = "") const;
  // The attribute as a finite number. ConfigError at its position otherwise ("'x' is not a
  // finite number"), or at the element if it is absent ("attribute 'a' is missing").
  double Number(const std::string& attribute, const std::string& label = "") const;
};

// A joint on base_link with a <limit> (URDF: every revolute and prismatic joint has one).
// Checked here as URDF: finite numbers, lower <= upper, 0 <= velocity, 0 <= effort; lower
// and upper default to 0 as in URDF. What else a component needs of them it checks itself.
struct JointLimit {
  std::string type;             // "revolute" or "prismatic"
  std::string where;            // "file:line:col" of the <joint>
  double lower = 0, upper = 0;  // rad (revolute) or m (prismatic)
  double velocity = 0;          // rad/s or m/s
  double effort = 0;            // N m or N
  Frame origin;                 // the joint's origin on base_link
  XmlElement limit;             // the <limit> element as written (positions)
};

struct HullGeometry {
  std::string urdf_file;
  std::string robot_name;
  // <helmsman:particulars> (the thesis's Table II-2 units)
  double length_ft = 0, beam_ft = 0, draft_ft = 0, displacement_lt = 0, block_coefficient = 0;
  double mass_kg = 0;  // base_link <inertial>
  // The origin of every joint on base_link, by its child link (e.g. fore_sensor, aft_sensor).
  std::map<std::string, Frame> frames;
  // Every revolute or prismatic joint on base_link, by joint name (e.g. rudder_joint).
  std::map<std::string, JointLimit> joints;
  // Every <helmsman:NAME> element of <robot> other than <helmsman:particulars>, by its full
  // name ("helmsman:rudder_servo"), for the component that reads it.
  std::map<std::string, XmlElement> extensions;
  // The names Extension() was asked for, by this geometry or any copy of it (the hull's own,
  // the one its components see), so that `helmsman check` can name the elements that no
  // component of a scenario read (a misspelt name, or a part the scenario does not have).
  // Components ask while they are built, on the thread that loads the scenario.
  std::shared_ptr<std::set<std::string>> extensions_asked = std::make_shared<std::set<std::string>>();

  // Distance between two named frames along the centreline, in ship lengths.
  double FrameSpacingL(const std::string& a, const std::string& b) const;
  // The joint named `name`, or null; the extension element named `name`, or null (its name
  // is recorded in extensions_asked, found or not).
  const JointLimit* Joint(const std::string& name) const;
  const XmlElement* Extension(const std::string& name) const;
  // The extension elements whose names nobody asked for, in name order.
  std::vector<const XmlElement*> UnaskedExtensions() const;
};

// Reads and checks a URDF; errors are ConfigError "file:line:col: error: element.attribute:
// what; allowed" (TinyXML positions; urdfdom's own errors point at the <robot> element).
HullGeometry LoadHullGeometry(const std::string& urdf_path);

}  // namespace helmsman
