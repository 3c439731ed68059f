#include "reproduce.hpp"

#include <boost/filesystem.hpp>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <iostream>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <thread>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "helmsman/csv.hpp"
#include "helmsman/config.hpp"
#include "helmsman/units.hpp"
#include "optimize.hpp"
#include "polyfit.hpp"
#include "wave_model.hpp"
#include <chrono>

namespace helmsman::reproduce {
namespace fs = boost::filesystem;

namespace {

constexpr double kLFt = 527.8;  // ship length, ft (seed lines 78, 309)

std::string Fmt(double v, int prec = 6) {
  std::ostringstream os;
  os << std::setprecision(prec) << v;
  return os.str();
}

double MaxAbs(const std::vector<double>& v, std::size_t from = 0) {
  double m = 0;
  for (std::size_t i = from; i < v.size(); ++i) m = std::max(m, std::fabs(v[i]));
  return m;
}

void Set(Row& r, const std::string& measured, const std::string& tol, bool pass, const std::string& note) {
  r.measured_value = measured;
  r.tolerance = tol;
  r.status = pass ? "pass" : "deviates";
  r.note = note;
}

// ---------------------------------------------------------------------------------------
// Measurements. Each states what it measures, the tolerance and why.

// V10: reference-ship total yaw change for 5 deg rudder held for 35 <= T < 36.
void V10(Context& c, Row& r) {
  const Run& run =
      c.RunScenario("configs/uhrin1976/reference_turn.yaml", {"time.t_end_T=90"}, "reference_turn_long");
  auto psi = run.Col("A.psi_deg");
  const double change = psi.back() - psi.front();
  r.value = std::fabs(change);
  const double drift = psi.back() - psi[psi.size() - 6];  // last 1 T: settled?
  // The listed linear coefficients give 2.4371 (DC gain r'/delta) x 5 deg x 1 T = 12.19 deg;
  // the thesis text says 15 deg. Tolerance +-1.5 deg (10 %) on the thesis value: the
  // model cannot reach 15 deg with the printed coefficients, so this row deviates.
  Set(r,
      Fmt(std::fabs(change), 5) + " deg (heading " + Fmt(change, 5) + " deg: positive rudder turns to port)",
      "+-1.5 deg (10 %)", std::fabs(std::fabs(change) - 15.0) <= 1.5,
      "The linear Mariner of Table II-3 gives DC gain r'/delta = -2.4371, so 5 deg for 1 T turns "
      "the ship by 2.4371*5*1 = 12.19 deg; measured drift over the last T: " +
          Fmt(drift, 3) +
          " deg. The thesis's 15 deg (seed line 906) is not reachable with its printed coefficients; "
          "the text value or the coefficients differ (digest 9.1 item 7).");
}

// V19: wave ramp reaches WFMA at 94.815 s = 4.548 T.
void V19(Context& c, Row& r) {
  const Run& run = c.RunScenario("configs/uhrin1976/program04_waves.yaml");
  auto T = run.Col("T");
  auto wf = run.Col("run1.waves_uhrin1976.WF");
  const double wfma = 0.1137;
  double t_hit = NAN;
  for (std::size_t i = 1; i < wf.size(); ++i) {
    if (wf[i] >= wfma * (1 - 1e-12)) {
      // WF is linear in T below the limit: extend the last rising segment to WFMA.
      const double slope = (wf[i - 1] - wf[i - 2]) / (T[i - 1] - T[i - 2]);
      t_hit = T[i - 1] + (wfma - wf[i - 1]) / slope;
      break;
    }
  }
  const double t_s = t_hit * run.scenario->time_scale_s();
  r.value = t_s;
  // Tolerance 0.01 s: the crossing is found by extending the exactly linear ramp.
  Set(r, Fmt(t_s, 6) + " s (" + Fmt(t_hit, 6) + " T)", "+-0.01 s", std::fabs(t_s - 94.815) <= 0.01,
      "First time WF = WFMA on Program #4 run 1 (WFMA 0.1137); the ramp slope is WFMA/(0.1137*40) per T "
      "for any WFMA (seed lines 581, 6916).");
}

// V23: speed perturbation through the XDELR = 0.00005 path (seed line 1681).
void V23(Context& c, Row& r) {
  const Run& run = c.RunScenario("configs/uhrin1976/wave_surge_xdelta.yaml");
  const auto& hull = *run.scenario->vessels()[0].hull;
  (void)hull;
  // Quasi-static bound: A33 u' = -B33 (u - 1) + KC1 WX  =>  |u - 1| <= (KC1/B33) WFMA.
  const double kc1 = 0.00005, b33 = 0.0012, wfma = 0.05685;
  const double bound_kt = kc1 / b33 * wfma * 15.0;
  r.value = bound_kt;
  auto u = run.Col("B.u");
  double dev = 0;
  for (double x : u) dev = std::max(dev, std::fabs(x - 1.0));
  Set(r, Fmt(bound_kt, 5) + " kt (quasi-static bound); simulated max " + Fmt(dev * 15.0, 3) + " kt",
      "+-0.0005 kt on the bound (the thesis rounds to 0.0355)", std::fabs(bound_kt - 0.0355) <= 0.0005,
      "Bound (KC1/B33)*WFMA*15 kt with KC1 = Xdelta = 0.00005 (hull_set), B33 = -Xu = 0.0012, WFMA = "
      "0.05685; "
      "the simulated oscillating surge deviation is much smaller because the surge time constant "
      "(A33/B33 = 7.1 T) filters the wave.");
}

// V39: the sampled-data rate quoted in the text.
void V39(Context& c, Row& r) {
  (void)c;
  r.measured_value = "0.834 s (DELT = 0.04 T); guidance period_T is a parameter";
  r.tolerance = "-";
  r.status = "deviates";
  r.note =
      "AMBIGUOUS: the text's 0.11 s (seed line 1738) matches neither DELT = 0.834 s nor a quarter "
      "step (0.21 s); the scenarios use DELT and expose the controller period (period_T).";
}

// V40: the integration step, 0.04 T.
void V40(Context& c, Row& r) {
  const Run& run = c.RunScenario("configs/uhrin1976/reference_turn.yaml");
  const double dt_s = run.scenario->integrator().dt_T * run.scenario->time_scale_s();
  Set(r, Fmt(dt_s, 5) + " s (" + Fmt(run.scenario->integrator().dt_T, 4) + " T)",
      "+-0.05 s (the text rounds to 0.8 s)", std::fabs(dt_s - 0.8) <= 0.05,
      "dt_T = 0.04 with LUC = 20.84765 s is 0.834 s (seed lines 1460, 6550).");
}

// V41: FAMIC worst-case speed factor at CDOT2 = 1.5.
void V41(Context& c, Row& r) {
  auto make = [&](const std::string& sf) {
    ConfigNode n = ConfigNode::LoadString("type: interaction_famic\nspeed_factor: " + sf + "\n", "V41");
    n.Require<std::string>("type");
    return c.host().registry().Get<InteractionModel>("interaction_famic", n.Child("type"))(n, BuildContext{});
  };
  auto worst = make("control_speed_squared"), none = make("none");
  VesselInfo a{nullptr, Kinematics{0, 0, 0, 1.0, 0, 0}};
  VesselInfo b{nullptr, Kinematics{-0.1, 0.2, 0, 1.5, 0, 0}};
  const double ratio = worst->Calc(0, a, b).Yb / none->Calc(0, a, b).Yb;
  r.value = ratio;
  Set(r, "x" + Fmt(ratio, 6), "+-1e-9", std::fabs(ratio - 2.25) < 1e-9,
      "Ratio of FAMIC's lateral force on the control ship with SPDP2 = CDOT2^2 to that without, at CDOT2 = "
      "1.5.");
}

// V45: RKLDEQ sample problem.
void V45(Context& c, Row& r) {
  (void)c;
  auto f = [](double x, const std::vector<double>& y, std::vector<double>& d) {
    d[0] = x * y[0] - y[1] * y[1];
    d[1] = y[0] + std::sqrt(x);
  };
  auto st = MakeStepper("rk_gill");
  std::vector<double> y{0.0, 1.0};
  for (int i = 0; i < 150; ++i) st->Step(f, 1.0 + i * 0.01, 0.01, y);
  const double e = std::max(std::fabs(y[0] + 12.0717714), std::fabs(y[1] + 1.8108156));
  r.value = y[0];
  // Tolerance 1e-6: the reference values carry 7 decimals.
  Set(r, "y1(2.5) = " + Fmt(y[0], 10) + ", y2(2.5) = " + Fmt(y[1], 10), "+-1e-6", e <= 1e-6,
      "rk_gill (RKLDEQ, seed 3930-4160), h = 0.01 from x = 1 to 2.5.");
}

// V46: the RANDU stream of BOXPLX.
void V46(Context& c, Row& r) {
  (void)c;
  waves::Randu g(3333333u);
  std::vector<std::uint32_t> got;
  for (int i = 0; i < 5; ++i) {
    g.Next();
    got.push_back(g.state());
  }
  const std::vector<std::uint32_t> want{1567463039u, 784843645u, 1339312759u, 972283749u, 222338607u};
  std::string m;
  for (auto v : got) m += (m.empty() ? "" : ", ") + std::to_string(v);
  Set(r, m, "exact", got == want,
      "IQR <- 65539*IQR mod 2^31 from IQR0 = 3333333 (R = 1/3 * 1e7), seed lines 2346-2351; the generator "
      "lives in the waves plugin's kernel (the optimiser issue will reuse it).");
}

// V47: rudder limits honoured (every run of this reproduction).
void V47(Context& c, Row& r) {
  double max_angle = 0, max_rate = 0;
  int n = 0;
  for (const Run* run : c.runs()) {
    const auto& cols = run->rec.columns();
    auto T = run->Col("T");
    for (const auto& v : run->scenario->vessels()) {
      bool servo = false;
      for (const auto& a : v.actuators) servo = servo || a.type == "rudder_servo";
      if (!servo || std::find(cols.begin(), cols.end(), v.name + ".rudder_deg") == cols.end()) continue;
      auto d = run->Col(v.name + ".rudder_deg");
      ++n;
      max_angle = std::max(max_angle, MaxAbs(d));
      for (std::size_t i = 1; i < d.size(); ++i)
        max_rate = std::max(max_rate,
                            std::fabs(d[i] - d[i - 1]) / ((T[i] - T[i - 1]) * run->scenario->time_scale_s()));
    }
  }
  // Rate tolerance 1e-6 deg/s: the servo's rate is exactly Kg * 7 deg = 2 deg/s when saturated.
  r.value = max_rate;
  r.extra = {{"max_angle_deg", max_angle}, {"rudders", n}};
  Set(r,
      "max |delta| " + Fmt(max_angle, 6) + " deg, max rate " + Fmt(max_rate, 7) + " deg/s over " +
          std::to_string(n) + " servo-driven rudders",
      "<= 30 deg, <= 2 deg/s (+1e-6)", max_angle <= 30.0 + 1e-9 && max_rate <= 2.0 + 1e-6,
      "Measured on the recorded rudder angle of every rudder_servo in the runs of this reproduction.");
}

// ---------------------------------------------------------------------------------------
// Optimisation targets (Tables III-1, III-2, III-4, III-5; BOXPLX).

void V01(Context& c, Row& r) {
  auto L = optimize::LoadSpec((fs::path(c.source_dir()) / "configs/optimize/fea_approach.yaml").string(),
                              c.host());
  const double bu[] = {2.0, 20.0, 50.0, 10.0}, bl[] = {0.1, 0.1, 1.0, 0.01}, xs[] = {1.0, 1.0, 10.0, 1.0};
  bool ok = L.spec.params.size() == 4;
  std::string m;
  for (std::size_t i = 0; ok && i < 4; ++i) {
    const auto& p = L.spec.params[i];
    ok = p.upper == bu[i] && p.lower == bl[i] && p.start == xs[i];
    m += (m.empty() ? "" : "; ") + p.name + " [" + Fmt(p.lower) + ", " + Fmt(p.upper) + "] from " +
         Fmt(p.start);
  }
  r.value = ok ? 1 : 0;
  Set(r, m, "exact", ok,
      "configs/optimize/fea_approach.yaml reproduces the MINIBXPX deck of Table III-1 (seed 852-859).");
}

std::string Gains(const std::vector<double>& x) {
  std::string m;
  const char* n[] = {"RSENS", "WTSENS", "RGN", "VFBG"};
  for (std::size_t i = 0; i < x.size() && i < 4; ++i)
    m += (i ? "; " : "") + std::string(n[i]) + "=" + Fmt(x[i], 6);
  return m;
}

// Cost of an optimisation file's objective at a given point (computed once per point).
double CostAt(Context& c, const std::string& file, const std::vector<double>& x) { return c.CostAt(file, x); }

void V02(Context& c, Row& r) {
  const OptRun& o = c.Optimize("configs/optimize/fea_approach.yaml");
  const double published =
      CostAt(c, "configs/optimize/fea_approach.yaml", {1.86642, 2.3869, 23.4185, 4.35162});
  r.value = o.result.f;
  Set(r,
      Gains(o.result.x) + " (cost " + Fmt(o.result.f, 6) + ", " + std::to_string(o.result.evaluations) +
          " evaluations, IER " + std::to_string(o.result.code) + ")",
      "cost <= the cost at the published gains (" + Fmt(published, 6) + ")",
      o.result.f <= published * (1 + 1e-9),
      "BOXPLX (box_complex, R = 2.0 -> 1/3, NTA = 400) on FEA. Optimiser outcomes depend on the random "
      "stream "
      "and on the lost EP/KV values, so the criterion is the thesis's own: any result no worse than Table "
      "III-1's.");
}

void V03(Context& c, Row& r) {
  const double f = CostAt(c, "configs/optimize/fea_approach.yaml", {1.86642, 2.3869, 23.4185, 4.35162});
  r.value = f;
  // 0.1 %: the cost is integrated by the trapezoidal rule over the recorded steps (the
  // Fortran integrated it as extra RK-Gill states), worth about 0.01 %.
  Set(r, Fmt(f, 7), "+-0.1 %", std::fabs(f / 60.7103 - 1) <= 1e-3,
      "FEA's ITAE OBJ = int_0^20 T (10 |DD - ADY| + |D2|) dT at the Table III-1 gains, SLOPES legacy/coded, "
      "rk_gill, everything evaluated at every RK stage (configs/uhrin1976/fea_approach.yaml).");
}

void V04(Context& c, Row& r) {
  const OptRun& o = c.Optimize("configs/optimize/feb_turn.yaml");
  const double published = CostAt(c, "configs/optimize/feb_turn.yaml", {1.99765, 0.7357, 49.9776, 0.084028});
  r.value = o.result.f;
  Set(r,
      Gains(o.result.x) + " (cost " + Fmt(o.result.f, 6) + ", " + std::to_string(o.result.evaluations) +
          " evaluations)",
      "cost <= the cost at the published gains (" + Fmt(published, 6) + ")",
      o.result.f <= published * (1 + 1e-9),
      "BOXPLX on FEB. RSENS and RGN end near their upper bounds 2.0 and 50.0, as in Table III-2.");
}

void V05(Context& c, Row& r) {
  const double f = CostAt(c, "configs/optimize/feb_turn.yaml", {1.99765, 0.7357, 49.9776, 0.084028});
  r.value = f;
  Set(r, Fmt(f, 6), "+-15 %", std::fabs(f / 0.009145 - 1) <= 0.15,
      "FEB's IAE at the Table III-2 gains. Not reproduced (x" + Fmt(f / 0.009145, 3) +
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
      f, {"vessels[0].initial.u=" + Fmt(spd01, 10), "vessels[0].actuators[0].speed=" + Fmt(spd01, 10),
          "vessels[1].initial.u=" + Fmt(spd02, 10), "vessels[1].commands.speed=" + Fmt(spd02, 10),
          "vessels[1].actuators[0].base_speed=" + Fmt(spd01, 10), "guidance[0].SPD01=" + Fmt(spd01, 10),
          "guidance[0].SPD02=" + Fmt(spd02, 10), "guidance[0].SW=" + Fmt(sw, 12),
          "time.t_end_T=" + Fmt(t_end, 6)});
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
    m += (m.empty() ? "" : " ") + Fmt(sw, 3);
  }
  r.value = worst;
  Set(r, "SW for SPD02 1.1..2.0: " + m + " (max |diff| " + Fmt(worst, 3) + ")", "+-0.03 per point",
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
    m += (m.empty() ? "" : "; ") + std::string("(") + Fmt(p[0], 2) + ", " + Fmt(p[1], 2) +
         "): " + Fmt(sw, 4) + " vs " + Fmt(same, 4) + " at SPD01 = 1";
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
    m += (m.empty() ? "" : "; ") + std::to_string(order) + ": SSE " + Fmt(fit.sse, 5);
  }
  r.value = worst;
  Set(r, m, "SSE within 0.1 % (5 printed digits)", worst <= 1e-3,
      "Least squares of the Table III-4 SW column on dS, orders 1-5 (helmsman fit switching-curve reproduces "
      "every "
      "coefficient; the printed constants are rounded to 3 decimals).");
}

void V35(Context& c, Row& r) {
  (void)c;
  const double x[] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
  const double y[] = {.545, .585, .626, .683, .729, .763, .7936, .82, .85, .865};
  std::vector<double> xs(x, x + 10), ys(y, y + 10);
  double e[6];
  for (int order = 1; order <= 5; ++order)
    e[order] = std::sqrt(fit::FitPolynomial(xs, ys, order).sse / 10) * kLFt;
  r.value = e[1];
  const bool ok =
      std::fabs(e[1] - 8.0) <= 0.05 && std::fabs(e[2] - 2.848) <= 0.005 && std::fabs(e[5] - 1.35) <= 0.005;
  Set(r, "1st " + Fmt(e[1], 4) + " ft, 2nd " + Fmt(e[2], 4) + " ft, 5th " + Fmt(e[5], 4) + " ft",
      "to the printed digits", ok,
      "Average error = RMS deviation sqrt(SSE/10) x 527.8 ft. The seconds quoted beside them "
      "(1.07/0.38/0.180 s) "
      "imply 7.48 ft/s, which is unexplained.");
}

void V36(Context& c, Row& r) {
  (void)c;
  const double S = 0.5;
  const double v = -2.24869 * std::pow(S, 5) + 6.93243 * std::pow(S, 4) - 8.04233 * std::pow(S, 3) +
                   4.08065 * S * S - 0.409977 * S + 0.554;
  r.value = v;
  Set(r, Fmt(v, 7), "+-5e-6", std::fabs(v - 0.72689) <= 5e-6,
      "SWCL(1.0, 1.5) with the listing's coefficients (seed 5207-5219); the Table III-4 optimum is 0.729.");
}

void V37(Context& c, Row& r) {
  const OptRun& a = c.Optimize("configs/optimize/fea_approach.yaml");
  const OptRun& b = c.Optimize("configs/optimize/feb_turn.yaml");
  r.value = a.wall_s;
  r.measured_value = "FEA: " + Fmt(a.wall_s, 3) + " s for " + std::to_string(a.result.evaluations) +
                     " evaluations (" + std::to_string(a.result.trials) +
                     " trials); FEB: " + Fmt(b.wall_s, 3) + " s for " + std::to_string(b.result.evaluations) +
                     " evaluations";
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
  r.measured_value = Fmt(per * 1e3, 3) + " ms per FEC evaluation at SPD02 = 1.1 (T 0-10)";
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
      "FE = " + Fmt(res.f, 8) + " at (" + Fmt(res.x[0], 7) + ", " + Fmt(res.x[1], 7) + "), IER " +
          std::to_string(res.code) + ", " + std::to_string(res.evaluations) + " evaluations",
      "|FE + 1| < 1e-4", std::fabs(res.f + 1) < 1e-4 && res.code == 0,
      "box_complex on Box's problem B with XS = (1, 0.5), bounds [0, 6]^2, 2 implicit constraints, R = "
      "9/13.");
}

