// Metrics of the standard manoeuvres; definitions in plugins/manoeuvres/README.md.
#include "manoeuvre_metrics.hpp"

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include "helmsman/errors.hpp"

namespace helmsman::manoeuvre {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kR2D = 180.0 / kPi;

std::string FindPrefix(const std::vector<std::string>& cols, const std::string& vessel) {
  if (!vessel.empty()) return vessel + ".";
  for (const auto& c : cols) {
    const auto p = c.rfind(".x_L");
    if (p != std::string::npos && p + 4 == c.size()) return c.substr(0, p + 1);
  }
  throw InternalError("no <vessel>.x_L column in the recorded run");
}

Track FromColumns(const std::vector<std::string>& cols, const std::vector<std::vector<double>>& rows,
                  const std::string& vessel) {
  const std::string pre = FindPrefix(cols, vessel);
  std::map<std::string, std::size_t> idx;
  for (std::size_t i = 0; i < cols.size(); ++i) idx[cols[i]] = i;
  auto col = [&](const std::string& n, bool required) -> long {
    auto it = idx.find(n);
    if (it == idx.end()) {
      if (required) throw InternalError("recorded run has no column '" + n + "'");
      return -1;
    }
    return static_cast<long>(it->second);
  };
  const long cT = col("T", true), cts = col("t_s", false);
  const long cx = col(pre + "x_L", true), cy = col(pre + "y_L", true), cp = col(pre + "psi_deg", true);
  const long cu = col(pre + "u", true), cv = col(pre + "v", true), cr = col(pre + "r", true);
  long cd = col(pre + "rudder_deg", false);
  const long cc = col(pre + "cmd.rudder_deg", false);
  if (cd < 0)  // a hull that does not record its rudder: the first steering gear's angle
    for (std::size_t i = 0; i < cols.size() && cd < 0; ++i)
      if (cols[i].compare(0, pre.size(), pre) == 0 && cols[i].size() > 10 &&
          cols[i].compare(cols[i].size() - 10, 10, ".delta_deg") == 0)
        cd = static_cast<long>(i);
  Track t;
  for (const auto& row : rows) {
    auto get = [&](long c) { return c < 0 ? 0.0 : row[static_cast<std::size_t>(c)]; };
    t.T.push_back(get(cT));
    t.x.push_back(get(cx));
    t.y.push_back(get(cy));
    t.psi_deg.push_back(get(cp));
    t.u.push_back(get(cu));
    t.v.push_back(get(cv));
    t.r.push_back(get(cr));
    t.rudder_deg.push_back(get(cd));
    t.cmd_rudder_deg.push_back(get(cc));
  }
  if (cts >= 0) {
    for (const auto& row : rows)
      if (row[static_cast<std::size_t>(cT)] > 0) {
        t.time_scale_s = row[static_cast<std::size_t>(cts)] / row[static_cast<std::size_t>(cT)];
        break;
      }
  }
  return t;
}

// Linear interpolation of a at fractional index i + f.
double Lerp(const std::vector<double>& a, std::size_t i, double f) { return a[i] + f * (a[i + 1] - a[i]); }

// First crossing of level by g (rising) from index `from`: (i, f) with g(i+f) = level.
bool FirstCrossing(const std::vector<double>& g, double level, std::size_t from, std::size_t& i, double& f) {
  for (std::size_t k = std::max<std::size_t>(from, 1); k < g.size(); ++k) {
    if (g[k - 1] < level && g[k] >= level) {
      i = k - 1;
      f = (level - g[k - 1]) / (g[k] - g[k - 1]);
      return true;
    }
    if (k == from && g[k - 1] >= level) {  // already at/above the level at the start
      i = k - 1;
      f = 0;
      return true;
    }
  }
  return false;
}

std::size_t IndexAt(const Track& t, double T) {
  return static_cast<std::size_t>(std::lower_bound(t.T.begin(), t.T.end(), T - 1e-9) - t.T.begin());
}

}  // namespace

Track TrackFromRecorder(const MemoryRecorder& rec, const std::string& vessel) {
  return FromColumns(rec.columns(), rec.rows(), vessel);
}

