// interaction_slopes: ship-ship interaction by table look-up, the thesis's SUBROUTINE
// SLOPES (Appendix A, seed lines 4164-5064), as an InteractionModel plugin around the
// kernel in slopes_model.hpp. See README.md.
#include <cmath>

#include "helmsman/config.hpp"
#include "helmsman/plugin.hpp"
#include "dissimilar.hpp"
#include "slopes_model.hpp"
#include "trans.hpp"

namespace helmsman::slopes {
namespace {

// The data file: the parameter, else the source tree's data/, else the installed copy.
std::string DataFile(const ConfigNode& n, const std::string& key, const std::string& name) {
  return FindPluginData(n, key, name, HELMSMAN_SLOPES_DATA_DIR, "interaction_slopes");
}

class SlopesInteraction : public InteractionModel {
 public:
  SlopesInteraction(Table t, Interp interp, FixArithmetic fix, bool both, SizeCorrection sc)
      : t_(std::move(t)), interp_(interp), fix_(fix), both_(both), sc_(sc) {}
  PairForces Calc(double, const VesselInfo& a, const VesselInfo& b) const override {
    double ADX = 0, ADY = 0;
    Trans(a.kin.psi, b.kin.x - a.kin.x, b.kin.y - a.kin.y, ADX, ADY);  // CALL TRANS(YAW1,DX,DY,ADX,ADY)
    if (!sc_.enabled) {                                                // the thesis, untouched
      const Forces f = Evaluate(t_, interp_, ADX, ADY, fix_);
      PairForces p;
      p.Yb = f.YY2;  // IF12 = KA1*D2 + YY2 (seed 6970)
      p.Nb = f.YN2;  // IF22 = KB1*D2 + YN2
      if (both_) {   // the thesis ignores the forces on the reference ship (seed line 529)
        p.Ya = f.YY1;
        p.Na = f.YN1;
      }
      return p;
    }
    const SizeCorrection::Factors k = sc_.At(a, b);
    const Forces f = Evaluate(t_, interp_, ADX * k.sx, ADY * k.sy, fix_);
    PairForces p;
    p.Yb = f.YY2 * k.fb;
    p.Nb = f.YN2 * k.fb;
    if (both_) {
      p.Ya = f.YY1 * k.fa;
      p.Na = f.YN1 * k.fa;
    }
    return p;
  }

 private:
  Table t_;
  Interp interp_;
  FixArithmetic fix_;
  bool both_;
  SizeCorrection sc_;
};

std::unique_ptr<InteractionModel> Make(const ConfigNode& n, const BuildContext& ctx) {
  const Grid grid =
      n.Choice("grid", {"coded", "physical"}, "coded") == "coded" ? Grid::kCoded : Grid::kPhysical;
  const Interp interp = n.Choice("interpolation", {"legacy", "bilinear"}, "legacy") == "legacy"
                            ? Interp::kLegacy
                            : Interp::kBilinear;
  const FixArithmetic fix = n.Choice("fix_arithmetic", {"ibm360", "ieee_single"}, "ibm360") == "ibm360"
                                ? FixArithmetic::kIbm360
                                : FixArithmetic::kIeeeSingle;
  const bool both = n.Choice("apply_to", {"control", "both"}, "control") == "both";
  const double length_ft = n.Number("length_ft", kThesisLengthFt, 1e-3, 1e6);
  const SizeCorrection sc = ReadSizeCorrection(n, ctx, kThesisLengthFt);
  const std::string y = DataFile(n, "y_table", "slopes_Y_force.csv");
  const std::string w = DataFile(n, "n_table", "slopes_N_moment.csv");
  try {
    return std::make_unique<SlopesInteraction>(LoadTables(y, w, grid, length_ft), interp, fix, both, sc);
  } catch (const DataError& e) {
    throw ConfigError(std::string(e.what()) + " (data for " + n.Where() + ")");
  }
}

void Register(Registry& r) {
  r.Add<InteractionModel>("interaction_slopes", &Make,
                          "ship-ship interaction by table look-up (SLOPES, Uhrin 1976 App. A)");
}

}  // namespace
}  // namespace helmsman::slopes

HELMSMAN_PLUGIN("interaction_slopes", "1.0.0", helmsman::slopes::Register)
