// The plugin of GuidanceLaw `python` (README.md beside this file). It registers the type and
// nothing else: the first `type: python` law loads the library that embeds the interpreter
// (python_law.cpp, libhelmsman_guidance_python_impl.so in the directory above the plugins),
// and with it libpython. A process whose scenarios have no Python law never loads Python
// (it would cost some 50 ms per CLI process).
#include <dlfcn.h>

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/filesystem.hpp>

#include <memory>
#include <mutex>
#include <string>

#include "helmsman/config.hpp"
#include "helmsman/plugin.hpp"

namespace helmsman::guidance_python {
namespace {

using MakeFn = GuidanceLaw* (*)(const ConfigNode*, const BuildContext*);

// The library, loaded once per process and never unloaded (laws and their errors refer to
// its code). On failure, the reason.
MakeFn LoadImplementation(std::string& path, std::string& error) {
  static std::once_flag once;
  static MakeFn make = nullptr;
  static std::string lib, why;
  std::call_once(once, [] {
    // <plugins>/libhelmsman_plugin_guidance_python.so -> <plugins>/../libhelmsman_guidance_python_impl.so
    const boost::filesystem::path here = boost::dll::this_line_location();
    lib = (here.parent_path().parent_path() / "libhelmsman_guidance_python_impl.so").string();
    void* h = dlopen(lib.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!h) {
      const char* e = dlerror();
      why = e ? e : "dlopen failed";
      return;
    }
    make = reinterpret_cast<MakeFn>(dlsym(h, "helmsman_guidance_python_make"));
    if (!make) why = "no symbol helmsman_guidance_python_make in it";
  });
  path = lib;
  error = why;
  return make;
}

std::unique_ptr<GuidanceLaw> Make(const ConfigNode& c, const BuildContext& ctx) {
  std::string path, error;
  const MakeFn make = LoadImplementation(path, error);
  if (!make)
    c.Child("type").Fail("the Python guidance laws cannot be loaded: " + path + ": " + error,
                         "build and install Helmsman with python3-dev and python3-pybind11");
  return std::unique_ptr<GuidanceLaw>(make(&c, &ctx));
}

void Register(Registry& r) {
  r.Add<GuidanceLaw>(
      "python", &Make,
      "a guidance law written in Python: module, class, commands, params (embedded interpreter)");
}

}  // namespace
}  // namespace helmsman::guidance_python

HELMSMAN_PLUGIN("guidance_python", "1.0.0", helmsman::guidance_python::Register)
