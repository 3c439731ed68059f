// The RAS closed loop (Programs #5-#10 and Appendix C): the approach and the turn with the
// fixed and the scheduled gains, the Table III-3 starts, waves, the speed law and its offsets,
// FAMIC in place of SLOPES, collision warnings. Each measurement states what it measures, its
// tolerance and why; distances are converted to feet with each scenario's own length.
#include <cmath>

#include "helmsman/config.hpp"
#include "helmsman/units.hpp"
#include "target_support.hpp"

namespace helmsman::reproduce {
namespace {

// Tolerances: the approach-phase and turn-phase numbers depend on the SLOPES reconstruction
// (about 40 % of the cells were rebuilt; the near-alongside moment rows entirely), so the
// calibration digest expects agreement within about 10-15 %; "pass" below means within 15 %
// unless a row says otherwise.
constexpr const char* kDsl = "configs/uhrin1976/";
constexpr double kTol = 0.15;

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

// The scenario's length unit (positions, ADX and ADY are in it), ft.
double Ft(const Run& run) { return run.scenario->length_ft(); }

// A distance `measured_L` of `run` (in its lengths) against the thesis's, in feet, within tol.
void Relative(Row& r, const Run& run, double measured_L, double thesis_ft, const std::string& note,
              double tol = kTol) {
  const double measured_ft = measured_L * Ft(run);
  r.value = measured_ft;
  const double rel = measured_ft / thesis_ft - 1.0;
  Set(r,
      FormatNumber(measured_ft, 4) + " ft (" + FormatNumber(measured_ft / Ft(run), 4) + " L; " +
          (rel >= 0 ? "+" : "") + FormatNumber(100 * rel, 3) + " %)",
      "+-" + FormatNumber(100 * tol, 3) + " % (SLOPES reconstruction)", std::fabs(rel) <= tol, note);
}

void V06(Context& c, Row& r) {
  const Run& run = c.RunScenario(std::string(kDsl) + "program05_turn_approach_gains.yaml", {}, "", true);
  Relative(r, run, MaxDev(Window(run, "rel.A.B.ADY", 8.0, 20.0), 0.2), 55.419,
           "max |ADY - DD| after the reference ship's 5 deg rudder (T 8-9), fixed approach gains, FEB-like "
           "alongside start (RECONSTRUCTED initial conditions, digest section 8).");
}

void V07(Context& c, Row& r) {
  const Run& run = c.RunScenario(std::string(kDsl) + "program05_turn_turn_gains.yaml");
  const double ft = MaxDev(Window(run, "rel.A.B.ADY", 8.0, 20.0), 0.2) * Ft(run);
  r.value = ft;
  // The thesis prints "2 ft" (one significant figure): +-0.5 ft.
  Set(r, FormatNumber(ft, 4) + " ft", "+-0.5 ft (the thesis rounds to 2 ft)", std::fabs(ft - 2.0) <= 0.5,
      "max |ADY - DD| after the reference turn with the fixed Table III-2 turn gains.");
}

void V08(Context& c, Row& r) {
  const Run& run = c.RunScenario(std::string(kDsl) + "program05_approach.yaml", {}, "", true);
  Relative(r, run, Overshoot(run, 0.2, 20.0), 17.9,
           "Program #5, fixed approach gains: after ADY first reaches DD, max(DD - ADY) over T <= 20.");
}

void V09(Context& c, Row& r) {
  const Run& run = c.RunScenario(std::string(kDsl) + "program06_swtch.yaml", {}, "", true);
  Relative(r, run, Overshoot(run, 0.2, 30.0), 10.6,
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
      "settling " + FormatNumber(a, 4) + " T with RSENS = 4.0 vs " + FormatNumber(b, 4) +
          " T without (ratio " + FormatNumber(a / b, 3) + ")",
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
    m += (m.empty() ? "" : "; ") + std::string("run ") + std::to_string(i + 1) + " " + FormatNumber(e, 3) +
         " L" + (warn ? " (collision warning)" : "");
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
  Set(r, FormatNumber(-at, 4) + " L astern when B crosses A's track", "+-0.3 L", std::fabs(-at - 2.6) <= 0.3,
      "Table III-3 run 5 (B starts on A's port quarter, must end to starboard): ADX where ADY changes sign.");
}

void V15(Context& c, Row& r) {
  const Run& run = c.RunScenario(std::string(kDsl) + "program06_table_III_3_run4.yaml");
  const double e = MaxDev(Window(run, "rel.A.B.ADY", 30.0, 35.0), 0.15);
  const double turn = MaxDev(Window(run, "rel.A.B.ADY", 35.0, 45.0), 0.15);
  r.value = e;
  Set(r,
      "max |ADY - 0.15| " + FormatNumber(e, 3) + " L before the turn, " + FormatNumber(turn * Ft(run), 3) +
          " ft in the turn",
      "< 0.005 L before the turn; turn excursion < 5 ft", e < 0.005 && turn * Ft(run) < 5.0,
      "Table III-3 run 4, DD = 0.15 L (" + FormatNumber(0.15 * Ft(run), 3) +
          " ft; the thesis prints 80.0 ft).");
}

void V16(Context& c, Row& r) {
  const Run& turn_gains = c.RunScenario(std::string(kDsl) + "program05_approach_turn_gains.yaml");
  const Run& approach = c.RunScenario(std::string(kDsl) + "program06_swtch.yaml");
  const double a = MaxDev(Window(turn_gains, "rel.A.B.ADY", 20.0, 30.0), 0.2);
  const double b = MaxDev(Window(approach, "rel.A.B.ADY", 20.0, 30.0), 0.2);
  r.value = a;
  r.extra = {{"scheduled", b}};
  Set(r,
      "max |ADY - DD| over T 20-30: " + FormatNumber(a, 3) + " L with the turn gains vs " +
          FormatNumber(b, 3) + " L with SWTCH",
      "turn-gain error > 0.005 L and > 3x the scheduled one", a > 0.005 && a > 3 * b,
      "Approach with the Table III-2 gains only (Fig. III-22): no reasonable steady state before the turn.");
}

void V17(Context& c, Row& r) {
  const Run& run = c.RunScenario(std::string(kDsl) + "program07_waves.yaml", {}, "", true);
  Relative(r, run, MaxDev(Window(run, "rel.A.B.ADY", 30.0, 45.0), 0.2), 1.95,
           "Program #7 (WL 1.0, WD -15, WFMA 0.05685): max |ADY - DD| over T 30-45. The wave model's random "
           "term is a substitute (RANDU + 12-uniform sum for DSL NORMAL), and the waves are crude.",
           0.25);
  r.tolerance = "+-25 % (SLOPES reconstruction and the substitute random term)";
}

void V18(Context& c, Row& r) {
  const Run& run = c.RunScenario(std::string(kDsl) + "program07_sea_WL1p5_WDm15_WFMA0p05685.yaml");
  const Run& base = c.RunScenario(std::string(kDsl) + "program07_waves.yaml");
  const double pre = MaxDev(Window(run, "rel.A.B.ADY", 30.0, 35.0), 0.2);
  const double turn = MaxDev(Window(run, "rel.A.B.ADY", 35.0, 45.0), 0.2) * Ft(run);
  const double turn_base = MaxDev(Window(base, "rel.A.B.ADY", 35.0, 45.0), 0.2) * Ft(base);
  r.value = turn;
  r.extra = {{"pre_turn_L", pre}, {"turn_base_ft", turn_base}};
  Set(r,
      "WL 1.5: no steady state before the turn (max |ADY - DD| " + FormatNumber(pre, 3) +
          " L over T 30-35); turn excursion " + FormatNumber(turn, 4) + " ft vs " +
          FormatNumber(turn_base, 3) + " ft at WL 1.0",
      "pre-turn error > 0.005 L and turn excursion > 5x the WL 1.0 run", pre > 0.005 && turn > 5 * turn_base,
      "Program #7 with WL = 1.5 L, WFMA 0.05685 (Fig. III-65).");
}

void V20(Context& c, Row& r) {
  const Run& run = c.RunScenario(std::string(kDsl) + "program08_speed_control.yaml", {}, "", true);
  Relative(r, run, MaxAbs(Window(run, "rel.A.B.ADX", 35.0, 45.0)), 8.13,
           "Program #8 (SPDREC + SWCL + engine, SWTCH): max |ADX| over T 35-45. The same case is quoted as "
           "8.286 ft at seed line 1696.");
}

void V21(Context& c, Row& r) {
  const Run& run = c.RunScenario(std::string(kDsl) + "program10_final.yaml", {}, "", true);
  Relative(
      r, run, MaxAbs(Window(run, "rel.A.B.ADX", 35.0, 45.0)), 9.5,
      "Program #10 (waves with WX after the speed integrator, XOFS = 0): max |ADX - XOFS| over T 35-45.");
}

void V22(Context& c, Row& r) {
  const Run& run = c.RunScenario(std::string(kDsl) + "program10_final.yaml");
  const double wf = MaxAbs(run.Col("B.waves_uhrin1976.WF"));
  const double wx = MaxAbs(run.Col("B.waves_uhrin1976.WX"));
  const double kt = VesselNamed(run, "B").hull->speed_kt();  // u = 1 in knots
  const double bound = 1.0 * wf * kt;                        // |KS2| * max WF * u1
  r.value = bound;
  Set(r,
      FormatNumber(bound, 6) + " kt (|KS2| max WF x " + FormatNumber(kt) + "); max |KS2 WX| x " +
          FormatNumber(kt) + " = " + FormatNumber(wx * kt, 4) + " kt",
      "+-1e-5 kt", std::fabs(bound - 0.85275) <= 1e-5,
      "The thesis's 0.85275 kt is |KS2| WFMA " + FormatNumber(kt) +
          " kt, the fundamental's amplitude in head seas. At WD = -15 "
          "deg the "
          "surge component is WF cos(EWD) and the second harmonic and random term add to it, hence the "
          "second "
          "number.");
}

// V24-V26: steady longitudinal bias when the reference ship runs at 1 + e but the law assumes SPD01 = 1.
void Bias(Context& c, Row& r, double e, double thesis_ft) {
  const Run& run = c.RunScenario(
      std::string(kDsl) + "program08_speed_control.yaml",
      {"vessels[0].actuators[1].speed=" + FormatNumber(1.0 + e, 10), "time.t_end_T=34", "events=[]"},
      "program08_reference_speed_error_" + FormatNumber(e, 3));
  auto adx = Window(run, "rel.A.B.ADX", 30.0, 34.0);
  double mean = 0;
  for (double x : adx) mean += x;
  mean /= adx.size();
  const double analytic = -e / 0.5;  // SPD01 - ADX dS = 1 + e, dS = 0.5
  r.value = mean;
  Set(r,
      FormatNumber(mean, 5) + " L = " + FormatNumber(std::fabs(mean) * Ft(run), 4) +
          " ft astern (linear-law analysis " + FormatNumber(analytic, 4) +
          " L = " + FormatNumber(std::fabs(analytic) * Ft(run), 4) + " ft)",
      "measured vs analytic +-2 %",
      std::fabs(mean / analytic - 1) <= 0.02 &&
          std::fabs(std::fabs(mean) * Ft(run) - thesis_ft) <= 0.15 * thesis_ft,
      "Program #8 with the reference ship at 1 + " + FormatNumber(e, 3) +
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
  Relative(r, run, MaxDev(Window(run, "rel.A.B.ADY", 35.0, 45.0), 0.2), 2.3,
           "Program #9 run A (SWTCHF, turn-set VFBG 0.1, XOFSD = 0): max |ADY - DD| over T 35-45.");
}

void V28(Context& c, Row& r) {
  const Run& b = c.RunScenario(std::string(kDsl) + "program09_offset_runB.yaml", {}, "", true);
  const Run& cc = c.RunScenario(std::string(kDsl) + "program09_offset_runC.yaml", {}, "", true);
  const double eb = MaxDev(Window(b, "rel.A.B.ADY", 35.0, 45.0), 0.2) * Ft(b);
  const double ec = MaxDev(Window(cc, "rel.A.B.ADY", 35.0, 45.0), 0.2) * Ft(cc);
  r.value = std::max(eb, ec);
  Set(r,
      "run B (XOFSD +0.1): " + FormatNumber(eb, 3) + " ft; run C (XOFSD -0.1): " + FormatNumber(ec, 3) +
          " ft",
      "+-25 %", std::fabs(eb / 2.3 - 1) <= 0.25 && std::fabs(ec / 2.3 - 1) <= 0.25,
      "max |ADY - DD| over T 35-45 at the 0.1 L offset stations. Off alongside, B sits in SLOPES rows whose "
      "moment cells are all reconstructed (digest 5.4), and the thesis's attribution of 2.3 ft is itself "
      "uncertain (validation-targets V28).");
}

void V29(Context& c, Row& r) {
  const Run& b = c.RunScenario(std::string(kDsl) + "program09_offset_runB.yaml");
  const Run& cc = c.RunScenario(std::string(kDsl) + "program09_offset_runC.yaml");
  const double eb = MaxDev(Window(b, "rel.A.B.ADY", 35.0, 45.0), 0.2) * Ft(b);
  const double ec = MaxDev(Window(cc, "rel.A.B.ADY", 35.0, 45.0), 0.2) * Ft(cc);
  const double xb = MaxDev(Window(b, "rel.A.B.ADX", 35.0, 45.0), 0.1) * Ft(b);
  const double xc = MaxDev(Window(cc, "rel.A.B.ADX", 35.0, 45.0), -0.1) * Ft(cc);
  r.value = ec / eb;
  Set(r,
      "lateral: astern " + FormatNumber(ec, 3) + " ft vs ahead " + FormatNumber(eb, 3) +
          " ft; longitudinal: astern " + FormatNumber(xc, 3) + " ft vs ahead " + FormatNumber(xb, 3) + " ft",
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
  Set(r,
      "XOFS = XOFSD from t = " + FormatNumber(first, 6) + " s (previous step " + FormatNumber(before, 6) +
          " s)",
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
      "ADX = " + FormatNumber(end, 4) + " L (" + FormatNumber(end * Ft(run), 3) +
          " ft) at T = 35; dead zone +-0.001 L = +-" + FormatNumber(0.001 * Ft(run), 3) + " ft",
      "|ADX| <= 0.001 L (+5 % for the approach into the zone)", std::fabs(end) <= 0.00105,
      "Program #8, calm, before the reference turn: the speed law's dead zone holds ADX inside +-0.001 L.");
}

void V42(Context& c, Row& r) {
  const Run& run = c.RunScenario("configs/uhrin1976/appendixC_famic_worst.yaml", {}, "", true);
  Relative(
      r, run, MaxDev(Window(run, "rel.A.B.ADY", 35.0, 45.0), 0.2), 2.96,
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
  Set(r, FormatNumber(mean, 4) + " deg", "+-1.0 deg (digest 8.4-9.7 deg)", std::fabs(mean - 8.7) <= 1.0,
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
      "start " + FormatNumber(-dx * Ft(run), 6) + " ft astern, " + FormatNumber(dy * Ft(run), 6) +
          " ft lateral; speeds " + FormatNumber(ub * vb.hull->speed_kt(), 4) + " kt / " +
          FormatNumber(ua * va.hull->speed_kt(), 4) + " kt",
      "exact", ok && std::fabs(run.scenario->guidance()[0].period_T - 0.04) < 1e-12,
      "Initial conditions of configs/uhrin1976/program06_swtch.yaml (every RAS program); DD = 0.2 L = " +
          FormatNumber(0.2 * Ft(run), 5) + " ft.");
}

}  // namespace

std::vector<Target> RasTargets() {
  return {{"V06", &V06}, {"V07", &V07}, {"V08", &V08}, {"V09", &V09}, {"V11", &V11}, {"V12", &V12},
          {"V13", &V13}, {"V14", &V14}, {"V15", &V15}, {"V16", &V16}, {"V17", &V17}, {"V18", &V18},
          {"V20", &V20}, {"V21", &V21}, {"V22", &V22}, {"V24", &V24}, {"V25", &V25}, {"V26", &V26},
          {"V27", &V27}, {"V28", &V28}, {"V29", &V29}, {"V30", &V30}, {"V31", &V31}, {"V42", &V42},
          {"V43", &V43}, {"V48", &V48}, {"V49", &V49}};
}

}  // namespace helmsman::reproduce
