// bench_rk4: integration steps per second through the plugin path (PluginHost + Scenario +
// Simulate) against hand-written loops of the same equations, one case at a time.
//
//   linear_servo    the linear 3-DOF Mariner (linear_3dof) with its rudder servo and two
//                   scripted command pulses, RK4 dt 0.04, 2000 steps (mariner_servo.yaml).
//                   BM_LinearServo_Plugin / BM_LinearServo_HandWritten.
//   nonlinear_turn  the nonlinear Chislett Mariner (nonlinear_3dof) with its rudder servo and
//                   the turning-circle law, RK4 dt 0.02, 5000 steps (mariner_nonlinear_turn.yaml).
//                   BM_NonlinearTurn_Plugin / BM_NonlinearTurn_HandWritten (the polynomial of
//                   mariner.m written out) and BM_NonlinearTurn_Kernel (a hand-written loop
//                   around the plugin's own Expansion code: the difference to the plugin path
//                   is the framework alone).
//   fea_two_ships   the FEA case: two linear Mariners, SLOPES interaction, HDGRAS + autopilot
//                   and the SPDCTR speed law at every stage, RK-Gill dt 0.04, 500 steps
//                   (fea_two_ships.yaml). BM_FeaTwoShips_Plugin / BM_FeaTwoShips_HandWritten
//                   (the same physics kernels as the plugins, called by hand).
//
// Each plugin-path iteration allocates a fresh ScenarioData and runs helmsman::Simulate with a
// null recorder. items_processed = integration steps, so items_per_second is steps/s.
//
// Before any timing, main() runs every case both ways and exits with status 1 unless every
// final state agrees to 1e-9 (and the scenarios' integrator, step and state layout match the
// hand-written constants). At the end it prints, per case, the steps/s of both paths and the
// ratio plugin time / hand-written time from the best repetition and from the median, and the
// judged ratio: the median of 15 rounds that time both paths back to back (PairedRatio: it
// cancels the drift of the machine's speed), with the target, and one line
//   RESULT case=... plugin_steps_per_s=... hand_steps_per_s=... ratio_best=... ratio_median=...
//          ratio_paired=... paired_min=... paired_max=... target=... status=...
// per case for tools/bench/run.
//
// Options (besides any --benchmark_* flag):
//   --smoke           agreement checks, then each benchmark briefly (one repetition); no targets
//   --assert-targets  exit with status 3 if a case misses its target (the paired ratio)
// Defaults: --benchmark_repetitions=7 --benchmark_enable_random_interleaving=true
//           --benchmark_min_time=0.1
#include <benchmark/benchmark.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "helmsman/config.hpp"
#include "helmsman/plugin.hpp"
#include "helmsman/scenario.hpp"
#include "helmsman/simulator.hpp"
#include "helmsman/units.hpp"
#include "hdgras.hpp"          // plugins/guidance_ras_heading (header-only kernels)
#include "nonlinear_3dof.hpp"  // plugins/nonlinear_3dof (compiled in)
#include "rbmeas.hpp"          // plugins/sensor_range_bearing (header-only kernel)
#include "slopes_model.hpp"    // plugins/interaction_slopes (helmsman_slopes_kernel)
#include "speed_laws.hpp"      // plugins/guidance_ras_speed (compiled in)
#include "trans.hpp"           // plugins/interaction_slopes

