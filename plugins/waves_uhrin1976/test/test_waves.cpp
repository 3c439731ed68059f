// Unit and validation tests for the Uhrin (1976) wave kernel.
// "seed line N" = shared/seed/000_735e46ebc51399fd.txt; V-numbers = validation-targets.csv.
#include "../wave_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace hw = helmsman::waves;
using hw::Params;

constexpr double kTruePi = 3.14159265358979323846;  // for test geometry, not the coded PI

namespace {

// Program #4 constants (seed lines 587-597): YAWDP2 = 0, CDOT2 = 1.5, WS = 5, WFMA = 0.1137.
Params Program4(double WL, double WD_deg) {
  Params p;
  p.WL = WL;
  p.WD_deg = WD_deg;
  p.WS_kt = 5.0;
  p.WFMA = 0.1137;
  return p;
}

// Program #7 baseline (seed lines 6874-6877): WS 5, WD -15, WL 1.0, WFMA 0.05685.
Params Program7() {
  Params p;
  p.WL = 1.0;
  p.WD_deg = -15.0;
  p.WS_kt = 5.0;
  p.WFMA = 0.05685;
  return p;
}

struct Peaks {
  double WX = 0, WY = 0, WN = 0;  // max |.| over the window
  double WRVmax = 0;              // max |WRV| drawn in the window
};

// Runs the kernel like a framework would: DELT steps, one BeginStep per step, the waveform
// sampled `sub` times inside each step (stands in for RK stages / fine plotting), constant
// CDOT2 and heading. Peaks are taken over [T_from, T_to].
Peaks ScanPeaks(const Params& p, double CDOT2, double yaw_deg, double T_from, double T_to, int sub = 400) {
  hw::State s = hw::MakeState(p, 0.0);
  Peaks pk;
  const double dT = hw::kDELT;
  for (int k = 0; k * dT < T_to; ++k) {
    const double T = k * dT;
    hw::BeginStep(p, s, T);
    if (T + dT >= T_from) pk.WRVmax = std::max(pk.WRVmax, std::abs(s.WRV));
    for (int j = 0; j < sub; ++j) {
      const double t = T + dT * j / sub;
      if (t < T_from || t > T_to) continue;
      const hw::Components c = hw::Evaluate(p, s, t, CDOT2, yaw_deg);
      pk.WX = std::max(pk.WX, std::abs(c.WX));
      pk.WY = std::max(pk.WY, std::abs(c.WY));
      pk.WN = std::max(pk.WN, std::abs(c.WN));
    }
    hw::EndStep(p, s, dT, hw::EncounterFrequency(p, CDOT2, yaw_deg));
  }
  return pk;
}

// Largest |a sin x + b sin 2x| over one period, fine grid (the clean peak of a component).
double HarmonicPeak(double a, double b) {
  double m = 0.0;
  for (int i = 0; i <= 200000; ++i) {
    const double x = 2.0 * kTruePi * i / 200000.0;
    m = std::max(m, std::abs(a * std::sin(x) + b * std::sin(2.0 * x)));
  }
  return m;
}

}  // namespace

// ---------------------------------------------------------------------------------------
// V46: RANDU stream of BOXPLX (seed lines 2268-2270, 2346-2351), R = 2.0 -> IQR0 = 3333333.
TEST(Randu, V46StreamFromBoxplxSeed) {
  hw::Randu r(3333333u);
  const std::uint32_t expected[5] = {1567463039u, 784843645u, 1339312759u, 972283749u, 222338607u};
  for (std::uint32_t e : expected) EXPECT_EQ(r.NextInt(), e);
}

TEST(Randu, UniformIsStateTimesConstantAndMatchesWideArithmetic) {
  hw::Randu r(1975u);
  std::uint64_t x = 1975u;
  for (int i = 0; i < 10000; ++i) {
    x = (x * 65539u) % 2147483648u;  // x_{k+1} = 65539 x_k mod 2^31
    const double u = r.Next();
    ASSERT_EQ(r.state(), x);
    ASSERT_DOUBLE_EQ(u, static_cast<double>(x) * 0.4656613e-9);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    ASSERT_EQ(x % 2u, 1u);  // odd seeds stay odd
  }
}