Track TrackFromCsv(const std::string& path, const std::string& vessel) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open");
  std::string line;
  std::vector<std::string> cols;
  std::vector<std::vector<double>> rows;
  if (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cols.push_back(c);
  }
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ','))
      row.push_back(c == "nan" || c.empty() ? kNaN : std::strtod(c.c_str(), nullptr));
    row.resize(cols.size(), kNaN);
    rows.push_back(std::move(row));
  }
  return FromColumns(cols, rows, vessel);
}

double ExecuteT(const Track& t) {
  for (std::size_t i = 0; i < t.size(); ++i)
    if (std::fabs(t.cmd_rudder_deg[i]) > 1e-9) return t.T[i];
  return kNaN;
}

// ---------------------------------------------------------------------------------------
TurningMetrics Turning(const Track& t, double execute_T) {
  TurningMetrics m;
  if (t.size() < 3) return m;
  m.execute_T = std::isfinite(execute_T) ? execute_T : ExecuteT(t);
  if (!std::isfinite(m.execute_T)) m.execute_T = t.T.front();
  const std::size_t i0 = std::min(IndexAt(t, m.execute_T), t.size() - 1);
  const double psi0 = t.psi_deg[i0] / kR2D, x0 = t.x[i0], y0 = t.y[i0];
  m.side = t.psi_deg.back() >= t.psi_deg[i0] ? 1.0 : -1.0;
  m.U0 = t.U(i0);
  std::vector<double> chi(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) chi[i] = m.side * (t.psi_deg[i] - t.psi_deg[i0]);
  m.max_heading_change_deg = *std::max_element(chi.begin() + static_cast<long>(i0), chi.end());
  auto along = [&](double x, double y) { return (x - x0) * std::cos(psi0) + (y - y0) * std::sin(psi0); };
  auto across = [&](double x, double y) {
    return m.side * (-(x - x0) * std::sin(psi0) + (y - y0) * std::cos(psi0));
  };
  std::size_t i;
  double f;
  if (FirstCrossing(chi, 90.0, i0 + 1, i, f)) {
    const double x = Lerp(t.x, i, f), y = Lerp(t.y, i, f);
    m.advance_L = along(x, y);
    m.transfer_L = across(x, y);
    m.T90 = Lerp(t.T, i, f) - m.execute_T;
    m.t90_s = m.T90 * t.time_scale_s;
  }
  if (FirstCrossing(chi, 180.0, i0 + 1, i, f)) {
    const double x = Lerp(t.x, i, f), y = Lerp(t.y, i, f);
    m.advance_180_L = along(x, y);
    m.tactical_diameter_L = across(x, y);
    m.T180 = Lerp(t.T, i, f) - m.execute_T;
    m.t180_s = m.T180 * t.time_scale_s;
  }
  // Steady turn: the last 360 deg of the run.
  const double chi_end = chi.back();
  if (chi_end >= 360.0) {
    std::size_t is = i0;
    FirstCrossing(chi, chi_end - 360.0, i0 + 1, is, f);
    m.steady = chi_end - 360.0 >= 180.0;
    // Kasa fit: x^2 + y^2 = 2 a x + 2 b y + c (least squares), R^2 = c + a^2 + b^2.
    double S[3][3] = {{0}}, B[3] = {0};
    double sr = 0, sU = 0, su = 0, sd = 0, sdr = 0;
    std::size_t n = 0;
    for (std::size_t k = is; k < t.size(); ++k) {
      const double px = t.x[k], py = t.y[k], rhs = px * px + py * py;
      const double row[3] = {2 * px, 2 * py, 1.0};
      for (int a = 0; a < 3; ++a) {
        B[a] += row[a] * rhs;
        for (int b = 0; b < 3; ++b) S[a][b] += row[a] * row[b];
      }
      sr += t.r[k];
      sU += t.U(k);
      su += t.u[k];
      sd += std::atan2(-m.side * t.v[k], t.u[k]);
      sdr += std::fabs(t.rudder_deg[k]);
      ++n;
    }
    // Solve the 3x3 normal equations (Cramer).
    auto det3 = [](double A[3][3]) {
      return A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
             A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
             A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
    };
    const double D = det3(S);
    if (n >= 3 && std::fabs(D) > 0) {
      double sol[3];
      for (int c = 0; c < 3; ++c) {
        double A[3][3];
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) A[a][b] = b == c ? B[a] : S[a][b];
        sol[c] = det3(A) / D;
      }
      m.steady_diameter_L = 2.0 * std::sqrt(sol[2] + sol[0] * sol[0] + sol[1] * sol[1]);
    }
    m.steady_r = sr / n;
    m.U_steady = sU / n;
    m.u_steady = su / n;
    m.steady_r_prime = m.steady_r / m.U_steady;
    m.steady_r_deg_s = m.steady_r * kR2D / t.time_scale_s;
    m.steady_diameter_rate_L = 2.0 * m.U_steady / std::fabs(m.steady_r);
    m.speed_loss = 1.0 - m.U_steady / m.U0;
    m.drift_deg = sd / n * kR2D;
    m.rudder_deg = sdr / n;
  }
  return m;
}

