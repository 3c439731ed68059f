#include "helmsman/config.hpp"

#include <algorithm>
#include <boost/filesystem.hpp>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <type_traits>

namespace helmsman {
namespace {

std::string Join(const std::set<std::string>& keys) {
  std::string out;
  for (const auto& k : keys) out += (out.empty() ? "" : ", ") + k;
  return out.empty() ? "(none)" : out;
}

std::string MarkText(const std::string& file, const YAML::Mark& m) {
  if (m.line < 0) return file;
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

// Edit distance (insertions, deletions, substitutions and swaps of neighbours) between
// `a` and `b`, ignoring case.
std::size_t EditDistance(const std::string& a, const std::string& b) {
  auto lower = [](std::string s) {
    for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  const std::string x = lower(a), y = lower(b);
  std::vector<std::vector<std::size_t>> d(x.size() + 1, std::vector<std::size_t>(y.size() + 1));
  for (std::size_t i = 0; i <= x.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= y.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= x.size(); ++i) {
    for (std::size_t j = 1; j <= y.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (x[i - 1] != y[j - 1])});
      if (i > 1 && j > 1 && x[i - 1] == y[j - 2] && x[i - 2] == y[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[x.size()][y.size()];
}

// The one name of `names` that `key` is most likely a misspelling of, or "": the closest
// within 2 edits (ignoring case), fewer for short names (one edit from 3 letters, none but
// case below: "Nv" is not a misspelling of "Nr"); a tie gives "".
std::string Closest(const std::string& key, const std::vector<std::string>& names) {
  std::string best;
  std::size_t best_d = 3;
  bool tie = false;
  for (const auto& n : names) {
    const std::size_t d = EditDistance(key, n);
    if (n == key || d > std::min<std::size_t>(2, std::max(key.size(), n.size()) / 3)) continue;
    if (d < best_d) {
      best = n;
      best_d = d;
      tie = false;
    } else if (d == best_d) {
      tie = true;
    }
  }
  return tie ? "" : best;
}

template <class T>
const char* TypeName();
template <>
const char* TypeName<double>() { return "a number"; }
template <>
const char* TypeName<int>() { return "an integer"; }
template <>
const char* TypeName<bool>() { return "true or false"; }
template <>
const char* TypeName<std::string>() { return "a string"; }
template <>
const char* TypeName<unsigned>() { return "a non-negative integer"; }

// The "what is allowed" part of a wrong-type message.
template <class T>
const char* TypeHint();
template <>
const char* TypeHint<double>() { return "write a decimal number such as 0.04"; }
template <>
const char* TypeHint<int>() { return "write an integer such as 5"; }
template <>
const char* TypeHint<bool>() { return "write true or false"; }
template <>
const char* TypeHint<std::string>() { return "write a single text value such as A"; }
template <>
const char* TypeHint<unsigned>() { return "write a non-negative integer such as 5"; }

// Keys that appear twice in one map of the tree under `n` (yaml-cpp keeps both and finds
// the first), in file order.
void FindDuplicateKeys(const YAML::Node& n, const std::string& file, const std::string& path,
                       std::vector<std::string>& errors) {
  if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i)
      FindDuplicateKeys(n[i], file, path + "[" + std::to_string(i) + "]", errors);
  }
  if (!n.IsMap()) return;
  std::map<std::string, int> first_line;  // key -> 1-based line where it first appears
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = it->first.Scalar();  // "" for a key that is not a scalar
    const std::string p = path.empty() ? k : path + "." + k;
    if (it->first.IsScalar() && !first_line.emplace(k, it->first.Mark().line + 1).second) {
      errors.push_back(MarkText(file, it->first.Mark()) + ": error: " + p + ": duplicate key (first at line " +
                       std::to_string(first_line[k]) + "); each key may appear once");
    }
    FindDuplicateKeys(it->second, file, p, errors);
  }
}

// Rejects every repeated key of a freshly loaded file at once, one message per line.
void RejectDuplicateKeys(const YAML::Node& root, const std::string& file) {
  std::vector<std::string> errors;
  FindDuplicateKeys(root, file, "", errors);
  std::string msg;
  for (const auto& e : errors) msg += (msg.empty() ? "" : "\n") + e;
  if (!msg.empty()) throw ConfigError(msg);
}

// True if `s` is a decimal number too large for a double (e.g. 1e400).
bool OverflowsDouble(const std::string& s) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return end != s.c_str() && *end == '\0' && errno == ERANGE && std::isinf(v);
}

// True if `s` is written as a whole number: optional sign, then digits only.
bool LooksInteger(const std::string& s) {
  const std::size_t start = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
  return s.size() > start && s.find_first_not_of("0123456789", start) == std::string::npos;
}

}  // namespace

ConfigNode::ConfigNode(YAML::Node node, std::shared_ptr<Shared> shared, std::string path)
    : node_(std::move(node)), shared_(std::move(shared)), path_(std::move(path)) {
  if (shared_) file_ = shared_->file;
}

ConfigNode ConfigNode::LoadFile(const std::string& path,
                                const std::vector<std::string>& overrides) {
  YAML::Node root;
  if (boost::filesystem::is_directory(path))
    throw ConfigError(path + ": error: is a directory; give a YAML file");
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": error: cannot open file; check the path");
  } catch (const YAML::Exception& e) {
    throw ConfigError(MarkText(path, e.mark) + ": error: YAML syntax: " + e.msg +
                      "; fix the YAML syntax");
  }
  RejectDuplicateKeys(root, path);
  for (const auto& o : overrides) ApplyOverride(root, o, path);
  auto shared = std::make_shared<Shared>();
  shared->file = path;
  for (const auto& o : overrides) shared->overridden.push_back(o.substr(0, o.find('=')));
  return ConfigNode(root, shared, "");
}