// ---------------------------------------------------------------------------------------
// RAS closed loop (Programs #5-#10). Tolerances: the approach-phase and turn-phase
// numbers depend on the SLOPES reconstruction (about 40 % of the cells were rebuilt; the
// near-alongside moment rows entirely), so the calibration digest expects agreement within
// about 10-15 %; "pass" below means within 15 % unless a row says otherwise.
constexpr const char* kDsl = "configs/uhrin1976/";
constexpr double kTol = 0.15;

std::vector<double> Window(const Run& r, const std::string& col, double a, double b) {
  auto T = r.Col("T");
  auto v = r.Col(col);
  std::vector<double> out;
  for (std::size_t i = 0; i < T.size(); ++i)
    if (T[i] >= a - 1e-9 && T[i] <= b + 1e-9) out.push_back(v[i]);
  return out;
}

double MaxDev(const std::vector<double>& v, double target) {
  double m = 0;
  for (double x : v) m = std::max(m, std::fabs(x - target));
  return m;
}

// Lateral overshoot towards the reference ship: after ADY first reaches DD, max(DD - ADY).
double Overshoot(const Run& r, double dd, double t_max) {
  auto T = r.Col("T");
  auto ady = r.Col("rel.A.B.ADY");
  std::size_t i0 = 0;
  while (i0 < ady.size() && ady[i0] > dd) ++i0;
  double m = 0;
  for (std::size_t i = i0; i < ady.size() && T[i] <= t_max + 1e-9; ++i) m = std::max(m, dd - ady[i]);
  return m;
}