TEST(Randu, GaussIsSumOfTwelveUniformsMinusSix) {
  hw::Randu a(1975u), b(1975u);
  for (int k = 0; k < 100; ++k) {
    double sum = 0.0;
    for (int i = 0; i < 12; ++i) sum += b.Next();
    EXPECT_DOUBLE_EQ(hw::Gauss(a, 0.3, 0.01137), (sum - 6.0) * 0.01137 + 0.3);
  }
}

TEST(Randu, GaussStatistics) {
  hw::Randu r(1975u);
  const int N = 200000;
  const double sd = 0.01137;
  double m = 0, m2 = 0, zmax = 0;
  for (int i = 0; i < N; ++i) {
    const double v = hw::Gauss(r, 0.0, sd);
    m += v;
    m2 += v * v;
    zmax = std::max(zmax, std::abs(v) / sd);
  }
  m /= N;
  const double s = std::sqrt(m2 / N - m * m);
  EXPECT_LT(std::abs(m), 4.0 * sd / std::sqrt(N));  // 4 standard errors
  EXPECT_NEAR(s / sd, 1.0, 0.01);                   // se of sd ~ 1/sqrt(2N) = 0.16 %
  EXPECT_LE(zmax, 6.0);                             // hard bound of the 12-sum
}

// ---------------------------------------------------------------------------------------
// V19: WF first equals WFMA at T = 4.548 (94.815 s), for any WFMA (seed lines 581, 6916-6917).
TEST(Ramp, V19ReachesWfmaAt4548ForAnyWfma) {
  EXPECT_NEAR(4.548 * hw::kLUC_s, 94.815, 5e-4);  // 94.81511 s
  for (double wfma : {0.1137, 0.05685}) {
    Params p = Program7();
    p.WFMA = wfma;
    EXPECT_EQ(hw::RampedAmplitude(p, 0.0), 0.0);
    EXPECT_EQ(hw::RampedAmplitude(p, -1.0), 0.0);  // RAMP(0.0) is 0 before T = 0
    EXPECT_NEAR(hw::RampedAmplitude(p, 4.548 / 2.0), wfma / 2.0, 1e-15);
    EXPECT_LT(hw::RampedAmplitude(p, 4.548 - 1e-6), wfma);
    EXPECT_NEAR(hw::RampedAmplitude(p, 4.548), wfma, 1e-15);
    for (double T : {4.548 + 1e-9, 5.0, 40.0, 1000.0}) EXPECT_EQ(hw::RampedAmplitude(p, T), wfma);
    // Bisection for the first time WF reaches WFMA (to 1e-12 relative).
    double lo = 0.0, hi = 10.0;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (hw::RampedAmplitude(p, mid) >= wfma * (1.0 - 1e-12) ? hi : lo) = mid;
    }
    EXPECT_NEAR(hi, 4.548, 1e-9);
    EXPECT_NEAR(hi * hw::kLUC_s, 94.815, 5e-4);
    // On the DELT = 0.04 grid the first sample at WFMA is step 114, T = 4.56 (95.06 s).
    int k = 0;
    while (hw::RampedAmplitude(p, k * hw::kDELT) < wfma * (1.0 - 1e-12)) ++k;
    EXPECT_EQ(k, 114);
  }
}

