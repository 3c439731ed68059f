#include "helmsman/config.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <boost/filesystem.hpp>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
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
      if (i > 1 && j > 1 && x[i - 1] == y[j - 2] && x[i - 2] == y[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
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
const char* TypeName<double>() {
  return "a number";
}
template <>
const char* TypeName<int>() {
  return "an integer";
}
template <>
const char* TypeName<bool>() {
  return "true or false";
}
template <>
const char* TypeName<std::string>() {
  return "a string";
}
template <>
const char* TypeName<unsigned>() {
  return "a non-negative integer";
}

// The "what is allowed" part of a wrong-type message.
template <class T>
const char* TypeHint();
template <>
const char* TypeHint<double>() {
  return "write a decimal number such as 0.04";
}
template <>
const char* TypeHint<int>() {
  return "write an integer such as 5";
}
template <>
const char* TypeHint<bool>() {
  return "write true or false";
}
template <>
const char* TypeHint<std::string>() {
  return "write a single text value such as A";
}
template <>
const char* TypeHint<unsigned>() {
  return "write a non-negative integer such as 5";
}

// Keys that appear twice in one map of the tree under `n` (yaml-cpp keeps both and finds
// the first), in file order.
// (Lists at most InputLimits::kListedErrors of them; `count` counts all.) The tree has passed
// CheckYamlText: it is finite and at most InputLimits::kNestingDepth deep.
void FindDuplicateKeys(const YAML::Node& n, const std::string& file, const std::string& path,
                       std::vector<std::string>& errors, std::size_t& count) {
  if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i)
      FindDuplicateKeys(n[i], file, path + "[" + std::to_string(i) + "]", errors, count);
  }
  if (!n.IsMap()) return;
  std::map<std::string, int> first_line;  // key -> 1-based line where it first appears
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = it->first.Scalar();  // "" for a key that is not a scalar
    const std::string p = path.empty() ? k : path + "." + k;
    if (it->first.IsScalar() && !first_line.emplace(k, it->first.Mark().line + 1).second) {
      if (++count <= InputLimits::kListedErrors)
        errors.push_back(MarkText(file, it->first.Mark()) + ": error: " + p +
                         ": duplicate key (first at line " + std::to_string(first_line[k]) +
                         "); each key may appear once");
    }
    FindDuplicateKeys(it->second, file, p, errors, count);
  }
}

// One message of several errors, one per line; past InputLimits::kListedErrors a last line
// "file: error: N more <what> are not listed".
std::string ErrorList(const std::vector<std::string>& errors, std::size_t count, const std::string& file,
                      const std::string& what) {
  std::string msg;
  for (const auto& e : errors) msg += (msg.empty() ? "" : "\n") + e;
  if (count > errors.size())
    msg += "\n" + file + ": error: " + std::to_string(count - errors.size()) + " more " + what +
           " are not listed; fix the ones above first";
  return msg;
}

// Rejects every repeated key of a freshly loaded file at once, one message per line.
void RejectDuplicateKeys(const YAML::Node& root, const std::string& file) {
  std::vector<std::string> errors;
  std::size_t count = 0;
  FindDuplicateKeys(root, file, "", errors, count);
  if (count) throw ConfigError(ErrorList(errors, count, file, "duplicate keys"));
}

// --- the structure of YAML text, from the parser's events ------------------------------

// The first byte of `text` that is not part of well-formed UTF-8 (overlong forms,
// surrogates and code points above U+10FFFF are ill-formed), or npos.
std::size_t FirstInvalidUtf8(const std::string& text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned char c = s[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t len = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (c >= 0xC2 && c <= 0xDF)
      len = 2;
    else if (c == 0xE0)
      len = 3, lo = 0xA0;
    else if (c == 0xED)
      len = 3, hi = 0x9F;
    else if (c >= 0xE1 && c <= 0xEF)
      len = 3;
    else if (c == 0xF0)
      len = 4, lo = 0x90;
    else if (c >= 0xF1 && c <= 0xF3)
      len = 4;
    else if (c == 0xF4)
      len = 4, hi = 0x8F;
    else
      return i;
    if (i + 1 >= n || s[i + 1] < lo || s[i + 1] > hi) return i;
    for (std::size_t k = 2; k < len; ++k)
      if (i + k >= n || (s[i + k] & 0xC0) != 0x80) return i;
    i += len;
  }
  return std::string::npos;
}

// A problem found in the event stream: where, the key path there, what and what is allowed.
struct YamlProblem {
  YAML::Mark mark;
  std::string path, what, allowed;
};