// ---------------------------------------------------------------------------------------
ZigzagMetrics Zigzag(const Track& t, double check_deg, double execute_T) {
  ZigzagMetrics m;
  m.check_deg = check_deg;
  if (t.size() < 3) return m;
  m.execute_T = std::isfinite(execute_T) ? execute_T : ExecuteT(t);
  if (!std::isfinite(m.execute_T)) m.execute_T = t.T.front();
  const std::size_t i0 = std::min(IndexAt(t, m.execute_T), t.size() - 1);
  // Direction: from the first command (delta > 0 turns to port), else from the heading.
  double cmd0 = 0;
  for (std::size_t k = i0; k < t.size() && cmd0 == 0; ++k) cmd0 = t.cmd_rudder_deg[k];
  if (cmd0 != 0) {
    m.side = cmd0 < 0 ? 1.0 : -1.0;
  } else {
    m.side = 1.0;
    for (std::size_t k = i0; k < t.size(); ++k)
      if (std::fabs(t.psi_deg[k] - t.psi_deg[i0]) > 1e-6) {
        m.side = t.psi_deg[k] > t.psi_deg[i0] ? 1.0 : -1.0;
        break;
      }
  }
  std::vector<double> chi(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) chi[i] = m.side * (t.psi_deg[i] - t.psi_deg[i0]);
  // Reversals from the command's sign changes.
  double last = 0;
  for (std::size_t k = i0; k < t.size(); ++k) {
    const double c = t.cmd_rudder_deg[k];
    if (c == 0) continue;
    if (last != 0 && (c > 0) != (last > 0)) m.reversal_T.push_back(t.T[k]);
    last = c;
  }
  m.reversals_from_command = !m.reversal_T.empty();
  if (!m.reversals_from_command) {
    // The zig-zag logic on the heading: reverse when dir*chi reaches the check angle.
    double dir = 1;
    for (std::size_t k = i0 + 1; k < t.size(); ++k) {
      const double a = dir * chi[k - 1], b = dir * chi[k];
      if (a < check_deg && b >= check_deg) {
        m.reversal_T.push_back(t.T[k - 1] + (check_deg - a) / (b - a) * (t.T[k] - t.T[k - 1]));
        dir = -dir;
      }
    }
  }
  // Overshoots: after reversal j (j = 0, 1, ...), dir = +1 for even j; extreme of dir*chi
  // until the next reversal (or the end of the run).
  for (std::size_t j = 0; j < m.reversal_T.size(); ++j) {
    const double dir = j % 2 == 0 ? 1.0 : -1.0;
    const std::size_t a = IndexAt(t, m.reversal_T[j]);
    const std::size_t b = j + 1 < m.reversal_T.size() ? IndexAt(t, m.reversal_T[j + 1]) : t.size() - 1;
    double best = -1e300, bestT = kNaN;
    std::size_t bk = a;
    for (std::size_t k = a; k <= b && k < t.size(); ++k)
      if (dir * chi[k] > best) {
        best = dir * chi[k];
        bestT = t.T[k];
        bk = k;
      }
    if (bk == b && j + 1 >= m.reversal_T.size()) break;  // still turning at the end: no extreme
    // Parabolic refinement of the extreme over three samples.
    if (bk > 0 && bk + 1 < t.size()) {
      const double y0 = dir * chi[bk - 1], y1 = dir * chi[bk], y2 = dir * chi[bk + 1];
      const double den = y0 - 2 * y1 + y2;
      if (den < 0) {
        const double p = 0.5 * (y0 - y2) / den;
        best = y1 - 0.25 * (y0 - y2) * p;
        bestT = t.T[bk] + p * (t.T[bk + 1] - t.T[bk]);
      }
    }
    m.overshoot_deg.push_back(best - check_deg);
    m.overshoot_T.push_back(bestT);
  }
  if (m.overshoot_deg.size() > 0) m.first_overshoot_deg = m.overshoot_deg[0];
  if (m.overshoot_deg.size() > 1) m.second_overshoot_deg = m.overshoot_deg[1];
  if (!m.reversal_T.empty()) {
    m.time_to_first_reversal_T = m.reversal_T[0] - m.execute_T;
    m.time_to_first_reversal_s = m.time_to_first_reversal_T * t.time_scale_s;
  }
  if (m.reversal_T.size() > 2) {
    m.period_T = m.reversal_T[2] - m.reversal_T[0];
    m.period_s = m.period_T * t.time_scale_s;
  }
  // Path travelled (trapezoidal integral of U dT) from execute until chi = check.
  double s = 0;
  for (std::size_t k = i0 + 1; k < t.size(); ++k) {
    const double dT = t.T[k] - t.T[k - 1];
    if (chi[k] >= check_deg) {
      const double f = (check_deg - chi[k - 1]) / (chi[k] - chi[k - 1]);
      const double Uf = t.U(k - 1) + f * (t.U(k) - t.U(k - 1));
      s += 0.5 * (t.U(k - 1) + Uf) * f * dT;
      m.reach_at_check_L = s;
      break;
    }
    s += 0.5 * (t.U(k - 1) + t.U(k)) * dT;
  }
  return m;
}

