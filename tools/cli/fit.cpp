// helmsman fit switching-curve | interaction (app/fit.hpp,
// tools/fit/README.md). Exit codes: 0 ok, 2 usage error (with the fit's usage);
// bad input files throw helmsman::ConfigError (exit 1 in main).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <stdexcept>

#include "app/fit.hpp"
#include "helmsman/config.hpp"
#include "verbs.hpp"

using namespace helmsman;

namespace {

const char* kFitUsage =
    "usage: helmsman fit switching-curve [--orders 1-5] [--data FILE.csv] "
    "[--out DIR]\n"
    "       helmsman fit interaction [--table y|n|both] [--orders "
    "thesis|auto|N|N,N,...]\n"
    "                                [--end-rows keep|drop] [--y-data FILE] "
    "[--n-data FILE]\n"
    "                                [--famic FILE] [--out DIR]\n"
    "  --orders (switching-curve): a range A-B or a list A,B,...; default 1-5\n"
    "  --orders (interaction): thesis = Table C-2 'Best Fit (Modified)' orders "
    "for DY 50-150 ft\n"
    "           and auto for 160-200 ft (default); auto = AICc choice among "
    "1..18; N = every\n"
    "           curve; N,N,... = curves J = 1, 2, ... (as many as listed)\n"
    "  --end-rows drop: leave out the SLOPES rows I = 1 and 23 (+-550 ft), a "
    "zero taper of the\n"
    "           table rather than data; then 21 points and ebar = sqrt(sum e^2 "
    "/ 21)\n"
    "  --out DIR (default out/fit)\n";

struct FitUsage : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Simple "--key value" options; unknown ones are usage errors.
std::map<std::string, std::string> ParseOptions(const std::vector<std::string>& args, std::size_t from,
                                                const std::vector<std::string>& allowed) {
  std::map<std::string, std::string> o;
  for (std::size_t i = from; i < args.size(); ++i) {
    std::string k = args[i], v;
    const auto eq = k.find('=');
    if (k.rfind("--", 0) == 0 && eq != std::string::npos) {
      v = k.substr(eq + 1);
      k = k.substr(0, eq);
    } else {
      if (i + 1 >= args.size()) throw FitUsage(k + " needs a value");
      v = args[++i];
    }
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == k;
    if (!ok) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw FitUsage("unknown option '" + k + "'; allowed: " + list);
    }
    o[k] = v;
  }
  return o;
}

std::string Opt(const std::map<std::string, std::string>& o, const std::string& k, const std::string& def) {
  auto it = o.find(k);
  return it == o.end() ? def : it->second;
}

int SwitchingCurve(const std::map<std::string, std::string>& opts, bool quiet) {
  app::FitOptions o;
  o.procedure = app::FitOptions::kSwitchingCurve;
  o.orders = Opt(opts, "--orders", "");
  o.data = Opt(opts, "--data", "");
  o.out = Opt(opts, "--out", "out/fit");
  const app::FitResult r = app::Fit(o);
  if (!quiet) {
    std::cout << "switching curve SW(dS): " << r.points << " points from " << r.data << "\n";
    std::cout << "order  sse           (Table III-5)  avg error ft\n";
    for (const auto& s : r.switching) {
      char b[160];
      std::snprintf(b, sizeof b, "%5d  %-12.5g  %-13s  %.4g%s\n", s.fit.order, s.fit.sse,
                    std::isnan(s.table_sse) ? "-" : FormatNumber(s.table_sse, 5).c_str(), s.avg_error_ft,
                    s.fit.ill_conditioned ? "  (ill-conditioned)" : "");
      std::cout << b;
    }
  }
  std::cout << "wrote " << r.out << "/fit_switching_{coefficients,orders,points,curve}.csv and " << r.out
            << "/fit_switching_summary.json\n";
  return 0;
}

int Interaction(const std::map<std::string, std::string>& opts, bool quiet) {
  app::FitOptions o;
  o.procedure = app::FitOptions::kInteraction;
  const std::string table = Opt(opts, "--table", "both");
  if (table != "y" && table != "n" && table != "both")
    throw FitUsage("--table: '" + table + "' is not a table; allowed: y, n, both");
  o.table = table == "y" ? app::FitOptions::kY : table == "n" ? app::FitOptions::kN : app::FitOptions::kBoth;
  o.orders = Opt(opts, "--orders", "");
  o.out = Opt(opts, "--out", "out/fit");
  const std::string end_rows = Opt(opts, "--end-rows", "keep");
  if (end_rows != "keep" && end_rows != "drop")
    throw FitUsage("--end-rows: '" + end_rows + "' is not a choice; allowed: keep, drop");
  o.drop_end_rows = end_rows == "drop";
  o.y_data = Opt(opts, "--y-data", "");
  o.n_data = Opt(opts, "--n-data", "");
  o.famic = Opt(opts, "--famic", "");
  const app::FitResult r = app::Fit(o);
  if (!quiet) {
    std::cout << "curve  order  sum e^2     ebar    (C-2 mod: order ebar)  "
                 "FAMIC-vs-SLOPES ebar\n";
    for (const auto& c : r.curves) {
      char b[200];
      std::snprintf(b, sizeof b, "%-5s  %5d  %-10.5g  %-6.3f  %-22s %s%s\n", c.curve.c_str(), c.fit.order,
                    c.fit.sse, c.ebar,
                    c.c2_mod_order >= 0
                        ? (std::to_string(c.c2_mod_order) + " " + FormatNumber(c.c2_mod_ebar, 4)).c_str()
                        : "-",
                    std::isnan(c.famic_ebar) ? "-" : FormatNumber(c.famic_ebar, 4).c_str(),
                    c.fit.ill_conditioned ? "  (ill-conditioned)" : "");
      std::cout << b;
    }
  }
  std::cout << "wrote " << r.out << "/fit_interaction_{curves,coefficients,points,dense}.csv and " << r.out
            << "/fit_interaction_summary.json\n";
  return 0;
}

}  // namespace

int CliFit(const std::vector<std::string>& args, const CliContext& ctx) {
  try {
    if (args.empty() || args[0] == "-h" || args[0] == "--help") {
      if (args.empty()) throw FitUsage("fit needs a procedure: switching-curve or interaction");
      std::cout << kFitUsage;
      return 0;
    }
    if (args[0] == "switching-curve")
      return SwitchingCurve(ParseOptions(args, 1, {"--orders", "--data", "--out"}), ctx.quiet);
    if (args[0] == "interaction")
      return Interaction(
          ParseOptions(args, 1,
                       {"--table", "--orders", "--out", "--end-rows", "--y-data", "--n-data", "--famic"}),
          ctx.quiet);
    throw FitUsage("unknown fit procedure '" + args[0] + "'; allowed: switching-curve, interaction");
  } catch (const FitUsage& e) {
    std::cerr << "helmsman: fit: " << e.what() << "\n" << kFitUsage;
    return 2;
  } catch (const app::OptionError& e) {
    std::cerr << "helmsman: fit: " << e.what() << "\n" << kFitUsage;
    return 2;
  }
}
