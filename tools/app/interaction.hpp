// helmsman interaction: tabulates InteractionModel types over a grid of ADX (partner offsets
// along A's heading, ship lengths) and ADY (lateral separation, ship lengths), as the thesis's
// Figures II-11/II-12 (SLOPES) and C-1/C-2 (FAMIC), and compares the models:
// DIR/interaction_grid.csv and DIR/interaction_compare.csv.
#pragma once
#include <string>
#include <vector>

#include "helmsman/plugin.hpp"

namespace helmsman::app {

struct InteractionParam {  // --param TYPE.key=value
  std::string model, key, value;
};

struct InteractionOptions {
  // The InteractionModel types; the first is the reference of the comparison. Empty = the default.
  std::vector<std::string> models = {"interaction_slopes", "interaction_famic"};
  std::vector<InteractionParam> params;                // each model's parameters (its `type:` map)
  double dx_min = -1.2, dx_max = 1.2, dx_step = 0.01;  // ADX grid, L
  std::vector<double> dy = {0.0947, 0.1137, 0.1326, 0.1516, 0.1705, 0.1895,
                            0.2084, 0.2274, 0.2463, 0.2653, 0.2842};  // ADY, L
  // Surge speeds of A and B (U); they act only through a model's speed factor.
  double cdot1 = 1.0, cdot2 = 1.0;
  std::string out_dir = "out/interaction";
};

// A model against the first one, over the whole grid: the RMS difference of the force and
// moment on the control ship B, in units of 1e-5.
struct InteractionComparison {
  std::string model, reference_model;
  double rms_dY = 0, rms_dN = 0;
};

struct InteractionResult {
  std::vector<std::string> models;
  long nx = 0;                                     // ADX points per ADY curve
  std::size_t ny = 0;                              // ADY curves
  std::vector<InteractionComparison> comparisons;  // models[1..] against models[0]
  std::string out_dir;
};

// Options that make no grid (non-finite numbers, dx_max <= dx_min, dx_step <= 0, more than
// 1e6 ADX points, no ADY, a parameter of a model that is not selected) are an OptionError
// (app/option_error.hpp); a model's bad parameters are a ConfigError.
InteractionResult Interaction(const InteractionOptions& options, PluginHost& host);

}  // namespace helmsman::app
