// What the harnesses of tests/fuzz share: a private temporary directory in which the
// fuzzer's bytes become files, the plugin host, and the rule of what is a finding.
//
// A harness feeds its input to a real loader of Helmsman. A configuration error (ConfigError,
// CsvError, PluginError) or a NumericalError is the expected answer to bad input: the CLI
// prints it and exits with status 1. Anything else that escapes -- an InternalError, a
// std::exception such as std::out_of_range (the CLI's "internal error", status 3) -- is a
// finding, and so are crashes, sanitizer reports, hangs (-timeout) and leaks.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "helmsman/errors.hpp"
#include "helmsman/plugin.hpp"

namespace helmsman_fuzz {

// The temporary directory of this process (/dev/shm/helmsman-fuzz-XXXXXX, in memory, or
// /tmp/helmsman-fuzz-XXXXXX where there is no /dev/shm), removed at exit.
// It holds symbolic links into the source tree so that the tree's relative paths resolve
// (see fuzz_config.cpp); removing it removes the links, never what they point to.
const std::string& WorkDir();

// Makes directory WorkDir()/rel (and its parents) and returns its path.
std::string MakeDir(const std::string& rel);

// Makes a symbolic link `link` -> `target` (replacing nothing: an existing link is kept).
void Link(const std::string& target, const std::string& link);

// Writes the bytes to `path` (created or truncated).
void WriteFile(const std::string& path, const std::uint8_t* data, std::size_t size);

// The source tree (configs/, hulls/, plugins/*/data) and the built plugins.
inline std::string SourceDir() { return HELMSMAN_SOURCE_DIR; }
inline std::string PluginDir() { return HELMSMAN_PLUGIN_DIR; }

// The plugin host with every plugin of the build loaded; created once and never destroyed,
// as in the CLI (app::ProcessHost, tools/app/host.hpp): the libraries stay mapped until exit.
helmsman::PluginHost& Host();

// Runs f(); the errors a user is shown for bad input are expected outcomes and end here.
template <class F>
void Expect(F&& f) {
  try {
    f();
  } catch (const helmsman::ConfigError&) {
  } catch (const helmsman::PluginError&) {
  } catch (const helmsman::NumericalError&) {
  }
}

// Keeps a value the compiler would otherwise drop as unused (no code is generated).
template <class T>
void Use(const T& v) {
  asm volatile("" : : "g"(&v) : "memory");
}

// HELMSMAN_FUZZ_LEAK_SELFTEST=1 in the environment: leaks a little memory on every input, so
// that `tools/fuzz --smoke` can check that leak detection reports it.
void LeakIfSelfTest();

}  // namespace helmsman_fuzz