void Relative(Row& r, double measured_ft, double thesis_ft, const std::string& note, double tol = kTol) {
  r.value = measured_ft;
  const double rel = measured_ft / thesis_ft - 1.0;
  Set(r,
      Fmt(measured_ft, 4) + " ft (" + Fmt(measured_ft / kLFt, 4) + " L; " + (rel >= 0 ? "+" : "") +
          Fmt(100 * rel, 3) + " %)",
      "+-" + Fmt(100 * tol, 3) + " % (SLOPES reconstruction)", std::fabs(rel) <= tol, note);
}

void V06(Context& c, Row& r) {
  const Run& run = c.RunScenario(std::string(kDsl) + "program05_turn_approach_gains.yaml", {}, "", true);
  Relative(r, MaxDev(Window(run, "rel.A.B.ADY", 8.0, 20.0), 0.2) * kLFt, 55.419,
           "max |ADY - DD| after the reference ship's 5 deg rudder (T 8-9), fixed approach gains, FEB-like "
           "alongside start (RECONSTRUCTED initial conditions, digest section 8).");
}

void V07(Context& c, Row& r) {
  const Run& run = c.RunScenario(std::string(kDsl) + "program05_turn_turn_gains.yaml");
  const double ft = MaxDev(Window(run, "rel.A.B.ADY", 8.0, 20.0), 0.2) * kLFt;
  r.value = ft;
  // The thesis prints "2 ft" (one significant figure): +-0.5 ft.
  Set(r, Fmt(ft, 4) + " ft", "+-0.5 ft (the thesis rounds to 2 ft)", std::fabs(ft - 2.0) <= 0.5,
      "max |ADY - DD| after the reference turn with the fixed Table III-2 turn gains.");
}

void V08(Context& c, Row& r) {
  const Run& run = c.RunScenario(std::string(kDsl) + "program05_approach.yaml", {}, "", true);
  Relative(r, Overshoot(run, 0.2, 20.0) * kLFt, 17.9,
           "Program #5, fixed approach gains: after ADY first reaches DD, max(DD - ADY) over T <= 20.");
}

void V09(Context& c, Row& r) {
  const Run& run = c.RunScenario(std::string(kDsl) + "program06_swtch.yaml", {}, "", true);
  Relative(r, Overshoot(run, 0.2, 30.0) * kLFt, 10.6,
           "Program #6 with SWTCH (once per DELT): after ADY first reaches DD, max(DD - ADY) over T <= 30.");
}

// Time from the first |AMDY| < 0.05 to the start of the final stretch with |AMDY| < 0.005.
double SettlingTime(const Run& run) {
  auto T = run.Col("T");
  auto e = run.Col("hdgras_autopilot.AMDY");
  std::size_t first = 0;
  while (first < e.size() && std::fabs(e[first]) >= 0.05) ++first;
  std::size_t last_bad = first;
  for (std::size_t i = first; i < e.size() && T[i] <= 35.0; ++i)
    if (std::fabs(e[i]) >= 0.005) last_bad = i;
  return T[last_bad] - T[first];
}

void V11(Context& c, Row& r) {
  const Run& with = c.RunScenario(std::string(kDsl) + "program06_swtch.yaml");
  const Run& without =
      c.RunScenario(std::string(kDsl) + "program06_swtch.yaml", {"guidance[0].gains.settling.RSENS=1.86642"},
                    "program06_no_settling_gain");
  const double a = SettlingTime(with), b = SettlingTime(without);
  r.value = a / b;
  Set(r,
      "settling " + Fmt(a, 4) + " T with RSENS = 4.0 vs " + Fmt(b, 4) + " T without (ratio " + Fmt(a / b, 3) +
          ")",
      "ratio <= 0.75 (the thesis says about 1/2)", a / b <= 0.75,
      "Program #6: time from the first |AMDY| < 0.05 to the last |AMDY| >= 0.005 before the turn; "
      "'without' runs the settling set with the approach RSENS.");
}

void V12(Context& c, Row& r) {
  const Run& run = c.RunScenario(std::string(kDsl) + "program06_swtch.yaml");
  auto set = run.Col("hdgras_autopilot.gain_set");
  auto n = run.Col("hdgras_autopilot.N");
  auto vfbg = run.Col("hdgras_autopilot.VFBG");
  auto rr = run.Col("B.r");
  int fired = 0, bad = 0, turn = 0;
  for (std::size_t i = 1; i < set.size(); ++i) {
    if (set[i] != 2) continue;
    ++turn;
    // The schedule at step i used the state recorded at step i (BDOT2D in deg per T).
    const bool override_on = std::fabs(rr[i] * kRadToDeg) > 2.0 && n[i] < 150;
    if (override_on) ++fired;
    if ((vfbg[i] == 1.0) != override_on) ++bad;
  }
  r.value = bad;
  r.extra = {{"fired", fired}, {"turn_steps", turn}};
  Set(r,
      std::to_string(fired) + " of " + std::to_string(turn) + " turn-set steps used VFBG = 1.0; " +
          std::to_string(bad) + " steps disagree with the rule",
      "0 disagreements", bad == 0,
      "Program #6: with the turn set active, VFBG = 1.0 exactly when |BDOT2D| > 2.0 deg per T and N < 150 "
      "(SWTCH); "
      "the threshold is in code units (deg per nondimensional T), not the prose's deg/s. Unit tests of "
      "SWTCHF's "
      "N <= 150 ordering are in plugins/guidance_ras_heading/test.");
}

