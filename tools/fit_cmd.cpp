// `helmsman fit switching-curve | interaction`: see tools/fit/README.md.
#include "fit_cmd.hpp"

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/filesystem.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "fit_data.hpp"
#include "helmsman/errors.hpp"
#include "helmsman/output.hpp"
#include "polyfit.hpp"

namespace fs = boost::filesystem;
using namespace helmsman;
using namespace helmsman::fit;

namespace {

constexpr double kShipLengthFt = 527.8;  // Mariner L; "average error" in ft = rms(SW) x L (V35)
constexpr int kSlopesPoints = 23;        // Table C-2: ebar = sqrt(sum e^2 / 23)
constexpr int kMaxOrder = 18;            // FAMIC's highest power (X1..X18)

const char* kFitUsage =
    "usage: helmsman fit switching-curve [--orders 1-5] [--data FILE.csv] [--out DIR]\n"
    "       helmsman fit interaction [--table y|n|both] [--orders thesis|auto|N|N,N,...]\n"
    "                                [--end-rows keep|drop] [--y-data FILE] [--n-data FILE]\n"
    "                                [--famic FILE] [--out DIR]\n"
    "  --orders (switching-curve): a range A-B or a list A,B,...; default 1-5\n"
    "  --orders (interaction): thesis = Table C-2 'Best Fit (Modified)' orders for DY 50-150 ft\n"
    "           and auto for 160-200 ft (default); auto = AICc choice among 1..18; N = every\n"
    "           curve; N,N,... = curves J = 1, 2, ... (as many as listed)\n"
    "  --end-rows drop: leave out the SLOPES rows I = 1 and 23 (+-550 ft), a zero taper of the\n"
    "           table rather than data; then 21 points and ebar = sqrt(sum e^2 / 21)\n"
    "  --out DIR (default out/fit)\n";

struct FitUsage : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Table III-5 as printed (seed lines 1468-1477): c0..c5 per order, and the SSE.
const std::array<std::array<double, 6>, 5> kTableIII5 = {{
    {0.524, 0.367928, 0, 0, 0, 0},
    {0.481, 0.582011, -0.194621, 0, 0, 0},
    {0.496, 0.449472, 0.0927511, -0.174164, 0, 0},
    {0.521, 0.120113, 1.29791, -1.82096, 0.748543, 0},
    {0.554, -0.409977, 4.08065, -8.04233, 6.93243, -2.24869},
}};
const std::array<double, 5> kTableIII5Sse = {2.2911e-3, 2.9117e-4, 1.9748e-4, 1.0517e-4, 6.5732e-5};
// The thesis's "average error" (seed line 1460), ft; 0 = not quoted.
const std::array<double, 5> kAvgErrorFt = {8.0, 2.848, 0, 0, 1.35};

// Table C-2 (seed lines 5714-5738): best fit order, sum e^2, ebar; modified order, sum e^2, ebar.
struct C2Row {
  const char* curve;
  int best_order;
  double best_sse, best_ebar;
  int mod_order;
  double mod_sse, mod_ebar;
};
const C2Row kTableC2[] = {
    {"Y50", 15, 2.1664, 0.307, 8, 70.345, 1.749},     {"Y60", 15, 2.1462, 0.305, 14, 2.1703, 0.307},
    {"Y70", 15, 0.41727, 0.135, 12, 1.1915, 0.228},   {"Y80", 15, 0.71421, 0.176, 18, 0.87588, 0.195},
    {"Y90", 15, 1.2793, 0.236, 14, 1.2981, 0.238},    {"Y100", 16, 1.1573, 0.224, 16, 1.1573, 0.224},
    {"Y110", 15, 1.2798, 0.236, 13, 1.3400, 0.241},   {"Y120", 15, 0.39722, 0.131, 13, 0.77148, 0.183},
    {"Y130", 15, 0.54194, 0.154, 18, 0.66737, 0.170}, {"Y140", 15, 0.77259, 0.183, 16, 1.0620, 0.215},
    {"Y150", 15, 0.26589, 0.108, 13, 0.44726, 0.139}, {"N50", 17, 0.80547, 0.187, 16, 0.80572, 0.187},
    {"N60", 18, 0.63879, 0.167, 14, 0.73449, 0.179},  {"N70", 17, 0.57433, 0.158, 14, 0.59042, 0.160},
    {"N80", 14, 0.43632, 0.138, 14, 0.43632, 0.138},  {"N90", 17, 0.77685, 0.184, 12, 0.83329, 0.190},
    {"N100", 15, 0.48934, 0.146, 12, 0.67948, 0.172}, {"N110", 15, 0.25701, 0.106, 14, 0.59247, 0.160},
    {"N120", 15, 0.29538, 0.113, 13, 0.62067, 0.164}, {"N130", 15, 0.051807, 0.047, 14, 0.064323, 0.053},
    {"N140", 15, 0.13166, 0.076, 10, 0.30835, 0.116}, {"N150", 15, 0.11837, 0.072, 12, 0.16549, 0.085},
};
const C2Row* FindC2(const std::string& curve) {
  for (const auto& r : kTableC2)
    if (curve == r.curve) return &r;
  return nullptr;
}

std::string G(double v, int digits = 10) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  char b[40];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}
std::string J(double v, int digits = 10) { return std::isfinite(v) ? G(v, digits) : "null"; }