// ---------------------------------------------------------------------------------------
// V22 (seed lines 1694-1696, 7650): 0.85275 kt = |KS2| * WFMA * 15 kt with WFMA = 0.05685.
// The thesis number is the quasi-static bound of the fundamental: WFX = WF*cos(EWD) equals
// WFMA in head seas (EWD = 0) after the ramp, and max |KS2 * WFX sin WE| * 15 kt = 0.85275.
TEST(Coupling, V22AfterIntegratorFundamentalBound) {
  Params p = Program7();
  p.WD_deg = 0.0;  // EWD = 0 with heading 0
  p.noise = Params::Noise::kOff;
  hw::Coupling cpl;
  cpl.surge = hw::Coupling::kAfterSpeedIntegrator;
  ASSERT_EQ(cpl.KS2, -1.0);
  hw::State s = hw::MakeState(p);
  hw::BeginStep(p, s, 0.0);
  const double CDOT2 = 1.5;
  const hw::Components c10 = hw::Evaluate(p, s, 10.0, CDOT2, 0.0);
  EXPECT_EQ(c10.EWD, 0.0);
  EXPECT_EQ(c10.WFX, 0.05685);  // exactly WFMA after the ramp
  EXPECT_EQ(c10.WFY, 0.0);
  EXPECT_EQ(c10.WFN, 0.0);

  // Dense scan of the fundamental over one encounter period after the ramp.
  const double WEF = c10.WEF;
  double fmax = 0.0, full_max = 0.0;
  const int n = 400000;
  for (int i = 0; i <= n; ++i) {
    const double T = 10.0 + (2.0 * hw::kPiCoded / WEF) * i / n;
    const hw::Components c = hw::Evaluate(p, s, T, CDOT2, 0.0);
    const hw::ShipInputs in = hw::ApplyCoupling(cpl, c);
    ASSERT_EQ(in.wx_rad, 0.0);  // no X-equation term in P#10 (seed line 7636)
    ASSERT_EQ(in.speed_offset, cpl.KS2 * c.WX);
    fmax = std::max(fmax, std::abs(cpl.KS2 * c.WFX * std::sin(c.WE)));
    full_max = std::max(full_max, std::abs(in.speed_offset));
  }
  EXPECT_NEAR(fmax * 15.0, 0.85275, 1e-6);

  // At WE = pi/2 + 2 pi k the second harmonic vanishes, so the full WX equals WFMA there.
  for (int k = 20; k < 25; ++k) {
    const double Tq = (kTruePi / 2.0 + 2.0 * kTruePi * k) / WEF;
    const hw::Components c = hw::Evaluate(p, s, Tq, CDOT2, 0.0);
    EXPECT_NEAR(c.WX, 0.05685, 1e-12);
    EXPECT_NEAR(std::abs(hw::ApplyCoupling(cpl, c).speed_offset) * 15.0, 0.85275, 1e-9);
  }
  // The full waveform (fundamental + second harmonic pi*WFX^2/WL) is larger than the bound:
  // max |KS2*WX|*15 = 0.90066 kt in head seas; with P#10's WD = -15 deg the fundamental
  // alone is 0.85275*cos(15 deg) = 0.82369 kt.
  EXPECT_NEAR(full_max * 15.0, 15.0 * HarmonicPeak(0.05685, hw::kPiCoded * 0.05685 * 0.05685), 1e-6);
  EXPECT_NEAR(full_max * 15.0, 0.90066, 1e-4);
  std::printf("[V22] fundamental bound %.6f kt, full max |KS2*WX|*15 %.6f kt\n", fmax * 15.0,
              full_max * 15.0);
}

// ---------------------------------------------------------------------------------------
// V23 (seed line 1681): through the rudder path with KC1 = XDELR = 0.00005 the speed
// perturbation is "only 0.0355 kts" = (KC1/B33)*WFMA*15 kt = 0.035531 kt. Measured as the
// steady speed deviation of the linear surge equation A33 u' = -B33 (u - 1) + KC1*WX
// (IF32/I32/CDDOT2, seed lines 6972-6978, NC2 = -XU = B33) for a constant WX = WFMA.
namespace {
constexpr double kA33 = 0.0085;   // MXUD (seed line 6864)
constexpr double kB33 = 0.0012;   // -XU  (seed line 6865)
constexpr double kKC1 = 0.00005;  // XDELR as quoted in the text (seed line 1681); 0.0 in code

// One RK4 step of u' = (-B33 (u - 1) + KC1 * wx(T)) / A33.
template <class WxOfT>
double Rk4Surge(double u, double T, double dT, WxOfT wx) {
  auto f = [&](double t, double uu) { return (-kB33 * (uu - 1.0) + kKC1 * wx(t)) / kA33; };
  const double k1 = f(T, u);
  const double k2 = f(T + dT / 2, u + dT / 2 * k1);
  const double k3 = f(T + dT / 2, u + dT / 2 * k2);
  const double k4 = f(T + dT, u + dT * k3);
  return u + dT / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
}
}  // namespace