namespace {

const char* const kPluginDir = HELMSMAN_BENCH_PLUGIN_DIR;
const char* const kLinearScenario = HELMSMAN_BENCH_SCENARIO;
const char* const kNonlinearScenario = HELMSMAN_BENCH_NONLINEAR_SCENARIO;
const char* const kNonlinearHull = HELMSMAN_BENCH_NONLINEAR_HULL;
const char* const kFeaScenario = HELMSMAN_BENCH_FEA_SCENARIO;
const char* const kSlopesDir = HELMSMAN_BENCH_SLOPES_DIR;

inline double Sat(double lim, double x) { return x < -lim ? -lim : (x > lim ? lim : x); }

// The hand-written runs are not inlined into their callers, so that the Google Benchmark
// functions and the paired rounds time the very same machine code (two inlined copies of a
// small loop can differ by 10 % in speed from their placement alone).
#if defined(__GNUC__)
#define BENCH_NOINLINE __attribute__((noinline))
#else
#define BENCH_NOINLINE
#endif

// Classical RK4 on a fixed-size array.
template <std::size_t N, class F>
inline void Rk4Step(F& f, double T, double h, std::array<double, N>& x) {
  std::array<double, N> k1, k2, k3, k4, t;
  f(T, x, k1);
  for (std::size_t i = 0; i < N; ++i) t[i] = x[i] + 0.5 * h * k1[i];
  f(T + 0.5 * h, t, k2);
  for (std::size_t i = 0; i < N; ++i) t[i] = x[i] + 0.5 * h * k2[i];
  f(T + 0.5 * h, t, k3);
  for (std::size_t i = 0; i < N; ++i) t[i] = x[i] + h * k3[i];
  f(T + h, t, k4);
  for (std::size_t i = 0; i < N; ++i) x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

// ---------------------------------------------------------------------------------------
// Case linear_servo. Every number must match mariner_servo.yaml and hulls/mariner.
namespace linear {

constexpr double kDt = 0.04;   // dt_T
constexpr long kSteps = 2000;  // t_end_T = 80 T
constexpr std::size_t kN = 7;  // x_L, y_L, psi_rad, u, v, r, delta_deg

// Code form of the hull (digest 2.3; FEA seed lines 2953-2967): Aij, Bij, KA1.. NC.
constexpr double A11 = 0.015, B11 = 0.01243, A21 = 0.00027, B21 = 0.0051;
constexpr double A12 = 0.000197, B12 = 0.00351, A22 = 0.00068, B22 = 0.00227;
constexpr double A33 = 0.0085, B33 = 0.0012;
constexpr double KA1 = 0.0027, KB1 = -0.00126, KC1 = 0.0, NC = 0.0012;
constexpr double D = A11 * A22 - A12 * A21;
// Servo: Kg = 2/7 per s times LUC = 20.84765 s = 5.956471428... per T. (The rounded
// 5.956471 would differ by 7e-8 relative and fail the 1e-9 agreement check.)
constexpr double LUC = 20.84765;
constexpr double KGT = (2.0 / 7.0) * LUC;
constexpr double kStops = 30.0, kErrMax = 7.0;
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

// The scenario's command: commands.rudder_deg 10 and two command_pulse events (set mode).
inline double RudderCommandDeg(double T) {
  double c = 10.0;
  if (T >= 20.013 && T < 40.013) c = -10.0;
  if (T >= 60.013 && T < 70.013) c = 35.0;
  return c;
}

using State = std::array<double, kN>;

struct Derivs {
  void operator()(double T, const State& x, State& dx) const {
    const double psi = x[2], u = x[3], v = x[4], r = x[5], delta_deg = x[6];
    const double d = delta_deg * kDegToRad;
    const double I1 = -B11 * v - B21 * r + KA1 * d;
    const double I2 = -B12 * v - B22 * r + KB1 * d;
    const double I3 = -B33 * u + KC1 * d + NC;
    const double c = std::cos(psi), s = std::sin(psi);
    dx[0] = u * c - v * s;
    dx[1] = u * s + v * c;
    dx[2] = r;
    dx[3] = I3 / A33;
    dx[4] = (I1 * A22 - I2 * A21) / D;
    dx[5] = (I2 * A11 - I1 * A12) / D;
    dx[6] = KGT * Sat(kErrMax, Sat(kStops, RudderCommandDeg(T)) - delta_deg);
  }
};

BENCH_NOINLINE State Run() {
  State x{0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0};
  Derivs f;
  for (long k = 0; k < kSteps; ++k) Rk4Step(f, k * kDt, kDt, x);  // T_k = k*dt, as Simulate
  return x;
}

}  // namespace linear

// ---------------------------------------------------------------------------------------
// Case nonlinear_turn. Every number must match mariner_nonlinear_turn.yaml and
// hulls/mariner_nonlinear/mariner_nonlinear.yaml (the MSS mariner.m coefficients).
namespace nonlinear {

constexpr double kDt = 0.02;   // dt_T
constexpr long kSteps = 5000;  // t_end_T = 100 T
constexpr std::size_t kN = 7;  // x_L, y_L, psi_rad, u, v, r, delta_deg
// Servo: stops 40 deg, error limit 7 deg, rate 5 deg/s; K'g = (5/7) per s * L/U0 (code form).
constexpr double kTimeScale = 20.85260770975057;  // L/U0, s (the hull file)
constexpr double kStops = 40.0, kErrMax = 7.0, kRate = 5.0;
constexpr double KGT = (kRate / kErrMax) * kTimeScale;
// Turning circle: 35 deg to starboard (the SNAME command -35 deg) from T = 2, sampled per step.
constexpr double kStartT = 2.0, kRudderDeg = 35.0;

// mariner.m: everything x 1e-5 except xG.
constexpr double S = 1e-5;
constexpr double m = S * 798, xG = -0.023, Iz = S * 39.2;
constexpr double Xudot = S * -42, Yvdot = S * -748, Yrdot = S * -9.354, Nvdot = S * 4.646, Nrdot = S * -43.8;
constexpr double M11 = m - Xudot, M22 = m - Yvdot, M23 = m * xG - Yrdot, M32 = m * xG - Nvdot,
                 M33 = Iz - Nrdot;
constexpr double Xu = S * -184, Xuu = S * -110, Xuuu = S * -215, Xvv = S * -899, Xrr = S * 18, Xdd = S * -95,
                 Xudd = S * -190, Xrv = S * 798, Xvd = S * 93, Xuvd = S * 93;
constexpr double Yv = S * -1160, Yr = S * -499, Yvvv = S * -8078, Yvvr = S * 15356, Yvu = S * -1160,
                 Yru = S * -499, Yd = S * 278, Yddd = S * -90, Yud = S * 556, Yuud = S * 278, Yvdd = S * -4,
                 Yvvd = S * 1190, Y0 = S * -4, Y0u = S * -8, Y0uu = S * -4;
constexpr double Nv = S * -264, Nr = S * -166, Nvvv = S * 1636, Nvvr = S * -5483, Nvu = S * -264,
                 Nru = S * -166, Nd = S * -139, Nddd = S * 45, Nud = S * -278, Nuud = S * -139, Nvdd = S * 13,
                 Nvvd = S * -489, N0 = S * 3, N0u = S * 6, N0uu = S * 3;

using State = std::array<double, kN>;

// The hull as mariner.m writes it (primes with the instantaneous speed U, du' = (u - U0)/U),
// plus the servo; `cmd` is the held rudder command (deg).
struct Derivs {
  double cmd = 0;
  void operator()(double, const State& x, State& dx) const {
    const double psi = x[2], u = x[3], v = x[4], r = x[5], delta_deg = x[6];
    const double d = delta_deg * helmsman::kDegToRad;
    double U = std::sqrt(u * u + v * v);
    if (!(U > 1e-9)) U = 1e-9;
    const double up = (u - 1.0) / U, vp = v / U, rp = r / U;
    const double X = Xu * up + Xuu * up * up + Xuuu * up * up * up + Xvv * vp * vp + Xrr * rp * rp +
                     Xdd * d * d + Xudd * up * d * d + Xrv * vp * rp + Xvd * vp * d + Xuvd * up * vp * d;
    const double Y = Yv * vp + Yr * rp + Yvvv * vp * vp * vp + Yvvr * vp * vp * rp + Yvu * up * vp +
                     Yru * up * rp + Yd * d + Yddd * d * d * d + Yud * up * d + Yuud * up * up * d +
                     Yvdd * vp * d * d + Yvvd * vp * vp * d + Y0 + Y0u * up + Y0uu * up * up;
    const double N = Nv * vp + Nr * rp + Nvvv * vp * vp * vp + Nvvr * vp * vp * rp + Nvu * up * vp +
                     Nru * up * rp + Nd * d + Nddd * d * d * d + Nud * up * d + Nuud * up * up * d +
                     Nvdd * vp * d * d + Nvvd * vp * vp * d + N0 + N0u * up + N0uu * up * up;
    const double U2 = U * U;
    const double fX = U2 * X, fY = U2 * Y, fN = U2 * N;
    const double det = M22 * M33 - M23 * M32;
    const double c = std::cos(psi), s = std::sin(psi);
    dx[0] = u * c - v * s;
    dx[1] = u * s + v * c;
    dx[2] = r;
    dx[3] = fX / M11;
    dx[4] = (M33 * fY - M23 * fN) / det;
    dx[5] = (M22 * fN - M32 * fY) / det;
    dx[6] = KGT * Sat(kErrMax, Sat(kStops, cmd) - delta_deg);
  }
};

inline double Command(long k) { return k * kDt >= kStartT - 1e-9 ? -kRudderDeg : 0.0; }

BENCH_NOINLINE State Run() {
  State x{0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0};
  Derivs f;
  for (long k = 0; k < kSteps; ++k) {
    f.cmd = Command(k);
    Rk4Step(f, k * kDt, kDt, x);
  }
  return x;
}

// The same loop around the plugin's own hull code (nonlinear3dof::Expansion, compiled into
// this program): what remains between this and the plugin path is the framework.
struct KernelDerivs {
  const helmsman::nonlinear3dof::Expansion* e = nullptr;
  double cmd = 0;
  void operator()(double, const State& x, State& dx) const {
    const double psi = x[2], u = x[3], v = x[4], r = x[5], delta_deg = x[6];
    const double d = delta_deg * helmsman::kDegToRad;
    const auto p = e->ToPrime(u, v, r);
    const std::array<double, 3> f = e->Forces(p, d);
    const double U2 = p.U * p.U;
    const std::array<double, 3> a = e->SolveMass({U2 * f[0], U2 * f[1], U2 * f[2]});
    const double c = std::cos(psi), s = std::sin(psi);
    dx[0] = u * c - v * s;
    dx[1] = u * s + v * c;
    dx[2] = r;
    dx[3] = a[0];
    dx[4] = a[1];
    dx[5] = a[2];
    dx[6] = KGT * Sat(kErrMax, Sat(kStops, cmd) - delta_deg);
  }
};

BENCH_NOINLINE State RunKernel(const helmsman::nonlinear3dof::Expansion& e) {
  State x{0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0};
  KernelDerivs f;
  f.e = &e;
  for (long k = 0; k < kSteps; ++k) {
    f.cmd = Command(k);
    Rk4Step(f, k * kDt, kDt, x);
  }
  return x;
}

}  // namespace nonlinear

// ---------------------------------------------------------------------------------------
// Case fea_two_ships. Every number must match fea_two_ships.yaml: two linear Mariners (the
// code form of linear::), A at constant speed 1, B's speed SPDCTR(ADX, 1, 1.5) and B's rudder
// command from HDGRAS + autopilot (fixed Table III-1 gains), both at every stage from the
// stage's positions (RBMEAS with D = 1 L), SLOPES on B at every stage; RK-Gill as RKLDEQ.
// The physics kernels are the plugins' own (hdgras.hpp, rbmeas.hpp, speed_laws, SLOPES).
namespace fea {

constexpr double kDt = 0.04;    // DT
constexpr long kSteps = 500;    // T 0-20
constexpr std::size_t kN = 14;  // A: x, y, psi, u, v, r, delta_deg; B: the same
constexpr double RSENS = 1.86642, WTSENS = 2.3869, RGN = 23.4185, VFBG = 4.35162;  // Table III-1
constexpr double kDD = 0.2, kRD = 1.0, kRudderLimit = 30.0, kU01 = 1.0, kU02 = 1.5;

using State = std::array<double, kN>;

// The linear hull (code form) with its surge speed set by a plant (surge state frozen).
inline void Hull(const double* x, double u, double d, double Y, double N, double* dx) {
  using namespace linear;
  const double psi = x[2], v = x[4], r = x[5];
  const double I1 = -B11 * v - B21 * r + (KA1 * d + Y);
  const double I2 = -B12 * v - B22 * r + (KB1 * d + N);
  const double c = std::cos(psi), s = std::sin(psi);
  dx[0] = u * c - v * s;
  dx[1] = u * s + v * c;
  dx[2] = r;
  dx[3] = 0.0;
  dx[4] = (I1 * A22 - I2 * A21) / D;
  dx[5] = (I2 * A11 - I1 * A12) / D;
}

struct Derivs {
  const helmsman::slopes::Table* table = nullptr;
  void operator()(double, const State& x, State& dx) const {
    const double xa = x[0], ya = x[1], psia = x[2];
    const double xb = x[7], yb = x[8], psib = x[9], rb = x[12];
    // B's sensors, HDGRAS and the autopilot: B's rudder command (deg).
    const helmsman::rbmeas::Result m = helmsman::rbmeas::Measure(psia, xa, ya, psib, xb, yb, 1.0, 1.0);
    helmsman::ras::HdgrasInput in;
    in.m = {m.R1, m.B1, m.BB1, m.R2, m.B2, m.BB2};
    in.IS = 1;
    in.DD = kDD;
    in.RD = kRD;
    in.RSENS = RSENS;
    in.WTSENS = WTSENS;
    in.PSIB = psib;
    const helmsman::ras::HdgrasOutput h = helmsman::ras::Hdgras(in);
    const double cmd_b = helmsman::ras::Autopilot(psib, rb, h.PSIDED, VFBG, RGN, kRudderLimit).DLTS;
    // SPDCTR on B's position ahead of A (TRANS): B's speed.
    const double dxab = xb - xa, dyab = yb - ya;
    const double ub = helmsman::ras_speed::Spdctr(dxab * std::cos(psia) + dyab * std::sin(psia), kU01, kU02);
    // SLOPES: the force and moment on B.
    double ADX = 0, ADY = 0;
    helmsman::slopes::Trans(psia, dxab, dyab, ADX, ADY);
    const helmsman::slopes::Forces f = helmsman::slopes::Evaluate(
        *table, helmsman::slopes::Interp::kLegacy, ADX, ADY, helmsman::slopes::FixArithmetic::kIbm360);
    Hull(x.data(), 1.0, x[6] * linear::kDegToRad, 0.0, 0.0, dx.data());
    Hull(x.data() + 7, ub, x[13] * linear::kDegToRad, f.YY2, f.YN2, dx.data() + 7);
    dx[6] = linear::KGT * Sat(linear::kErrMax, Sat(linear::kStops, 0.0) - x[6]);
    dx[13] = linear::KGT * Sat(linear::kErrMax, Sat(linear::kStops, cmd_b) - x[13]);
  }
};

// Runge-Kutta-Gill (RKLDEQ) on a fixed-size array.
inline void GillStep(const Derivs& f, double T, double h, State& y) {
  State q{}, k;
  const double h2 = h / 2, h3 = 2 * h, h6 = h / 6;
  const double a[3] = {0.5, 0.2928932188134525, 1.7071067811865475};
  const double ts[3] = {T, T + h2, T + h2};
  for (int stage = 0; stage < 3; ++stage) {
    f(ts[stage], y, k);
    const double A = a[stage];
    for (std::size_t l = 0; l < kN; ++l) {
      y[l] += A * (h * k[l] - q[l]);
      q[l] = h3 * A * k[l] + (1 - 3 * A) * q[l];
    }
  }
  f(T + h, y, k);
  for (std::size_t i = 0; i < kN; ++i) y[i] += h6 * k[i] - q[i] / 3;
}

BENCH_NOINLINE State Run(const helmsman::slopes::Table& table) {
  State x{5.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.4, 0.0, 1.5, 0.0, 0.0, 0.0};
  Derivs f;
  f.table = &table;
  for (long k = 0; k < kSteps; ++k) GillStep(f, k * kDt, kDt, x);
  return x;
}

}  // namespace fea

// ---------------------------------------------------------------------------------------
// The plugin path.

struct Loaded {
  helmsman::PluginHost host;  // must outlive the scenarios
  std::unique_ptr<helmsman::Scenario> linear, nonlinear, fea;
  std::unique_ptr<helmsman::nonlinear3dof::Expansion> expansion;
  helmsman::slopes::Table slopes;
  Loaded() {
    host.LoadDirectory(kPluginDir);
    linear = helmsman::Scenario::Load(kLinearScenario, host);
    nonlinear = helmsman::Scenario::Load(kNonlinearScenario, host);
    fea = helmsman::Scenario::Load(kFeaScenario, host);
    const std::string dir = kSlopesDir;
    slopes = helmsman::slopes::LoadTables(dir + "/slopes_Y_force.csv", dir + "/slopes_N_moment.csv",
                                          helmsman::slopes::Grid::kCoded);
    const helmsman::ConfigNode hull = helmsman::ConfigNode::LoadFile(kNonlinearHull);
    expansion =
        std::make_unique<helmsman::nonlinear3dof::Expansion>(helmsman::nonlinear3dof::Expansion::Read(hull));
  }
};
Loaded* g_loaded = nullptr;

void PluginBench(benchmark::State& state, const helmsman::Scenario& sc) {
  long steps = 0;
  for (auto _ : state) {
    auto data = sc.AllocateData();
    helmsman::RunResult r = helmsman::Simulate(sc, *data, nullptr);
    benchmark::DoNotOptimize(r.final_state.data());
    benchmark::ClobberMemory();
    steps = r.steps;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * steps);
}

template <class F>
void HandBench(benchmark::State& state, long steps, F&& run) {
  for (auto _ : state) {
    auto x = run();
    benchmark::DoNotOptimize(x.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * steps);
}

void BM_LinearServo_Plugin(benchmark::State& s) { PluginBench(s, *g_loaded->linear); }
void BM_LinearServo_HandWritten(benchmark::State& s) { HandBench(s, linear::kSteps, linear::Run); }
void BM_NonlinearTurn_Plugin(benchmark::State& s) { PluginBench(s, *g_loaded->nonlinear); }
void BM_NonlinearTurn_HandWritten(benchmark::State& s) { HandBench(s, nonlinear::kSteps, nonlinear::Run); }
void BM_NonlinearTurn_Kernel(benchmark::State& s) {
  HandBench(s, nonlinear::kSteps, [] { return nonlinear::RunKernel(*g_loaded->expansion); });
}
void BM_FeaTwoShips_Plugin(benchmark::State& s) { PluginBench(s, *g_loaded->fea); }
void BM_FeaTwoShips_HandWritten(benchmark::State& s) {
  HandBench(s, fea::kSteps, [] { return fea::Run(g_loaded->slopes); });
}

void Register(bool smoke) {
  for (auto* b : {benchmark::RegisterBenchmark("BM_LinearServo_Plugin", BM_LinearServo_Plugin),
                  benchmark::RegisterBenchmark("BM_LinearServo_HandWritten", BM_LinearServo_HandWritten),
                  benchmark::RegisterBenchmark("BM_NonlinearTurn_Plugin", BM_NonlinearTurn_Plugin),
                  benchmark::RegisterBenchmark("BM_NonlinearTurn_HandWritten", BM_NonlinearTurn_HandWritten),
                  benchmark::RegisterBenchmark("BM_NonlinearTurn_Kernel", BM_NonlinearTurn_Kernel),
                  benchmark::RegisterBenchmark("BM_FeaTwoShips_Plugin", BM_FeaTwoShips_Plugin),
                  benchmark::RegisterBenchmark("BM_FeaTwoShips_HandWritten", BM_FeaTwoShips_HandWritten)}) {
    b->Unit(benchmark::kMicrosecond);
    if (smoke) b->Iterations(2);
  }
}

// The cases: which benchmarks to compare and the ratio each must hold.
struct Case {
  const char* name;
  const char* plugin;
  const char* hand;
  double target;  // plugin time / hand-written time, at most
  const char* what;
};
const Case kCases[] = {
    {"linear_servo", "BM_LinearServo_Plugin", "BM_LinearServo_HandWritten", 1.5,
     "linear Mariner + servo + 2 events, RK4, vs hand-written"},
    {"nonlinear_turn", "BM_NonlinearTurn_Plugin", "BM_NonlinearTurn_HandWritten", 1.5,
     "Chislett Mariner + servo + turning circle, RK4, vs hand-written (mariner.m polynomial)"},
    {"nonlinear_turn_kernel", "BM_NonlinearTurn_Plugin", "BM_NonlinearTurn_Kernel", 1.5,
     "the same, vs a hand-written loop around the plugin's own hull code (framework cost only)"},
    {"fea_two_ships", "BM_FeaTwoShips_Plugin", "BM_FeaTwoShips_HandWritten", 2.0,
     "two Mariners, SLOPES per stage, HDGRAS + SPDCTR per stage, RK-Gill, vs hand-written"},
};

// Console reporter that also keeps each benchmark's steps/s: the "best" and "median"
// aggregates with repetitions, else the last run.
class RateReporter : public benchmark::ConsoleReporter {
 public:
  using ConsoleReporter::ConsoleReporter;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.error_occurred) continue;
      auto it = r.counters.find("items_per_second");
      if (it == r.counters.end()) continue;
      if (r.run_type == Run::RT_Iteration) rates_[r.run_name.function_name].push_back(it->second.value);
    }
    ConsoleReporter::ReportRuns(runs);
  }
  // The fastest repetition, and the median one (steps/s; 0 if not run).
  double Best(const std::string& n) const {
    auto it = rates_.find(n);
    return it == rates_.end() ? 0.0 : *std::max_element(it->second.begin(), it->second.end());
  }
  double Median(const std::string& n) const {
    auto it = rates_.find(n);
    if (it == rates_.end()) return 0.0;
    std::vector<double> v = it->second;
    std::sort(v.begin(), v.end());
    const std::size_t k = v.size() / 2;
    return v.size() % 2 ? v[k] : 0.5 * (v[k - 1] + v[k]);
  }