// Follows the parser's events of one document: the key path of the node arriving, the
// nesting depth, the anchors (open while their node is being read, then its size and
// height) and the number of nodes with every alias expanded. yaml-cpp builds a cyclic
// tree for an alias inside its own anchor, and shares aliased nodes, so that a walk of the
// tree would recurse without end or visit exponentially many nodes; both are refused here.
class YamlStructure : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1)
      throw YamlProblem{
          mark, "", "a second YAML document starts here",
          "a file holds one document: remove this '---' line and what follows, or split the file"};
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { Leaf(mark, anchor, nullptr); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string& value) override {
    Leaf(mark, anchor, &value);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const Anchor* a = anchor < anchors_.size() ? &anchors_[anchor] : nullptr;
    const std::string name = a ? "*" + a->name : std::string("the alias");
    if (!a || !a->closed)
      throw YamlProblem{mark, Path(),
                        "alias '" + name + "' is inside the node of its own anchor '&" +
                            (a ? a->name : std::string("?")) + "' (a cycle)",
                        "an alias may only repeat a complete node written before it"};
    if (static_cast<int>(stack_.size()) + a->height > InputLimits::kNestingDepth)
      throw YamlProblem{mark, Path(),
                        "alias '" + name + "' nests the document deeper than " +
                            std::to_string(InputLimits::kNestingDepth) + " levels",
                        "at most " + std::to_string(InputLimits::kNestingDepth) + " nested maps and lists"};
    Count(mark, a->size, "alias '" + name + "'");
    Added(a->size, a->height, nullptr);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    Open(mark, anchor, false);
  }
  void OnSequenceEnd() override { Close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    Open(mark, anchor, true);
  }
  void OnMapEnd() override { Close(); }
  void OnAnchor(const YAML::Mark&, const std::string& name) override { pending_name_ = name; }

 private:
  struct Frame {
    bool map = false;
    bool at_key = true;     // a map: the next node is a key
    std::string key;        // a map: the last key (the path of its value)
    std::size_t index = 0;  // a sequence: the index of the next element
    YAML::anchor_t anchor = 0;
    std::size_t size = 1;  // nodes so far, itself included, aliases expanded
    int height = 1;        // levels of maps and lists, itself included
  };
  struct Anchor {
    std::string name;
    bool closed = false;
    std::size_t size = 0;
    int height = 0;
  };

  // The key path of the node arriving now, as ConfigNode writes it (a.b[2].c).
  std::string Path() const {
    std::string p;
    for (const Frame& f : stack_) {
      if (!f.map)
        p += "[" + std::to_string(f.index) + "]";
      else
        p += (p.empty() ? "" : ".") + (f.at_key ? std::string("(a key)") : f.key);
    }
    return p;
  }
  void Define(YAML::anchor_t anchor, bool closed, std::size_t size, int height) {
    if (anchor == 0) return;
    if (anchors_.size() <= anchor) anchors_.resize(anchor + 1);
    Anchor& a = anchors_[anchor];
    if (!closed) a.name = pending_name_.empty() ? "?" : pending_name_;
    pending_name_.clear();
    a.closed = closed;
    a.size = size;
    a.height = height;
  }
  void Count(const YAML::Mark& mark, std::size_t n, const std::string& who) {
    total_ += n;
    if (total_ > InputLimits::kYamlNodes)
      throw YamlProblem{mark, Path(),
                        (who.empty() ? std::string("the document") : who + " makes the document") +
                            " hold more than " + std::to_string(InputLimits::kYamlNodes) +
                            " nodes with its aliases expanded",
                        "at most " + std::to_string(InputLimits::kYamlNodes) +
                            " nodes (aliases count as often as they are used)"};
  }
  void Leaf(const YAML::Mark& mark, YAML::anchor_t anchor, const std::string* scalar) {
    Count(mark, 1, "");
    Define(anchor, false, 0, 0);
    Define(anchor, true, 1, 0);
    Added(1, 0, scalar);
  }
  // A node of `size` nodes and `height` levels is complete: it belongs to the open collection.
  void Added(std::size_t size, int height, const std::string* scalar) {
    if (stack_.empty()) return;
    Frame& f = stack_.back();
    f.size += size;
    f.height = std::max(f.height, height + 1);
    if (!f.map) {
      ++f.index;
    } else {
      if (f.at_key) f.key = scalar ? *scalar : std::string("?");
      f.at_key = !f.at_key;
    }
  }
  void Open(const YAML::Mark& mark, YAML::anchor_t anchor, bool map) {
    if (static_cast<int>(stack_.size()) >= InputLimits::kNestingDepth)
      throw YamlProblem{
          mark, Path(),
          "maps and lists are nested deeper than " + std::to_string(InputLimits::kNestingDepth) + " levels",
          "at most " + std::to_string(InputLimits::kNestingDepth) + " nested maps and lists"};
    Count(mark, 1, "");
    Define(anchor, false, 0, 0);
    Frame f;
    f.map = map;
    f.anchor = anchor;
    stack_.push_back(f);
  }
  void Close() {
    const Frame f = stack_.back();
    stack_.pop_back();
    Define(f.anchor, true, f.size, f.height);
    Added(f.size, f.height, nullptr);
  }

  int documents_ = 0;
  std::vector<Frame> stack_;
  std::vector<Anchor> anchors_;  // by anchor id (1, 2, ... in the order of the document)
  std::string pending_name_;
  std::size_t total_ = 0;
};