TEST(Coupling, V23RudderPathQuasiStaticSpeedDeviation) {
  const double WFMA = 0.05685;
  double u = 1.0;
  for (int k = 0; k < 300 / 0.04; ++k)  // 300 T = 42 time constants A33/B33 = 7.08 T
    u = Rk4Surge(u, k * 0.04, 0.04, [&](double) { return WFMA; });
  const double dev_kt = (u - 1.0) * 15.0;
  EXPECT_NEAR(dev_kt, (kKC1 / kB33) * WFMA * 15.0, 1e-9);
  EXPECT_NEAR(dev_kt, 0.0355313, 1e-6);
  EXPECT_NEAR(dev_kt, 0.0355, 5e-5);  // thesis value as printed

  // Same equation driven by the actual oscillating WX (P#7 baseline, CDOT2 = 1.5): the
  // 7.08 T surge time constant filters the ~0.55 T encounter period, so the real deviation
  // is far below the quasi-static 0.0355 kt. Informational, asserted loosely.
  const Params p = Program7();
  hw::State s = hw::MakeState(p);
  hw::Coupling cpl;  // rudder path
  u = 1.0;
  double dyn_max = 0.0;
  for (int k = 0; k < 60 / 0.04; ++k) {
    const double T = k * 0.04;
    hw::BeginStep(p, s, T);
    u = Rk4Surge(u, T, 0.04,
                 [&](double t) { return hw::ApplyCoupling(cpl, hw::Evaluate(p, s, t, 1.5, 0.0)).wx_rad; });
    hw::EndStep(p, s, 0.04, hw::EncounterFrequency(p, 1.5, 0.0));
    if (T >= 40.0) dyn_max = std::max(dyn_max, std::abs(u - 1.0) * 15.0);
  }
  EXPECT_LT(dyn_max, 0.05 * 0.0355);
  std::printf("[V23] quasi-static %.7f kt; dynamic max with oscillating WX %.7f kt\n", dev_kt, dyn_max);
}

// ---------------------------------------------------------------------------------------
// DERIVED (digest section 7): Table II-5 encounter frequencies and peak amplitudes.
// Tolerance: the digest prints 3 decimals (2 for WEF), so half a unit of the last digit
// (5e-4 for peaks) plus 2e-5 for the time-grid sampling of the peak (dt = 1e-4 T, phase step
// <= 2.3e-3 rad, peak error < 1e-6). Noise is off here; see the next test for noise.
namespace {
struct TableRow {
  int run;
  double WL, WD, WEF, period_s, WX, WY, WN;
};
const TableRow kTableII5[] = {
    {1, 0.5, 15, 22.90, 5.7, 0.161, 0.031, 0.067},  {2, 1.0, 15, 11.45, 11.4, 0.129, 0.030, 0.060},
    {3, 1.5, 15, 7.63, 17.2, 0.119, 0.030, 0.058},  {4, 0.5, 30, 22.48, 5.8, 0.138, 0.067, 0.138},
    {5, 1.0, 30, 11.24, 11.7, 0.113, 0.060, 0.113}, {6, 1.5, 30, 7.49, 17.5, 0.106, 0.058, 0.106},
};
}  // namespace

TEST(TableII5, DerivedEncounterFrequenciesAndPeaks) {
  for (const TableRow& r : kTableII5) {
    Params p = Program4(r.WL, r.WD);
    p.noise = Params::Noise::kOff;
    const double WEF = hw::EncounterFrequency(p, 1.5, 0.0);
    EXPECT_NEAR(WEF, r.WEF, 0.005) << "run " << r.run;
    EXPECT_NEAR(2.0 * kTruePi / WEF * hw::kLUC_s, r.period_s, 0.05) << "run " << r.run;

    const Peaks pk = ScanPeaks(p, 1.5, 0.0, 5.0, 10.0);
    const double tol = 5e-4 + 2e-5;
    EXPECT_NEAR(pk.WX, r.WX, tol) << "run " << r.run;
    EXPECT_NEAR(pk.WY, r.WY, tol) << "run " << r.run;
    EXPECT_NEAR(pk.WN, r.WN, tol) << "run " << r.run;

    // Tight check against the analytic peak of a sin x + (pi a^2/WL) sin 2x.
    const double e = r.WD * hw::kPiCoded / 180.0, WF = 0.1137;
    const double a[3] = {WF * std::cos(e), WF * std::sin(e), WF * std::sin(2 * e)};
    const double got[3] = {pk.WX, pk.WY, pk.WN};
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(got[i], HarmonicPeak(a[i], hw::kPiCoded * a[i] * a[i] / r.WL), 2e-5);
    std::printf("[II-5 run %d] WEF %.3f  T_e %.2f s  |WX| %.4f |WY| %.4f |WN| %.4f\n", r.run, WEF,
                2.0 * kTruePi / WEF * hw::kLUC_s, pk.WX, pk.WY, pk.WN);
  }
}