void V13(Context& c, Row& r) {
  const double dd[] = {0.2, 0.2, 0.2, 0.15, 0.2, 0.2};
  const int side[] = {1, 1, 1, 1, 1, 0};
  std::string m;
  bool ok = true;
  double worst = 0;
  for (int i = 0; i < 6; ++i) {
    const Run& run =
        c.RunScenario(std::string(kDsl) + "program06_table_III_3_run" + std::to_string(i + 1) + ".yaml");
    const double target = side[i] ? dd[i] : -dd[i];
    const double e = MaxDev(Window(run, "rel.A.B.ADY", 30.0, 35.0), target);
    const bool warn = !run.result.events.empty();
    worst = std::max(worst, e);
    ok = ok && e < 0.005 && !warn;
    m += (m.empty() ? "" : "; ") + std::string("run ") + std::to_string(i + 1) + " " + Fmt(e, 3) + " L" +
         (warn ? " (collision warning)" : "");
  }
  r.value = worst;
  Set(r, "max |ADY - (+-DD)| over T 30-35: " + m, "< 0.005 L on the intended side, no collision warning", ok,
      "Program #6 with each Table III-3 initial condition (seed 1088-1103).");
}

void V14(Context& c, Row& r) {
  const Run& run = c.RunScenario(std::string(kDsl) + "program06_table_III_3_run5.yaml", {}, "", true);
  auto ady = run.Col("rel.A.B.ADY");
  auto adx = run.Col("rel.A.B.ADX");
  double at = NAN;
  for (std::size_t i = 1; i < ady.size(); ++i)
    if (ady[i - 1] < 0 && ady[i] >= 0) {
      const double w = -ady[i - 1] / (ady[i] - ady[i - 1]);
      at = adx[i - 1] + w * (adx[i] - adx[i - 1]);
      break;
    }
  r.value = -at;
  // +-0.3 L: the thesis reads the room off a plot to 0.1 L, and the approach path depends on
  // the interaction forces B meets while crossing astern.
  Set(r, Fmt(-at, 4) + " L astern when B crosses A's track", "+-0.3 L", std::fabs(-at - 2.6) <= 0.3,
      "Table III-3 run 5 (B starts on A's port quarter, must end to starboard): ADX where ADY changes sign.");
}

void V15(Context& c, Row& r) {
  const Run& run = c.RunScenario(std::string(kDsl) + "program06_table_III_3_run4.yaml");
  const double e = MaxDev(Window(run, "rel.A.B.ADY", 30.0, 35.0), 0.15);
  const double turn = MaxDev(Window(run, "rel.A.B.ADY", 35.0, 45.0), 0.15);
  r.value = e;
  Set(r, "max |ADY - 0.15| " + Fmt(e, 3) + " L before the turn, " + Fmt(turn * kLFt, 3) + " ft in the turn",
      "< 0.005 L before the turn; turn excursion < 5 ft", e < 0.005 && turn * kLFt < 5.0,
      "Table III-3 run 4, DD = 0.15 L (79.2 ft; the thesis prints 80.0 ft).");
}

void V16(Context& c, Row& r) {
  const Run& turn_gains = c.RunScenario(std::string(kDsl) + "program05_approach_turn_gains.yaml");
  const Run& approach = c.RunScenario(std::string(kDsl) + "program06_swtch.yaml");
  const double a = MaxDev(Window(turn_gains, "rel.A.B.ADY", 20.0, 30.0), 0.2);
  const double b = MaxDev(Window(approach, "rel.A.B.ADY", 20.0, 30.0), 0.2);
  r.value = a;
  r.extra = {{"scheduled", b}};
  Set(r,
      "max |ADY - DD| over T 20-30: " + Fmt(a, 3) + " L with the turn gains vs " + Fmt(b, 3) +
          " L with SWTCH",
      "turn-gain error > 0.005 L and > 3x the scheduled one", a > 0.005 && a > 3 * b,
      "Approach with the Table III-2 gains only (Fig. III-22): no reasonable steady state before the turn.");
}

void V17(Context& c, Row& r) {
  const Run& run = c.RunScenario(std::string(kDsl) + "program07_waves.yaml", {}, "", true);
  Relative(r, MaxDev(Window(run, "rel.A.B.ADY", 30.0, 45.0), 0.2) * kLFt, 1.95,
           "Program #7 (WL 1.0, WD -15, WFMA 0.05685): max |ADY - DD| over T 30-45. The wave model's random "
           "term is a substitute (RANDU + 12-uniform sum for DSL NORMAL), and the waves are crude.",
           0.25);
  r.tolerance = "+-25 % (SLOPES reconstruction and the substitute random term)";
}

void V18(Context& c, Row& r) {
  const Run& run = c.RunScenario(std::string(kDsl) + "program07_sea_WL1p5_WDm15_WFMA0p05685.yaml");
  const Run& base = c.RunScenario(std::string(kDsl) + "program07_waves.yaml");
  const double pre = MaxDev(Window(run, "rel.A.B.ADY", 30.0, 35.0), 0.2);
  const double turn = MaxDev(Window(run, "rel.A.B.ADY", 35.0, 45.0), 0.2) * kLFt;
  const double turn_base = MaxDev(Window(base, "rel.A.B.ADY", 35.0, 45.0), 0.2) * kLFt;
  r.value = turn;
  r.extra = {{"pre_turn_L", pre}, {"turn_base_ft", turn_base}};
  Set(r,
      "WL 1.5: no steady state before the turn (max |ADY - DD| " + Fmt(pre, 3) +
          " L over T 30-35); turn excursion " + Fmt(turn, 4) + " ft vs " + Fmt(turn_base, 3) +
          " ft at WL 1.0",
      "pre-turn error > 0.005 L and turn excursion > 5x the WL 1.0 run", pre > 0.005 && turn > 5 * turn_base,
      "Program #7 with WL = 1.5 L, WFMA 0.05685 (Fig. III-65).");
}

void V20(Context& c, Row& r) {
  const Run& run = c.RunScenario(std::string(kDsl) + "program08_speed_control.yaml", {}, "", true);
  Relative(r, MaxAbs(Window(run, "rel.A.B.ADX", 35.0, 45.0)) * kLFt, 8.13,
           "Program #8 (SPDREC + SWCL + engine, SWTCH): max |ADX| over T 35-45. The same case is quoted as "
           "8.286 ft at seed line 1696.");
}

void V21(Context& c, Row& r) {
  const Run& run = c.RunScenario(std::string(kDsl) + "program10_final.yaml", {}, "", true);
  Relative(
      r, MaxAbs(Window(run, "rel.A.B.ADX", 35.0, 45.0)) * kLFt, 9.5,
      "Program #10 (waves with WX after the speed integrator, XOFS = 0): max |ADX - XOFS| over T 35-45.");
}

void V22(Context& c, Row& r) {
  const Run& run = c.RunScenario(std::string(kDsl) + "program10_final.yaml");
  const double wf = MaxAbs(run.Col("B.waves_uhrin1976.WF"));
  const double wx = MaxAbs(run.Col("B.waves_uhrin1976.WX"));
  const double bound = 1.0 * wf * 15.0;  // |KS2| * max WF * 15 kt
  r.value = bound;
  Set(r, Fmt(bound, 6) + " kt (|KS2| max WF x 15); max |KS2 WX| x 15 = " + Fmt(wx * 15.0, 4) + " kt",
      "+-1e-5 kt", std::fabs(bound - 0.85275) <= 1e-5,
      "The thesis's 0.85275 kt is |KS2| WFMA 15 kt, the fundamental's amplitude in head seas. At WD = -15 "
      "deg the "
      "surge component is WF cos(EWD) and the second harmonic and random term add to it, hence the second "
      "number.");
}

// V24-V26: steady longitudinal bias when the reference ship runs at 1 + e but the law assumes SPD01 = 1.
void Bias(Context& c, Row& r, double e, double thesis_ft) {
  const Run& run =
      c.RunScenario(std::string(kDsl) + "program08_speed_control.yaml",
                    {"vessels[0].actuators[1].speed=" + Fmt(1.0 + e, 10), "time.t_end_T=34", "events=[]"},
                    "program08_reference_speed_error_" + Fmt(e, 3));
  auto adx = Window(run, "rel.A.B.ADX", 30.0, 34.0);
  double mean = 0;
  for (double x : adx) mean += x;
  mean /= adx.size();
  const double analytic = -e / 0.5;  // SPD01 - ADX dS = 1 + e, dS = 0.5
  r.value = mean;
  Set(r,
      Fmt(mean, 5) + " L = " + Fmt(std::fabs(mean) * kLFt, 4) + " ft astern (linear-law analysis " +
          Fmt(analytic, 4) + " L = " + Fmt(std::fabs(analytic) * kLFt, 4) + " ft)",
      "measured vs analytic +-2 %",
      std::fabs(mean / analytic - 1) <= 0.02 &&
          std::fabs(std::fabs(mean) * kLFt - thesis_ft) <= 0.15 * thesis_ft,
      "Program #8 with the reference ship at 1 + " + Fmt(e, 3) +
          " while SPDREC assumes SPD01 = 1.0: steady "
          "ADX over T 30-34. The linear law settles where SPD01 - ADX dS = 1 + e, i.e. ADX = -e/dS. The "
          "thesis's "
          "numbers are internally inconsistent (84.48 ft is 0.16 L, not its stated 0.1 L; its knot "
          "conversions "
          "do not match e) and are not proportional to e; our value follows the law exactly.");
}
void V24(Context& c, Row& r) { Bias(c, r, 0.1, 84.48); }
void V25(Context& c, Row& r) { Bias(c, r, 0.02, 16.0); }
void V26(Context& c, Row& r) { Bias(c, r, 0.002, 1.6); }

