// helmsman fit as a function (tools/fit/README.md): least-squares polynomial fits of the
// thesis's switching curve (Table III-5) and interaction curves (Tables C-1/C-2), written to
//   OUT/fit_switching_{coefficients,orders,points,curve}.csv, OUT/fit_switching_summary.json
//   OUT/fit_interaction_{curves,coefficients,points,dense}.csv, OUT/fit_interaction_summary.json
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "app/option_error.hpp"
#include "fit/polyfit.hpp"

namespace helmsman::app {

struct FitOptions {
  enum Procedure { kSwitchingCurve, kInteraction } procedure = kSwitchingCurve;
  std::string out = "out/fit";
  // The orders. Switching curve: a range A-B or a list A,B,... ("": 1-5). Interaction:
  // thesis (Table C-2 'Best Fit (Modified)' orders for DY 50-150 ft, auto for 160-200 ft),
  // auto (AICc choice among 1..18), N (every curve), N,N,... (curves J = 1, 2, ..., as many
  // as listed) ("": thesis). A malformed text is an OptionError.
  std::string orders;
  // Input files; "": the data of the repository (or of the install tree's share/helmsman).
  std::string data;                            // switching points (Table III-4)
  std::string y_data, n_data, famic;           // SLOPES Y and N tables, FAMIC coefficients
  enum Table { kY, kN, kBoth } table = kBoth;  // interaction: which SLOPES tables
  // Interaction: leave out the SLOPES rows I = 1 and 23 (+-550 ft), a zero taper of the table
  // rather than data; then 21 points and ebar = sqrt(sum e^2 / 21).
  bool drop_end_rows = false;
};

// One fit of the switching curve SW(dS).
struct SwitchingCurveFit {
  fit::PolyFit fit;
  double check_rms = NAN;     // rms deviation at the check points (NaN: none)
  double avg_error_ft = NAN;  // rms * the Mariner's length (the thesis's "average error")
  double table_sse = NAN;     // Table III-5's SSE (orders 1-5; NaN otherwise)
};

// One fit of an interaction curve (a SLOPES column).
struct InteractionCurveFit {
  std::string table, curve;  // "y" or "n"; "Y50" ...
  int J = 0;
  double dy_ft = 0;
  std::string order_rule;  // given, Table C-2 modified, auto (AICc)
  fit::PolyFit fit;
  double ebar = NAN;      // sqrt(sse / points)
  int c2_mod_order = -1;  // Table C-2 'Best Fit (Modified)' (-1: not in the table)
  double c2_mod_ebar = NAN;
  double famic_ebar = NAN;  // FAMIC's polynomial against this column (NaN: no FAMIC curve)
};

struct FitResult {
  std::string out;
  std::string data;        // switching curve: the switching points file
  std::size_t points = 0;  // the fit points of every curve
  std::vector<SwitchingCurveFit> switching;
  std::vector<InteractionCurveFit> curves;
  std::vector<std::string> files;  // written, in OUT
};

// Throws ConfigError (a data file), OptionError (orders that are malformed or need more
// points than the data have), Error.
FitResult Fit(const FitOptions& options);

}  // namespace helmsman::app