// With the faithful RANDU noise (held per DELT step) the peaks move by the random term
// WRV*WFc*sin(WE) only. Rigorous bound: |peak_noisy - peak_clean| <= max|WRV| * |WFc|.
// WRV has sd WFMA/10 = 0.01137, i.e. about 1.1 % of the fundamental per standard deviation;
// over the 125 steps of a 5 T window the largest |WRV| is about 3 sd (12-sum hard limit
// 6 sd = 6.8 %), so a 5 % relative tolerance on the digest's noise-free peaks is used.
TEST(TableII5, PeaksWithFaithfulNoise) {
  for (const TableRow& r : kTableII5) {
    Params clean = Program4(r.WL, r.WD);
    clean.noise = Params::Noise::kOff;
    Params noisy = Program4(r.WL, r.WD);  // RANDU, seed 1975
    const Peaks c = ScanPeaks(clean, 1.5, 0.0, 5.0, 10.0);
    const Peaks n = ScanPeaks(noisy, 1.5, 0.0, 5.0, 10.0);
    ASSERT_GT(n.WRVmax, 0.0);
    EXPECT_LE(n.WRVmax, 6.0 * 0.01137);
    const double e = r.WD * hw::kPiCoded / 180.0, WF = 0.1137;
    const double amp[3] = {std::abs(WF * std::cos(e)), std::abs(WF * std::sin(e)),
                           std::abs(WF * std::sin(2 * e))};
    const double cp[3] = {c.WX, c.WY, c.WN}, np[3] = {n.WX, n.WY, n.WN};
    const double digest[3] = {r.WX, r.WY, r.WN};
    for (int i = 0; i < 3; ++i) {
      EXPECT_LE(std::abs(np[i] - cp[i]), n.WRVmax * amp[i] + 1e-9) << "run " << r.run;
      EXPECT_NEAR(np[i] / digest[i], 1.0, 0.05) << "run " << r.run << " comp " << i;
    }
    std::printf(
        "[II-5 run %d noisy] max|WRV|/sd %.2f  |WX| %.4f (%+.2f%%) |WY| %.4f (%+.2f%%)"
        " |WN| %.4f (%+.2f%%)\n",
        r.run, n.WRVmax / 0.01137, n.WX, 100 * (n.WX / c.WX - 1), n.WY, 100 * (n.WY / c.WY - 1), n.WN,
        100 * (n.WN / c.WN - 1));
  }
}

// ---------------------------------------------------------------------------------------
// Noise: held per step, determinism, statistics.
TEST(Noise, HeldAcrossStagesAndRedrawnEachStep) {
  const Params p = Program7();
  hw::State s = hw::MakeState(p);
  hw::Randu ref(1975u);
  for (int k = 0; k < 50; ++k) {
    const double T = k * 0.04;
    hw::BeginStep(p, s, T);
    const double expect = hw::Gauss(ref, 0.0, 0.05685 / 10.0);
    EXPECT_DOUBLE_EQ(s.WRV, expect);
    // RK4 stages T, T+h/2, T+h/2, T+h all see the same WRV.
    for (double t : {T, T + 0.02, T + 0.02, T + 0.04}) EXPECT_EQ(hw::Evaluate(p, s, t, 1.5, 0.0).WRV, expect);
    hw::EndStep(p, s, 0.04, hw::EncounterFrequency(p, 1.5, 0.0));
  }
  EXPECT_EQ(s.draws, 50u);
}

namespace {
std::vector<hw::Components> RunSequence(const Params& p, int steps) {
  hw::State s = hw::MakeState(p);
  std::vector<hw::Components> out;
  for (int k = 0; k < steps; ++k) {
    const double T = k * 0.04;
    hw::BeginStep(p, s, T);
    out.push_back(hw::Evaluate(p, s, T + 0.02, 1.5, 3.0 * std::sin(T)));
    hw::EndStep(p, s, 0.04, hw::EncounterFrequency(p, 1.5, 3.0 * std::sin(T + 0.04)));
  }
  return out;
}
}  // namespace

