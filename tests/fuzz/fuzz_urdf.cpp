// Harness: the URDF geometry loader (helmsman::LoadHullGeometry: urdfdom, then TinyXML for
// the helmsman: extension elements and positions). The input is written to a .urdf file; a
// geometry that loads is used as the sensors use it (FrameSpacingL between its frames).
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "helmsman/geometry.hpp"

namespace {

const std::string& Path() {
  static const std::string p = helmsman_fuzz::MakeDir("urdf") + "/input.urdf";
  return p;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  Path();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  helmsman_fuzz::LeakIfSelfTest();
  helmsman_fuzz::WriteFile(Path(), data, size);
  helmsman_fuzz::Expect([&] {
    const helmsman::HullGeometry g = helmsman::LoadHullGeometry(Path());
    for (const auto& a : g.frames)
      for (const auto& b : g.frames) helmsman_fuzz::Use(g.FrameSpacingL(a.first, b.first));
  });
  return 0;
}
