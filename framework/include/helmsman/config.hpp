// ConfigNode: a YAML node that remembers its file, line, column and key path, so that
// every configuration error reads
//   file:line:col: error: key.path: what is wrong; what is allowed
// Keys are strict: every key a reader asks for is remembered, and CheckAllKeysUsed()
// (called once a whole file has been read) rejects every key nobody asked for, listing
// the known ones.
#pragma once
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "helmsman/errors.hpp"

namespace helmsman {

// Limits on file-driven input (README "Input rules"); each is a ConfigError at the file
// (and line) where it is exceeded, so hostile or broken files end in a message, never in a
// crash or a hang.
struct InputLimits {
  // 1 MB is 150 times the largest file of the tree and parses in well under a second.
  static constexpr std::uintmax_t kYamlBytes = 1u << 20;  // a YAML file: 1 MB
  static constexpr std::uintmax_t kXmlBytes = 1u << 20;   // a URDF file: 1 MB
  static constexpr int kNestingDepth = 64;                // nested YAML maps/lists, XML elements
  static constexpr std::size_t kYamlNodes = 1000000;      // nodes of a document, aliases expanded
  static constexpr std::size_t kNameBytes = 255;          // one file or directory name
  static constexpr std::size_t kPathBytes = 4095;         // a whole path
  static constexpr std::size_t kListedErrors = 20;        // errors listed at once, then "N more"
};

// "" if `path` is short enough to name a file here, else what is wrong with it, e.g.
// "the path has a name of 300 bytes; at most 255 bytes per name and 4095 in all".
std::string PathLengthProblem(const std::string& path);
// What a stat() mode that is not a regular file is: "a directory", "a FIFO (named pipe)", ...
const char* FileTypeName(unsigned st_mode);

// Reads a whole input file. It must be a regular file: a directory, FIFO, socket or device
// is refused before it is opened (nothing blocks), and so is a file of more than max_bytes.
// `kind` names it in messages ("YAML file"); `missing_hint` is the advice when it cannot be
// opened. Errors are ConfigError "path: error: what; allowed".
std::string ReadInputFile(const std::string& path, const std::string& kind, std::uintmax_t max_bytes,
                          const std::string& missing_hint);

// Checks that text is well-formed UTF-8 (no overlong forms, surrogates or code points above
// U+10FFFF, no sequence cut short). Throws ConfigError "name:line:col: error: invalid UTF-8
// (byte 0xNN); save the file as UTF-8 text", the column counted in characters.
void CheckUtf8Text(const std::string& text, const std::string& name);

// Checks YAML text before it is turned into a tree: UTF-8 only, one document, at most
// InputLimits::kNestingDepth levels, no alias inside the node it refers to (a cycle), at most
// InputLimits::kYamlNodes nodes with every alias expanded. Throws ConfigError
// "name:line:col: error: key.path: what; allowed"; syntax errors are left to the parser.
void CheckYamlText(const std::string& text, const std::string& name);

class ConfigNode {
 public:
  // Parses a YAML file; a syntax error becomes a ConfigError with file:line:col. The file
  // and every override pass CheckYamlText, so the tree is finite and not deeper than the
  // limit: the recursive walks below (CheckAllKeysUsed, MarkAllUsed) always end.
  static ConfigNode LoadFile(const std::string& path, const std::vector<std::string>& overrides = {});
  // Parses YAML text; `name` stands in for the file name in messages.
  static ConfigNode LoadString(const std::string& text, const std::string& name);

  ConfigNode() = default;

  // --- structure -----------------------------------------------------------------
  bool IsMap() const { return node_.IsMap(); }
  bool IsSequence() const { return node_.IsSequence(); }
  bool IsScalar() const { return node_.IsScalar(); }
  bool IsNull() const { return !node_ || node_.IsNull(); }
  // True if the map has `key`; also marks the key as known.
  bool Has(const std::string& key) const;
  // The child under `key`; a missing key is an error.
  ConfigNode Child(const std::string& key) const;
  // The child under `key`, or a null node if absent (marks the key as known).
  ConfigNode OptionalChild(const std::string& key) const;
  // Elements of a sequence (an error if this is not a sequence); a null node gives {}.
  std::vector<ConfigNode> Items() const;
  // Keys of a map, in file order.
  std::vector<std::string> Keys() const;

