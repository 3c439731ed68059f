// helmsman fit as a function (app/fit.hpp, tools/fit/README.md).
#include "app/fit.hpp"

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/filesystem.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

#include "fit/fit_data.hpp"
#include "helmsman/errors.hpp"
#include "helmsman/json.hpp"
#include "helmsman/output.hpp"

namespace fs = boost::filesystem;

namespace helmsman::app {

using namespace helmsman::fit;

namespace {

constexpr double kShipLengthFt = 527.8;  // Mariner L; "average error" in ft = rms(SW) x L (V35)
constexpr int kSlopesPoints = 23;        // Table C-2: ebar = sqrt(sum e^2 / 23)
constexpr int kMaxOrder = 18;            // FAMIC's highest power (X1..X18)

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
  if (pos != s.size()) throw OptionError(opt + ": '" + s + "' is not an integer");
  if (v < 0 || v > kMaxOrder)
    throw OptionError(opt + ": order " + s + " out of range; allowed 0.." + std::to_string(kMaxOrder));
  return v;
}

std::vector<int> ParseOrderList(const std::string& s, const std::string& opt) {
  std::vector<int> out;
  const auto dash = s.find('-');
  if (dash != std::string::npos && s.find(',') == std::string::npos) {
    const int a = ParseInt(s.substr(0, dash), opt), b = ParseInt(s.substr(dash + 1), opt);
    if (b < a) throw OptionError(opt + ": empty range '" + s + "'");
    for (int k = a; k <= b; ++k) out.push_back(k);
    return out;
  }
  std::stringstream ss(s);
  std::string tok;
  while (std::getline(ss, tok, ',')) out.push_back(ParseInt(tok, opt));
  if (out.empty()) throw OptionError(opt + ": no orders given");
  return out;
}

void MakeDir(const std::string& dir) {
  boost::system::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the output directory (" + ec.message() + ")");
}

// ------------------------------------------------------------------------------------------
void SwitchingCurve(const FitOptions& o, FitResult& res) {
  const std::vector<int> orders = ParseOrderList(o.orders.empty() ? "1-5" : o.orders, "--orders");
  const std::string data = !o.data.empty() ? o.data
                                           : FindData("configs/uhrin1976/table_III_4_switching_points.csv",
                                                      "configs/uhrin1976/table_III_4_switching_points.csv");
  const std::string& out = o.out;
  const SwitchingPoints p = LoadSwitchingPoints(data);
  for (int m : orders)
    if (static_cast<std::size_t>(m) + 1 > p.dS.size())
      throw OptionError("--orders: order " + std::to_string(m) + " needs at least " + std::to_string(m + 1) +
                        " fit points; " + data + " has " + std::to_string(p.dS.size()));
  std::vector<PolyFit> fits;
  for (int m : orders) fits.push_back(FitPolynomial(p.dS, p.SW, m));

  std::ostringstream coef, ord, pts, curve;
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

  JsonWriter js;
  js.BeginObject();
  js.Field("what", "switching curve SW(dS), least squares, Table III-5");
  js.Field("data", data).Field("n_fit", p.dS.size()).Field("n_check", p.check_dS.size());
  js.Field("method", "Householder QR (column pivoting) on the Vandermonde in x/max|x|");
  js.Field("avg_error_ft_definition", "sqrt(SSE/n) * 527.8 ft");
  js.Key("fits").BeginArray();
  for (std::size_t i = 0; i < fits.size(); ++i) {
    const PolyFit& f = fits[i];
    const bool printed = f.order >= 1 && f.order <= 5;
    js.BeginObject(JsonWriter::kInline);
    js.Field("order", f.order).Key("coefficients").Array(f.coefficients);
    js.Field("sse", f.sse).Field("rms", f.rms).Field("avg_error_ft", f.rms * kShipLengthFt);
    js.Field("check_rms", check_rms[i]).Field("cond_scaled", f.cond_scaled).Field("cond_raw", f.cond_raw);
    js.Field("ill_conditioned", f.ill_conditioned);
    if (printed) {
      const auto& t = kTableIII5[static_cast<std::size_t>(f.order - 1)];
      js.Key("table_III_5").BeginObject();
      js.Key("coefficients").Array(std::vector<double>(t.begin(), t.begin() + f.order + 1));
      js.Field("sse", kTableIII5Sse[static_cast<std::size_t>(f.order - 1)]);
      js.EndObject();
      if (kAvgErrorFt[static_cast<std::size_t>(f.order - 1)] > 0)
        js.Field("thesis_avg_error_ft", kAvgErrorFt[static_cast<std::size_t>(f.order - 1)]);
    }
    js.EndObject();
    SwitchingCurveFit s;
    s.fit = f;
    s.check_rms = check_rms[i];
    s.avg_error_ft = f.rms * kShipLengthFt;
    if (printed) s.table_sse = kTableIII5Sse[static_cast<std::size_t>(f.order - 1)];
    res.switching.push_back(std::move(s));
  }
  js.EndArray();
  js.EndObject();

  MakeDir(out);
  const std::vector<std::pair<std::string, std::string>> files = {
      {"fit_switching_coefficients.csv", coef.str()},
      {"fit_switching_orders.csv", ord.str()},
      {"fit_switching_points.csv", pts.str()},
      {"fit_switching_curve.csv", curve.str()},
      {"fit_switching_summary.json", js.str()}};
  for (const auto& f : files) WriteFileAtomic((fs::path(out) / f.first).string(), f.second);
  res.data = data;
  res.points = p.dS.size();
  for (const auto& f : files) res.files.push_back((fs::path(out) / f.first).string());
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

void Interaction(const FitOptions& o, FitResult& res) {
  const std::string table = o.table == FitOptions::kY ? "y" : o.table == FitOptions::kN ? "n" : "both";
  const std::string orders_s = o.orders.empty() ? "thesis" : o.orders;
  const std::string& out = o.out;
  const std::string end_rows = o.drop_end_rows ? "drop" : "keep";
  const bool drop_ends = o.drop_end_rows;
  const std::string ydata = !o.y_data.empty() ? o.y_data
                                              : FindData("plugins/interaction_slopes/data/slopes_Y_force.csv",
                                                         "interaction_slopes/slopes_Y_force.csv");
  const std::string ndata = !o.n_data.empty()
                                ? o.n_data
                                : FindData("plugins/interaction_slopes/data/slopes_N_moment.csv",
                                           "interaction_slopes/slopes_N_moment.csv");
  const std::string famic_file = !o.famic.empty()
                                     ? o.famic
                                     : FindData("plugins/interaction_famic/data/famic_coefficients.csv",
                                                "interaction_famic/famic_coefficients.csv");
  std::vector<int> fixed;
  const bool rule_thesis = orders_s == "thesis", rule_auto = orders_s == "auto";
  if (!rule_thesis && !rule_auto) fixed = ParseOrderList(orders_s, "--orders");
  const auto famic = LoadFamicCoefficients(famic_file);

  std::vector<CurveResult> curves;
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
      curves.push_back(std::move(r));
    }
  }