 private:
  std::map<std::string, std::vector<double>> rates_;  // per repetition
};

// ---------------------------------------------------------------------------------------
// Paired timing: the judged ratio. The machine's speed drifts (a shared virtual machine):
// the fastest repetitions of two benchmarks may come from different moments. So each case
// is also timed in rounds, the plugin path and the hand-written loop back to back (their
// order alternating), each for kRoundSeconds of process CPU time after one untimed run; the
// ratio of a round is
// its plugin time per step over its hand-written time per step, and the case's ratio is
// the median of its rounds' ratios.

constexpr int kRounds = 15;
constexpr double kRoundSeconds = 0.05;

double CpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// CPU seconds per integration step of `run` (one whole run of `steps` steps per call),
// after one untimed run (so that the other path's turn leaves no cold caches in the time).
template <class F>
double SecondsPerStep(F&& run, long steps, double min_s) {
  run();
  long n = 0;
  const double t0 = CpuSeconds();
  double t = t0;
  do {
    run();
    ++n;
    t = CpuSeconds();
  } while (t - t0 < min_s);
  return (t - t0) / (static_cast<double>(n) * static_cast<double>(steps));
}

struct Paired {
  double median = 0, lo = 0, hi = 0;  // of the rounds' ratios
};

template <class P, class H>
Paired PairedRatio(P&& plugin, H&& hand, long steps, int rounds, double min_s) {
  std::vector<double> r;
  for (int k = 0; k < rounds; ++k) {
    double tp, th;
    if (k % 2 == 0) {
      tp = SecondsPerStep(plugin, steps, min_s);
      th = SecondsPerStep(hand, steps, min_s);
    } else {
      th = SecondsPerStep(hand, steps, min_s);
      tp = SecondsPerStep(plugin, steps, min_s);
    }
    r.push_back(tp / th);
  }
  std::sort(r.begin(), r.end());
  const std::size_t m = r.size() / 2;
  return {r.size() % 2 ? r[m] : 0.5 * (r[m - 1] + r[m]), r.front(), r.back()};
}