// ---------------------------------------------------------------------------------------
PullOutMetrics PullOut(const Track& t, double window_T) {
  PullOutMetrics m;
  if (t.size() < 3) return m;
  bool on = false;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (std::fabs(t.cmd_rudder_deg[k]) > 1e-9)
      on = true;
    else if (on) {
      m.release_T = t.T[k];
      m.r_release = t.r[k];
      break;
    }
  }
  if (!std::isfinite(m.release_T)) return m;
  const double T_end = t.T.back();
  double s = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t.T[k] >= T_end - window_T - 1e-9 && t.T[k] > m.release_T) {
      s += t.r[k];
      ++n;
    }
  if (n == 0) return m;
  m.r_residual = s / n;
  m.r_residual_deg_s = m.r_residual * kR2D / t.time_scale_s;
  m.residual_ratio = std::fabs(m.r_residual / m.r_release);
  m.stable = m.residual_ratio < 0.1;
  return m;
}

// ---------------------------------------------------------------------------------------
SpiralMetrics Spiral(const Track& t, double average_fraction) {
  SpiralMetrics m;
  const double exT = ExecuteT(t);
  if (!std::isfinite(exT)) return m;
  std::size_t k = IndexAt(t, exT);
  int leg = 0;
  double trend = 0;  // sign of the first change of the command
  while (k < t.size()) {
    std::size_t e = k;
    while (e + 1 < t.size() && t.cmd_rudder_deg[e + 1] == t.cmd_rudder_deg[k]) ++e;
    // Segment [k, e]: the held command is recorded at the sample that starts it.
    const double T0 = t.T[k], T1 = t.T[e];
    double sr = 0, sp = 0;
    std::size_t n = 0;
    for (std::size_t j = k; j <= e; ++j)
      if (t.T[j] >= T1 - average_fraction * (T1 - T0) - 1e-9) {
        sr += t.r[j];
        sp += t.r[j] / t.U(j);
        ++n;
      }
    const double d = t.cmd_rudder_deg[k];
    if (!m.points.empty()) {
      const double ch = d - m.points.back().rudder_deg;
      if (trend == 0)
        trend = ch > 0 ? 1 : -1;
      else if (leg == 0 && ch * trend < 0)
        leg = 1;
    }
    if (n > 0 && e > k) m.points.push_back({d, sr / n, sp / n, sr / n * kR2D / t.time_scale_s, leg});
    k = e + 1;
  }
  auto zero = [&](int lg) {
    const SpiralPoint* prev = nullptr;
    for (const auto& p : m.points) {
      if (p.leg != lg) continue;
      if (prev && ((prev->r_prime < 0) != (p.r_prime < 0) || p.r_prime == 0))
        return prev->rudder_deg +
               (0 - prev->r_prime) / (p.r_prime - prev->r_prime) * (p.rudder_deg - prev->rudder_deg);
      prev = &p;
    }
    return kNaN;
  };
  m.zero_first_leg_deg = zero(0);
  m.zero_return_leg_deg = zero(1);
  m.loop_width_deg = std::fabs(m.zero_first_leg_deg - m.zero_return_leg_deg);
  m.has_loop = m.loop_width_deg > 0.25;
  // Loop height at the rudder angle closest to 0 present on both legs.
  double best = 1e300;
  for (const auto& a : m.points)
    for (const auto& b : m.points)
      if (a.leg == 0 && b.leg == 1 && a.rudder_deg == b.rudder_deg && std::fabs(a.rudder_deg) < best) {
        best = std::fabs(a.rudder_deg);
        m.loop_height_r_prime = std::fabs(a.r_prime - b.r_prime);
      }
  return m;
}