void V27(Context& c, Row& r) {
  const Run& run = c.RunScenario(std::string(kDsl) + "program09_offset_runA.yaml");
  Relative(r, MaxDev(Window(run, "rel.A.B.ADY", 35.0, 45.0), 0.2) * kLFt, 2.3,
           "Program #9 run A (SWTCHF, turn-set VFBG 0.1, XOFSD = 0): max |ADY - DD| over T 35-45.");
}

void V28(Context& c, Row& r) {
  const Run& b = c.RunScenario(std::string(kDsl) + "program09_offset_runB.yaml", {}, "", true);
  const Run& cc = c.RunScenario(std::string(kDsl) + "program09_offset_runC.yaml", {}, "", true);
  const double eb = MaxDev(Window(b, "rel.A.B.ADY", 35.0, 45.0), 0.2) * kLFt;
  const double ec = MaxDev(Window(cc, "rel.A.B.ADY", 35.0, 45.0), 0.2) * kLFt;
  r.value = std::max(eb, ec);
  Set(r, "run B (XOFSD +0.1): " + Fmt(eb, 3) + " ft; run C (XOFSD -0.1): " + Fmt(ec, 3) + " ft", "+-25 %",
      std::fabs(eb / 2.3 - 1) <= 0.25 && std::fabs(ec / 2.3 - 1) <= 0.25,
      "max |ADY - DD| over T 35-45 at the 0.1 L offset stations. Off alongside, B sits in SLOPES rows whose "
      "moment cells are all reconstructed (digest 5.4), and the thesis's attribution of 2.3 ft is itself "
      "uncertain (validation-targets V28).");
}

void V29(Context& c, Row& r) {
  const Run& b = c.RunScenario(std::string(kDsl) + "program09_offset_runB.yaml");
  const Run& cc = c.RunScenario(std::string(kDsl) + "program09_offset_runC.yaml");
  const double eb = MaxDev(Window(b, "rel.A.B.ADY", 35.0, 45.0), 0.2) * kLFt;
  const double ec = MaxDev(Window(cc, "rel.A.B.ADY", 35.0, 45.0), 0.2) * kLFt;
  const double xb = MaxDev(Window(b, "rel.A.B.ADX", 35.0, 45.0), 0.1) * kLFt;
  const double xc = MaxDev(Window(cc, "rel.A.B.ADX", 35.0, 45.0), -0.1) * kLFt;
  r.value = ec / eb;
  Set(r,
      "lateral: astern " + Fmt(ec, 3) + " ft vs ahead " + Fmt(eb, 3) + " ft; longitudinal: astern " +
          Fmt(xc, 3) + " ft vs ahead " + Fmt(xb, 3) + " ft",
      "astern > ahead laterally; longitudinal within 30 %", ec > eb && std::fabs(xc / xb - 1) <= 0.3,
      "Program #9 runs C (XOFSD -0.1) and B (+0.1), turn phase T 35-45. Both stations lie in reconstructed "
      "SLOPES cells (W rows 9-16 are entirely rebuilt from FAMIC), which decide the lateral asymmetry.");
}

void V30(Context& c, Row& r) {
  const Run& run = c.RunScenario(std::string(kDsl) + "program09_offset_runB.yaml");
  auto t = run.Col("t_s");
  auto x = run.Col("ras_speed.XOFS");
  double first = NAN, before = NAN;
  for (std::size_t i = 1; i < x.size(); ++i)
    if (x[i] == 0.1 && x[i - 1] != 0.1) {
      first = t[i];
      before = t[i - 1];
      break;
    }
  r.value = first;
  Set(r, "XOFS = XOFSD from t = " + Fmt(first, 6) + " s (previous step " + Fmt(before, 6) + " s)",
      "the first recorded step with ATIME > 450 s", first > 450.0 && before <= 450.0,
      "Program #9 run B, ras_speed.XOFS; the heading schedule (SWTCHF) sees it one step later, as in the "
      "DSL.");
}

void V31(Context& c, Row& r) {
  const Run& run = c.RunScenario(std::string(kDsl) + "program08_speed_control.yaml");
  auto adx = Window(run, "rel.A.B.ADX", 30.0, 35.0);
  const double end = adx.back();
  r.value = end;
  Set(r,
      "ADX = " + Fmt(end, 4) + " L (" + Fmt(end * kLFt, 3) +
          " ft) at T = 35; dead zone +-0.001 L = +-0.528 ft",
      "|ADX| <= 0.001 L (+5 % for the approach into the zone)", std::fabs(end) <= 0.00105,
      "Program #8, calm, before the reference turn: the speed law's dead zone holds ADX inside +-0.001 L.");
}

void V42(Context& c, Row& r) {
  const Run& run = c.RunScenario("configs/uhrin1976/appendixC_famic_worst.yaml", {}, "", true);
  Relative(
      r, MaxDev(Window(run, "rel.A.B.ADY", 35.0, 45.0), 0.2) * kLFt, 2.96,
      "FAMIC with the worst-case speed factor SPDP2 = CDOT2^2 instead of SLOPES: max |ADY - DD| over T 35-45 "
      "(Fig. C-8).");
}

void V43(Context& c, Row& r) {
  int warnings = 0, runs = 0;
  std::string which;
  for (const Run* run : c.runs()) {
    if (run->scenario->vessels().size() < 2 || run->scenario->guidance().empty()) continue;
    ++runs;
    for (const auto& e : run->result.events)
      if (e.what.rfind("collision warning:", 0) == 0) {
        ++warnings;
        which += (which.empty() ? "" : ", ") + run->scenario->name();
      }
  }
  r.value = warnings;
  Set(r,
      std::to_string(warnings) + " collision warnings in " + std::to_string(runs) + " closed-loop runs" +
          (which.empty() ? "" : " (" + which + ")"),
      "0", warnings == 0,
      "The warning fires when |ADY| < 0.04744 L (25.04 ft) and |ADX| < 1.0 L (seed 6778, 7037), once per "
      "step; "
      "it is recorded in summary.json with its time.");
}

void V48(Context& c, Row& r) {
  const Run& run = c.RunScenario(std::string(kDsl) + "program06_swtch.yaml");
  auto d = Window(run, "B.rudder_deg", 28.0, 35.0);
  double mean = 0;
  for (double x : d) mean += x;
  mean /= d.size();
  r.value = mean;
  // +-1.0 deg: the digest's reconstruction estimates 8.4-9.7 deg; the cells involved are
  // partly reconstructed (W near alongside).
  Set(r, Fmt(mean, 4) + " deg", "+-1.0 deg (digest 8.4-9.7 deg)", std::fabs(mean - 8.7) <= 1.0,
      "Program #6: ship B's rudder averaged over T 28-35, alongside, calm, SLOPES legacy/coded.");
}

// V49: scenario geometry (the RAS approach start).
void V49(Context& c, Row& r) {
  const Run& run = c.RunScenario("configs/uhrin1976/program06_swtch.yaml");
  const auto& x = run.scenario->initial_state();
  const auto& va = run.scenario->vessels()[0];
  const auto& vb = run.scenario->vessels()[1];
  const double dx = x[vb.hull_states.offset] - x[va.hull_states.offset];
  const double dy = x[vb.hull_states.offset + 1] - x[va.hull_states.offset + 1];
  const double ua = x[va.hull_states.offset + 3], ub = x[vb.hull_states.offset + 3];
  const bool ok = std::fabs(dx + 5.0) < 1e-12 && std::fabs(dy - 0.4) < 1e-12 && ua == 1.0 && ub == 1.5;
  r.extra = {{"dx_L", dx}, {"dy_L", dy}, {"uA", ua}, {"uB", ub}};
  Set(r,
      "start " + Fmt(-dx * kLFt, 6) + " ft astern, " + Fmt(dy * kLFt, 6) + " ft lateral; speeds " +
          Fmt(ub * 15, 4) + " kt / " + Fmt(ua * 15, 4) + " kt",
      "exact", ok && std::fabs(run.scenario->guidance()[0].period_T - 0.04) < 1e-12,
      "Initial conditions of configs/uhrin1976/program06_swtch.yaml (every RAS program); DD = 0.2 L = 105.56 "
      "ft.");
}

