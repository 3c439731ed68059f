// Plugin library guidance_ras_speed: registers the GuidanceLaw `ras_speed` (SPDCTR, SPDREC,
// SPDOFC of Uhrin 1976, ch. III.B). See README.md beside this file.
#include "helmsman/plugin.hpp"
#include "ras_speed.hpp"

namespace helmsman::ras_speed {
namespace {
void Register(Registry& r) {
  r.Add<GuidanceLaw>(
      "ras_speed", &MakeRasSpeed,
      "RAS speed laws SPDCTR/SPDREC/SPDOFC (+SWCL): speed command from ADX (ch. III.B, Programs #5-#10)");
}
}  // namespace
}  // namespace helmsman::ras_speed

HELMSMAN_PLUGIN("guidance_ras_speed", "1.0.0", helmsman::ras_speed::Register)
