#include "app/interaction.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>

#include "app/option_error.hpp"
#include "helmsman/config.hpp"
#include "helmsman/model.hpp"
#include "helmsman/output.hpp"

namespace helmsman::app {

namespace {

// Numbers in messages: 12 significant digits.
std::string Num(double v) { return FormatNumber(v, 12); }

void CheckOptions(const InteractionOptions& o, const std::vector<std::string>& models) {
  for (const auto& [name, v] : {std::pair<const char*, double>{"dx-min", o.dx_min},
                                {"dx-max", o.dx_max},
                                {"dx-step", o.dx_step},
                                {"cdot1", o.cdot1},
                                {"cdot2", o.cdot2}})
    if (!std::isfinite(v)) throw OptionError(std::string("--") + name + " must be a finite number");
  if (!(o.dx_step > 0) || !(o.dx_max > o.dx_min)) throw OptionError("need dx-max > dx-min and dx-step > 0");
  if (o.dy.empty())
    throw OptionError("--dy is empty; give one or more lateral separations in L, e.g. --dy 0.1,0.2");
  for (double y : o.dy)
    if (!std::isfinite(y)) throw OptionError("--dy: '" + Num(y) + "' is not a finite number");
  for (const auto& p : o.params) {
    if (std::find(models.begin(), models.end(), p.model) == models.end()) {
      std::string list;
      for (const auto& m : models) list += (list.empty() ? "" : ", ") + m;
      throw OptionError("--param " + p.model + "." + p.key + "=" + p.value + ": model '" + p.model +
                        "' is not selected (selected: " + list + "); add --model " + p.model +
                        " or drop the --param");
    }
  }
}

}  // namespace

InteractionResult Interaction(const InteractionOptions& o, PluginHost& host) {
  InteractionResult res;
  res.models = o.models.empty() ? InteractionOptions{}.models : o.models;
  CheckOptions(o, res.models);
  // At most 1e6 ADX points per DY curve (the count is formed in double: no integer overflow).
  const double nx_d = std::floor((o.dx_max - o.dx_min) / o.dx_step + 1e-9) + 1;
  if (!(nx_d <= 1e6))
    throw OptionError("--dx-step " + Num(o.dx_step) + " gives " + Num(nx_d) +
                      " ADX points from --dx-min to --dx-max; "
                      "at most 1000000 are allowed: use a larger step");
  res.nx = static_cast<long>(nx_d);
  res.ny = o.dy.size();
  res.out_dir = o.out_dir;
  const auto& models = res.models;
  const long nx = res.nx;
  // Each model from its parameters as a small YAML map.
  std::vector<std::unique_ptr<InteractionModel>> built;
  for (const auto& m : models) {
    std::string yaml = "type: " + m + "\n";
    for (const auto& p : o.params)
      if (p.model == m) yaml += p.key + ": " + p.value + "\n";
    ConfigNode node = ConfigNode::LoadString(yaml, "--model " + m);
    node.Require<std::string>("type");
    BuildContext ctx;
    built.push_back(host.registry().Get<InteractionModel>(m, node.Child("type"))(node, ctx));
    node.CheckAllKeysUsed();
  }
  std::ostringstream grid, cmp;
  grid << "model,ADX_L,ADY_L,YY1,YN1,YY2,YN2\n" << std::setprecision(10);
  // Force and moment on each ship, in units of 1e-5 (the tables' unit).
  std::vector<std::vector<std::array<double, 2>>> on_b(built.size());
  for (std::size_t k = 0; k < built.size(); ++k) {
    for (double y : o.dy) {
      for (long i = 0; i < nx; ++i) {
        const double x = o.dx_min + i * o.dx_step;
        VesselInfo a{nullptr, Kinematics{0, 0, 0, o.cdot1, 0, 0}};
        VesselInfo b{nullptr, Kinematics{x, y, 0, o.cdot2, 0, 0}};
        // Forces on both ships, as the model applies them (its apply_to).
        const PairForces f = built[k]->Calc(0.0, a, b);
        grid << models[k] << "," << x << "," << y << "," << f.Ya * 1e5 << "," << f.Na * 1e5 << ","
             << f.Yb * 1e5 << "," << f.Nb * 1e5 << "\n";
        on_b[k].push_back({f.Yb * 1e5, f.Nb * 1e5});
      }
    }
  }
  // Differences of every model against the first, per DY curve.
  cmp << "model,reference_model,ADY_L,rms_dY,max_abs_dY,rms_dN,max_abs_dN\n" << std::setprecision(6);
  for (std::size_t k = 1; k < built.size(); ++k) {
    double tot_y = 0, tot_n = 0;
    for (std::size_t j = 0; j < o.dy.size(); ++j) {
      double sy = 0, sn = 0, my = 0, mn = 0;
      for (long i = 0; i < nx; ++i) {
        const auto& r0 = on_b[0][j * nx + i];
        const auto& r1 = on_b[k][j * nx + i];
        const double ey = r1[0] - r0[0], en = r1[1] - r0[1];
        sy += ey * ey;
        sn += en * en;
        my = std::max(my, std::fabs(ey));
        mn = std::max(mn, std::fabs(en));
      }
      tot_y += sy;
      tot_n += sn;
      cmp << models[k] << "," << models[0] << "," << o.dy[j] << "," << std::sqrt(sy / nx) << "," << my << ","
          << std::sqrt(sn / nx) << "," << mn << "\n";
    }
    const double n_all = static_cast<double>(nx * o.dy.size());
    res.comparisons.push_back({models[k], models[0], std::sqrt(tot_y / n_all), std::sqrt(tot_n / n_all)});
  }
  OutputDir dir(o.out_dir);
  WriteFileAtomic(dir.File("interaction_grid.csv"), grid.str());
  WriteFileAtomic(dir.File("interaction_compare.csv"), cmp.str());
  dir.Keep();
  return res;
}

}  // namespace helmsman::app