ConfigNode ConfigNode::LoadString(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(MarkText(name, e.mark) + ": error: YAML syntax: " + e.msg +
                      "; fix the YAML syntax");
  }
  RejectDuplicateKeys(root, name);
  auto shared = std::make_shared<Shared>();
  shared->file = name;
  return ConfigNode(root, shared, "");
}

std::string ConfigNode::ChildPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void ConfigNode::MarkUsed(const std::string& key) const {
  if (shared_) shared_->used[path_].insert(key);
}

void ConfigNode::MarkAllUsed() const {
  if (node_.IsMap()) {
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      const std::string k = it->first.Scalar();
      MarkUsed(k);
      ConfigNode(it->second, shared_, ChildPath(k)).MarkAllUsed();
    }
  } else if (node_.IsSequence()) {
    for (std::size_t i = 0; i < node_.size(); ++i)
      ConfigNode(node_[i], shared_, path_ + "[" + std::to_string(i) + "]").MarkAllUsed();
  }
}

bool ConfigNode::Has(const std::string& key) const {
  MarkUsed(key);
  if (!node_.IsMap()) return false;
  return static_cast<bool>(node_[key]);
}

ConfigNode ConfigNode::Child(const std::string& key) const {
  MarkUsed(key);
  if (!node_.IsMap()) {
    Fail("expected a map holding '" + key + "'", "write it as 'key: value' pairs");
  }
  YAML::Node c = node_[key];
  if (!c) FailMissing({key}, "required key '" + key + "' is missing", "add '" + key + ": ...'");
  return ConfigNode(c, shared_, ChildPath(key));
}

void ConfigNode::FailMissing(const std::vector<std::string>& keys, const std::string& what,
                             const std::string& allowed) const {
  // A key of this map that no reader has asked for so far and is close to a missing one
  // is most likely its misspelling: report that key, where it is.
  if (node_.IsMap()) {
    const std::set<std::string> used = shared_ ? shared_->used[path_] : std::set<std::string>{};
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (used.count(k)) continue;
      const std::string meant = Closest(k, keys);
      if (meant.empty()) continue;
      std::string where = OverrideAt(ChildPath(k));
      if (where.empty()) where = MarkText(file_, it->first.Mark());
      throw ConfigError(where + ": error: " + (path_.empty() ? "(top level)" : path_) + ": key '" + k +
                        "' is not a parameter and required key '" + meant + "' is missing; did you mean '" +
                        meant + "'?");
    }
  }
  Fail(what, allowed);
}