// The repository or install tree file `rel` (e.g. "configs/uhrin1976/x.csv"), or `share_rel`
// under <prefix>/share/helmsman.
std::string FindData(const std::string& rel, const std::string& share_rel) {
  fs::path src = fs::path(HELMSMAN_SOURCE_DIR) / rel;
  if (fs::exists(src)) return src.string();
  fs::path share =
      boost::dll::program_location().parent_path().parent_path() / "share" / "helmsman" / share_rel;
  if (fs::exists(share)) return share.string();
  return src.string();  // the error then names the source-tree path
}

int ParseInt(const std::string& s, const std::string& opt) {
  std::size_t pos = 0;
  int v = 0;
  try {
    v = std::stoi(s, &pos);
  } catch (const std::exception&) {
    pos = std::string::npos;
  }
  if (pos != s.size()) throw FitUsage(opt + ": '" + s + "' is not an integer");
  if (v < 0 || v > kMaxOrder)
    throw FitUsage(opt + ": order " + s + " out of range; allowed 0.." + std::to_string(kMaxOrder));
  return v;
}

std::vector<int> ParseOrderList(const std::string& s, const std::string& opt) {
  std::vector<int> out;
  const auto dash = s.find('-');
  if (dash != std::string::npos && s.find(',') == std::string::npos) {
    const int a = ParseInt(s.substr(0, dash), opt), b = ParseInt(s.substr(dash + 1), opt);
    if (b < a) throw FitUsage(opt + ": empty range '" + s + "'");
    for (int k = a; k <= b; ++k) out.push_back(k);
    return out;
  }
  std::stringstream ss(s);
  std::string tok;
  while (std::getline(ss, tok, ',')) out.push_back(ParseInt(tok, opt));
  if (out.empty()) throw FitUsage(opt + ": no orders given");
  return out;
}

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

void MakeDir(const std::string& dir) {
  boost::system::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the output directory (" + ec.message() + ")");
}