// One run of each path, as the benchmarks time them.
auto PluginRun(const helmsman::Scenario& sc) {
  return [&sc] {
    auto data = sc.AllocateData();
    helmsman::RunResult res = helmsman::Simulate(sc, *data, nullptr);
    benchmark::DoNotOptimize(res.final_state.data());
    benchmark::ClobberMemory();
  };
}
template <class F>
auto HandRun(F f) {
  return [f] {
    auto x = f();
    benchmark::DoNotOptimize(x.data());
    benchmark::ClobberMemory();
  };
}

Paired PairedCase(const std::string& name, int rounds, double min_s) {
  const Loaded& l = *g_loaded;
  if (name == "linear_servo")
    return PairedRatio(PluginRun(*l.linear), HandRun(linear::Run), linear::kSteps, rounds, min_s);
  if (name == "nonlinear_turn")
    return PairedRatio(PluginRun(*l.nonlinear), HandRun(nonlinear::Run), nonlinear::kSteps, rounds, min_s);
  if (name == "nonlinear_turn_kernel")
    return PairedRatio(PluginRun(*l.nonlinear), HandRun([&l] { return nonlinear::RunKernel(*l.expansion); }),
                       nonlinear::kSteps, rounds, min_s);
  return PairedRatio(PluginRun(*l.fea), HandRun([&l] { return fea::Run(l.slopes); }), fea::kSteps, rounds,
                     min_s);
}

