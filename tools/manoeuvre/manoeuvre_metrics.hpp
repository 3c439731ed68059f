// Metrics of the standard manoeuvres from a recorded run (tools/manoeuvre/README.md):
// turning circle, zig-zag, pull-out, spiral, and the IMO MSC.137(76) criteria.
// Units: positions in ship lengths L, T = t u1/L, speeds in units of u1, r in rad per unit T,
// psi in deg (clockwise, continuous: not wrapped). Heading change chi = s (psi - psi_execute)
// with s = +1 for a starboard turn.
#pragma once
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "helmsman/json.hpp"
#include "helmsman/output.hpp"

namespace helmsman::manoeuvre {

// One vessel's recorded run.
struct Track {
  std::vector<double> T, x, y, psi_deg, u, v, r, rudder_deg, cmd_rudder_deg;
  double time_scale_s = 1.0;  // seconds per unit T
  std::size_t size() const { return T.size(); }
  double U(std::size_t i) const { return std::hypot(u[i], v[i]); }
};

// From a recorder / a timeseries.csv: the columns <vessel>.x_L, .y_L, .psi_deg, .u, .v, .r,
// .rudder_deg, .cmd.rudder_deg (vessel "" = the first vessel). time_scale_s from t_s / T.
Track TrackFromRecorder(const MemoryRecorder& rec, const std::string& vessel = "");
Track TrackFromCsv(const std::string& path, const std::string& vessel = "");

// T of the first sample with a non-zero rudder command; NaN if none.
double ExecuteT(const Track& t);

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---------------------------------------------------------------------------------------
struct TurningMetrics {
  double execute_T = kNaN;
  double side = 1;                    // +1 starboard, -1 port
  double rudder_deg = kNaN;           // |rudder| reached (mean over the steady turn)
  double advance_L = kNaN;            // along the approach course, execute -> 90 deg change
  double transfer_L = kNaN;           // normal to it (towards the turn), at 90 deg
  double tactical_diameter_L = kNaN;  // transfer at 180 deg
  double advance_180_L = kNaN;        // advance at 180 deg (position along course)
  double T90 = kNaN, T180 = kNaN;     // time from execute to 90 / 180 deg (T units)
  double t90_s = kNaN, t180_s = kNaN;
  double max_heading_change_deg = 0;
  bool steady = false;                   // the last 360 deg start after 180 deg of turn
  double steady_diameter_L = kNaN;       // circle fitted (Kasa) over the last 360 deg
  double steady_diameter_rate_L = kNaN;  // 2 U / r over the same segment
  double steady_r = kNaN;                // rad per T (= r' at U = u1)
  double steady_r_prime = kNaN;          // r L / U (instantaneous U)
  double steady_r_deg_s = kNaN;
  double U0 = kNaN, U_steady = kNaN;  // approach / steady speed (units of u1)
  double u_steady = kNaN;             // steady surge speed
  double speed_loss = kNaN;           // 1 - U_steady / U0
  double drift_deg = kNaN;            // steady drift angle atan2(-v, u) magnitude, deg
};
TurningMetrics Turning(const Track& t, double execute_T = kNaN);

// ---------------------------------------------------------------------------------------
struct ZigzagMetrics {
  double check_deg = kNaN;
  double execute_T = kNaN;
  double side = 1;
  std::vector<double> reversal_T;     // rudder reversals (from the command, or the heading)
  std::vector<double> overshoot_deg;  // after reversal k: extreme |chi| - check
  std::vector<double> overshoot_T;    // T of that extreme
  double first_overshoot_deg = kNaN, second_overshoot_deg = kNaN;
  double time_to_first_reversal_T = kNaN, time_to_first_reversal_s = kNaN;  // execute -> rev 1
  double period_T = kNaN, period_s = kNaN;                                  // rev 1 -> rev 3
  double reach_at_check_L = kNaN;  // path travelled from execute to chi = check
  bool reversals_from_command = true;
};
// check_deg: the heading check angle; reversals from the rudder command's sign changes when
// the track has them, else from the zig-zag logic applied to the heading (interpolated).
ZigzagMetrics Zigzag(const Track& t, double check_deg, double execute_T = kNaN);

// ---------------------------------------------------------------------------------------
struct PullOutMetrics {
  double release_T = kNaN;   // rudder back to amidships
  double r_release = kNaN;   // yaw rate at release, rad/T
  double r_residual = kNaN;  // mean yaw rate over the last window_T
  double r_residual_deg_s = kNaN;
  double residual_ratio = kNaN;  // |r_residual / r_release|
  bool stable = false;           // residual_ratio < 0.1
};
PullOutMetrics PullOut(const Track& t, double window_T = 5.0);

// ---------------------------------------------------------------------------------------
struct SpiralPoint {
  double rudder_deg;  // commanded (Helmsman sign: > 0 turns to port)
  double r;           // rad per T
  double r_prime;     // r L / U
  double r_deg_s;
  int leg;  // 0 first leg (the sequence's first direction), 1 return leg
};
struct SpiralMetrics {
  std::vector<SpiralPoint> points;
  double zero_first_leg_deg = kNaN, zero_return_leg_deg = kNaN;  // rudder where r' changes sign
  double loop_width_deg = kNaN;       // |difference|; ~0 for a directionally stable ship
  double loop_height_r_prime = kNaN;  // r' difference of the legs at the rudder closest to 0
  bool has_loop = false;              // loop_width_deg > 0.25
};
// Each constant-command step: the mean over its last `average_fraction`.
SpiralMetrics Spiral(const Track& t, double average_fraction = 0.25);

// ---------------------------------------------------------------------------------------
// IMO MSC.137(76) Annex 5.3 (confirmed against imorules.com, Resolution MSC.137(76), 5.3).
struct ImoCheck {
  std::string id, criterion, unit;
  double limit = kNaN, value = kNaN;
  bool pass = false;
};
double FirstOvershootLimit10(double L_over_V_s);   // 10/10 first overshoot limit, deg
double SecondOvershootLimit10(double L_over_V_s);  // 10/10 second overshoot limit, deg
std::vector<ImoCheck> ImoTurning(const TurningMetrics& m);
std::vector<ImoCheck> ImoZigzag10(const ZigzagMetrics& m, double L_over_V_s);  // incl. initial turning
std::vector<ImoCheck> ImoZigzag20(const ZigzagMetrics& m);

// The metrics as JSON objects (summary.json "metrics" and "imo"), written into `j` where a
// value is due.
void WriteJson(JsonWriter& j, const TurningMetrics& m, double time_scale_s);
void WriteJson(JsonWriter& j, const ZigzagMetrics& m);
void WriteJson(JsonWriter& j, const PullOutMetrics& m);
void WriteJson(JsonWriter& j, const SpiralMetrics& m);
void WriteJson(JsonWriter& j, const std::vector<ImoCheck>& c);

}  // namespace helmsman::manoeuvre