TEST(Noise, SameSeedIdenticalDifferentSeedDiffers) {
  for (auto noise : {Params::Noise::kRanduFaithful, Params::Noise::kMt19937}) {
    for (auto phase : {Params::Phase::kFaithful, Params::Phase::kIntegrated}) {
      Params p = Program7();
      p.noise = noise;
      p.phase = phase;
      const auto a = RunSequence(p, 1000), b = RunSequence(p, 1000);
      for (size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].WRV, b[i].WRV);
        ASSERT_EQ(a[i].WX, b[i].WX);
        ASSERT_EQ(a[i].WY, b[i].WY);
        ASSERT_EQ(a[i].WN, b[i].WN);
      }
      p.seed = 1977;  // odd, valid for RANDU too
      const auto c = RunSequence(p, 1000);
      int differ = 0;
      for (size_t i = 0; i < a.size(); ++i) differ += (a[i].WRV != c[i].WRV);
      EXPECT_GT(differ, 990);
    }
  }
}

TEST(Noise, Mt19937MeanZeroSdWfmaOverTen) {
  Params p = Program7();
  p.noise = Params::Noise::kMt19937;
  hw::State s = hw::MakeState(p);
  const int N = 200000;
  const double sd = p.WFMA / 10.0;
  double m = 0, m2 = 0;
  for (int k = 0; k < N; ++k) {
    hw::BeginStep(p, s, k * 0.04);
    m += s.WRV;
    m2 += s.WRV * s.WRV;
  }
  m /= N;
  const double sdev = std::sqrt(m2 / N - m * m);
  EXPECT_LT(std::abs(m), 4.0 * sd / std::sqrt(N));
  EXPECT_NEAR(sdev / sd, 1.0, 0.01);
  std::printf("[mt19937] mean %.3e (se %.1e), sd/(WFMA/10) %.5f\n", m, sd / std::sqrt(N), sdev / sd);
}

TEST(Noise, OffGivesDeterministicHarmonicsOnly) {
  Params p = Program7();
  p.noise = Params::Noise::kOff;
  p.seed = 2;  // even seed is fine when RANDU is not used
  hw::State s = hw::MakeState(p);
  for (int k = 0; k < 200; ++k) {
    hw::BeginStep(p, s, k * 0.04);
    const hw::Components c = hw::Evaluate(p, s, k * 0.04, 1.5, 0.0);
    ASSERT_EQ(c.WRV, 0.0);
    ASSERT_EQ(c.WX, c.WXF);
    ASSERT_EQ(c.WY, c.WYF);
    ASSERT_EQ(c.WN, c.WNF);
  }
}

// ---------------------------------------------------------------------------------------
// Phase: faithful WE = WEF*T vs integrated.
TEST(Phase, IntegratedEqualsFaithfulForConstantWef) {
  Params pf = Program7(), pi = Program7();
  pf.noise = pi.noise = Params::Noise::kOff;
  pi.phase = Params::Phase::kIntegrated;
  hw::State sf = hw::MakeState(pf), si = hw::MakeState(pi);
  for (int k = 0; k < 1500; ++k) {
    const double T = k * 0.04;
    hw::BeginStep(pf, sf, T);
    hw::BeginStep(pi, si, T);
    for (double t : {T, T + 0.02, T + 0.04}) {
      const auto a = hw::Evaluate(pf, sf, t, 1.5, 0.0), b = hw::Evaluate(pi, si, t, 1.5, 0.0);
      ASSERT_NEAR(b.WE, a.WE, 1e-9 * (1.0 + a.WE));
      ASSERT_NEAR(b.WX, a.WX, 1e-10);
    }
    const double wef = hw::EncounterFrequency(pi, 1.5, 0.0);
    hw::EndStep(pf, sf, 0.04, wef);
    hw::EndStep(pi, si, 0.04, wef);
  }
}