// ---------------------------------------------------------------------------------------
// Agreement before timing.

template <std::size_t N>
bool Compare(const char* name, const helmsman::Scenario& sc, const char* scheme, long steps, double dt,
             const std::vector<const char*>& states,
             const std::vector<std::pair<const char*, std::array<double, N>>>& refs) {
  bool ok = true;
  const auto& ic = sc.integrator();
  if (ic.scheme != scheme || ic.dt_T != dt) {
    std::fprintf(stderr, "bench_rk4: %s: expected integrator %s, dt_T %g (got %s, %g)\n", sc.file().c_str(),
                 scheme, dt, ic.scheme.c_str(), ic.dt_T);
    ok = false;
  }
  if (sc.state_size() != N) {
    std::fprintf(stderr, "bench_rk4: %s: expected %zu states, got %zu\n", sc.file().c_str(), N,
                 sc.state_size());
    return false;
  }
  for (std::size_t i = 0; i < N; ++i) {
    if (sc.state_names()[i] != states[i]) {
      std::fprintf(stderr, "bench_rk4: state %zu is '%s', expected '%s'\n", i, sc.state_names()[i].c_str(),
                   states[i]);
      ok = false;
    }
  }
  auto data = sc.AllocateData();
  const helmsman::RunResult r = helmsman::Simulate(sc, *data, nullptr);
  if (r.steps != steps) {
    std::fprintf(stderr, "bench_rk4: %s runs %ld steps, the hand-written loop %ld\n", sc.file().c_str(),
                 r.steps, steps);
    ok = false;
  }
  std::printf("%s: final state after %ld %s steps (T = %g)\n", name, steps, scheme, steps * dt);
  std::printf("  %-26s %22s", "state", "plugin path");
  for (const auto& ref : refs) std::printf(" %22s %10s", ref.first, "|diff|");
  std::printf("\n");
  double worst = 0;
  for (std::size_t i = 0; i < N; ++i) {
    std::printf("  %-26s %22.15g", states[i], r.final_state[i]);
    for (const auto& ref : refs) {
      const double diff = std::fabs(r.final_state[i] - ref.second[i]);
      if (!(diff <= 1e-9)) ok = false;  // also catches NaN
      worst = std::fmax(worst, diff);
      std::printf(" %22.15g %10.3g", ref.second[i], diff);
    }
    std::printf("\n");
  }
  std::printf("%s: %s, largest difference %.3g (tolerance 1e-9)\n\n", name, ok ? "AGREE" : "DISAGREE", worst);
  return ok;
}