// ---------------------------------------------------------------------------------------
double FirstOvershootLimit10(double lv) { return lv < 10 ? 10.0 : lv >= 30 ? 20.0 : 5.0 + 0.5 * lv; }
double SecondOvershootLimit10(double lv) { return lv < 10 ? 25.0 : lv >= 30 ? 40.0 : 17.5 + 0.75 * lv; }

namespace {
ImoCheck Check(const std::string& id, const std::string& what, const std::string& unit, double limit,
               double value) {
  ImoCheck c{id, what, unit, limit, value, false};
  c.pass = std::isfinite(value) && value <= limit;
  return c;
}
}  // namespace

std::vector<ImoCheck> ImoTurning(const TurningMetrics& m) {
  return {Check("advance", "5.3.1 turning ability: advance <= 4.5 L", "L", 4.5, m.advance_L),
          Check("tactical_diameter", "5.3.1 turning ability: tactical diameter <= 5 L", "L", 5.0,
                m.tactical_diameter_L)};
}

std::vector<ImoCheck> ImoZigzag10(const ZigzagMetrics& m, double lv) {
  std::ostringstream a, b;
  a << std::setprecision(4) << "5.3.3.1 10/10 zig-zag first overshoot <= " << FirstOvershootLimit10(lv)
    << " deg (L/V = " << lv << " s)";
  b << std::setprecision(4) << "5.3.3.2 10/10 zig-zag second overshoot <= " << SecondOvershootLimit10(lv)
    << " deg (L/V = " << lv << " s)";
  return {
      Check("initial_turning",
            "5.3.2 initial turning: 10 deg rudder, travel <= 2.5 L to 10 deg heading change", "L", 2.5,
            m.reach_at_check_L),
      Check("first_overshoot_10_10", a.str(), "deg", FirstOvershootLimit10(lv), m.first_overshoot_deg),
      Check("second_overshoot_10_10", b.str(), "deg", SecondOvershootLimit10(lv), m.second_overshoot_deg)};
}

std::vector<ImoCheck> ImoZigzag20(const ZigzagMetrics& m) {
  return {Check("first_overshoot_20_20", "5.3.3.3 20/20 zig-zag first overshoot <= 25 deg", "deg", 25.0,
                m.first_overshoot_deg)};
}