  // --- values ----------------------------------------------------------------------
  template <class T>
  T As() const;
  template <class T>
  T Require(const std::string& key) const {
    return Child(key).As<T>();
  }
  template <class T>
  T Optional(const std::string& key, const T& fallback) const {
    ConfigNode c = OptionalChild(key);
    return c.IsNull() ? fallback : c.As<T>();
  }
  // A string that must be one of `allowed`.
  std::string Choice(const std::string& key, const std::vector<std::string>& allowed,
                     const std::string& fallback = "") const;
  // A finite number; optional bounds give "must be in [lo, hi]" errors.
  double Number(const std::string& key, double lo = -INFINITY, double hi = INFINITY) const;
  double Number(const std::string& key, double fallback, double lo, double hi) const;
  // A path relative to this file's directory, made absolute.
  std::string Path(const std::string& key) const;

  // --- errors ----------------------------------------------------------------------
  // "file:line:col" (1-based) of this node; "file: --set KEY" for command-line values.
  std::string Where() const;
  const std::string& key_path() const { return path_; }
  const std::string& file() const { return file_; }
  std::string Dir() const;
  // Throws ConfigError "where: error: key.path: what; allowed".
  [[noreturn]] void Fail(const std::string& what, const std::string& allowed = "") const;
  // Fails because a required key (one of `keys`) is missing. A key of this map that no
  // reader has asked for and looks like a misspelling of one of `keys` is reported at its
  // own position ("key 'tme' is not a parameter and required key 'time' is missing; did you
  // mean 'time'?"); otherwise this map fails with `what; allowed`.
  [[noreturn]] void FailMissing(const std::vector<std::string>& keys, const std::string& what,
                                const std::string& allowed) const;
  // Rejects keys of this map that no reader asked for (now, not at the end).
  void RejectUnknownKeys() const;
  // Marks every key of this subtree as read (a section deliberately not used, e.g. the
  // hull's default equipment when the scenario gives its own).
  void MarkAllUsed() const;
  // Walks the whole tree from the root and reports every unused key at once.
  void CheckAllKeysUsed() const;

  const YAML::Node& yaml() const { return node_; }

 private:
  struct Shared {
    std::string file;
    std::map<std::string, std::set<std::string>> used;  // key path -> keys asked for
    std::vector<std::string> overridden;                // key paths set by --set / hull_set
  };
  ConfigNode(YAML::Node node, std::shared_ptr<Shared> shared, std::string path);
  std::string ChildPath(const std::string& key) const;
  std::string OverrideAt(const std::string& path) const;  // "file: --set KEY" or
  void MarkUsed(const std::string& key) const;
  // Appends up to InputLimits::kListedErrors messages to `errors` and counts all in `count`.
  void CollectUnused(std::vector<std::string>& errors, std::size_t& count) const;
  [[noreturn]] void FailNotScalar(const std::string& type, const std::string& hint) const;
  std::string UnknownKeyMessage(const std::string& key, const YAML::Node& key_node) const;

  YAML::Node node_;
  std::shared_ptr<Shared> shared_;
  std::string file_;
  std::string path_;
};

// Applies one `key.path=value` override (the CLI's --set) to a YAML tree. The path uses
// dots for map keys and [i] for sequence elements; the last key may be new.
void ApplyOverride(YAML::Node root, const std::string& assignment, const std::string& file);

// A number as error messages show it: `precision` significant digits (0.04, 4.797, 1e+06).
std::string FormatNumber(double v, int precision = 6);

// A time of map `n` as its file gives it, for messages: "to_s = 700 (33.58 T)" when given in
// seconds (key ks), "to_T = 36" in T (key kT), "to_T = 0 (the default)" when absent.
std::string TimeAsWritten(const ConfigNode& n, const std::string& kT, const std::string& ks, double value_T);

}  // namespace helmsman