ConfigNode ConfigNode::OptionalChild(const std::string& key) const {
  MarkUsed(key);
  if (!node_.IsMap()) {
    if (IsNull()) return ConfigNode(YAML::Node(), shared_, ChildPath(key));
    Fail("expected a map holding '" + key + "'", "write it as 'key: value' pairs");
  }
  YAML::Node c = node_[key];
  if (!c) return ConfigNode(YAML::Node(), shared_, ChildPath(key));
  return ConfigNode(c, shared_, ChildPath(key));
}

std::vector<ConfigNode> ConfigNode::Items() const {
  std::vector<ConfigNode> out;
  if (IsNull()) return out;
  if (!node_.IsSequence()) Fail("expected a list", "write it as '- item' lines or [a, b]");
  for (std::size_t i = 0; i < node_.size(); ++i) {
    out.push_back(ConfigNode(node_[i], shared_, path_ + "[" + std::to_string(i) + "]"));
  }
  return out;
}

std::vector<std::string> ConfigNode::Keys() const {
  std::vector<std::string> out;
  if (!node_.IsMap()) return out;
  for (auto it = node_.begin(); it != node_.end(); ++it) out.push_back(it->first.Scalar());
  return out;
}

void ConfigNode::FailNotScalar(const std::string& type, const std::string& hint) const {
  const char* got = node_.IsSequence() ? ", not a list" : node_.IsMap() ? ", not a map" : ", but the value is empty";
  Fail("expected " + type + got, hint);
}

template <class T>
T ConfigNode::As() const {
  if (!node_ || !node_.IsScalar()) FailNotScalar(TypeName<T>(), TypeHint<T>());
  try {
    return node_.as<T>();
  } catch (const YAML::Exception&) {
    if constexpr (std::is_integral<T>::value && !std::is_same<T, bool>::value) {
      if (LooksInteger(node_.Scalar()))
        Fail("'" + node_.Scalar() + "' is out of the range of " + TypeName<T>(),
             "write a whole number from " + std::to_string(std::numeric_limits<T>::min()) + " to " +
                 std::to_string(std::numeric_limits<T>::max()));
    }
    Fail("'" + node_.Scalar() + "' is not " + TypeName<T>(), TypeHint<T>());
  }
}
template <>
double ConfigNode::As<double>() const {
  if (!node_ || !node_.IsScalar()) FailNotScalar(TypeName<double>(), TypeHint<double>());
  double v = 0;
  try {
    v = node_.as<double>();
  } catch (const YAML::Exception&) {
    if (OverflowsDouble(node_.Scalar()))
      Fail("'" + node_.Scalar() + "' is out of the range of a double",
           "write a finite number, of magnitude at most 1.8e308");
    Fail("'" + node_.Scalar() + "' is not a number", TypeHint<double>());
  }
  if (!std::isfinite(v)) Fail("'" + node_.Scalar() + "' is not finite", "use a finite number");
  return v;
}
template int ConfigNode::As<int>() const;
template bool ConfigNode::As<bool>() const;
template std::string ConfigNode::As<std::string>() const;
template unsigned ConfigNode::As<unsigned>() const;

std::string ConfigNode::Choice(const std::string& key, const std::vector<std::string>& allowed,
                               const std::string& fallback) const {
  ConfigNode c = fallback.empty() ? Child(key) : OptionalChild(key);
  if (c.IsNull()) return fallback;
  std::string v = c.As<std::string>();
  for (const auto& a : allowed)
    if (a == v) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  c.Fail("'" + v + "' is not a valid choice", "allowed: " + list);
}