// ---------------------------------------------------------------------------------------
void WriteJson(JsonWriter& j, const TurningMetrics& m, double ts) {
  j.BeginObject();
  j.Field("execute_T", m.execute_T).Field("side", m.side > 0 ? "starboard" : "port");
  j.Field("rudder_deg", m.rudder_deg).Field("advance_L", m.advance_L).Field("transfer_L", m.transfer_L);
  j.Field("tactical_diameter_L", m.tactical_diameter_L).Field("advance_180_L", m.advance_180_L);
  j.Field("time_to_90_s", m.t90_s).Field("time_to_180_s", m.t180_s);
  j.Field("time_to_90_T", m.T90).Field("time_to_180_T", m.T180);
  j.Field("steady", m.steady).Field("steady_diameter_L", m.steady_diameter_L);
  j.Field("steady_diameter_2U_over_r_L", m.steady_diameter_rate_L);
  j.Field("steady_yaw_rate_per_T", m.steady_r).Field("steady_r_prime", m.steady_r_prime);
  j.Field("steady_yaw_rate_deg_s", m.steady_r_deg_s);
  j.Field("approach_speed_u1", m.U0).Field("steady_speed_u1", m.U_steady);
  j.Field("steady_surge_u1", m.u_steady).Field("speed_loss", m.speed_loss);
  j.Field("drift_angle_deg", m.drift_deg).Field("max_heading_change_deg", m.max_heading_change_deg);
  j.Field("time_scale_s", ts);
  j.EndObject();
}

void WriteJson(JsonWriter& j, const ZigzagMetrics& m) {
  j.BeginObject();
  j.Field("check_deg", m.check_deg).Field("execute_T", m.execute_T);
  j.Field("side", m.side > 0 ? "starboard" : "port");
  j.Field("first_overshoot_deg", m.first_overshoot_deg).Field("second_overshoot_deg", m.second_overshoot_deg);
  j.Field("time_to_first_reversal_s", m.time_to_first_reversal_s);
  j.Field("time_to_first_reversal_T", m.time_to_first_reversal_T);
  j.Field("period_s", m.period_s).Field("period_T", m.period_T);
  j.Field("reach_at_check_L", m.reach_at_check_L);
  j.Key("reversal_T").Array(m.reversal_T);
  j.Key("overshoot_deg").Array(m.overshoot_deg);
  j.Key("overshoot_T").Array(m.overshoot_T);
  j.Field("reversals_from", m.reversals_from_command ? "command" : "heading");
  j.EndObject();
}

void WriteJson(JsonWriter& j, const PullOutMetrics& m) {
  j.BeginObject(JsonWriter::kInline);
  j.Field("release_T", m.release_T).Field("r_release_per_T", m.r_release);
  j.Field("r_residual_per_T", m.r_residual).Field("r_residual_deg_s", m.r_residual_deg_s);
  j.Field("residual_ratio", m.residual_ratio).Field("stable", m.stable);
  j.EndObject();
}

void WriteJson(JsonWriter& j, const SpiralMetrics& m) {
  j.BeginObject();
  j.Field("zero_first_leg_deg", m.zero_first_leg_deg).Field("zero_return_leg_deg", m.zero_return_leg_deg);
  j.Field("loop_width_deg", m.loop_width_deg).Field("loop_height_r_prime", m.loop_height_r_prime);
  j.Field("has_loop", m.has_loop);
  j.Key("points").BeginArray();
  for (const auto& p : m.points) {
    j.BeginObject(JsonWriter::kInline);
    j.Field("rudder_deg", p.rudder_deg).Field("r_per_T", p.r).Field("r_prime", p.r_prime);
    j.Field("r_deg_s", p.r_deg_s).Field("leg", p.leg);
    j.EndObject();
  }
  j.EndArray();
  j.EndObject();
}

void WriteJson(JsonWriter& j, const std::vector<ImoCheck>& c) {
  j.BeginObject();
  for (const auto& k : c) {
    j.Key(k.id).BeginObject(JsonWriter::kInline);
    j.Field("criterion", k.criterion).Field("limit", k.limit).Field("value", k.value).Field("unit", k.unit);
    j.Field("pass", k.pass).Field("result", k.pass ? "pass" : "fail");
    j.EndObject();
  }
  j.EndObject();
}

}  // namespace helmsman::manoeuvre