// Runs YamlStructure over `text`; a syntax error is left to the real parse (which reports it
// with the same position), so only YamlProblem escapes.
void CheckYamlStructure(const std::string& text) {
  std::istringstream in(text);
  YamlStructure check;
  try {
    YAML::Parser parser(in);
    while (parser.HandleNextDocument(check)) {
    }
  } catch (const YAML::Exception&) {
    // reported by YAML::Load with its position
  }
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

const char* FileTypeName(unsigned st_mode) {
  const mode_t m = static_cast<mode_t>(st_mode);
  if (S_ISDIR(m)) return "a directory";
  if (S_ISFIFO(m)) return "a FIFO (named pipe)";
  if (S_ISSOCK(m)) return "a socket";
  if (S_ISCHR(m)) return "a character device";
  if (S_ISBLK(m)) return "a block device";
  return "not a regular file";
}

std::string PathLengthProblem(const std::string& path) {
  std::size_t longest = 0, start = 0;
  for (std::size_t i = 0; i <= path.size(); ++i) {
    if (i == path.size() || path[i] == '/') {
      longest = std::max(longest, i - start);
      start = i + 1;
    }
  }
  const std::string limits = "at most " + std::to_string(InputLimits::kNameBytes) +
                             " bytes per file or directory name and " +
                             std::to_string(InputLimits::kPathBytes) + " in all";
  if (longest > InputLimits::kNameBytes)
    return "the path has a name of " + std::to_string(longest) + " bytes, longer than the file-name limit; " +
           limits;
  if (path.size() > InputLimits::kPathBytes)
    return "the path is " + std::to_string(path.size()) + " bytes long, longer than the path limit; " +
           limits;
  return "";
}

namespace {
std::string SizeText(std::uintmax_t bytes) {
  if (bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MB";
  return std::to_string(bytes) + " bytes";
}
}  // namespace

std::string ReadInputFile(const std::string& path, const std::string& kind, std::uintmax_t max_bytes,
                          const std::string& missing_hint) {
  auto fail = [&](const std::string& what) { throw ConfigError(path + ": error: " + what); };
  const std::string a_kind = "a " + kind;  // "a YAML file", "a URDF file"
  const std::string give = "give " + a_kind;
  const std::string too_long = PathLengthProblem(path);
  if (!too_long.empty()) fail(too_long);
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT || errno == ENOTDIR) fail("cannot open file; " + missing_hint);
    fail(std::string("cannot open file (") + std::strerror(errno) + "); " + missing_hint);
  }
  // Never open anything but a regular file: opening a FIFO blocks until a writer comes.
  if (S_ISDIR(st.st_mode)) fail("is a directory; " + give);
  if (!S_ISREG(st.st_mode))
    fail(std::string("is ") + FileTypeName(st.st_mode) + ", not a regular file; " + give);
  auto too_big = [&](std::uintmax_t size) {
    fail("the file has " + std::to_string(size) + " bytes, more than the limit for " + a_kind + " (" +
         SizeText(max_bytes) + "); at most " + std::to_string(max_bytes) + " bytes");
  };
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) too_big(static_cast<std::uintmax_t>(st.st_size));
  // O_NONBLOCK: should the path have become a FIFO since the stat, open does not wait.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) fail(std::string("cannot open file (") + std::strerror(errno) + "); " + missing_hint);
  struct Close {
    int fd;
    ~Close() { ::close(fd); }
  } closer{fd};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) fail("is not a regular file; " + give);
  std::string text;
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(std::string("cannot read file (") + std::strerror(errno) + "); " + missing_hint);
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    if (text.size() > max_bytes) too_big(text.size());
  }
  return text;
}

void CheckUtf8Text(const std::string& text, const std::string& name) {
  const std::size_t bad = FirstInvalidUtf8(text);
  if (bad != std::string::npos) {
    // line and column (in characters) of the byte, 1-based
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i < bad; ++i) {
      if (text[i] == '\n') {
        ++line;
        col = 1;
      } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
        ++col;
      }
    }
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned>(static_cast<unsigned char>(text[bad])));
    throw ConfigError(name + ":" + std::to_string(line) + ":" + std::to_string(col) +
                      ": error: invalid UTF-8 (byte " + hex + "); save the file as UTF-8 text");
  }
}

void CheckYamlText(const std::string& text, const std::string& name) {
  CheckUtf8Text(text, name);
  try {
    CheckYamlStructure(text);
  } catch (const YamlProblem& p) {
    throw ConfigError(MarkText(name, p.mark) + ": error: " + (p.path.empty() ? "(top level)" : p.path) +
                      ": " + p.what + "; " + p.allowed);
  }
}