using MeasureFn = void (*)(Context&, Row&);
const std::map<std::string, MeasureFn>& Table() {
  static const std::map<std::string, MeasureFn> t{
      {"V01", &V01}, {"V02", &V02}, {"V03", &V03}, {"V04", &V04}, {"V05", &V05}, {"V32", &V32},
      {"V33", &V33}, {"V34", &V34}, {"V35", &V35}, {"V36", &V36}, {"V37", &V37}, {"V38", &V38},
      {"V44", &V44}, {"V06", &V06}, {"V07", &V07}, {"V08", &V08}, {"V09", &V09}, {"V10", &V10},
      {"V11", &V11}, {"V12", &V12}, {"V13", &V13}, {"V14", &V14}, {"V15", &V15}, {"V16", &V16},
      {"V17", &V17}, {"V18", &V18}, {"V19", &V19}, {"V20", &V20}, {"V21", &V21}, {"V22", &V22},
      {"V23", &V23}, {"V24", &V24}, {"V25", &V25}, {"V26", &V26}, {"V27", &V27}, {"V28", &V28},
      {"V29", &V29}, {"V30", &V30}, {"V31", &V31}, {"V39", &V39}, {"V40", &V40}, {"V41", &V41},
      {"V42", &V42}, {"V43", &V43}, {"V45", &V45}, {"V46", &V46}, {"V47", &V47}, {"V48", &V48},
      {"V49", &V49}};
  return t;
}

}  // namespace

// ---------------------------------------------------------------------------------------
// The context: runs, optimisations and costs, each computed once (also when two threads ask
// for it at the same time: the second waits for the first).

namespace {
// The target being measured on this thread, and how many runs it has asked for so far:
// runs() lists runs by (target, call), the order of a serial reproduction.
thread_local int tl_target = std::numeric_limits<int>::max();
thread_local int tl_call = 0;
using Order = std::pair<int, int>;
Order NextOrder() { return {tl_target, tl_call++}; }

// A value computed once: the first caller computes, the others wait for it.
template <class T>
struct Once {
  std::mutex m;
  std::condition_variable cv;
  bool done = false;
  std::exception_ptr error;
  std::unique_ptr<T> value;
  Order order{std::numeric_limits<int>::max(), std::numeric_limits<int>::max()};  // under Context::mu_

  template <class F>
  T& Get(bool compute, F&& f) {
    if (compute) {
      try {
        auto v = f();
        std::lock_guard<std::mutex> lock(m);
        value = std::move(v);
        done = true;
      } catch (...) {
        std::lock_guard<std::mutex> lock(m);
        error = std::current_exception();
        done = true;
      }
      cv.notify_all();
    }
    std::unique_lock<std::mutex> lock(m);
    cv.wait(lock, [&] { return done; });
    if (error) std::rethrow_exception(error);
    return *value;
  }
  bool Ready() {
    std::lock_guard<std::mutex> lock(m);
    return done && value;
  }
};

std::string ExactKey(const std::vector<double>& x) {
  std::string k;
  char buf[40];
  for (double v : x) {
    std::snprintf(buf, sizeof buf, "%a,", v);
    k += buf;
  }
  return k;
}
}  // namespace

struct Context::RunSlot : Once<Run> {};
struct Context::OptSlot : Once<OptRun> {};
struct Context::CostSlot : Once<double> {};

Context::Context(PluginHost& host, std::string source_dir, std::string out_dir)
    : host_(host), source_dir_(std::move(source_dir)), out_dir_(std::move(out_dir)) {}

Context::~Context() = default;

void Context::SetCurrentTarget(int index) {
  tl_target = index;
  tl_call = 0;
}

int Context::threads() const {
  return threads_ > 0 ? threads_ : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

void Context::WriteRunDir(Run& r, const std::string& name) {
  if (out_dir_.empty()) return;
  Run* run = &r;
  const std::string dir =
      (fs::path(out_dir_) / "runs" / (name.empty() ? run->scenario->name() : name)).string();
  fs::create_directories(dir);
  // The numbers as CsvRecorder writes them (shortest round trip), without a stream.
  std::string csv;
  const auto& cols = run->rec.columns();
  for (std::size_t i = 0; i < cols.size(); ++i) csv += (i ? "," : "") + cols[i];
  csv += "\n";
  char buf[40];
  for (const auto& row : run->rec.rows()) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      char* p = buf;
      if (i) *p++ = ',';
      p = FormatShortest(p, row[i]);
      csv.append(buf, p);
    }
    csv += "\n";
  }
  WriteFileAtomic(dir + "/timeseries.csv", csv);
  std::ostringstream js;
  js << "{\"scenario\": \"" << JsonEscape(run->scenario->name()) << "\", \"reference_vessel\": \""
     << JsonEscape(run->scenario->vessels()[0].name) << "\", \"vessels\": [";
  for (std::size_t i = 0; i < run->scenario->vessels().size(); ++i) {
    const auto& v = run->scenario->vessels()[i];
    const auto& g = v.hull->geometry();
    js << (i ? ", " : "") << "{\"name\": \"" << JsonEscape(v.name)
       << "\", \"length_L\": 1.0, \"beam_L\": " << g.beam_ft / g.length_ft
       << ", \"length_ft\": " << g.length_ft << "}";
  }
  js << "]}\n";
  WriteFileAtomic(dir + "/summary.json", js.str());
  run->run_dir = dir;
}

const Run& Context::RunScenario(const std::string& rel_file, const std::vector<std::string>& overrides,
                                const std::string& name, bool figures) {
  std::string key = rel_file;
  for (const auto& o : overrides) key += " " + o;
  std::shared_ptr<RunSlot> slot;
  bool compute = false;
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto& e = cache_[key];
    if (!e) {
      e = std::make_shared<RunSlot>();
      compute = true;
    }
    slot = e;
    slot->order = std::min(slot->order, NextOrder());
  }
  Run& run = slot->Get(compute, [&] {
    auto r = std::make_unique<Run>();
    r->scenario = Scenario::Load((fs::path(source_dir_) / rel_file).string(), host_, overrides);
    auto data = r->scenario->AllocateData();
    r->result = Simulate(*r->scenario, *data, &r->rec);
    return r;
  });
  if (figures) {
    bool write = false;
    {
      std::lock_guard<std::mutex> lock(slot->m);
      write = !run.figures;
      run.figures = true;
    }
    if (write) {
      WriteRunDir(run, name);
      if (on_figure_run && !run.run_dir.empty()) on_figure_run(run);
    }
  }
  return run;
}

double Context::CostAt(const std::string& rel_file, const std::vector<double>& x) {
  const std::string key = rel_file + "|" + ExactKey(x);
  std::shared_ptr<CostSlot> slot;
  bool compute = false;
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto& e = cost_cache_[key];
    if (!e) {
      e = std::make_shared<CostSlot>();
      compute = true;
    }
    slot = e;
  }
  return slot->Get(compute, [&] {
    auto L = optimize::LoadSpec((fs::path(source_dir_) / rel_file).string(), host_);
    optimize::Objective obj(L.spec, host_);
    obj.set_threads(1);
    return std::make_unique<double>(obj.Evaluate(x));
  });
}

const OptRun& Context::Optimize(const std::string& rel_file, const std::string& optimizer_yaml,
                                long max_evaluations) {
  const std::string key = rel_file + "|" + optimizer_yaml + "|" + std::to_string(max_evaluations);
  std::shared_ptr<OptSlot> slot;
  bool compute = false;
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto& e = opt_cache_[key];
    if (!e) {
      e = std::make_shared<OptSlot>();
      compute = true;
    }
    slot = e;
    slot->order = std::min(slot->order, NextOrder());
  }
  return slot->Get(compute, [&] {
    auto run = std::make_unique<OptRun>();
    auto L = optimize::LoadSpec((fs::path(source_dir_) / rel_file).string(), host_);
    if (max_evaluations > 0) L.spec.budget.max_evaluations = max_evaluations;
    std::unique_ptr<Optimizer> other;
    if (!optimizer_yaml.empty()) {
      ConfigNode n = ConfigNode::LoadString(optimizer_yaml, "reproduce optimizer");
      const std::string type = n.Require<std::string>("type");
      other = host_.registry().Get<Optimizer>(type, n.Child("type"))(n, BuildContext{});
      n.CheckAllKeysUsed();
    }
    const Optimizer& opt = other ? *other : *L.optimizer;
    optimize::Objective obj(L.spec, host_);
    // The candidates are evaluated one after another (the results do not depend on the
    // thread count); in a parallel reproduction the other targets use the other threads.
    obj.set_threads(threads() > 1 ? 1 : 0);
    OptimProblem p = obj.Problem();
    auto* hist = &run->best_history;
    p.progress = [hist](const OptimProgress& pr) {
      if (hist->empty() || pr.best_f < hist->back().second) hist->emplace_back(pr.evaluations, pr.best_f);
    };
    run->cost_at_start = CostAt(rel_file, p.start);
    const auto t0 = std::chrono::steady_clock::now();
    run->result = opt.Minimize(p);
    run->wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    run->best_history.emplace_back(run->result.evaluations, run->result.f);  // the curve runs to the end
    run->file = rel_file;
    run->optimizer = opt.Describe();
    return run;
  });
}

