#include "helmsman/geometry.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <sstream>

#include "helmsman/config.hpp"
#include "helmsman/errors.hpp"

namespace helmsman {
namespace {

constexpr double kFt = 0.3048;

// Captures urdfdom's console_bridge messages instead of letting them print.
class CaptureHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_WARN) return;
    // One line: urdfdom's messages may end in, or hold, newlines.
    std::string t = text;
    for (char& c : t)
      if (c == '\n' || c == '\r') c = ' ';
    while (!t.empty() && (t.back() == ' ' || t.back() == '.')) t.pop_back();
    if (!t.empty()) messages += (messages.empty() ? "" : "; ") + t;
  }
  std::string messages;
};

std::mutex g_urdf_mutex;  // console_bridge's handler is global

// "file:line:col" of an element or attribute (TinyXML positions are 1-based).
std::string Where(const std::string& file, const TiXmlBase* e) {
  return file + ":" + std::to_string(e->Row()) + ":" + std::to_string(e->Column());
}

const TiXmlAttribute* FindAttribute(const TiXmlElement* e, const char* name) {
  for (const TiXmlAttribute* a = e->FirstAttribute(); a; a = a->Next())
    if (std::strcmp(a->Name(), name) == 0) return a;
  return nullptr;
}

// "file:line:col: error: <label>.<name>: " at the attribute (at the element if it is absent).
std::string AttrError(const std::string& file, const TiXmlElement* e, const std::string& label,
                      const char* name) {
  const TiXmlAttribute* a = FindAttribute(e, name);
  return Where(file, a ? static_cast<const TiXmlBase*>(a) : e) + ": error: " + label + "." + name + ": ";
}

// A required finite number; `label` names the element in messages (e.g. helmsman:particulars).
double Attr(const std::string& file, const TiXmlElement* e, const char* name, const std::string& label) {
  const char* v = e->Attribute(name);
  if (!v) {
    throw ConfigError(Where(file, e) + ": error: " + label + ": attribute '" + name + "' is missing; add " +
                      name + "=\"...\"");
  }
  char* end = nullptr;
  const double d = std::strtod(v, &end);
  if (end == v || *end != '\0' || !std::isfinite(d))
    throw ConfigError(AttrError(file, e, label, name) + "'" + v +
                      "' is not a finite number; write a decimal number");
  return d;
}
double Attr(const std::string& file, const TiXmlElement* e, const char* name) {
  return Attr(file, e, name, e->ValueStr());
}

// A required number > 0.
double Positive(const std::string& file, const TiXmlElement* e, const char* name,
                const std::string& allowed) {
  const double d = Attr(file, e, name);
  if (!(d > 0))
    throw ConfigError(AttrError(file, e, e->ValueStr(), name) + "value " + e->Attribute(name) +
                      " is not > 0; " + allowed);
  return d;
}

// An element as written, with positions.
XmlElement ToXmlElement(const std::string& file, const TiXmlElement* e) {
  XmlElement x;
  x.name = e->ValueStr();
  x.where = Where(file, e);
  for (const TiXmlAttribute* a = e->FirstAttribute(); a; a = a->Next())
    x.attributes[a->Name()] = XmlElement::Attribute{a->ValueStr(), Where(file, a)};
  return x;
}