bool CheckAgreement(const Loaded& l) {
  bool ok =
      Compare<linear::kN>("linear_servo", *l.linear, "rk4", linear::kSteps, linear::kDt,
                          {"A.x_L", "A.y_L", "A.psi_rad", "A.u", "A.v", "A.r", "A.rudder_servo.delta_deg"},
                          {{"hand-written", linear::Run()}});
  ok = Compare<nonlinear::kN>(
           "nonlinear_turn", *l.nonlinear, "rk4", nonlinear::kSteps, nonlinear::kDt,
           {"ship.x_L", "ship.y_L", "ship.psi_rad", "ship.u", "ship.v", "ship.r",
            "ship.rudder_servo.delta_deg"},
           {{"hand-written", nonlinear::Run()}, {"kernel loop", nonlinear::RunKernel(*l.expansion)}}) &&
       ok;
  ok = Compare<fea::kN>("fea_two_ships", *l.fea, "rk_gill", fea::kSteps, fea::kDt,
                        {"A.x_L", "A.y_L", "A.psi_rad", "A.u", "A.v", "A.r", "A.rudder_servo.delta_deg",
                         "B.x_L", "B.y_L", "B.psi_rad", "B.u", "B.v", "B.r", "B.rudder_servo.delta_deg"},
                        {{"hand-written", fea::Run(l.slopes)}}) &&
       ok;
  return ok;
}