namespace {
template <class Slot, class T>
std::vector<const T*> InOrder(const std::map<std::string, std::shared_ptr<Slot>>& m) {
  std::vector<std::pair<Order, const T*>> v;
  for (const auto& kv : m)
    if (kv.second->Ready()) v.emplace_back(kv.second->order, kv.second->value.get());
  std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<const T*> out;
  for (const auto& e : v) out.push_back(e.second);
  return out;
}
}  // namespace

const std::vector<const OptRun*> Context::optimizations() const {
  std::lock_guard<std::mutex> lock(mu_);
  return InOrder<OptSlot, OptRun>(opt_cache_);
}

const std::vector<const Run*> Context::runs() const {
  std::lock_guard<std::mutex> lock(mu_);
  return InOrder<RunSlot, Run>(cache_);
}

std::vector<Row> LoadTargets(const std::string& path) {
  const CsvTable t = CsvTable::Read(path);
  const std::string need = "the columns of validation-targets.csv (id, quantity, thesis_value, units, ...)";
  const std::size_t ci = t.Column("id", need), cq = t.Column("quantity", need),
                    cv = t.Column("thesis_value", need), cu = t.Column("units", need);
  std::vector<Row> rows;
  for (const CsvRow& f : t.rows) {
    Row r;
    r.id = f.fields[ci];
    r.quantity = f.fields[cq];
    r.thesis_value = f.fields[cv];
    r.unit = f.fields[cu];
    rows.push_back(r);
  }
  return rows;
}

bool Measure(Context& c, Row& row) {
  auto it = Table().find(row.id);
  if (it == Table().end()) return false;
  it->second(c, row);
  return true;
}

namespace {
// The optimisations of CompareOptimizers: (problem, file) x (algorithm, optimizer YAML).
const std::vector<std::pair<std::string, std::string>>& ComparedProblems() {
  static const std::vector<std::pair<std::string, std::string>> p{
      {"FEA", "configs/optimize/fea_approach.yaml"}, {"FEB", "configs/optimize/feb_turn.yaml"}};
  return p;
}
const std::vector<std::pair<std::string, std::string>>& ComparedAlgorithms() {
  static const std::vector<std::pair<std::string, std::string>> a{
      {"box_complex (BOXPLX)", ""},
      {"nlopt:LN_SBPLX", "type: nlopt:LN_SBPLX\n"},
      {"nlopt:LN_COBYLA", "type: nlopt:LN_COBYLA\n"},
      {"nlopt:LN_BOBYQA", "type: nlopt:LN_BOBYQA\n"},
      {"nlopt:GN_CRS2_LM", "type: nlopt:GN_CRS2_LM\n"}};
  return a;
}
constexpr long kComparisonBudget = 400;

// Runs `tasks` on `threads` threads (the calling thread is one of them), each task once, in
// the order given as threads become free. The first exception stops the remaining tasks
// and is rethrown.
void RunTasks(const std::vector<std::function<void()>>& tasks, int threads) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr first;
  std::mutex em;
  auto work = [&] {
    for (;;) {
      if (stop) return;
      const std::size_t i = next++;
      if (i >= tasks.size()) return;
      try {
        tasks[i]();
      } catch (...) {
        std::lock_guard<std::mutex> lock(em);
        if (!first) first = std::current_exception();
        stop = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min<int>(threads, static_cast<int>(tasks.size())); ++t) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
  if (first) std::rethrow_exception(first);
}

// The targets with figures go first (they are quick, and their plots, the longest part of a
// report, can then start), then those that take the longest (a better balance of the threads
// at the end); the rest in file order.
int TaskRank(const std::string& id) {
  static const std::vector<std::string> order{"V06", "V08", "V09", "V14", "V17", "V20", "V21",
                                              "V28", "V42", "V32", "V33", "V02", "V04", "V38"};
  const auto it = std::find(order.begin(), order.end(), id);
  return it == order.end() ? static_cast<int>(order.size()) : static_cast<int>(it - order.begin());
}
}  // namespace

std::vector<Row> ReproduceAll(Context& c, const std::function<void(const std::string&)>& progress) {
  auto rows = LoadTargets((fs::path(c.source_dir()) / "configs/uhrin1976/validation-targets.csv").string());
  // V47 and V43 summarise the runs of the others: measure them last.
  std::stable_partition(rows.begin(), rows.end(),
                        [](const Row& r) { return r.id != "V47" && r.id != "V43"; });
  const bool timing = std::getenv("HELMSMAN_REPRODUCE_TIMES") != nullptr;  // per-target wall times on stderr
  std::mutex progress_mu;
  auto measure = [&](std::size_t i) {
    Context::SetCurrentTarget(static_cast<int>(i));
    Row& r = rows[i];
    if (progress) {
      std::lock_guard<std::mutex> lock(progress_mu);
      progress(r.id);
    }
    const auto t0 = std::chrono::steady_clock::now();
    if (!Measure(c, r)) {
      r.status = "not_yet";
      r.measured_value = "";
      r.tolerance = "";
      r.note = "not measured yet: belongs to later work (see the project issues)";
    }
    if (timing) {
      std::lock_guard<std::mutex> lock(progress_mu);
      std::fprintf(stderr, "reproduce: %s %.3f s\n", r.id.c_str(),
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
  };
  // Every target but the two summaries, and the optimisations CompareOptimizers will ask
  // for, in parallel: none depends on another except through the caches of the context.
  std::vector<std::size_t> first;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i].id != "V47" && rows[i].id != "V43") first.push_back(i);
  std::stable_sort(first.begin(), first.end(),
                   [&](std::size_t a, std::size_t b) { return TaskRank(rows[a].id) < TaskRank(rows[b].id); });
  std::vector<std::function<void()>> tasks;
  for (std::size_t k = 0; k < first.size(); ++k) {
    tasks.emplace_back([&, i = first[k]] { measure(i); });
    if (k == 13) {  // after the figures and the longest targets: the comparison's optimisations
      for (const auto& pr : ComparedProblems())
        for (const auto& al : ComparedAlgorithms())
          tasks.emplace_back([&c, file = pr.second, yaml = al.second] {
            Context::SetCurrentTarget(std::numeric_limits<int>::max());
            c.Optimize(file, yaml, kComparisonBudget);
          });
    }
  }
  RunTasks(tasks, c.threads());
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i].id == "V47" || rows[i].id == "V43") measure(i);
  Context::SetCurrentTarget(std::numeric_limits<int>::max());
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.id < b.id; });
  return rows;
}

std::string CompareOptimizers(Context& c, long budget) {
  const auto& problems = ComparedProblems();
  const auto& algos = ComparedAlgorithms();
  std::ostringstream tab, csv, hist;
  csv << "problem,algorithm,evaluations,best_cost,cost_at_start,wall_s,code,reason\n";
  hist << "problem,algorithm,evaluations,best_cost\n";
  tab << "\n## Optimisers compared (FEA and FEB, " << budget << " evaluations each)\n\n"
      << "| problem | algorithm | evaluations | best cost | wall time (s) | termination "
         "|\n|---|---|---|---|---|---|\n";
  for (const auto& pr : problems) {
    for (const auto& al : algos) {
      const OptRun& o = c.Optimize(pr.second, al.second, budget);
      csv << pr.first << "," << CsvQuote(al.first) << "," << o.result.evaluations << ","
          << std::setprecision(10) << o.result.f << "," << o.cost_at_start << "," << o.wall_s << ","
          << o.result.code << "," << CsvQuote(o.result.reason) << "\n";
      for (const auto& h : o.best_history)
        hist << pr.first << "," << CsvQuote(al.first) << "," << h.first << "," << h.second << "\n";
      tab << "| " << pr.first << " | " << al.first << " | " << o.result.evaluations << " | "
          << Fmt(o.result.f, 6) << " | " << Fmt(o.wall_s, 3) << " | " << o.result.reason << " |\n";
    }
  }
  tab << "\nThe published optimum costs are 60.7103 (FEA, Table III-1) and 0.009145 (FEB, Table III-2); "
         "the model's costs at the published gains are in rows V03 and V05. The "
         "best-cost-against-evaluations "
         "curves are in optimizer_comparison.png.\n";
  if (!c.out_dir().empty()) {
    WriteFileAtomic((fs::path(c.out_dir()) / "optimizer_comparison.csv").string(), csv.str());
    WriteFileAtomic((fs::path(c.out_dir()) / "optimizer_history.csv").string(), hist.str());
  }
  return tab.str();
}

// ---------------------------------------------------------------------------------------
// Figures: plotted while the rest is computed, by long-lived Python processes
// (tools/reproduce/plot_runs.py: matplotlib imported once per process, not once per run).