// Every revolute and prismatic joint's <limit>, checked as URDF before urdfdom (which gives
// no positions): present, finite numbers, lower <= upper, velocity and effort >= 0. Returns,
// by joint name, the position of the <joint> and its <limit> element.
std::map<std::string, std::pair<std::string, XmlElement>> CheckJointLimits(const std::string& file,
                                                                           const TiXmlElement* robot) {
  std::map<std::string, std::pair<std::string, XmlElement>> out;
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const char* name = j->Attribute("name");
    const char* type = j->Attribute("type");
    if (!name || !type || (std::strcmp(type, "revolute") != 0 && std::strcmp(type, "prismatic") != 0))
      continue;
    const TiXmlElement* limit = j->FirstChildElement("limit");
    if (!limit)
      throw ConfigError(
          Where(file, j) + ": error: " + name +
          ": no <limit>; add <limit lower=\"...\" upper=\"...\" velocity=\"...\" effort=\"...\"/> "
          "(URDF: a " +
          type + " joint has one)");
    const std::string label = std::string(name) + ".limit";
    const double lower = limit->Attribute("lower") ? Attr(file, limit, "lower", label) : 0.0;
    const double upper = limit->Attribute("upper") ? Attr(file, limit, "upper", label) : 0.0;
    const double velocity = Attr(file, limit, "velocity", label);
    const double effort = Attr(file, limit, "effort", label);
    // As written; an absent one is URDF's default 0 (Attribute() would be null).
    auto text = [&](const char* a) {
      return limit->Attribute(a) ? std::string(limit->Attribute(a)) : std::string("0 (absent)");
    };
    if (!(lower <= upper))
      throw ConfigError(Where(file, limit) + ": error: " + label + ": lower " + text("lower") +
                        " is above upper " + text("upper") +
                        " (the limits are inverted); allowed: lower <= upper");
    if (!(velocity >= 0))
      throw ConfigError(AttrError(file, limit, label, "velocity") + "value " + limit->Attribute("velocity") +
                        " is negative; allowed: 0 <= velocity (the joint's maximum speed)");
    if (!(effort >= 0))
      throw ConfigError(AttrError(file, limit, label, "effort") + "value " + limit->Attribute("effort") +
                        " is negative; allowed: 0 <= effort (the joint's maximum effort)");
    out[name] = {Where(file, j), ToXmlElement(file, limit)};
  }
  return out;
}

// "file:line:col" of byte `at` of `text` (1-based; columns count characters, a tab as one,
// as TinyXML does with SetTabSize(1)).
std::string WhereAt(const std::string& file, const std::string& text, std::size_t at) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < at && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
      ++col;
    }
  }
  return file + ":" + std::to_string(line) + ":" + std::to_string(col);
}

// A pass over the raw XML before TinyXML and urdfdom see it: elements may nest at most
// InputLimits::kNestingDepth deep (the parsers recurse per level; thousands of levels made
// them run for minutes), and every attribute value must be quoted (TinyXML would accept
// name=value). Malformed markup is left to TinyXML, which reports it with its position.
void CheckXmlText(const std::string& file, const std::string& xml) {
  const std::size_t n = xml.size();
  auto starts = [&](std::size_t i, const char* s) { return xml.compare(i, std::strlen(s), s) == 0; };
  auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  auto name_end = [&](std::size_t i) {
    while (i < n && !space(xml[i]) && xml[i] != '=' && xml[i] != '/' && xml[i] != '>' && xml[i] != '<') ++i;
    return i;
  };
  int depth = 0;
  std::size_t i = 0;
  while (i < n) {
    if (xml[i] != '<') {
      ++i;
      continue;
    }
    // comments, CDATA, processing instructions, <!DOCTYPE ...> and end tags
    if (starts(i, "<!") || starts(i, "<?") || starts(i, "</")) {
      const char* end = starts(i, "<!--")        ? "-->"
                        : starts(i, "<![CDATA[") ? "]]>"
                        : starts(i, "<?")        ? "?>"
                                                 : ">";
      if (starts(i, "</")) --depth;
      const std::size_t e = xml.find(end, i + 2);
      if (e == std::string::npos) return;  // unterminated: TinyXML's error
      i = e + std::strlen(end);
      continue;
    }
    // a start tag: <name attr="v" ...> or <name .../>
    const std::size_t tag = i;
    const std::size_t ne = name_end(i + 1);
    const std::string element = xml.substr(i + 1, ne - i - 1);
    if (++depth > InputLimits::kNestingDepth)
      throw ConfigError(WhereAt(file, xml, tag) + ": error: " + element +
                        ": elements are nested deeper than " + std::to_string(InputLimits::kNestingDepth) +
                        " levels; at most " + std::to_string(InputLimits::kNestingDepth) +
                        " nested elements");
    i = ne;
    for (;;) {
      while (i < n && space(xml[i])) ++i;
      if (i >= n) return;
      if (xml[i] == '>') {
        ++i;
        break;
      }
      if (xml[i] == '/' && i + 1 < n && xml[i + 1] == '>') {
        --depth;
        i += 2;
        break;
      }
      const std::size_t an = i;
      i = name_end(i);
      if (i == an) return;  // a stray character: TinyXML's error
      const std::string attr = xml.substr(an, i - an);
      while (i < n && space(xml[i])) ++i;
      if (i >= n || xml[i] != '=') continue;
      ++i;
      while (i < n && space(xml[i])) ++i;
      if (i < n && (xml[i] == '"' || xml[i] == '\'')) {
        const std::size_t q = xml.find(xml[i], i + 1);
        if (q == std::string::npos) return;
        i = q + 1;
        continue;
      }
      throw ConfigError(WhereAt(file, xml, i < n ? i : an) + ": error: " + element + "." + attr +
                        ": the attribute value is not in quotes; write " + attr +
                        "=\"...\" (XML attribute values "
                        "are quoted)");
    }
  }
}

}  // namespace