namespace {
// Checks and parses YAML text (the first and only document; an empty text gives a null node).
YAML::Node ParseYaml(const std::string& text, const std::string& name) {
  if (text.size() > InputLimits::kYamlBytes)
    throw ConfigError(name + ": error: the text has " + std::to_string(text.size()) +
                      " bytes, more than the limit for a YAML file (" + SizeText(InputLimits::kYamlBytes) +
                      "); at most " + std::to_string(InputLimits::kYamlBytes) + " bytes");
  CheckYamlText(text, name);
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(MarkText(name, e.mark) + ": error: YAML syntax: " + e.msg + "; fix the YAML syntax");
  }
}
}  // namespace

ConfigNode ConfigNode::LoadFile(const std::string& path, const std::vector<std::string>& overrides) {
  YAML::Node root =
      ParseYaml(ReadInputFile(path, "YAML file", InputLimits::kYamlBytes, "check the path"), path);
  RejectDuplicateKeys(root, path);
  for (const auto& o : overrides) ApplyOverride(root, o, path);
  auto shared = std::make_shared<Shared>();
  shared->file = path;
  for (const auto& o : overrides) shared->overridden.push_back(o.substr(0, o.find('=')));
  return ConfigNode(root, shared, "");
}

ConfigNode ConfigNode::LoadString(const std::string& text, const std::string& name) {
  YAML::Node root = ParseYaml(text, name);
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
  const char* got = node_.IsSequence() ? ", not a list"
                    : node_.IsMap()    ? ", not a map"
                                       : ", but the value is empty";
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
  const std::string too_long = PathLengthProblem(bp.string());
  if (!too_long.empty()) {
    const auto semi = too_long.find("; ");
    c.Fail(too_long.substr(0, semi), too_long.substr(semi + 2));
  }
  struct stat st {};
  if (::stat(bp.c_str(), &st) != 0) {
    if (errno == ENOENT || errno == ENOTDIR)
      c.Fail("file '" + bp.string() + "' does not exist", "paths are relative to the directory of " + file_);
    c.Fail("cannot access '" + bp.string() + "' (" + std::strerror(errno) + ")", "give a readable file");
  }
  if (S_ISDIR(st.st_mode)) c.Fail("'" + bp.string() + "' is a directory", "give a file");
  // A FIFO or device would block or never end when it is read.
  if (!S_ISREG(st.st_mode))
    c.Fail("'" + bp.string() + "' is " + FileTypeName(st.st_mode) + ", not a regular file", "give a file");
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

std::string ConfigNode::UnknownKeyMessage(const std::string& key, const YAML::Node& key_node) const {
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

void ConfigNode::CollectUnused(std::vector<std::string>& errors, std::size_t& count) const {
  if (node_.IsMap()) {
    // A map nobody looked into at all is a free-form value (e.g. a comment block) only if
    // its parent asked for it; its own keys must still have been asked for.
    const auto& used = shared_->used[path_];
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (!used.count(k)) {
        // Only the listed ones get a message (with its suggestions): linear in the file.
        if (++count <= InputLimits::kListedErrors) errors.push_back(UnknownKeyMessage(k, it->first));
      } else {
        ConfigNode(it->second, shared_, ChildPath(k)).CollectUnused(errors, count);
      }
    }
  } else if (node_.IsSequence()) {
    for (std::size_t i = 0; i < node_.size(); ++i)
      ConfigNode(node_[i], shared_, path_ + "[" + std::to_string(i) + "]").CollectUnused(errors, count);
  }
}

void ConfigNode::CheckAllKeysUsed() const {
  std::vector<std::string> errors;
  std::size_t count = 0;
  CollectUnused(errors, count);
  if (count) throw ConfigError(ErrorList(errors, count, file_, "keys that are not parameters"));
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
  const std::string text = assignment.substr(eq + 1);
  if (text.size() > InputLimits::kYamlBytes)
    bad("the value is longer than " + SizeText(InputLimits::kYamlBytes));
  std::string refused;  // what CheckYamlText says about the value (a cycle, a second document, ...)
  try {
    CheckYamlText(text, "value");
  } catch (const ConfigError& e) {
    refused = e.what();
    const auto at = refused.find(": error: ");
    if (at != std::string::npos) refused = refused.substr(at + 9);
  }
  if (!refused.empty()) bad("the value is refused (" + refused + ")");
  try {
    value = YAML::Load(text);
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
  if (segs.size() > static_cast<std::size_t>(InputLimits::kNestingDepth))
    bad("the key path has " + std::to_string(segs.size()) + " parts; at most " +
        std::to_string(InputLimits::kNestingDepth) + " are allowed");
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
