// The models and numerics under the programs: the reference ship's turn, the wave ramp and
// the surge path of the waves, FAMIC's speed factor, the integration step and RK-Gill, the
// rudder servo's limits. Each measurement states what it measures, its tolerance and why.
#include <algorithm>
#include <cmath>

#include "helmsman/config.hpp"
#include "target_support.hpp"

namespace helmsman::reproduce {
namespace {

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
      FormatNumber(std::fabs(change), 5) + " deg (heading " + FormatNumber(change, 5) +
          " deg: positive rudder turns to port)",
      "+-1.5 deg (10 %)", std::fabs(std::fabs(change) - 15.0) <= 1.5,
      "The linear Mariner of Table II-3 gives DC gain r'/delta = -2.4371, so 5 deg for 1 T turns "
      "the ship by 2.4371*5*1 = 12.19 deg; measured drift over the last T: " +
          FormatNumber(drift, 3) +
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
  Set(r, FormatNumber(t_s, 6) + " s (" + FormatNumber(t_hit, 6) + " T)", "+-0.01 s",
      std::fabs(t_s - 94.815) <= 0.01,
      "First time WF = WFMA on Program #4 run 1 (WFMA 0.1137); the ramp slope is WFMA/(0.1137*40) per T "
      "for any WFMA (seed lines 581, 6916).");
}

// V23: speed perturbation through the XDELR = 0.00005 path (seed line 1681).
void V23(Context& c, Row& r) {
  const Run& run = c.RunScenario("configs/uhrin1976/wave_surge_xdelta.yaml");
  const double kt = VesselNamed(run, "B").hull->speed_kt();  // u = 1 in knots
  // Quasi-static bound: A33 u' = -B33 (u - 1) + KC1 WX  =>  |u - 1| <= (KC1/B33) WFMA.
  const double kc1 = 0.00005, b33 = 0.0012, wfma = 0.05685;
  const double bound_kt = kc1 / b33 * wfma * kt;
  r.value = bound_kt;
  auto u = run.Col("B.u");
  double dev = 0;
  for (double x : u) dev = std::max(dev, std::fabs(x - 1.0));
  Set(r,
      FormatNumber(bound_kt, 5) + " kt (quasi-static bound); simulated max " + FormatNumber(dev * kt, 3) +
          " kt",
      "+-0.0005 kt on the bound (the thesis rounds to 0.0355)", std::fabs(bound_kt - 0.0355) <= 0.0005,
      "Bound (KC1/B33)*WFMA*" + FormatNumber(kt) +
          " kt with KC1 = Xdelta = 0.00005 (hull_set), B33 = -Xu = 0.0012, WFMA = "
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
  Set(r, FormatNumber(dt_s, 5) + " s (" + FormatNumber(run.scenario->integrator().dt_T, 4) + " T)",
      "+-0.05 s (the text rounds to 0.8 s)", std::fabs(dt_s - 0.8) <= 0.05,
      "dt_T = " + FormatNumber(run.scenario->integrator().dt_T) +
          " with LUC = " + FormatNumber(run.scenario->time_scale_s(), 7) + " s is " + FormatNumber(dt_s, 3) +
          " s (seed lines 1460, 6550).");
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
  Set(r, "x" + FormatNumber(ratio, 6), "+-1e-9", std::fabs(ratio - 2.25) < 1e-9,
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
  Set(r, "y1(2.5) = " + FormatNumber(y[0], 10) + ", y2(2.5) = " + FormatNumber(y[1], 10), "+-1e-6", e <= 1e-6,
      "rk_gill (RKLDEQ, seed 3930-4160), h = 0.01 from x = 1 to 2.5.");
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
      "max |delta| " + FormatNumber(max_angle, 6) + " deg, max rate " + FormatNumber(max_rate, 7) +
          " deg/s over " + std::to_string(n) + " servo-driven rudders",
      "<= 30 deg, <= 2 deg/s (+1e-6)", max_angle <= 30.0 + 1e-9 && max_rate <= 2.0 + 1e-6,
      "Measured on the recorded rudder angle of every rudder_servo in the runs of this reproduction.");
}

}  // namespace

std::vector<Target> ModelTargets() {
  return {{"V10", &V10}, {"V19", &V19}, {"V23", &V23}, {"V39", &V39},
          {"V40", &V40}, {"V41", &V41}, {"V45", &V45}, {"V47", &V47}};
}

}  // namespace helmsman::reproduce