double HullGeometry::FrameSpacingL(const std::string& a, const std::string& b) const {
  auto ia = frames.find(a), ib = frames.find(b);
  if (ia == frames.end() || ib == frames.end()) {
    throw ConfigError(urdf_file + ": error: frames '" + a + "' and '" + b +
                      "' are both needed; add fixed joints for them to base_link");
  }
  return std::fabs(ia->second.x_m - ib->second.x_m) / (length_ft * kFt);
}

const JointLimit* HullGeometry::Joint(const std::string& name) const {
  const auto i = joints.find(name);
  return i == joints.end() ? nullptr : &i->second;
}

const XmlElement* HullGeometry::Extension(const std::string& name) const {
  if (extensions_asked) extensions_asked->insert(name);
  const auto i = extensions.find(name);
  return i == extensions.end() ? nullptr : &i->second;
}

std::vector<const XmlElement*> HullGeometry::UnaskedExtensions() const {
  std::vector<const XmlElement*> out;
  for (const auto& e : extensions)
    if (!extensions_asked || !extensions_asked->count(e.first)) out.push_back(&e.second);
  return out;
}

std::string XmlElement::ErrorAt(const std::string& attribute, const std::string& label) const {
  const auto i = attributes.find(attribute);
  return (i == attributes.end() ? where : i->second.where) + ": error: " + (label.empty() ? name : label) +
         "." + attribute + ": ";
}

double XmlElement::Number(const std::string& attribute, const std::string& label) const {
  const auto i = attributes.find(attribute);
  if (i == attributes.end())
    throw ConfigError(where + ": error: " + (label.empty() ? name : label) + ": attribute '" + attribute +
                      "' is missing; add " + attribute + "=\"...\"");
  const std::string& v = i->second.value;
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (v.empty() || end != v.c_str() + v.size() || !std::isfinite(d))
    throw ConfigError(ErrorAt(attribute, label) + "'" + v +
                      "' is not a finite number; write a decimal number");
  return d;
}