// CDOT2 = 1 + 0.05 T (a steady acceleration), head seas. The exact phase is
// 2 pi/WL ((1 + WV) T + 0.025 T^2); the trapezoid is exact for a linear WEF. The faithful
// WE = WEF*T has instantaneous frequency WEF + T dWEF/dT (the chirp artefact).
TEST(Phase, ChirpArtefactOfFaithfulPhase) {
  Params pf = Program7(), pi = Program7();
  pf.WD_deg = pi.WD_deg = 0.0;
  pf.noise = pi.noise = Params::Noise::kOff;
  pi.phase = Params::Phase::kIntegrated;
  const double WV = 5.0 / 15.0, k2pi = 2.0 * hw::kPiCoded;
  auto cdot2 = [](double T) { return 1.0 + 0.05 * T; };
  hw::State sf = hw::MakeState(pf), si = hw::MakeState(pi), su = hw::MakeState(pi);
  // Prime WEF at T0 (EndStep with dT = 0); `su` is left unprimed: its first step uses a
  // rectangle rule, a one-off phase error <= 0.5*dT^2*|dWEF/dT| = 2.5e-4 rad here.
  hw::EndStep(pi, si, 0.0, hw::EncounterFrequency(pi, cdot2(0.0), 0.0));
  const double unprimed_bound = 0.5 * 0.04 * 0.04 * k2pi * 0.05 / pi.WL;
  for (int k = 0; k < 250; ++k) {  // to T = 10
    const double T = k * 0.04;
    hw::BeginStep(pf, sf, T);
    hw::BeginStep(pi, si, T);
    hw::BeginStep(pi, su, T);
    for (double t : {T, T + 0.02, T + 0.04}) {
      ASSERT_LE(std::abs(hw::Evaluate(pi, su, t, cdot2(t), 0.0).WE -
                         k2pi / pf.WL * ((1.0 + WV) * t + 0.025 * t * t)),
                unprimed_bound + 1e-9);
      const double exact = k2pi / pf.WL * ((1.0 + WV) * t + 0.025 * t * t);
      ASSERT_NEAR(hw::Evaluate(pi, si, t, cdot2(t), 0.0).WE, exact, 1e-9);
      ASSERT_NEAR(hw::Evaluate(pf, sf, t, cdot2(t), 0.0).WE, k2pi / pf.WL * ((1.0 + WV) * t + 0.05 * t * t),
                  1e-9);
    }
    hw::EndStep(pf, sf, 0.04, hw::EncounterFrequency(pf, cdot2(T + 0.04), 0.0));
    hw::EndStep(pi, si, 0.04, hw::EncounterFrequency(pi, cdot2(T + 0.04), 0.0));
    hw::EndStep(pi, su, 0.04, hw::EncounterFrequency(pi, cdot2(T + 0.04), 0.0));
  }
  // Instantaneous frequency at T = 8 by a central difference inside a step.
  const double T = 8.0, h = 1e-4, wef = hw::EncounterFrequency(pf, cdot2(T), 0.0);
  hw::State s = hw::MakeState(pf);
  const double ff =
      (hw::Evaluate(pf, s, T + h, cdot2(T + h), 0.0).WE - hw::Evaluate(pf, s, T - h, cdot2(T - h), 0.0).WE) /
      (2 * h);
  EXPECT_NEAR(ff - wef, T * k2pi * 0.05 / pf.WL, 1e-6);  // +2.513 rad/T spurious
}

TEST(Phase, IntegratedRequiresEndStep) {
  Params p = Program7();
  p.phase = Params::Phase::kIntegrated;
  hw::State s = hw::MakeState(p);
  hw::BeginStep(p, s, 0.0);
  EXPECT_THROW(hw::BeginStep(p, s, 0.04), std::logic_error);
  hw::EndStep(p, s, 0.04, 11.0);
  EXPECT_NO_THROW(hw::BeginStep(p, s, 0.04));
}

// ---------------------------------------------------------------------------------------
// Direction convention: EWD = WD - YAWDP2, WD = direction the waves come FROM.
TEST(Direction, HeadFollowingBeamAndUnwrappedYaw) {
  Params p = Program7();
  p.noise = Params::Noise::kOff;
  hw::State s = hw::MakeState(p);
  const double WV = 5.0 / 15.0, T = 10.0;
  p.WD_deg = 15.0;  // waves from 015, ship heading 015: head seas
  auto c = hw::Evaluate(p, s, T, 1.5, 15.0);
  EXPECT_EQ(c.EWD, 0.0);
  EXPECT_EQ(c.WFX, p.WFMA);
  EXPECT_EQ(c.WFY, 0.0);
  EXPECT_EQ(c.WFN, 0.0);
  EXPECT_NEAR(c.WEF, 2 * hw::kPiCoded * (1.5 + WV) / p.WL, 1e-12);  // (U + c)/lambda
  c = hw::Evaluate(p, s, T, 1.5, 15.0 + 180.0);                     // following seas
  EXPECT_NEAR(c.WFX, -p.WFMA, 1e-12);
  EXPECT_NEAR(c.WEF, 2 * hw::kPiCoded * (1.5 - WV) / p.WL, 1e-6);  // (U - c)/lambda
  // Waves on the starboard bow (EWD = +30 deg): WFY > 0 pushes to starboard through
  // KA1 = +0.0027; WFN > 0 with KB1 = -0.00126 turns the bow to port (as coded).
  p.WD_deg = 30.0;
  c = hw::Evaluate(p, s, T, 1.5, 0.0);
  EXPECT_GT(c.WFY, 0.0);
  EXPECT_GT(c.WFN, 0.0);
  // Unwrapped yaw (YAWDP2 = DEGRAD(0,1,...)): one extra turn changes nothing beyond the
  // 3.1415926 vs pi rounding (sin(2*3.1415926) = 1.1e-7, times WF).
  const auto w1 = hw::Evaluate(p, s, T, 1.5, 10.0), w2 = hw::Evaluate(p, s, T, 1.5, 370.0);
  EXPECT_NEAR(w1.WX, w2.WX, 1e-7);
  EXPECT_NEAR(w1.WY, w2.WY, 1e-7);
  EXPECT_NEAR(w1.WN, w2.WN, 1e-7);
  EXPECT_NEAR(w1.WEF, w2.WEF, 1e-6);
}