  std::ostringstream cur, coef, pts, dense;
  cur << "table,curve,J,dy_ft,order_rule,order,n,sse,ebar,cond_scaled,cond_raw,ill_conditioned,c2_best_order,"
         "c2_best_sse,c2_best_ebar,c2_mod_order,c2_mod_sse,c2_mod_ebar,famic_order,famic_sse_vs_slopes,"
         "famic_ebar_vs_slopes,famic_recovery_rel_err\n";
  coef << "table,curve,J,dy_ft,order,power,coefficient,famic\n";
  pts << "table,curve,J,dy_ft,I,X,DX_ft,data,fit,residual,famic\n";
  dense << "table,curve,J,dy_ft,X,DX_ft,fit,famic\n";
  for (const CurveResult& r : curves) {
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
  for (const CurveResult& r : curves) n_ill += r.fit.ill_conditioned ? 1 : 0;
  JsonWriter js;
  js.BeginObject();
  js.Field("what", "interaction curve fits of the SLOPES table (Tables C-1/C-2 procedure)");
  js.Field("y_data", ydata).Field("n_data", ndata).Field("famic", famic_file).Field("orders", orders_s);
  js.Field("variable", "X = DX_ft/250 = 0.2*(I-12), DX_ft = -550..+550 ft every 50 ft");
  js.Field("end_rows", end_rows).Field("n_points", npts);
  js.Field("ebar_definition", "sqrt(sum e^2 / n_points) (Table C-2: n = 23)");
  js.Field("ill_conditioned_count", n_ill);
  js.Key("curves").BeginArray();
  for (const CurveResult& r : curves) {
    js.BeginObject(JsonWriter::kInline);
    js.Field("curve", r.curve).Field("J", r.J).Field("dy_ft", r.dy_ft).Field("order", r.fit.order);
    js.Field("order_rule", r.order_rule).Field("sse", r.fit.sse).Field("ebar", std::sqrt(r.fit.sse / npts));
    js.Field("cond_scaled", r.fit.cond_scaled).Field("cond_raw", r.fit.cond_raw);
    js.Field("ill_conditioned", r.fit.ill_conditioned);
    if (!r.fit.note.empty()) js.Field("note", r.fit.note);
    if (r.c2) {
      js.Key("table_C_2").BeginObject();
      js.Field("best_order", r.c2->best_order).Field("best_sse", r.c2->best_sse);
      js.Field("best_ebar", r.c2->best_ebar).Field("mod_order", r.c2->mod_order);
      js.Field("mod_sse", r.c2->mod_sse).Field("mod_ebar", r.c2->mod_ebar);
      js.EndObject();
    }
    if (r.famic) {
      js.Field("famic_sse_vs_slopes", r.famic_sse)
          .Field("famic_ebar_vs_slopes", std::sqrt(r.famic_sse / npts));
      js.Field("famic_recovery_rel_err", r.famic_recovery_err);
    }
    js.EndObject();
    InteractionCurveFit c;
    c.table = r.table;
    c.curve = r.curve;
    c.J = r.J;
    c.dy_ft = r.dy_ft;
    c.order_rule = r.order_rule;
    c.fit = r.fit;
    c.ebar = std::sqrt(r.fit.sse / npts);
    if (r.c2) {
      c.c2_mod_order = r.c2->mod_order;
      c.c2_mod_ebar = r.c2->mod_ebar;
    }
    if (r.famic) c.famic_ebar = std::sqrt(r.famic_sse / npts);
    res.curves.push_back(std::move(c));
  }
  js.EndArray();
  js.EndObject();

  MakeDir(out);
  const std::vector<std::pair<std::string, std::string>> files = {
      {"fit_interaction_curves.csv", cur.str()},
      {"fit_interaction_coefficients.csv", coef.str()},
      {"fit_interaction_points.csv", pts.str()},
      {"fit_interaction_dense.csv", dense.str()},
      {"fit_interaction_summary.json", js.str()}};
  for (const auto& f : files) WriteFileAtomic((fs::path(out) / f.first).string(), f.second);
  res.points = static_cast<std::size_t>(npts);
  for (const auto& f : files) res.files.push_back((fs::path(out) / f.first).string());
}

}  // namespace

FitResult Fit(const FitOptions& o) {
  FitResult res;
  res.out = o.out;
  try {
    if (o.procedure == FitOptions::kSwitchingCurve)
      SwitchingCurve(o, res);
    else
      Interaction(o, res);
  } catch (const std::invalid_argument& e) {  // from FitPolynomial: a data-size problem
    throw Error(std::string("helmsman: fit: ") + e.what());
  }
  return res;
}

}  // namespace helmsman::app