HullGeometry LoadHullGeometry(const std::string& path) {
  HullGeometry g;
  g.urdf_file = path;
  // A regular file of at most InputLimits::kXmlBytes (a FIFO or device is refused unopened).
  const std::string xml =
      ReadInputFile(path, "URDF file", InputLimits::kXmlBytes, "check the hull's 'geometry:' path");
  // UTF-8 only: TinyXML 2.6.2 takes a lead byte's length on trust, so a sequence cut short by
  // the end of the text makes it read past the end (found by tests/fuzz/fuzz_urdf).
  CheckUtf8Text(xml, path);
  CheckXmlText(path, xml);

  // 1. The XML itself, with TinyXML (positions; a tab counts as one column).
  TiXmlDocument doc;
  doc.SetTabSize(1);
  doc.Parse(xml.c_str());
  if (doc.ErrorId() == TiXmlBase::TIXML_ERROR_DOCUMENT_EMPTY)
    throw ConfigError(
        path + ":1:1: error: XML: the file is empty; a URDF has one <robot name=\"...\"> root element");
  if (doc.Error()) {
    std::string where = path;
    if (doc.ErrorRow() > 0)
      where += ":" + std::to_string(doc.ErrorRow()) + ":" + std::to_string(doc.ErrorCol());
    std::string desc = doc.ErrorDesc();
    while (!desc.empty() && (desc.back() == '.' || desc.back() == ' ')) desc.pop_back();
    throw ConfigError(where + ": error: XML: " + desc +
                      "; write well-formed XML (every element closed, "
                      "attribute values quoted)");
  }
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) {
    const TiXmlElement* root = doc.RootElement();
    throw ConfigError((root ? Where(path, root) : path) +
                      ": error: " + (root ? root->ValueStr() : std::string("(document)")) +
                      ": no <robot> element; a URDF has one <robot name=\"...\"> root element");
  }
  const auto limits = CheckJointLimits(path, robot);

  // 2. urdfdom: links, joints, limits.
  urdf::ModelInterfaceSharedPtr model;
  {
    std::lock_guard<std::mutex> lock(g_urdf_mutex);
    CaptureHandler handler;
    console_bridge::useOutputHandler(&handler);
    model = urdf::parseURDF(xml);
    console_bridge::restorePreviousOutputHandler();
    if (!model) {
      throw ConfigError(
          Where(path, robot) + ": error: robot: URDF is not valid: " +
          (handler.messages.empty() ? std::string("urdfdom gave no reason") : handler.messages) +
          "; see the URDF specification (links, joints, <limit effort velocity>)");
    }
  }
  g.robot_name = model->getName();
  auto base = model->getLink("base_link");
  if (!base)
    throw ConfigError(Where(path, robot) +
                      ": error: robot: URDF has no link 'base_link'; the hull frame must be named base_link");
  if (base->inertial) g.mass_kg = base->inertial->mass;
  for (const auto& kv : model->joints_) {
    const auto& j = kv.second;
    if (j->parent_link_name != "base_link") continue;
    const auto& p = j->parent_to_joint_origin_transform.position;
    g.frames[j->child_link_name] = Frame{p.x, p.y, p.z};
    const bool limited = j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::PRISMATIC;
    const auto l = limits.find(j->name);
    if (!limited || !j->limits || l == limits.end()) continue;  // CheckJointLimits saw every one
    JointLimit& jl = g.joints[j->name];
    jl.type = j->type == urdf::Joint::REVOLUTE ? "revolute" : "prismatic";
    jl.lower = j->limits->lower;
    jl.upper = j->limits->upper;
    jl.velocity = j->limits->velocity;
    jl.effort = j->limits->effort;
    jl.origin = Frame{p.x, p.y, p.z};
    jl.where = l->second.first;
    jl.limit = l->second.second;
  }

  // 3. Extension elements, with positions.
  const TiXmlElement* part = robot->FirstChildElement("helmsman:particulars");
  if (!part) {
    throw ConfigError(Where(path, robot) +
                      ": error: robot: <helmsman:particulars> is missing; add <helmsman:particulars "
                      "length_ft=... beam_ft=... draft_ft=... displacement_lt=... block_coefficient=.../>");
  }
  g.length_ft = Positive(path, part, "length_ft", "allowed: a length in feet > 0");
  g.beam_ft = Positive(path, part, "beam_ft", "allowed: a beam in feet > 0");
  g.draft_ft = Positive(path, part, "draft_ft", "allowed: a draft in feet > 0");
  g.displacement_lt = Attr(path, part, "displacement_lt");
  g.block_coefficient = Attr(path, part, "block_coefficient");
  for (const TiXmlElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string& name = e->ValueStr();
    if (name.compare(0, 9, "helmsman:") != 0 || name == "helmsman:particulars") continue;
    if (g.extensions.count(name))
      throw ConfigError(Where(path, e) + ": error: " + name + ": the element is given twice (first at " +
                        g.extensions[name].where + "); give it once");
    g.extensions[name] = ToXmlElement(path, e);
  }
  return g;
}

}  // namespace helmsman
