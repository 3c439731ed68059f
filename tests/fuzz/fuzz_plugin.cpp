// Harness: the check of a plugin library before it is mapped. The input is written to
// WORK/plugins/libhelmsman_plugin_fuzz.so, alone in its plugin directory, and
// helmsman::LibraryFileProblem (what PluginHost::LoadLibrary checks before dlopen: a regular
// file holding a complete ELF shared object of this process's kind) judges it. A file it
// refuses must then be refused by PluginHost::LoadDirectory too, with a PluginError that
// names the file -- never mapped (a truncated library mapped past its end dies of SIGBUS).
//
// A file the check accepts is a complete ELF shared object: loading it would run the dynamic
// loader's relocation and the library's own code, which a plugin directory trusts (glibc's
// dlopen does not defend against hostile ELF files either), so the harness stops there. The
// manifest checks after dlopen (ABI version, registry size, fingerprint, duplicate types) are
// tested with real libraries in tests/plugin_loading.
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "helmsman/plugin.hpp"

namespace {

struct Paths {
  std::string dir, file;
};

const Paths& Setup() {
  static const Paths p = [] {
    Paths out;
    out.dir = helmsman_fuzz::MakeDir("plugins");
    out.file = out.dir + "/libhelmsman_plugin_fuzz.so";
    return out;
  }();
  return p;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  Setup();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  helmsman_fuzz::LeakIfSelfTest();
  const Paths& p = Setup();
  helmsman_fuzz::WriteFile(p.file, data, size);
  const std::string problem = helmsman::LibraryFileProblem(p.file);
  if (problem.empty()) return 0;  // a complete ELF shared object: see above
  // One host for all inputs: a refused file changes nothing in it (no library, no warning).
  static helmsman::PluginHost host;
  try {
    host.LoadDirectory(p.dir);
  } catch (const helmsman::PluginError& e) {
    const std::string what = e.what();
    if (what.rfind(p.file + ": ", 0) != 0 || what.find(problem) == std::string::npos) __builtin_trap();
    return 0;
  }
  __builtin_trap();  // a refused file was loaded, or refused without an error
}