double ConfigNode::Number(const std::string& key, double lo, double hi) const {
  ConfigNode c = Child(key);
  double v = c.As<double>();
  if (v < lo || v > hi) {
    std::ostringstream os;
    os << "must be in [" << lo << ", " << hi << "]";
    c.Fail("value " + c.yaml().Scalar() + " is out of range", os.str());
  }
  return v;
}

double ConfigNode::Number(const std::string& key, double fallback, double lo, double hi) const {
  if (OptionalChild(key).IsNull()) return fallback;
  return Number(key, lo, hi);
}

std::string ConfigNode::Path(const std::string& key) const {
  ConfigNode c = Child(key);
  std::string p = c.As<std::string>();
  boost::filesystem::path bp(p);
  if (bp.is_relative()) bp = boost::filesystem::path(Dir()) / bp;
  bp = bp.lexically_normal();
  if (!boost::filesystem::exists(bp)) {
    c.Fail("file '" + bp.string() + "' does not exist",
           "paths are relative to the directory of " + file_);
  }
  if (boost::filesystem::is_directory(bp)) c.Fail("'" + bp.string() + "' is a directory", "give a file");
  return bp.string();
}

namespace {
// True if key path `a` equals `b` or is a prefix of it at a '.' or '[' boundary.
bool PathPrefix(const std::string& a, const std::string& b) {
  if (a.size() > b.size() || b.compare(0, a.size(), a) != 0) return false;
  return a.size() == b.size() || b[a.size()] == '.' || b[a.size()] == '[';
}
}  // namespace

std::string ConfigNode::OverrideAt(const std::string& path) const {
  if (shared_)
    for (const auto& o : shared_->overridden)
      if (PathPrefix(o, path) || PathPrefix(path, o)) return file_ + ": --set " + o;
  return "";
}

std::string ConfigNode::Where() const {
  std::string o = OverrideAt(path_);
  if (!o.empty()) return o;
  if (node_ && node_.Mark().line >= 0) return MarkText(file_, node_.Mark());
  // An empty document (empty file, only blanks or comments) has no position: its start.
  if (path_.empty()) return file_ + ":1:1";
  return file_;
}

std::string ConfigNode::Dir() const {
  auto d = boost::filesystem::path(file_).parent_path();
  return d.empty() ? "." : d.string();
}

void ConfigNode::Fail(const std::string& what, const std::string& allowed) const {
  std::string msg = Where() + ": error: " + (path_.empty() ? "(top level)" : path_) + ": " + what;
  if (!allowed.empty()) msg += "; " + allowed;
  throw ConfigError(msg);
}

std::string ConfigNode::UnknownKeyMessage(const std::string& key,
                                          const YAML::Node& key_node) const {
  std::set<std::string> known = shared_ ? shared_->used[path_] : std::set<std::string>{};
  std::string where = OverrideAt(ChildPath(key));
  if (where.empty()) where = MarkText(file_, key_node.Mark());
  const std::string meant = Closest(key, std::vector<std::string>(known.begin(), known.end()));
  return where + ": error: " + (path_.empty() ? "(top level)" : path_) + ": key '" + key +
         "' is not a parameter; " + (meant.empty() ? "" : "did you mean '" + meant + "'? ") +
         "known keys: " + Join(known);
}

void ConfigNode::RejectUnknownKeys() const {
  if (!node_.IsMap()) return;
  const auto& used = shared_->used[path_];
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!used.count(it->first.Scalar())) throw ConfigError(UnknownKeyMessage(it->first.Scalar(), it->first));
  }
}

void ConfigNode::CollectUnused(std::vector<std::string>& errors) const {
  if (node_.IsMap()) {
    // A map nobody looked into at all is a free-form value (e.g. a comment block) only if
    // its parent asked for it; its own keys must still have been asked for.
    const auto& used = shared_->used[path_];
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (!used.count(k)) {
        errors.push_back(UnknownKeyMessage(k, it->first));
      } else {
        ConfigNode(it->second, shared_, ChildPath(k)).CollectUnused(errors);
      }
    }
  } else if (node_.IsSequence()) {
    for (std::size_t i = 0; i < node_.size(); ++i)
      ConfigNode(node_[i], shared_, path_ + "[" + std::to_string(i) + "]").CollectUnused(errors);
  }
}

