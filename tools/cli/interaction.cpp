// helmsman interaction [--model TYPE ...] [--param TYPE.key=value ...] [--dx-min L] [--dx-max L]
// [--dx-step L] [--dy L,L,...] [--cdot1 U] [--cdot2 U] [--out DIR]
#include <boost/program_options.hpp>

#include <cmath>
#include <iostream>

#include "app/interaction.hpp"
#include "verbs.hpp"

namespace po = boost::program_options;
using namespace helmsman;

namespace {

// --dy: a comma-separated list of finite numbers; an empty list or an empty entry is an error.
std::vector<double> DyOption(const std::string& dys) {
  if (dys.find_first_not_of(" ") == std::string::npos)
    throw UsageError("--dy is empty; give one or more lateral separations in L, e.g. --dy 0.1,0.2");
  std::vector<std::string> toks;
  for (std::size_t a = 0;;) {
    const std::size_t b = dys.find(',', a);
    toks.push_back(dys.substr(a, b == std::string::npos ? std::string::npos : b - a));
    if (b == std::string::npos) break;
    a = b + 1;
  }
  std::vector<double> dy;
  for (const auto& tok : toks) {
    if (tok.find_first_not_of(" ") == std::string::npos)
      throw UsageError("--dy '" + dys + "' has an empty entry; give numbers separated by single commas");
    double v = NAN;
    try {
      std::size_t end = 0;
      v = std::stod(tok, &end);
      if (tok.find_first_not_of(" ", end) != std::string::npos) v = NAN;
    } catch (...) {
    }
    if (!std::isfinite(v)) throw UsageError("--dy: '" + tok + "' is not a finite number");
    dy.push_back(v);
  }
  return dy;
}

// --param TYPE.key=value
app::InteractionParam ParamOption(const std::string& p) {
  const auto dot = p.find('.'), eq = p.find('=');
  if (dot == std::string::npos || eq == std::string::npos || dot > eq || dot == 0 || eq == dot + 1)
    throw UsageError("--param " + p +
                     ": expected TYPE.key=value, e.g. --param interaction_famic.speed_factor=...");
  return {p.substr(0, dot), p.substr(dot + 1, eq - dot - 1), p.substr(eq + 1)};
}

}  // namespace

int CliInteraction(const std::vector<std::string>& args, const CliContext& ctx) {
  po::options_description od("interaction");
  app::InteractionOptions o;
  std::vector<std::string> models, params;
  std::string dys;
  od.add_options()("model", po::value(&models)->composing())("param", po::value(&params)->composing())(
      "dx-min", po::value(&o.dx_min))("dx-max", po::value(&o.dx_max))("dx-step", po::value(&o.dx_step))(
      "dy", po::value(&dys))("cdot1", po::value(&o.cdot1))("cdot2", po::value(&o.cdot2))(
      "out", po::value(&o.out_dir));
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(od).run(), vm);
  po::notify(vm);
  if (!models.empty()) o.models = models;
  if (vm.count("dy")) o.dy = DyOption(dys);
  for (const auto& p : params) o.params.push_back(ParamOption(p));
  const app::InteractionResult r = app::Interaction(o, CliHost(ctx));
  std::cout << "interaction: " << r.models.size() << " model(s), " << r.nx << " x " << r.ny << " points\n";
  for (const auto& c : r.comparisons)
    std::cout << "  " << c.model << " - " << c.reference_model << ": RMS difference on the control ship Y "
              << c.rms_dY << "e-5, N " << c.rms_dN << "e-5\n";
  std::cout << "wrote " << r.out_dir << "/interaction_grid.csv and " << r.out_dir
            << "/interaction_compare.csv\n";
  return 0;
}
