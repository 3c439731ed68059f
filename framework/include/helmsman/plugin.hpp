// Plugins: shared libraries that register model types in a Registry.
//
// Each library exports one C-linkage function `helmsman_plugin_manifest` returning a
// PluginManifest, which the loader checks before anything else (ABI version, the size of
// Registry as the plugin saw it, and a build fingerprint). A plugin library is written as
//
//   #include "helmsman/plugin.hpp"
//   static void Register(helmsman::Registry& r) {
//     r.Add<helmsman::Actuator>("rudder_servo", &MakeRudderServo);
//   }
//   HELMSMAN_PLUGIN("rudder_servo", "1.0.0", Register)
#pragma once
#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <typeindex>
#include <vector>

#include <Eigen/Core>

#include "helmsman/errors.hpp"
#include "helmsman/model.hpp"
#include "helmsman/optim.hpp"

// 3: declared command and signal channels; 4: Event::ActiveFrom/ActiveTo and
// Sensor/Monitor/GuidanceLaw::ReadsStatesOnly (the vtables grew); 5: Actuator::ReadsKinematics;
// 6: HullGeometry holds URDF terms only (joints, extensions) instead of rudder fields;
// 7: Event::ConstantWhileActive and Actuator::AssignsSignals (the vtables grew).
#define HELMSMAN_PLUGIN_ABI_VERSION 7

#define HELMSMAN_STR2(x) #x
#define HELMSMAN_STR(x) HELMSMAN_STR2(x)
// Compiler, C++ standard and Eigen version: plugins must match the framework on these.
#define HELMSMAN_BUILD_FINGERPRINT \
  "gcc-" HELMSMAN_STR(__GNUC__) "." HELMSMAN_STR(__GNUC_MINOR__) " cxx-" HELMSMAN_STR(   \
      __cplusplus) " eigen-" HELMSMAN_STR(EIGEN_WORLD_VERSION) "." HELMSMAN_STR(          \
      EIGEN_MAJOR_VERSION) "." HELMSMAN_STR(EIGEN_MINOR_VERSION) " ptr-" HELMSMAN_STR(     \
      __SIZEOF_POINTER__)

namespace helmsman {

class ConfigNode;
class Registry;

// What every factory receives besides its parameters.
struct BuildContext {
  const Hull* hull = nullptr;             // the vessel's hull (null for scenario-level models)
  std::string vessel;                     // the vessel's name ("" for scenario-level models)
  std::size_t vessel_index = 0;           // its index in the scenario
  std::vector<std::string> vessel_names;  // all vessels of the scenario, in order
  double time_scale_s = 0;                // LUC: seconds per unit (scenario) T
  double length_ft = 0;                   // the scenario's length unit (first vessel's L), ft
  double initial_u = 1.0;                 // the vessel's initial surge speed (units of u1)
  const ConfigNode* hull_data = nullptr;  // the vessel's hull file (component data sections)
  double dt_T = 0;                        // the integration step (scenario T); models whose inputs
                                          // change between evaluation times check themselves against it
  // Guidance laws: the vessel's sensor channels ("<sensor id>.<channel>", as GuidanceContext::
  // channels at run time), so that a law can reject a channel nobody provides at load.
  // Unset (not known) for other components and for contexts built by hand.
  std::optional<std::vector<std::string>> sensor_channels;
};

template <class T>
using Factory = std::function<std::unique_ptr<T>(const ConfigNode& params, const BuildContext& ctx)>;
using HullFactory = std::function<std::unique_ptr<Hull>(const HullContext& ctx)>;

// The interface names used in messages and in `helmsman plugins`.
template <class T>
const char* InterfaceName();
template <>
inline const char* InterfaceName<Hull>() {
  return "Hull";
}
template <>
inline const char* InterfaceName<Actuator>() {
  return "Actuator";
}
template <>
inline const char* InterfaceName<ForceModel>() {
  return "ForceModel";
}
template <>
inline const char* InterfaceName<InteractionModel>() {
  return "InteractionModel";
}
template <>
inline const char* InterfaceName<Sensor>() {
  return "Sensor";
}
template <>
inline const char* InterfaceName<GuidanceLaw>() {
  return "GuidanceLaw";
}
template <>
inline const char* InterfaceName<Event>() {
  return "Event";
}
template <>
inline const char* InterfaceName<Monitor>() {
  return "Monitor";
}
template <>
inline const char* InterfaceName<Optimizer>() {
  return "Optimizer";
}

// Registry keyed by (interface, type name); the type name is the `type:` of the YAML.
class Registry {
 public:
  struct Entry {
    std::string interface_name;
    std::string type_name;
    std::string library;  // path of the library that registered it ("built-in" otherwise)
    std::string summary;
    std::shared_ptr<void> factory;  // points at a Factory<T> (or HullFactory)
  };

