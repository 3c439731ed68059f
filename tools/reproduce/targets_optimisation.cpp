// Chapter III's optimisations: the FEA and FEB decks and optima (Tables III-1, III-2), the
// FEC switching factor and its curve fit (Tables III-4, III-5), BOXPLX on Box's problem B and
// its RANDU stream, and the costs of the time then and now. Each measurement states what it
// measures, its tolerance and why.
#include <boost/filesystem.hpp>

#include <chrono>
#include <cmath>

#include "helmsman/config.hpp"
#include "helmsman/random.hpp"
#include "optimize.hpp"
#include "polyfit.hpp"
#include "target_support.hpp"

namespace helmsman::reproduce {
namespace fs = boost::filesystem;
namespace {

void V01(Context& c, Row& r) {
  auto L = optimize::LoadSpec((fs::path(c.source_dir()) / "configs/optimize/fea_approach.yaml").string(),
                              c.host());
  const double bu[] = {2.0, 20.0, 50.0, 10.0}, bl[] = {0.1, 0.1, 1.0, 0.01}, xs[] = {1.0, 1.0, 10.0, 1.0};
  bool ok = L.spec.params.size() == 4;
  std::string m;
  for (std::size_t i = 0; ok && i < 4; ++i) {
    const auto& p = L.spec.params[i];
    ok = p.upper == bu[i] && p.lower == bl[i] && p.start == xs[i];
    m += (m.empty() ? "" : "; ") + p.name + " [" + FormatNumber(p.lower) + ", " + FormatNumber(p.upper) +
         "] from " + FormatNumber(p.start);
  }
  r.value = ok ? 1 : 0;
  Set(r, m, "exact", ok,
      "configs/optimize/fea_approach.yaml reproduces the MINIBXPX deck of Table III-1 (seed 852-859).");
}

std::string Gains(const std::vector<double>& x) {
  std::string m;
  const char* n[] = {"RSENS", "WTSENS", "RGN", "VFBG"};
  for (std::size_t i = 0; i < x.size() && i < 4; ++i)
    m += (i ? "; " : "") + std::string(n[i]) + "=" + FormatNumber(x[i], 6);
  return m;
}

void V02(Context& c, Row& r) {
  const OptRun& o = c.Optimize("configs/optimize/fea_approach.yaml");
  const double published =
      c.CostAt("configs/optimize/fea_approach.yaml", {1.86642, 2.3869, 23.4185, 4.35162});
  r.value = o.result.f;
  Set(r,
      Gains(o.result.x) + " (cost " + FormatNumber(o.result.f, 6) + ", " +
          std::to_string(o.result.evaluations) + " evaluations, IER " + std::to_string(o.result.code) + ")",
      "cost <= the cost at the published gains (" + FormatNumber(published, 6) + ")",
      o.result.f <= published * (1 + 1e-9),
      "BOXPLX (box_complex, R = 2.0 -> 1/3, NTA = 400) on FEA. Optimiser outcomes depend on the random "
      "stream "
      "and on the lost EP/KV values, so the criterion is the thesis's own: any result no worse than Table "
      "III-1's.");
}

void V03(Context& c, Row& r) {
  const double f = c.CostAt("configs/optimize/fea_approach.yaml", {1.86642, 2.3869, 23.4185, 4.35162});
  r.value = f;
  // 0.1 %: the cost is integrated by the trapezoidal rule over the recorded steps (the
  // Fortran integrated it as extra RK-Gill states), worth about 0.01 %.
  Set(r, FormatNumber(f, 7), "+-0.1 %", std::fabs(f / 60.7103 - 1) <= 1e-3,
      "FEA's ITAE OBJ = int_0^20 T (10 |DD - ADY| + |D2|) dT at the Table III-1 gains, SLOPES legacy/coded, "
      "rk_gill, everything evaluated at every RK stage (configs/uhrin1976/fea_approach.yaml).");
}

void V04(Context& c, Row& r) {
  const OptRun& o = c.Optimize("configs/optimize/feb_turn.yaml");
  const double published = c.CostAt("configs/optimize/feb_turn.yaml", {1.99765, 0.7357, 49.9776, 0.084028});
  r.value = o.result.f;
  Set(r,
      Gains(o.result.x) + " (cost " + FormatNumber(o.result.f, 6) + ", " +
          std::to_string(o.result.evaluations) + " evaluations)",
      "cost <= the cost at the published gains (" + FormatNumber(published, 6) + ")",
      o.result.f <= published * (1 + 1e-9),
      "BOXPLX on FEB. RSENS and RGN end near their upper bounds 2.0 and 50.0, as in Table III-2.");
}

void V05(Context& c, Row& r) {
  const double f = c.CostAt("configs/optimize/feb_turn.yaml", {1.99765, 0.7357, 49.9776, 0.084028});
  r.value = f;
  Set(r, FormatNumber(f, 6), "+-15 %", std::fabs(f / 0.009145 - 1) <= 0.15,
      "FEB's IAE at the Table III-2 gains. Not reproduced (x" + FormatNumber(f / 0.009145, 3) +
          "): the IAE is dominated by "
          "a steady lateral bias of 0.0005-0.0008 L set by the near-alongside yaw moment, whose SLOPES cells "
          "are all "
          "reconstructed (calibration digest section 4: 0.0140 with the same options).");
}

// V32/V33: switching factor SW per (SPD01, SPD02), by a golden-section search over SW on FEC.
double FecCost(Context& c, optimize::Spec spec, double spd01, double spd02, double sw, double t_end) {
  const std::string f = "configs/uhrin1976/fec_speed_1p5.yaml";
  spec.t1 = t_end;
  const Run& run = c.RunScenario(
      f, {"vessels[0].initial.u=" + FormatNumber(spd01, 10),
          "vessels[0].actuators[0].speed=" + FormatNumber(spd01, 10),
          "vessels[1].initial.u=" + FormatNumber(spd02, 10),
          "vessels[1].commands.speed=" + FormatNumber(spd02, 10),
          "vessels[1].actuators[0].base_speed=" + FormatNumber(spd01, 10),
          "guidance[0].SPD01=" + FormatNumber(spd01, 10), "guidance[0].SPD02=" + FormatNumber(spd02, 10),
          "guidance[0].SW=" + FormatNumber(sw, 12), "time.t_end_T=" + FormatNumber(t_end, 6)});
  return optimize::CostOfColumns(spec, run.rec.columns(), run.rec.rows());
}

double BestSw(Context& c, const optimize::Spec& spec, double spd01, double spd02, double t_end) {
  double a = 0.3, b = 1.0;
  const double g = (std::sqrt(5.0) - 1) / 2;
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = FecCost(c, spec, spd01, spd02, x1, t_end), f2 = FecCost(c, spec, spd01, spd02, x2, t_end);
  for (int it = 0; it < 22; ++it) {
    if (f1 <= f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - g * (b - a);
      f1 = FecCost(c, spec, spd01, spd02, x1, t_end);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + g * (b - a);
      f2 = FecCost(c, spec, spd01, spd02, x2, t_end);
    }
  }
  return 0.5 * (a + b);
}

void V32(Context& c, Row& r) {
  auto L =
      optimize::LoadSpec((fs::path(c.source_dir()) / "configs/optimize/fec_speed.yaml").string(), c.host());
  const double thesis[] = {.545, .585, .626, .683, .729, .763, .7936, .82, .85, .865};
  std::string m;
  double worst = 0;
  for (int k = 0; k < 10; ++k) {
    const double spd02 = 1.1 + 0.1 * k;
    // Table III-4: the SPD02 = 1.1 cost is "based on 20 min problem time", the others on 10.
    const double sw = BestSw(c, L.spec, 1.0, spd02, k == 0 ? 20.0 : 10.0);
    worst = std::max(worst, std::fabs(sw - thesis[k]));
    m += (m.empty() ? "" : " ") + FormatNumber(sw, 3);
  }
  r.value = worst;
  Set(r, "SW for SPD02 1.1..2.0: " + m + " (max |diff| " + FormatNumber(worst, 3) + ")", "+-0.03 per point",
      worst <= 0.03,
      "Golden-section search of SW over [0.3, 1.0] on the FEC cost (ITAE of ADX, SPD01 = 1.0). The FEC "
      "listing is "
      "mostly lost: its engine delay (KD), its position integration and the SW search box are RECONSTRUCTED "
      "(configs/uhrin1976/fec_speed_1p5.yaml), which moves the optimum of this flat cost; BOXPLX on one "
      "variable has only 2 vertices and stalls, hence the 1-D search.");
}

void V33(Context& c, Row& r) {
  auto L =
      optimize::LoadSpec((fs::path(c.source_dir()) / "configs/optimize/fec_speed.yaml").string(), c.host());
  const double pts[3][2] = {{1.5, 1.1}, {1.5, 1.2}, {1.6, 1.2}};  // (SPD02, SPD01)
  std::string m;
  double worst = 0;
  for (const auto& p : pts) {
    const double sw = BestSw(c, L.spec, p[1], p[0], 10.0);
    const double same = BestSw(c, L.spec, 1.0, 1.0 + (p[0] - p[1]), 10.0);
    worst = std::max(worst, std::fabs(sw - same));
    m += (m.empty() ? "" : "; ") + std::string("(") + FormatNumber(p[0], 2) + ", " + FormatNumber(p[1], 2) +
         "): " + FormatNumber(sw, 4) + " vs " + FormatNumber(same, 4) + " at SPD01 = 1";
  }
  r.value = worst;
  Set(r, m, "+-0.02 between equal speed differences", worst <= 0.02,
      "The thesis's check that SW depends on the speed difference only (Table III-4 check points): FEC with "
      "SPD01 != 1 against SPD01 = 1 at the same dS.");
}

void V34(Context& c, Row& r) {
  (void)c;
  const double x[] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
  const double y[] = {.545, .585, .626, .683, .729, .763, .7936, .82, .85, .865};
  const double sse_thesis[] = {2.2911e-3, 2.9117e-4, 1.9748e-4, 1.0517e-4, 6.5732e-5};
  std::vector<double> xs(x, x + 10), ys(y, y + 10);
  std::string m;
  double worst = 0;
  for (int order = 1; order <= 5; ++order) {
    auto fit = fit::FitPolynomial(xs, ys, order);
    worst = std::max(worst, std::fabs(fit.sse / sse_thesis[order - 1] - 1));
    m += (m.empty() ? "" : "; ") + std::to_string(order) + ": SSE " + FormatNumber(fit.sse, 5);
  }
  r.value = worst;
  Set(r, m, "SSE within 0.1 % (5 printed digits)", worst <= 1e-3,
      "Least squares of the Table III-4 SW column on dS, orders 1-5 (helmsman fit switching-curve reproduces "
      "every "
      "coefficient; the printed constants are rounded to 3 decimals).");
}

void V35(Context& c, Row& r) {
  const double x[] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
  const double y[] = {.545, .585, .626, .683, .729, .763, .7936, .82, .85, .865};
  std::vector<double> xs(x, x + 10), ys(y, y + 10);
  // SW is in ship lengths of the FEC scenario (the speed-change problem of Table III-4).
  const double L_ft = c.Load("configs/uhrin1976/fec_speed_1p5.yaml").length_ft();
  double e[6];
  for (int order = 1; order <= 5; ++order)
    e[order] = std::sqrt(fit::FitPolynomial(xs, ys, order).sse / 10) * L_ft;
  r.value = e[1];
  const bool ok =
      std::fabs(e[1] - 8.0) <= 0.05 && std::fabs(e[2] - 2.848) <= 0.005 && std::fabs(e[5] - 1.35) <= 0.005;
  Set(r,
      "1st " + FormatNumber(e[1], 4) + " ft, 2nd " + FormatNumber(e[2], 4) + " ft, 5th " +
          FormatNumber(e[5], 4) + " ft",
      "to the printed digits", ok,
      "Average error = RMS deviation sqrt(SSE/10) x " + FormatNumber(L_ft) +
          " ft. The seconds quoted beside them (1.07/0.38/0.180 s) imply 7.48 ft/s, which is unexplained.");
}

void V36(Context& c, Row& r) {
  (void)c;
  const double S = 0.5;
  const double v = -2.24869 * std::pow(S, 5) + 6.93243 * std::pow(S, 4) - 8.04233 * std::pow(S, 3) +
                   4.08065 * S * S - 0.409977 * S + 0.554;
  r.value = v;
  Set(r, FormatNumber(v, 7), "+-5e-6", std::fabs(v - 0.72689) <= 5e-6,
      "SWCL(1.0, 1.5) with the listing's coefficients (seed 5207-5219); the Table III-4 optimum is 0.729.");
}

void V37(Context& c, Row& r) {
  const OptRun& a = c.Optimize("configs/optimize/fea_approach.yaml");
  const OptRun& b = c.Optimize("configs/optimize/feb_turn.yaml");
  r.value = a.wall_s;
  r.measured_value = "FEA: " + FormatNumber(a.wall_s, 3) + " s for " + std::to_string(a.result.evaluations) +
                     " evaluations (" + std::to_string(a.result.trials) +
                     " trials); FEB: " + FormatNumber(b.wall_s, 3) + " s for " +
                     std::to_string(b.result.evaluations) + " evaluations";
  r.tolerance = "-";
  r.status = "pass";
  r.note =
      "Historical cost on the IBM 360/67: 2.5-3 h per 400 iterations (seed 810). Measured here on this "
      "machine, "
      "inside the parallel reproduction (one thread per optimisation, beside the other targets); the "
      "benchmark "
      "is build/bin/bench_optimize.";
}

void V38(Context& c, Row& r) {
  auto L =
      optimize::LoadSpec((fs::path(c.source_dir()) / "configs/optimize/fec_speed.yaml").string(), c.host());
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 25; ++i) FecCost(c, L.spec, 1.0, 1.1, 0.5 + 0.01 * i, 10.0);
  const double per = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / 25;
  r.value = per;
  r.measured_value = FormatNumber(per * 1e3, 3) + " ms per FEC evaluation at SPD02 = 1.1 (T 0-10)";
  r.tolerance = "-";
  r.status = "pass";
  r.note = "Historical: over 4 min of CPU for SPD02 = 1.1 and the run did not complete (seed 1444-1447).";
}

void V44(Context& c, Row& r) {
  // Box (1965) problem B (seed 2004-2061): maximise f = x1^2 x2^3 ... as the listing's example:
  // FE = -((9 - (x1 - 3)^2) x2^3)/(27 sqrt 3), 0 <= x1, 0 <= x2 <= x1/sqrt3, x1 + sqrt3 x2 <= 6.
  ConfigNode n =
      ConfigNode::LoadString("type: box_complex\nR: 0.6923076923\nNTA: 5000\nEP: 1.0e-5\nKV: 5\n", "V44");
  n.Require<std::string>("type");
  auto opt = c.host().registry().Get<Optimizer>("box_complex", n.Child("type"))(n, BuildContext{});
  OptimProblem p;
  p.names = {"x1", "x2"};
  p.lower = {0.0, 0.0};
  p.upper = {6.0, 6.0};
  p.start = {1.0, 0.5};
  const double s3 = std::sqrt(3.0);
  p.evaluate = [&](const std::vector<std::vector<double>>& x, std::vector<double>& f) {
    f.resize(x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
      f[i] = -((9 - (x[i][0] - 3) * (x[i][0] - 3)) * x[i][1] * x[i][1] * x[i][1]) / (27 * s3);
  };
  p.feasible = [&](const std::vector<double>& x) {
    return x[1] <= x[0] / s3 + 1e-15 && x[0] + s3 * x[1] <= 6.0;
  };
  auto res = opt->Minimize(p);
  r.value = res.f;
  Set(r,
      "FE = " + FormatNumber(res.f, 8) + " at (" + FormatNumber(res.x[0], 7) + ", " +
          FormatNumber(res.x[1], 7) + "), IER " + std::to_string(res.code) + ", " +
          std::to_string(res.evaluations) + " evaluations",
      "|FE + 1| < 1e-4", std::fabs(res.f + 1) < 1e-4 && res.code == 0,
      "box_complex on Box's problem B with XS = (1, 0.5), bounds [0, 6]^2, 2 implicit constraints, R = "
      "9/13.");
}

// V46: the RANDU stream of BOXPLX.
void V46(Context& c, Row& r) {
  (void)c;
  random::Lcg65539 g(3333333u);
  std::vector<std::uint32_t> got;
  for (int i = 0; i < 5; ++i) got.push_back(g.NextInt());
  const std::vector<std::uint32_t> want{1567463039u, 784843645u, 1339312759u, 972283749u, 222338607u};
  std::string m;
  for (auto v : got) m += (m.empty() ? "" : ", ") + std::to_string(v);
  Set(r, m, "exact", got == want,
      "IQR <- 65539*IQR mod 2^31 from IQR0 = 3333333 (R = 1/3 * 1e7), seed lines 2346-2351; the generator "
      "is the framework's helmsman::random::Lcg65539, which box_complex and the waves plugin draw from.");
}

}  // namespace

std::vector<Target> OptimisationTargets() {
  return {{"V01", &V01}, {"V02", &V02}, {"V03", &V03}, {"V04", &V04}, {"V05", &V05},
          {"V32", &V32}, {"V33", &V33}, {"V34", &V34}, {"V35", &V35}, {"V36", &V36},
          {"V37", &V37}, {"V38", &V38}, {"V44", &V44}, {"V46", &V46}};
}

const std::vector<ComparedOptimisation>& ComparedOptimisations() {
  static const std::vector<ComparedOptimisation> v = [] {
    const std::pair<const char*, const char*> problems[] = {{"FEA", "configs/optimize/fea_approach.yaml"},
                                                            {"FEB", "configs/optimize/feb_turn.yaml"}};
    const std::pair<const char*, const char*> algorithms[] = {
        {"box_complex (BOXPLX)", ""},
        {"nlopt:LN_SBPLX", "type: nlopt:LN_SBPLX\n"},
        {"nlopt:LN_COBYLA", "type: nlopt:LN_COBYLA\n"},
        {"nlopt:LN_BOBYQA", "type: nlopt:LN_BOBYQA\n"},
        {"nlopt:GN_CRS2_LM", "type: nlopt:GN_CRS2_LM\n"}};
    std::vector<ComparedOptimisation> all;
    for (const auto& p : problems)
      for (const auto& a : algorithms) all.push_back({p.first, p.second, a.first, a.second});
    return all;
  }();
  return v;
}

}  // namespace helmsman::reproduce