// ---------------------------------------------------------------------------------------
TEST(Coupling, RudderPathChannels) {
  const Params p = Program7();
  hw::State s = hw::MakeState(p);
  hw::BeginStep(p, s, 0.0);
  const auto c = hw::Evaluate(p, s, 7.3, 1.5, -2.0);
  const hw::Coupling cpl;  // default: rudder path, KS2 = -1
  EXPECT_EQ(cpl.surge, hw::Coupling::kRudderPath);
  const auto in = hw::ApplyCoupling(cpl, c);
  EXPECT_EQ(in.wy_rad, c.WY);
  EXPECT_EQ(in.wn_rad, c.WN);
  EXPECT_EQ(in.wx_rad, c.WX);
  EXPECT_EQ(in.speed_offset, 0.0);
  hw::Coupling after;
  after.surge = hw::Coupling::kAfterSpeedIntegrator;
  after.KS2 = -0.5;
  const auto in2 = hw::ApplyCoupling(after, c);
  EXPECT_EQ(in2.wy_rad, c.WY);
  EXPECT_EQ(in2.wn_rad, c.WN);
  EXPECT_EQ(in2.wx_rad, 0.0);
  EXPECT_EQ(in2.speed_offset, -0.5 * c.WX);
}

TEST(Params, ValidationAndNames) {
  EXPECT_THROW(hw::Validate(Params{}), std::invalid_argument);  // WL, WD_deg, WFMA unset
  Params p = Program7();
  EXPECT_NO_THROW(hw::Validate(p));
  p.seed = 1976;  // even: invalid for RANDU
  EXPECT_THROW(hw::MakeState(p), std::invalid_argument);
  p.noise = Params::Noise::kMt19937;
  EXPECT_NO_THROW(hw::MakeState(p));
  p = Program7();
  p.WL = 0.0;
  EXPECT_THROW(hw::Validate(p), std::invalid_argument);
  p = Program7();
  p.WFMA = 0.0;  // calm sea, as P#10 suggests (seed line 7543)
  EXPECT_NO_THROW(hw::Validate(p));
  hw::State s = hw::MakeState(p);
  hw::BeginStep(p, s, 0.0);
  EXPECT_EQ(hw::Evaluate(p, s, 20.0, 1.5, 0.0).WX, 0.0);

  EXPECT_EQ(hw::ParseNoise("randu"), Params::Noise::kRanduFaithful);
  EXPECT_EQ(hw::ParseNoise("mt19937"), Params::Noise::kMt19937);
  EXPECT_EQ(hw::ParseNoise("off"), Params::Noise::kOff);
  EXPECT_EQ(hw::ParsePhase("faithful"), Params::Phase::kFaithful);
  EXPECT_EQ(hw::ParsePhase("integrated"), Params::Phase::kIntegrated);
  EXPECT_EQ(hw::ParseSurgeCoupling("rudder_path"), hw::Coupling::kRudderPath);
  EXPECT_EQ(hw::ParseSurgeCoupling("after_speed_integrator"), hw::Coupling::kAfterSpeedIntegrator);
  try {
    hw::ParseNoise("gauss");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("randu, mt19937, off"), std::string::npos);
  }
  EXPECT_THROW(hw::ParsePhase("chirp"), std::invalid_argument);
  EXPECT_THROW(hw::ParseSurgeCoupling("x"), std::invalid_argument);
}