  template <class T>
  void Add(const std::string& type_name, Factory<T> f, const std::string& summary = "") {
    AddEntry(InterfaceName<T>(), type_name, summary, std::make_shared<Factory<T>>(std::move(f)));
  }
  void AddHull(const std::string& type_name, HullFactory f, const std::string& summary = "") {
    AddEntry("Hull", type_name, summary, std::make_shared<HullFactory>(std::move(f)));
  }

  bool Has(const std::string& interface_name, const std::string& type_name) const;
  // Known type names of one interface, for error messages.
  std::vector<std::string> Known(const std::string& interface_name) const;
  const std::vector<Entry>& entries() const { return entries_; }

  // Throws ConfigError at `where` (the `type:` node) for unknown types.
  template <class T>
  const Factory<T>& Get(const std::string& type_name, const ConfigNode& where) const {
    return *static_cast<const Factory<T>*>(Find(InterfaceName<T>(), type_name, where).factory.get());
  }
  const HullFactory& GetHull(const std::string& type_name, const ConfigNode& where) const {
    return *static_cast<const HullFactory*>(Find("Hull", type_name, where).factory.get());
  }

  // Which library registrations are attributed to (set by the loader).
  void SetCurrentLibrary(const std::string& lib) { current_library_ = lib; }
  // Removes the entries added after the first n (rolls back a failed registration).
  void TruncateTo(std::size_t n);
  std::size_t size() const { return entries_.size(); }

 private:
  void AddEntry(const std::string& iface, const std::string& type, const std::string& summary,
                std::shared_ptr<void> f);
  const Entry& Find(const std::string& iface, const std::string& type, const ConfigNode& where) const;
  std::vector<Entry> entries_;
  std::map<std::pair<std::string, std::string>, std::size_t> index_;
  std::string current_library_ = "built-in";
};

// C layout; abi_version stays the first field forever.
extern "C" struct PluginManifest {
  int abi_version;
  std::size_t registry_size;
  const char* build_fingerprint;
  const char* library_name;
  const char* library_version;
  void (*register_types)(Registry&);
};

// Loads plugin libraries and owns them; must outlive every Scenario built from its registry.
class PluginHost {
 public:
  PluginHost();
  ~PluginHost();
  PluginHost(const PluginHost&) = delete;
  PluginHost& operator=(const PluginHost&) = delete;

  // Loads one library (any file name); PluginError on a missing/bad manifest or duplicates.
  void LoadLibrary(const std::string& path);
  // Loads every libhelmsman_plugin_*.so in a directory (sorted by name). An entry that is
  // not a regular file (or a link to one) -- a FIFO, a directory, a socket, a device -- is
  // skipped and recorded in warnings(); a regular file that is not a complete ELF shared
  // object (e.g. a truncated copy) is a PluginError before it is mapped.
  void LoadDirectory(const std::string& dir);
  // The plugin directory next to the running executable (<exe>/../lib/helmsman/plugins).
  static std::string DefaultPluginDir();
  // The tools' search path: DefaultPluginDir(), then every directory of the environment
  // variable HELMSMAN_PLUGIN_PATH (colon-separated), then `extra` (e.g. --plugin-dir).
  void LoadSearchPath(const std::vector<std::string>& extra);

  Registry& registry() { return registry_; }
  const Registry& registry() const { return registry_; }

  struct LibraryInfo {
    std::string path, name, version;
  };
  const std::vector<LibraryInfo>& libraries() const { return infos_; }
  // What the loader skipped, one line each ("path: skipped: why"); the tools print them.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Registry registry_;
  std::vector<LibraryInfo> infos_;
  std::vector<std::string> warnings_;
};

// A plugin's data file: the path given under `key` in its parameters (relative to the
// scenario file), else `file_name` in `source_data_dir` (the source tree, for a build tree),
// else <prefix>/share/helmsman/<plugin_name>/<file_name> (an installed Helmsman). A
// ConfigError at the parameters names what was looked for.
std::string FindPluginData(const ConfigNode& params, const std::string& key, const std::string& file_name,
                           const std::string& source_data_dir, const std::string& plugin_name);

// "" if `path` is a regular file holding a complete ELF shared object of this process's word
// size and byte order (header, program and section headers and segments within the file),
// else what is wrong: the check PluginHost::LoadLibrary makes before the file is mapped.
std::string LibraryFileProblem(const std::string& path);

// Registers the framework's built-in types (events) the same way plugins do.
void RegisterBuiltins(Registry& r);

}  // namespace helmsman

#define HELMSMAN_PLUGIN(name, version, register_fn)                                 \
  extern "C" __attribute__((visibility("default"))) const helmsman::PluginManifest* \
  helmsman_plugin_manifest() {                                                      \
    static const helmsman::PluginManifest m{HELMSMAN_PLUGIN_ABI_VERSION,            \
                                            sizeof(helmsman::Registry),             \
                                            HELMSMAN_BUILD_FINGERPRINT,             \
                                            name,                                   \
                                            version,                                \
                                            &register_fn};                          \
    return &m;                                                                      \
  }