// ------------------------------------------------------------------------------------------
int SwitchingCurve(const std::map<std::string, std::string>& o, bool quiet) {
  const std::vector<int> orders = ParseOrderList(Opt(o, "--orders", "1-5"), "--orders");
  const std::string data = Opt(o, "--data",
                               FindData("configs/uhrin1976/table_III_4_switching_points.csv",
                                        "configs/uhrin1976/table_III_4_switching_points.csv"));
  const std::string out = Opt(o, "--out", "out/fit");
  const SwitchingPoints p = LoadSwitchingPoints(data);
  for (int m : orders)
    if (static_cast<std::size_t>(m) + 1 > p.dS.size())
      throw FitUsage("--orders: order " + std::to_string(m) + " needs at least " + std::to_string(m + 1) +
                     " fit points; " + data + " has " + std::to_string(p.dS.size()));
  std::vector<PolyFit> fits;
  for (int m : orders) fits.push_back(FitPolynomial(p.dS, p.SW, m));

  std::ostringstream coef, ord, pts, curve, js;
  coef << "order,power,coefficient,table_III_5,abs_diff,rel_diff\n";
  ord << "order,n,sse,table_III_5_sse,sse_rel_diff,rms,avg_error_ft,thesis_avg_error_ft,check_rms,cond_"
         "scaled,cond_raw,"
         "ill_conditioned\n";
  std::vector<double> check_rms;
  for (const PolyFit& f : fits) {
    const bool printed = f.order >= 1 && f.order <= 5;
    for (int k = 0; k <= f.order; ++k) {
      const double c = f.coefficients[static_cast<std::size_t>(k)];
      coef << f.order << "," << k << "," << G(c);
      if (printed) {
        const double t = kTableIII5[static_cast<std::size_t>(f.order - 1)][static_cast<std::size_t>(k)];
        coef << "," << G(t) << "," << G(std::fabs(c - t), 4) << ","
             << G(t != 0 ? std::fabs(c - t) / std::fabs(t) : 0, 4);
      } else {
        coef << ",,,";
      }
      coef << "\n";
    }
    double cs = 0;
    for (std::size_t i = 0; i < p.check_dS.size(); ++i) {
      const double e = p.check_SW[i] - EvalPolynomial(f.coefficients, p.check_dS[i]);
      cs += e * e;
    }
    check_rms.push_back(p.check_dS.empty() ? NAN : std::sqrt(cs / p.check_dS.size()));
    const double tsse = printed ? kTableIII5Sse[static_cast<std::size_t>(f.order - 1)] : NAN;
    const double tavg = printed && kAvgErrorFt[static_cast<std::size_t>(f.order - 1)] > 0
                            ? kAvgErrorFt[static_cast<std::size_t>(f.order - 1)]
                            : NAN;
    ord << f.order << "," << f.n << "," << G(f.sse) << "," << (printed ? G(tsse) : "") << ","
        << (printed ? G(std::fabs(f.sse - tsse) / tsse, 4) : "") << "," << G(f.rms) << ","
        << G(f.rms * kShipLengthFt) << "," << (std::isfinite(tavg) ? G(tavg) : "") << ","
        << (std::isfinite(check_rms.back()) ? G(check_rms.back()) : "") << "," << G(f.cond_scaled, 6) << ","
        << G(f.cond_raw, 6) << "," << (f.ill_conditioned ? 1 : 0) << "\n";
  }
  pts << "set,dS,SW";
  curve << "dS";
  for (const PolyFit& f : fits) {
    pts << ",fit" << f.order;
    curve << ",fit" << f.order;
  }
  pts << "\n";
  curve << "\n";
  auto row = [&](const char* set, double x, double y) {
    pts << set << "," << G(x) << "," << G(y);
    for (const PolyFit& f : fits) pts << "," << G(EvalPolynomial(f.coefficients, x));
    pts << "\n";
  };
  for (std::size_t i = 0; i < p.dS.size(); ++i) row("fit", p.dS[i], p.SW[i]);
  for (std::size_t i = 0; i < p.check_dS.size(); ++i) row("check", p.check_dS[i], p.check_SW[i]);
  double lo = p.dS[0], hi = p.dS[0];
  for (double x : p.dS) lo = std::min(lo, x), hi = std::max(hi, x);
  const int steps = 180;
  for (int s = 0; s <= steps; ++s) {
    const double x = lo + (hi - lo) * s / steps;
    curve << G(x);
    for (const PolyFit& f : fits) curve << "," << G(EvalPolynomial(f.coefficients, x));
    curve << "\n";
  }

  js << "{\n  \"what\": \"switching curve SW(dS), least squares, Table III-5\",\n";
  js << "  \"data\": \"" << JsonEscape(data) << "\",\n  \"n_fit\": " << p.dS.size()
     << ",\n  \"n_check\": " << p.check_dS.size() << ",\n";
  js << "  \"method\": \"Householder QR (column pivoting) on the Vandermonde in x/max|x|\",\n";
  js << "  \"avg_error_ft_definition\": \"sqrt(SSE/n) * 527.8 ft\",\n  \"fits\": [\n";
  for (std::size_t i = 0; i < fits.size(); ++i) {
    const PolyFit& f = fits[i];
    const bool printed = f.order >= 1 && f.order <= 5;
    js << "    {\"order\": " << f.order << ", \"coefficients\": [";
    for (int k = 0; k <= f.order; ++k)
      js << (k ? ", " : "") << J(f.coefficients[static_cast<std::size_t>(k)]);
    js << "], \"sse\": " << J(f.sse) << ", \"rms\": " << J(f.rms)
       << ", \"avg_error_ft\": " << J(f.rms * kShipLengthFt) << ", \"check_rms\": " << J(check_rms[i])
       << ", \"cond_scaled\": " << J(f.cond_scaled, 6) << ", \"cond_raw\": " << J(f.cond_raw, 6)
       << ", \"ill_conditioned\": " << (f.ill_conditioned ? "true" : "false");
    if (printed) {
      js << ", \"table_III_5\": {\"coefficients\": [";
      for (int k = 0; k <= f.order; ++k)
        js << (k ? ", " : "")
           << J(kTableIII5[static_cast<std::size_t>(f.order - 1)][static_cast<std::size_t>(k)]);
      js << "], \"sse\": " << J(kTableIII5Sse[static_cast<std::size_t>(f.order - 1)]) << "}";
      if (kAvgErrorFt[static_cast<std::size_t>(f.order - 1)] > 0)
        js << ", \"thesis_avg_error_ft\": " << J(kAvgErrorFt[static_cast<std::size_t>(f.order - 1)]);
    }
    js << "}" << (i + 1 < fits.size() ? "," : "") << "\n";
  }
  js << "  ]\n}\n";

  MakeDir(out);
  const std::vector<std::pair<std::string, std::string>> files = {
      {"fit_switching_coefficients.csv", coef.str()},
      {"fit_switching_orders.csv", ord.str()},
      {"fit_switching_points.csv", pts.str()},
      {"fit_switching_curve.csv", curve.str()},
      {"fit_switching_summary.json", js.str()}};
  for (const auto& f : files) WriteFileAtomic((fs::path(out) / f.first).string(), f.second);
  if (!quiet) {
    std::cout << "switching curve SW(dS): " << p.dS.size() << " points from " << data << "\n";
    std::cout << "order  sse           (Table III-5)  avg error ft\n";
    for (const PolyFit& f : fits) {
      char b[160];
      const bool printed = f.order >= 1 && f.order <= 5;
      std::snprintf(b, sizeof b, "%5d  %-12.5g  %-13s  %.4g%s\n", f.order, f.sse,
                    printed ? G(kTableIII5Sse[static_cast<std::size_t>(f.order - 1)], 5).c_str() : "-",
                    f.rms * kShipLengthFt, f.ill_conditioned ? "  (ill-conditioned)" : "");
      std::cout << b;
    }
  }
  std::cout << "wrote " << out << "/fit_switching_{coefficients,orders,points,curve}.csv and " << out
            << "/fit_switching_summary.json\n";
  return 0;
}