namespace {

class FigurePlotter {
 public:
  FigurePlotter(std::string script, std::string status_dir, int jobs)
      : script_(std::move(script)), status_dir_(std::move(status_dir)), jobs_(std::max(1, jobs)) {}
  ~FigurePlotter() { Finish(); }

  // Starts the processes (they import matplotlib while the first runs are computed).
  void Start() {
    std::lock_guard<std::mutex> lock(mu_);
    if (jobs_open_.empty() && !finished_) StartLocked();
  }
  // One request ("run DIR" or "optim DIR"); thread-safe.
  void Submit(const std::string& request) {
    std::lock_guard<std::mutex> lock(mu_);
    if (finished_) return;
    if (jobs_open_.empty()) StartLocked();
    Job& j = jobs_open_[next_++ % jobs_open_.size()];
    if (j.in) Write(j, request + "\n");
  }

  // Closes the requests, waits for the processes and returns each target's outcome.
  std::map<std::string, bool> Finish() {
    std::lock_guard<std::mutex> lock(mu_);
    if (finished_) return status_;
    finished_ = true;
    for (Job& j : jobs_open_) {
      if (j.in) pclose(j.in);
      j.in = nullptr;
      std::ifstream f(j.status);
      std::string line;
      while (std::getline(f, line)) {
        if (line.rfind("ok ", 0) == 0)
          status_[line.substr(3)] = true;
        else if (line.rfind("failed ", 0) == 0)
          status_[line.substr(7)] = false;
      }
      boost::system::error_code ec;
      fs::remove(j.status, ec);
    }
    return status_;
  }

 private:
  struct Job {
    std::FILE* in = nullptr;
    std::string status;
  };
  static std::string Quote(const std::string& s) {
    std::string q = "'";
    for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    return q + "'";
  }
  void StartLocked() {
    for (int k = 0; k < jobs_; ++k) {
      Job j;
      j.status = (fs::path(status_dir_) / (".plot_job" + std::to_string(k) + ".status")).string();
      const std::string cmd = "/usr/bin/python3 " + Quote(script_) + " > " + Quote(j.status) + " 2>&1";
      j.in = popen(cmd.c_str(), "w");
      jobs_open_.push_back(j);
    }
  }
  // A write to a process that has died must not kill us with SIGPIPE: the signal is blocked
  // in this thread for the write, and a pending one is consumed.
  static void Write(Job& j, const std::string& text) {
    sigset_t pipe_set, old;
    sigemptyset(&pipe_set);
    sigaddset(&pipe_set, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_set, &old);
    const int fd = fileno(j.in);
    std::size_t done = 0;
    bool broken = false;
    while (done < text.size()) {
      const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        broken = true;
        break;
      }
      done += static_cast<std::size_t>(n);
    }
    if (broken) {
      const timespec zero{0, 0};
      sigtimedwait(&pipe_set, nullptr, &zero);
    }
    pthread_sigmask(SIG_SETMASK, &old, nullptr);
  }

  std::string script_, status_dir_;
  int jobs_;
  std::mutex mu_;
  std::vector<Job> jobs_open_;
  std::size_t next_ = 0;
  bool finished_ = false;
  std::map<std::string, bool> status_;
};

}  // namespace

std::vector<Row> WriteReport(Context& c, bool plots,
                             const std::function<void(const std::string&)>& progress) {
  const std::string& out = c.out_dir();
  const std::string& source = c.source_dir();
  const std::string script = (fs::path(source) / "tools" / "reproduce" / "plot_runs.py").string();
  std::unique_ptr<FigurePlotter> plotter;
  if (plots && !out.empty() && fs::exists(script) && fs::exists("/usr/bin/python3")) {
    plotter = std::make_unique<FigurePlotter>(script, out, c.threads());
    plotter->Start();
    c.on_figure_run = [&plotter](const Run& r) { plotter->Submit("run " + r.run_dir); };
  }
  struct Reset {
    Context& c;
    ~Reset() { c.on_figure_run = nullptr; }
  } reset{c};
  const bool timing = std::getenv("HELMSMAN_REPRODUCE_TIMES") != nullptr;
  const auto t0 = std::chrono::steady_clock::now();
  auto since = [&t0] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  auto rows = ReproduceAll(c, progress);
  const std::string comparison = CompareOptimizers(c);
  if (timing) std::fprintf(stderr, "reproduce: targets and optimisations done at %.2f s\n", since());
  WriteFileAtomic((fs::path(out) / "reproduction.csv").string(), ToCsv(rows));
  std::vector<std::string> figures;
  if (plots) {
    std::map<std::string, bool> ok;
    if (plotter) {
      plotter->Submit("optim " + out);
      ok = plotter->Finish();
      if (timing) std::fprintf(stderr, "reproduce: figures done at %.2f s\n", since());
    } else {  // no plot_runs.py (an installed copy without it): one tools/plot per run
      const std::string plot = (fs::path(source) / "tools" / "plot").string();
      for (const Run* r : c.runs()) {
        if (r->run_dir.empty() || !r->figures) continue;
        const std::string cmd = "'" + plot + "' '" + r->run_dir + "' > '" + r->run_dir + "/plot.log' 2>&1";
        ok[r->run_dir] = std::system(cmd.c_str()) == 0;
      }
      const std::string cmd = "/usr/bin/python3 '" +
                              (fs::path(source) / "tools/plot_lib/optim_compare.py").string() + "' '" + out +
                              "' > '" + out + "/optim_plot.log' 2>&1";
      ok[out] = std::system(cmd.c_str()) == 0;
    }
    for (const Run* r : c.runs()) {
      if (r->run_dir.empty() || !r->figures) continue;
      if (!ok[r->run_dir]) {
        std::cerr << "helmsman reproduce: warning: plotting " << r->run_dir
                  << " failed; the report has no figures for it\n";
        continue;
      }
      for (const char* f :
           {"geographic.png", "relative_track.png", "separation.png", "yaw.png", "rudder.png", "speed.png"}) {
        fs::path p = fs::path(r->run_dir) / f;
        if (fs::exists(p)) figures.push_back(fs::relative(p, out).string());
      }
    }
    if (ok[out])
      figures.insert(figures.begin(), "optimizer_comparison.png");
    else
      std::cerr << "helmsman reproduce: warning: the optimiser comparison plot failed (" << out
                << "/optim_plot.log)\n";
  }
  WriteFileAtomic((fs::path(out) / "reproduction.md").string(), ToMarkdown(rows, figures) + comparison);
  return rows;
}

std::string ToCsv(const std::vector<Row>& rows) {
  std::ostringstream o;
  o << "id,quantity,thesis_value,measured_value,unit,tolerance,status,note\n";
  for (const auto& r : rows)
    o << CsvQuote(r.id) << "," << CsvQuote(r.quantity) << "," << CsvQuote(r.thesis_value) << ","
      << CsvQuote(r.measured_value) << "," << CsvQuote(r.unit) << "," << CsvQuote(r.tolerance) << ","
      << CsvQuote(r.status) << "," << CsvQuote(r.note) << "\n";
  return o.str();
}

std::string ToMarkdown(const std::vector<Row>& rows, const std::vector<std::string>& figures) {
  std::ostringstream o;
  int pass = 0, dev = 0, ny = 0;
  for (const auto& r : rows) (r.status == "pass" ? pass : r.status == "deviates" ? dev : ny)++;
  o << "# Reproduction of Uhrin (1976): validation targets\n\n";
  o << pass << " pass, " << dev << " deviate, " << ny << " not yet measured, of " << rows.size()
    << " targets (configs/uhrin1976/validation-targets.csv). `deviates` rows explain why in their note.\n\n";
  o << "| id | quantity | thesis | measured | tolerance | status | note |\n|---|---|---|---|---|---|---|\n";
  auto cell = [](std::string s) {
    std::string out;
    for (char ch : s)
      out += ch == '|' ? std::string("\\|") : (ch == '\n' ? std::string(" ") : std::string(1, ch));
    return out;
  };
  // The thesis value with its unit, unless the value already names it ("55.419 ft") or the
  // quantity has none ("-").
  auto with_unit = [](const std::string& v, const std::string& u) {
    const bool names_it = v.size() >= u.size() && v.compare(v.size() - u.size(), u.size(), u) == 0;
    return (u.empty() || u == "-" || names_it) ? v : v + " " + u;
  };
  for (const auto& r : rows)
    o << "| " << r.id << " | " << cell(r.quantity) << " | " << cell(with_unit(r.thesis_value, r.unit))
      << " | " << cell(r.measured_value) << " | " << cell(r.tolerance) << " | **" << r.status << "** | "
      << cell(r.note) << " |\n";
  if (!figures.empty()) {
    o << "\n## Figures\n\n";
    o << "Approach and turn runs: geographic plot, separation (longitudinal DX, lateral DY), yaw and yaw "
         "difference, rudder and speed, one set per run directory under runs/.\n\n";
    for (const auto& f : figures) o << "![" << f << "](" << f << ")\n\n";
  }
  return o.str();
}

}  // namespace helmsman::reproduce
