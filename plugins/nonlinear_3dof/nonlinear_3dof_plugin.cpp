#include <memory>

#include "helmsman/plugin.hpp"
#include "nonlinear_3dof.hpp"

namespace {
void Register(helmsman::Registry& r) {
  r.AddHull(
      "nonlinear_3dof",
      [](const helmsman::HullContext& c) {
        return std::make_unique<helmsman::nonlinear3dof::Nonlinear3Dof>(c);
      },
      "Abkowitz-style nonlinear 3-DOF hull; Taylor-expansion terms by name from the hull YAML");
}
}  // namespace

HELMSMAN_PLUGIN("nonlinear_3dof", "1.0.0", Register)
