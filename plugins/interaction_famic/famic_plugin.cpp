// interaction_famic: ship-ship interaction by polynomial fits, the thesis's SUBROUTINE
// FAMIC (Appendix C, seed lines 5612-6020), as an InteractionModel plugin around the
// kernel in famic_model.hpp. See README.md.
#include <cmath>

#include "famic_model.hpp"
#include "helmsman/config.hpp"
#include "dissimilar.hpp"
#include "helmsman/plugin.hpp"
#include "trans.hpp"

namespace helmsman::famic {
namespace {

std::string DataFile(const ConfigNode& n, const std::string& key, const std::string& name) {
  return FindPluginData(n, key, name, HELMSMAN_FAMIC_DATA_DIR, "interaction_famic");
}

// Dissimilar ships: slopes::SizeCorrection (plugins/interaction_slopes/dissimilar.hpp).
// FAMIC applies the force factors through its length-correction multipliers, XLP1 (on
// ship A) and XLP2 (on ship B), and the position factors to ADX, ADY; the curves are read
// at the table ship length L0 (XL2 = L0).
using slopes::ReadSizeCorrection;
using slopes::SizeCorrection;

class FamicInteraction : public InteractionModel {
 public:
  FamicInteraction(Coeffs c, Params p, bool both, SizeCorrection sc)
      : c_(std::move(c)), p_(p), both_(both), sc_(sc) {}
  PairForces Calc(double, const VesselInfo& a, const VesselInfo& b) const override {
    double ADX = 0, ADY = 0;
    slopes::Trans(a.kin.psi, b.kin.x - a.kin.x, b.kin.y - a.kin.y, ADX, ADY);
    Forces f;
    if (!sc_.enabled) {  // the thesis, untouched
      f = Evaluate(c_, p_, ADX, ADY, a.kin.u, b.kin.u);
    } else {
      const SizeCorrection::Factors k = sc_.At(a, b);
      Params q = p_;
      q.length_ft = sc_.table_length_ft;  // XL2: the curves' ship length; positions converted below
      q.xlp1 = p_.xlp1 * k.fa;
      q.xlp2 = p_.xlp2 * k.fb;
      f = Evaluate(c_, q, ADX * k.sx, ADY * k.sy, a.kin.u, b.kin.u);
    }
    PairForces out;
    out.Yb = f.YY2;
    out.Nb = f.YN2;
    if (both_) {
      out.Ya = f.YY1;
      out.Na = f.YN1;
    }
    return out;
  }

 private:
  Coeffs c_;
  Params p_;
  bool both_;
  SizeCorrection sc_;
};

std::unique_ptr<InteractionModel> Make(const ConfigNode& n, const BuildContext& ctx) {
  Params p;
  p.x_scale_ft = n.Number("x_scale_ft", 250.0, 1e-3, 1e6);
  p.length_ft = n.Number("length_ft", 527.8, 1e-3, 1e6);
  const std::string sf =
      n.Choice("speed_factor", {"none", "reference_speed_squared", "control_speed_squared"}, "none");
  p.speed = sf == "none" ? Params::kNone
                         : (sf == "reference_speed_squared" ? Params::kReferenceSpeedSquared
                                                            : Params::kControlSpeedSquared);
  ConfigNode lc = n.OptionalChild("length_correction");
  p.xlp1 = lc.Number("xlp1", 1.0, 0.0, 1e3);
  p.xlp2 = lc.Number("xlp2", 1.0, 0.0, 1e3);
  const bool both = n.Choice("apply_to", {"control", "both"}, "control") == "both";
  const SizeCorrection sc = ReadSizeCorrection(n, ctx, 527.8);
  if (sc.enabled && p.speed != Params::kNone && sc.speed_exponent != 0)
    n.Child("speed_factor")
        .Fail("the thesis's speed_factor and dissimilar.speed_exponent would both scale the forces by speed",
              "set speed_factor: none, or dissimilar.speed_exponent: 0");
  const std::string file = DataFile(n, "coefficients", "famic_coefficients.csv");
  try {
    return std::make_unique<FamicInteraction>(LoadCoefficients(file), p, both, sc);
  } catch (const DataError& e) {
    throw ConfigError(std::string(e.what()) + " (data for " + n.Where() + ")");
  }
}

void Register(Registry& r) {
  r.Add<InteractionModel>("interaction_famic", &Make,
                          "ship-ship interaction by polynomial fits (FAMIC, Uhrin 1976 App. C)");
}

}  // namespace
}  // namespace helmsman::famic

HELMSMAN_PLUGIN("interaction_famic", "1.0.0", helmsman::famic::Register)