// ------------------------------------------------------------------------------------------
struct CurveResult {
  std::string table, curve;
  int J = 0;
  double dy_ft = 0;
  std::string order_rule;
  PolyFit fit;
  const C2Row* c2 = nullptr;
  const std::vector<double>* famic = nullptr;
  double famic_sse = NAN;           // FAMIC polynomial vs this SLOPES column
  double famic_recovery_err = NAN;  // max |c - c_famic| / max|c_famic| refitting FAMIC's own nodes
  int famic_order = -1;
};

int Interaction(const std::map<std::string, std::string>& o, bool quiet) {
  const std::string table = Opt(o, "--table", "both");
  if (table != "y" && table != "n" && table != "both")
    throw FitUsage("--table: '" + table + "' is not a table; allowed: y, n, both");
  const std::string orders_s = Opt(o, "--orders", "thesis");
  const std::string out = Opt(o, "--out", "out/fit");
  const std::string end_rows = Opt(o, "--end-rows", "keep");
  if (end_rows != "keep" && end_rows != "drop")
    throw FitUsage("--end-rows: '" + end_rows + "' is not a choice; allowed: keep, drop");
  const bool drop_ends = end_rows == "drop";
  const std::string ydata = Opt(o, "--y-data",
                                FindData("plugins/interaction_slopes/data/slopes_Y_force.csv",
                                         "interaction_slopes/slopes_Y_force.csv"));
  const std::string ndata = Opt(o, "--n-data",
                                FindData("plugins/interaction_slopes/data/slopes_N_moment.csv",
                                         "interaction_slopes/slopes_N_moment.csv"));
  const std::string famic_file = Opt(o, "--famic",
                                     FindData("plugins/interaction_famic/data/famic_coefficients.csv",
                                              "interaction_famic/famic_coefficients.csv"));
  std::vector<int> fixed;
  const bool rule_thesis = orders_s == "thesis", rule_auto = orders_s == "auto";
  if (!rule_thesis && !rule_auto) fixed = ParseOrderList(orders_s, "--orders");
  const auto famic = LoadFamicCoefficients(famic_file);

  std::vector<CurveResult> res;
  std::vector<double> X;
  std::vector<int> rows_used;  // 0-based SLOPES rows
  for (int i = 1; i <= kSlopesPoints; ++i) {
    if (drop_ends && (i == 1 || i == kSlopesPoints)) continue;
    X.push_back(0.2 * (i - 12));  // X = DX_ft/250, DX_ft = 50(I-12)
    rows_used.push_back(i - 1);
  }
  const int npts = static_cast<int>(X.size());
  std::map<std::string, std::vector<double>> data_of;  // curve -> values
  for (const char* tb : {"y", "n"}) {
    if (table != "both" && table != tb) continue;
    const SlopesTable t = LoadSlopesTable(std::string(tb) == "y" ? ydata : ndata);
    const std::size_t ncols = fixed.size() > 1 ? std::min(fixed.size(), t.values.size()) : t.values.size();
    for (std::size_t j = 0; j < ncols; ++j) {
      CurveResult r;
      r.table = tb;
      r.J = static_cast<int>(j + 1);
      r.dy_ft = 50.0 + 10.0 * j;
      r.curve = (std::string(tb) == "y" ? "Y" : "N") + std::to_string(static_cast<int>(r.dy_ft));
      r.c2 = FindC2(r.curve);
      auto fm = famic.find(r.curve);
      if (fm != famic.end()) r.famic = &fm->second;
      std::vector<double> y;
      for (int i : rows_used) y.push_back(t.values[j][static_cast<std::size_t>(i)]);
      int m;
      if (fixed.size() == 1) {
        m = fixed[0];
        r.order_rule = "given";
      } else if (fixed.size() > 1) {
        m = fixed[j];
        r.order_rule = "given";
      } else if (rule_thesis && r.c2) {
        m = r.c2->mod_order;
        r.order_rule = "Table C-2 modified";
      } else {
        m = AutoOrder(X, y, kMaxOrder);
        r.order_rule = "auto (AICc)";
        if (m == 0) m = 1;
      }
      r.fit = FitPolynomial(X, y, m);
      if (r.famic) {
        double s = 0;
        std::vector<double> fy;
        for (std::size_t i = 0; i < X.size(); ++i) {
          const double e = y[i] - EvalPolynomial(*r.famic, X[i]);
          s += e * e;
          fy.push_back(EvalPolynomial(*r.famic, X[i]));
        }
        r.famic_sse = s;
        r.famic_order = static_cast<int>(r.famic->size()) - 1;
        const PolyFit back = FitPolynomial(X, fy, r.famic_order);
        double md = 0, mc = 0;
        for (std::size_t k = 0; k < r.famic->size(); ++k) {
          md = std::max(md, std::fabs(back.coefficients[k] - (*r.famic)[k]));
          mc = std::max(mc, std::fabs((*r.famic)[k]));
        }
        r.famic_recovery_err = md / mc;
      }
      data_of[r.curve] = y;
      res.push_back(std::move(r));
    }
  }

  std::ostringstream cur, coef, pts, dense, js;
  cur << "table,curve,J,dy_ft,order_rule,order,n,sse,ebar,cond_scaled,cond_raw,ill_conditioned,c2_best_order,"
         "c2_best_sse,c2_best_ebar,c2_mod_order,c2_mod_sse,c2_mod_ebar,famic_order,famic_sse_vs_slopes,"
         "famic_ebar_vs_slopes,famic_recovery_rel_err\n";
  coef << "table,curve,J,dy_ft,order,power,coefficient,famic\n";
  pts << "table,curve,J,dy_ft,I,X,DX_ft,data,fit,residual,famic\n";
  dense << "table,curve,J,dy_ft,X,DX_ft,fit,famic\n";
  for (const CurveResult& r : res) {
    const PolyFit& f = r.fit;
    const std::string head = r.table + "," + r.curve + "," + std::to_string(r.J) + "," + G(r.dy_ft);
    cur << head << "," << r.order_rule << "," << f.order << "," << f.n << "," << G(f.sse) << ","
        << G(std::sqrt(f.sse / npts)) << "," << G(f.cond_scaled, 6) << "," << G(f.cond_raw, 6) << ","
        << (f.ill_conditioned ? 1 : 0);
    if (r.c2)
      cur << "," << r.c2->best_order << "," << G(r.c2->best_sse) << "," << G(r.c2->best_ebar) << ","
          << r.c2->mod_order << "," << G(r.c2->mod_sse) << "," << G(r.c2->mod_ebar);
    else
      cur << ",,,,,,";
    if (r.famic)
      cur << "," << r.famic_order << "," << G(r.famic_sse) << "," << G(std::sqrt(r.famic_sse / npts)) << ","
          << G(r.famic_recovery_err, 4);
    else
      cur << ",,,,";
    cur << "\n";
    const int kmax = std::max(f.order, r.famic ? r.famic_order : 0);
    for (int k = 0; k <= kmax; ++k) {
      coef << head << "," << f.order << "," << k << ",";
      if (k <= f.order) coef << G(f.coefficients[static_cast<std::size_t>(k)]);
      coef << ",";
      if (r.famic && k <= r.famic_order) coef << G((*r.famic)[static_cast<std::size_t>(k)]);
      coef << "\n";
    }
    const auto& y = data_of.at(r.curve);
    for (std::size_t i = 0; i < X.size(); ++i) {
      const double p = EvalPolynomial(f.coefficients, X[i]);
      pts << head << "," << (rows_used[i] + 1) << "," << G(X[i]) << "," << G(X[i] * 250.0) << "," << G(y[i])
          << "," << G(p) << "," << G(y[i] - p) << "," << (r.famic ? G(EvalPolynomial(*r.famic, X[i])) : "")
          << "\n";
    }
    for (int s = -110; s <= 110; ++s) {
      const double x = 0.02 * s;
      dense << head << "," << G(x) << "," << G(x * 250.0) << "," << G(EvalPolynomial(f.coefficients, x))
            << "," << (r.famic ? G(EvalPolynomial(*r.famic, x)) : "") << "\n";
    }
  }
  int n_ill = 0;
  for (const CurveResult& r : res) n_ill += r.fit.ill_conditioned ? 1 : 0;
  js << "{\n  \"what\": \"interaction curve fits of the SLOPES table (Tables C-1/C-2 procedure)\",\n";
  js << "  \"y_data\": \"" << JsonEscape(ydata) << "\",\n  \"n_data\": \"" << JsonEscape(ndata) << "\",\n";
  js << "  \"famic\": \"" << JsonEscape(famic_file) << "\",\n  \"orders\": \"" << JsonEscape(orders_s)
     << "\",\n";
  js << "  \"variable\": \"X = DX_ft/250 = 0.2*(I-12), DX_ft = -550..+550 ft every 50 ft\",\n";
  js << "  \"end_rows\": \"" << end_rows << "\",\n  \"n_points\": " << npts << ",\n";
  js << "  \"ebar_definition\": \"sqrt(sum e^2 / n_points) (Table C-2: n = 23)\",\n  "
        "\"ill_conditioned_count\": "
     << n_ill << ",\n";
  js << "  \"curves\": [\n";
  for (std::size_t i = 0; i < res.size(); ++i) {
    const CurveResult& r = res[i];
    js << "    {\"curve\": \"" << r.curve << "\", \"J\": " << r.J << ", \"dy_ft\": " << J(r.dy_ft)
       << ", \"order\": " << r.fit.order << ", \"order_rule\": \"" << r.order_rule
       << "\", \"sse\": " << J(r.fit.sse) << ", \"ebar\": " << J(std::sqrt(r.fit.sse / npts))
       << ", \"cond_scaled\": " << J(r.fit.cond_scaled, 6) << ", \"cond_raw\": " << J(r.fit.cond_raw, 6)
       << ", \"ill_conditioned\": " << (r.fit.ill_conditioned ? "true" : "false");
    if (!r.fit.note.empty()) js << ", \"note\": \"" << JsonEscape(r.fit.note) << "\"";
    if (r.c2)
      js << ", \"table_C_2\": {\"best_order\": " << r.c2->best_order
         << ", \"best_sse\": " << J(r.c2->best_sse) << ", \"best_ebar\": " << J(r.c2->best_ebar)
         << ", \"mod_order\": " << r.c2->mod_order << ", \"mod_sse\": " << J(r.c2->mod_sse)
         << ", \"mod_ebar\": " << J(r.c2->mod_ebar) << "}";
    if (r.famic)
      js << ", \"famic_sse_vs_slopes\": " << J(r.famic_sse)
         << ", \"famic_ebar_vs_slopes\": " << J(std::sqrt(r.famic_sse / npts))
         << ", \"famic_recovery_rel_err\": " << J(r.famic_recovery_err, 4);
    js << "}" << (i + 1 < res.size() ? "," : "") << "\n";
  }
  js << "  ]\n}\n";

  MakeDir(out);
  const std::vector<std::pair<std::string, std::string>> files = {
      {"fit_interaction_curves.csv", cur.str()},
      {"fit_interaction_coefficients.csv", coef.str()},
      {"fit_interaction_points.csv", pts.str()},
      {"fit_interaction_dense.csv", dense.str()},
      {"fit_interaction_summary.json", js.str()}};
  for (const auto& f : files) WriteFileAtomic((fs::path(out) / f.first).string(), f.second);
  if (!quiet) {
    std::cout << "curve  order  sum e^2     ebar    (C-2 mod: order ebar)  FAMIC-vs-SLOPES ebar\n";
    for (const CurveResult& r : res) {
      char b[200];
      std::snprintf(b, sizeof b, "%-5s  %5d  %-10.5g  %-6.3f  %-22s %s%s\n", r.curve.c_str(), r.fit.order,
                    r.fit.sse, std::sqrt(r.fit.sse / npts),
                    r.c2 ? (std::to_string(r.c2->mod_order) + " " + G(r.c2->mod_ebar, 4)).c_str() : "-",
                    r.famic ? G(std::sqrt(r.famic_sse / npts), 4).c_str() : "-",
                    r.fit.ill_conditioned ? "  (ill-conditioned)" : "");
      std::cout << b;
    }
  }
  std::cout << "wrote " << out << "/fit_interaction_{curves,coefficients,points,dense}.csv and " << out
            << "/fit_interaction_summary.json\n";
  return 0;
}

}  // namespace

int CmdFit(const std::vector<std::string>& args, const std::vector<std::string>& /*plugin_dirs*/,
           bool quiet) {
  try {
    if (args.empty() || args[0] == "-h" || args[0] == "--help") {
      if (args.empty()) throw FitUsage("fit needs a procedure: switching-curve or interaction");
      std::cout << kFitUsage;
      return 0;
    }
    if (args[0] == "switching-curve")
      return SwitchingCurve(ParseOptions(args, 1, {"--orders", "--data", "--out"}), quiet);
    if (args[0] == "interaction")
      return Interaction(
          ParseOptions(args, 1,
                       {"--table", "--orders", "--out", "--end-rows", "--y-data", "--n-data", "--famic"}),
          quiet);
    throw FitUsage("unknown fit procedure '" + args[0] + "'; allowed: switching-curve, interaction");
  } catch (const FitUsage& e) {
    std::cerr << "helmsman: fit: " << e.what() << "\n" << kFitUsage;
    return 2;
  } catch (const std::invalid_argument& e) {  // from FitPolynomial: a data-size problem
    throw Error(std::string("helmsman: fit: ") + e.what());
  }
}