bool HasFlag(int argc, char** argv, const char* prefix) {
  for (int i = 1; i < argc; ++i)
    if (std::strncmp(argv[i], prefix, std::strlen(prefix)) == 0) return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  // Our own options, removed before Google Benchmark sees the rest.
  bool smoke = false, assert_targets = false;
  std::vector<char*> args{argv[0]};
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--smoke") == 0)
      smoke = true;
    else if (std::strcmp(argv[i], "--assert-targets") == 0)
      assert_targets = true;
    else
      args.push_back(argv[i]);
  }
  std::vector<std::string> defaults;
  if (!smoke && !HasFlag(argc, argv, "--benchmark_repetitions"))
    defaults.push_back("--benchmark_repetitions=7");
  if (!smoke && !HasFlag(argc, argv, "--benchmark_enable_random_interleaving"))
    defaults.push_back("--benchmark_enable_random_interleaving=true");
  if (!smoke && !HasFlag(argc, argv, "--benchmark_min_time")) defaults.push_back("--benchmark_min_time=0.1");
  for (auto& d : defaults) args.push_back(d.data());
  int n = static_cast<int>(args.size());
  args.push_back(nullptr);
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 2;

  std::unique_ptr<Loaded> loaded;
  try {
    loaded = std::make_unique<Loaded>();
    g_loaded = loaded.get();
    if (!CheckAgreement(*loaded)) {
      std::fprintf(stderr, "bench_rk4: the plugin path and the hand-written loops disagree; not timing\n");
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_rk4: %s\n", e.what());
    return 1;
  }
  Register(smoke);
  RateReporter reporter(isatty(fileno(stdout)) ? benchmark::ConsoleReporter::OO_ColorTabular
                                               : benchmark::ConsoleReporter::OO_Tabular);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();

  std::printf("\n%-22s %14s %14s %11s %11s %18s %7s  %s\n", "case", "plugin steps/s", "hand steps/s",
              "ratio best", "ratio med.", "ratio paired", "target", smoke ? "(smoke: no targets)" : "");
  bool missed = false;
  for (const Case& c : kCases) {
    const double pb = reporter.Best(c.plugin), hb = reporter.Best(c.hand);
    const double pm = reporter.Median(c.plugin), hm = reporter.Median(c.hand);
    if (!(pb > 0 && hb > 0)) {
      std::printf("%-22s (not run: use a --benchmark_filter that includes %s and %s)\n", c.name, c.plugin,
                  c.hand);
      continue;
    }
    // Time per step is 1/rate: plugin time / hand-written time = hand rate / plugin rate.
    const double rb = hb / pb, rm = (pm > 0 && hm > 0) ? hm / pm : rb;
    // The judged figure: the paired rounds (smoke: one short round, no target).
    const Paired pr = smoke ? PairedCase(c.name, 1, 0.0) : PairedCase(c.name, kRounds, kRoundSeconds);
    const bool pass = pr.median <= c.target;
    missed = missed || !pass;
    std::printf("%-22s %14.4g %14.4g %10.2fx %10.2fx %6.2fx (%.2f-%.2f) %6.2fx  %s\n", c.name, pb, hb, rb, rm,
                pr.median, pr.lo, pr.hi, c.target, smoke ? "" : (pass ? "PASS" : "MISS"));
    std::printf(
        "RESULT case=%s plugin_steps_per_s=%.6g hand_steps_per_s=%.6g ratio_best=%.4f ratio_median=%.4f "
        "ratio_paired=%.4f paired_min=%.4f paired_max=%.4f target=%.2f status=%s\n",
        c.name, pb, hb, rb, rm, pr.median, pr.lo, pr.hi, c.target,
        smoke ? "smoke" : (pass ? "PASS" : "MISS"));
  }
  std::printf(
      "ratio = plugin-path time / hand-written time per step (best: the fastest repetition of each, "
      "med.: the medians; paired, judged: the median of %d rounds timed back to back, with their range)\n",
      kRounds);
  return (assert_targets && !smoke && missed) ? 3 : 0;
}