void ConfigNode::CheckAllKeysUsed() const {
  std::vector<std::string> errors;
  CollectUnused(errors);
  if (errors.empty()) return;
  std::string msg;
  for (const auto& e : errors) msg += (msg.empty() ? "" : "\n") + e;
  throw ConfigError(msg);
}

void ApplyOverride(YAML::Node root, const std::string& assignment, const std::string& file) {
  const auto eq = assignment.find('=');
  auto bad = [&](const std::string& what) {
    throw ConfigError(file + ": error: --set " + assignment + ": " + what +
                      "; write --set key.path=value, e.g. --set time.t_end_T=10");
  };
  if (eq == std::string::npos) bad("missing '='");
  if (eq == 0) bad("the key path before '=' is empty");
  const std::string path = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    bad("value is not valid YAML (" + e.msg + ")");
  }
  // Split into segments: names and [index].
  std::vector<std::string> segs;
  std::string cur;
  for (std::size_t i = 0; i < path.size(); ++i) {
    char c = path[i];
    if (c == '.') {
      if (!cur.empty()) segs.push_back(cur);
      cur.clear();
    } else if (c == '[') {
      if (!cur.empty()) segs.push_back(cur);
      cur = "[";
    } else if (c == ']') {
      segs.push_back(cur + "]");
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) segs.push_back(cur);
  if (segs.empty()) bad("empty key path");
  for (const auto& seg : segs)
    if (seg.front() == '[' && seg.back() != ']') bad("'" + seg + "' is not an index [N]");
  auto index = [&](const std::string& seg) -> std::size_t {
    const std::string digits = seg.substr(1, seg.size() - 2);
    if (seg.size() < 3 || seg.back() != ']' || digits.find_first_not_of("0123456789") != std::string::npos)
      bad("'" + seg + "' is not an index [N]");
    if (digits.size() > 9) bad("index " + seg + " is out of range");
    return std::stoul(digits);
  };
  // yaml-cpp Node assignment rebinds, so walk with a vector of nodes.
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i + 1 < segs.size(); ++i) {
    YAML::Node n = chain.back();
    const std::string& s = segs[i];
    if (s.front() == '[') {
      std::size_t idx = index(s);
      if (!n.IsSequence() || idx >= n.size()) bad("'" + s + "' does not exist");
      chain.push_back(n[idx]);
    } else {
      if (!n.IsMap()) bad("'" + s + "' is not inside a map");
      // A missing intermediate map is created (its keys are checked like any other).
      if (!n[s]) n[s] = YAML::Node(YAML::NodeType::Map);
      chain.push_back(n[s]);
    }
  }
  YAML::Node parent = chain.back();
  const std::string& last = segs.back();
  if (last.front() == '[') {
    std::size_t idx = index(last);
    if (!parent.IsSequence() || idx >= parent.size()) bad("'" + last + "' does not exist");
    parent[idx] = value;
  } else {
    if (!parent.IsMap()) bad("'" + last + "' is not inside a map");
    parent[last] = value;
  }
}

std::string FormatNumber(double v, int precision) {
  std::ostringstream os;
  os.precision(precision);
  os << v;
  return os.str();
}

std::string TimeAsWritten(const ConfigNode& n, const std::string& kT, const std::string& ks, double value_T) {
  if (n.Has(ks)) return ks + " = " + n.Child(ks).yaml().Scalar() + " (" + FormatNumber(value_T) + " T)";
  if (n.Has(kT)) return kT + " = " + n.Child(kT).yaml().Scalar();
  return kT + " = " + FormatNumber(value_T) + " (the default)";
}

}  // namespace helmsman
