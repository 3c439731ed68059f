// Length and speed corrections for ships of different size (README.md, "Ships of
// different length and speed"), shared by interaction_slopes and interaction_famic.
#pragma once
#include <cmath>

#include "helmsman/config.hpp"
#include "helmsman/model.hpp"
#include "helmsman/plugin.hpp"
#include "slopes_model.hpp"

namespace helmsman::slopes {

// Off by default: the thesis's two equal Mariners at 15 kt, bit-identical. When on, the pair's positions (in
// the scenario's length unit, BuildContext::length_ft) are converted to feet and to the table's ship length
// L0 with the pair's mean length Lm = (La + Lb)/2:
//   ADX_table = ADX * (Ls/L0) * (L0/Lm)^x_exponent,  ADY_table = ADY * (Ls/L0) * (L0/Lm)^y_exponent
// and the force/moment on ship k (partner p) is multiplied by
//   (L_p/L_k)^force_exponent * (U_p/U_ref)^speed_exponent,
// U in kt (kin.u * hull->speed_kt()), U_ref = table_speed_kt or (speed_reference: own) U_k.
// For La = Lb = Ls = L0 and U = U0 every factor is exactly 1.0.
struct SizeCorrection {
  bool enabled = false;
  double scenario_length_ft = kThesisLengthFt;  // Ls
  double table_length_ft = kThesisLengthFt;     // L0
  double table_speed_kt = 15.0;                 // U0
  double x_exponent = 1.0, y_exponent = 0.0, force_exponent = 2.0, speed_exponent = 2.0;
  bool speed_own = false;
  struct Factors {
    double sx = 1, sy = 1, fa = 1, fb = 1;
  };
  Factors At(const VesselInfo& a, const VesselInfo& b) const {
    Factors f;
    const double La = a.hull->length_ft(), Lb = b.hull->length_ft();
    const double Lm = 0.5 * (La + Lb);
    const double base = scenario_length_ft / table_length_ft;
    f.sx = base * std::pow(table_length_ft / Lm, x_exponent);
    f.sy = base * std::pow(table_length_ft / Lm, y_exponent);
    const double Ua = a.kin.u * a.hull->speed_kt(), Ub = b.kin.u * b.hull->speed_kt();
    const double refa = speed_own ? Ua : table_speed_kt, refb = speed_own ? Ub : table_speed_kt;
    f.fa =
        std::pow(Lb / La, force_exponent) * (speed_exponent == 0 ? 1.0 : std::pow(Ub / refa, speed_exponent));
    f.fb =
        std::pow(La / Lb, force_exponent) * (speed_exponent == 0 ? 1.0 : std::pow(Ua / refb, speed_exponent));
    return f;
  }
};

inline SizeCorrection ReadSizeCorrection(const ConfigNode& n, const BuildContext& ctx,
                                         double table_length_default) {
  SizeCorrection c;
  ConfigNode d = n.OptionalChild("dissimilar");
  if (d.IsNull()) return c;
  c.enabled = d.Optional<bool>("enabled", false);
  c.table_length_ft = d.Number("table_length_ft", table_length_default, 1e-3, 1e6);
  c.table_speed_kt = d.Number("table_speed_kt", 15.0, 1e-3, 1e3);
  c.x_exponent = d.Number("x_exponent", 1.0, -10.0, 10.0);
  c.y_exponent = d.Number("y_exponent", 0.0, -10.0, 10.0);
  c.force_exponent = d.Number("force_exponent", 2.0, -10.0, 10.0);
  c.speed_exponent = d.Number("speed_exponent", 2.0, -10.0, 10.0);
  c.speed_own = d.Choice("speed_reference", {"table", "own"}, "table") == "own";
  if (c.enabled && !(ctx.length_ft > 0))
    d.Fail("the scenario's length unit (BuildContext::length_ft) is not set", "");
  c.scenario_length_ft = ctx.length_ft > 0 ? ctx.length_ft : kThesisLengthFt;
  return c;
}

}  // namespace helmsman::slopes
