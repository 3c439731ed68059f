// BOXPLX: M. J. Box's complex method (1965) as in the NPS library routine the thesis uses
// (Uhrin 1976, seed lines 1783-2880; guidance digest section 6.1). Header-only kernel: no
// plugin machinery, so the tests can call it directly. Decisions: README.md.
//
// Variable names follow the listing: V(coordinate, vertex) -> V[vertex][coordinate],
// FUN, CEN, SUM, NT (trials), NPT (permissible trials), NFE/NCE (FE/KE evaluations),
// NTFS ("function almost unchanged" counter), IER.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "helmsman/optim.hpp"
#include "helmsman/random.hpp"

namespace helmsman::box {

// IBM SSP RANDU exactly as listed in BOXPLX (seed lines 2346-2351):
//   IQR = IQR*65539 ; IF (IQR.LT.0) IQR = IQR+2147483647+1 ; RQX = FLOAT(IQR)*.4656613E-9
// i.e. IQR <- 65539*IQR mod 2^31 (32-bit two's-complement wrap). RQX in double precision.
// The generator is helmsman/random.hpp's Lcg65539; BOXPLX's own part is the seed.
class Randu : public random::Lcg65539 {
 public:
  explicit Randu(std::uint32_t iqr) : random::Lcg65539(iqr) {}
  // The starting value from the caller's R (seed lines 2268-2270): R outside (0, 1) is
  // replaced by 1/3; IQR = R*1.E7 (truncated to an integer), made odd by adding 101.
  static std::uint32_t SeedFromR(double R) {
    // R is REAL*4 in the listing: the product is formed in single precision (IEEE here;
    // the IBM 360's truncating hex floats give 6923177 instead of 6923077 for R = 9/13).
    float r = static_cast<float>(R);
    if (!(r > 0.0f && r < 1.0f)) r = 1.0f / 3.0f;
    const float prod = r * 1.0e7f;
    auto iqr = static_cast<std::uint32_t>(prod);
    if (iqr % 2 == 0) iqr += 101;
    return iqr;
  }
};

struct Settings {
  double R = 1.0 / 3.0;  // first random number (outside (0,1): 1/3)
  long NTA = 2000;       // trial limit (<= 0: 2000)
  bool IP = false;       // integer programming: AINT(v+0.5), bounds not shrunk
  double EP = 1.0e-5;    // AMBIGUOUS (value lost): bound shrink and "unchanged" tolerance
  int KV = 5;            // AMBIGUOUS (value lost): every KV'th move over-reflects through the best
  double ALPHA = 1.3;    // over-reflection factor (seed: ALPHA = 1.3)
};

struct Result {
  std::vector<double> XS;  // best point
  double YMN = std::numeric_limits<double>::infinity();
  int IER = 0;  // -1, 0, 1, 2, 3 (BOXPLX); 4 evaluation budget, 5 time budget (Helmsman)
  long NT = 0, NPT = 0, NFE = 0, NCE = 0;
  int restarts = 0;
  std::vector<double> BL, BU;  // the bounds as altered (shrunk by EP)
};

inline std::string IerMeaning(int ier) {
  switch (ier) {
    case -1:
      return "IER=-1: no feasible start, vertex or centroid (dead end)";
    case 0:
      return "IER=0: function almost unchanged for NCT = 6*NV+10 consecutive trials (normal return)";
    case 1:
      return "IER=1: no feasible vertex could be found at a trial";
    case 2:
      return "IER=2: the worst vertex could not be made no-longer-worst";
    case 3:
      return "IER=3: trial limit NTA reached";
    case 4:
      return "IER=4 (Helmsman): evaluation budget reached";
    case 5:
      return "IER=5 (Helmsman): time budget reached";
    default:
      return "IER=" + std::to_string(ier);
  }
}

// Runs BOXPLX on `p` (bounds, start, evaluate, feasible = KE, budget, progress).
// The random initial complex (vertices 2..K) is evaluated as one batch: its construction
// depends only on KE, never on FE, so the path is that of the sequential listing.
inline Result Boxplx(const OptimProblem& p, const Settings& s) {
  ValidateProblem(p, "box_complex");
  EvaluationCounter ec(p);
  const int NV = static_cast<int>(p.start.size());
  const long NTA = s.NTA <= 0 ? 2000 : s.NTA;
  const double EP = s.EP;
  const int KV = s.KV;
  const double ALPHA = s.ALPHA, BETA = ALPHA + 1.0;
  auto KE = [&](const std::vector<double>& x) { return p.feasible && !p.feasible(x) ? 1 : 0; };
  auto AINT = [](double v) { return std::trunc(v + 0.5); };  // AINT(v+.5)
  Result res;
  std::vector<double> BL = p.lower, BU = p.upper;
  const int K = 2 * NV;
  const int NLIM = 5 * NV + 10;
  const int NCT = NLIM + NV;
  const double FKM = K - 1;
  std::vector<std::vector<double>> V(K, std::vector<double>(NV, 0.0));
  std::vector<double> FUN(K, 0.0), CEN(NV), SUM(NV);
  long NT = 0, NPT = 0, NFE = 0, NCE = 0;
  int NTFS = 0, IER = 0;
  std::vector<double> XS = p.start;
  // Start point -> vertex 1; outlying coordinates are moved to the bound (format 49).
  for (int I = 0; I < NV; ++I) {
    double VT = XS[I];
    if (VT < BL[I]) VT = BL[I];
    if (VT > BU[I]) VT = BU[I];
    V[0][I] = VT;
    CEN[I] = VT;
    if (!s.IP) {
      BL[I] = BL[I] + std::max(EP, EP * std::fabs(BL[I]));
      BU[I] = BU[I] - std::max(EP, EP * std::fabs(BU[I]));
    }
    SUM[I] = VT;
  }
  XS = V[0];
  auto finish = [&](double ymn) {
    res.XS = XS;
    res.YMN = ymn;
    res.IER = IER;
    res.NT = NT;
    res.NPT = NPT;
    res.NFE = NFE;
    res.NCE = NCE;
    res.BL = BL;
    res.BU = BU;
    return res;
  };
  NCE = 1;
  if (KE(V[0]) != 0) {  // format 50: IMPLICIT CONSTRAINT VIOLATED AT START. DEAD END.
    IER = -1;
    return finish(std::numeric_limits<double>::infinity());
  }
  NFE = 1;
  Randu rng(Randu::SeedFromR(s.R));
  FUN[0] = ec.Evaluate1(V[0]);
  double YMN = FUN[0];
  auto clampv = [&](double vt, int I) { return std::max(std::min(vt, BU[I]), BL[I]); };
  auto FBV = [&]() {  // index of the minimum FUN, first on ties
    int M = 0;
    for (int I = 1; I < K; ++I)
      if (FUN[I] < FUN[M]) M = I;
    return M;
  };
  auto over_budget = [&]() {
    if (ec.BudgetExhausted()) return 4;
    if (p.budget.max_time_s > 0 && ec.ElapsedSeconds() > p.budget.max_time_s) return 5;
    return 0;
  };

  for (;;) {  // label 6: (re)start
    double FI = 1;
    double FUNOLD = FUN[0];
    bool dead = false;
    std::vector<std::vector<double>> batch;
    for (int I = 1; I < K && !dead; ++I) {
      FI = FI + 1;
      int LIMIT = 0;
      for (;;) {  // label 7
        LIMIT = LIMIT + 1;
        if (LIMIT >= NLIM) {  // "end calculation if feasible centroid cannot be found"
          dead = true;
          break;
        }
        for (int J = 0; J < NV; ++J) {
          const double RQX = rng.Next();
          V[I][J] = BL[J] + RQX * (BU[J] - BL[J]);
          if (s.IP) V[I][J] = AINT(V[I][J]);
        }
        bool ok = false;
        for (int L = 1; L <= NLIM; ++L) {  // implicit constraints: halve toward the centroid
          NCE = NCE + 1;
          if (KE(V[I]) == 0) {
            ok = true;
            break;
          }
          for (int J = 0; J < NV; ++J) {
            V[I][J] = 0.5 * (V[I][J] + CEN[J]);
            if (s.IP) V[I][J] = AINT(V[I][J]);
          }
        }
        if (!ok) {  // 11: format 51; 12: IER = -1
          dead = true;
          break;
        }
        // 13: centroid of vertices 1..I (faithful: SUM keeps a vertex rejected below)
        for (int J = 0; J < NV; ++J) {
          SUM[J] = SUM[J] + V[I][J];
          CEN[J] = SUM[J] / FI;
        }
        NCE = NCE + 1;
        if (KE(CEN) != 0) continue;  // GO TO 7
        NFE = NFE + 1;
        batch.push_back(V[I]);  // FUN(I) = FE(V(1,I)), evaluated below as one batch
        break;
      }
    }
    if (dead) {
      IER = -1;
      return finish(YMN);  // GO TO 48 (format 56 prints FUN(M))
    }
    {
      std::vector<double> f;
      ec.Evaluate(batch, f);
      for (int I = 1; I < K; ++I) FUN[I] = f[I - 1];
    }
    int J = 0;  // worst vertex, first on ties
    for (int I = 1; I < K; ++I)
      if (FUN[I] > FUN[J]) J = I;
    bool stop = false;
    while (!stop) {             // label 17
      int JN = J == 0 ? 1 : 0;  // next-to-worst, first on ties
      for (int I = 0; I < K; ++I)
        if (I != J && FUN[I] > FUN[JN]) JN = I;
      int LIMIT = 1;
      for (int I = 0; I < NV; ++I) {  // centroid of the other K-1 and over-reflect
        double VT = V[J][I];
        SUM[I] = SUM[I] - VT;
        CEN[I] = SUM[I] / FKM;
        VT = BETA * CEN[I] - ALPHA * VT;
        if (s.IP) VT = AINT(VT);
        V[J][I] = clampv(VT, I);
      }
      NT = NT + 1;
      ec.SetTrials(NT);
      for (;;) {  // label 20
        bool feasible = false;
        for (int N = 1; N <= NLIM; ++N) {
          NCE = NCE + 1;
          if (KE(V[J]) == 0) {
            feasible = true;
            break;
          }
          if (N % KV == 0) {  // through the best vertex
            const int M = FBV();
            for (int I = 0; I < NV; ++I) {
              double VT = BETA * V[M][I] - ALPHA * V[J][I];
              if (s.IP) VT = AINT(VT);
              V[J][I] = clampv(VT, I);
            }
          } else {  // toward the centroid
            for (int I = 0; I < NV; ++I) {
              V[J][I] = 0.5 * (CEN[I] + V[J][I]);
              if (s.IP) V[J][I] = AINT(V[J][I]);
            }
          }
          NT = NT + 1;  // 24
        }
        if (!feasible) {  // IER = 1, format 52
          IER = 1;
          stop = true;
          break;
        }
        NFE = NFE + 1;  // 26
        const double FUNTRY = ec.Evaluate1(V[J]);
        const double AFO = std::fabs(FUNTRY - FUNOLD);
        const double AMX = std::max(std::fabs(EP * FUNOLD), EP);
        if (AFO > AMX) {
          NTFS = 0;  // 27
        } else {
          NTFS = NTFS + 1;
          if (NTFS >= NCT) {  // format 53: function almost unchanged (normal return)
            IER = 0;
            stop = true;
            break;
          }
        }
        if (FUNTRY < FUN[JN]) {  // 34: no longer worst
          FUN[J] = FUNTRY;
          FUNOLD = FUNTRY;
          NPT = NPT + 1;
          if (NPT % 100 == 0) {  // anti-creep: recompute the sums
            for (int I = 0; I < NV; ++I) {
              SUM[I] = 0;
              for (int L = 0; L < K; ++L) SUM[I] += V[L][I];
            }
          } else {
            for (int I = 0; I < NV; ++I) SUM[I] = SUM[I] + V[J][I];
          }
          if (NT >= NTA) {
            IER = 3;  // 41: format 54
            stop = true;
          } else if (const int b = over_budget()) {
            IER = b;
            stop = true;
          } else {
            J = JN;  // the old next-to-worst is now the worst
          }
          break;
        }
        LIMIT = LIMIT + 1;  // still worst
        if (LIMIT % KV == 0) {
          const int M = FBV();
          for (int I = 0; I < NV; ++I) {
            double VT = BETA * V[M][I] - ALPHA * V[J][I];
            if (s.IP) VT = AINT(VT);
            V[J][I] = clampv(VT, I);
          }
        } else {  // 30/31: halfway to the centroid
          for (int I = 0; I < NV; ++I) {
            V[J][I] = 0.5 * (CEN[I] + V[J][I]);
            if (s.IP) V[J][I] = AINT(V[J][I]);
          }
        }
        if (LIMIT >= NLIM) {  // 32: IER = 2, format 52
          IER = 2;
          stop = true;
          break;
        }
        NT = NT + 1;  // 33
        ec.SetTrials(NT);
        if (const int b = over_budget()) {  // Helmsman budgets, checked once per trial
          IER = b;
          stop = true;
          break;
        }
      }
    }
    // 42
    const int M = FBV();
    bool restart = false;
    if (IER >= 3) {
      restart = false;
    } else if (FUN[M] >= YMN || std::fabs(FUN[M] - YMN) <= std::max(EP, EP * YMN)) {
      // 47: no significant improvement since the last (re)start: return
      return finish(YMN);
    } else {
      restart = true;
    }
    // 44
    YMN = FUN[M];
    FUN[0] = FUN[M];
    const std::vector<double> best = V[M];
    for (int I = 0; I < NV; ++I) {
      CEN[I] = best[I];
      SUM[I] = best[I];
      V[0][I] = best[I];
    }
    XS = best;
    if (!restart) return finish(YMN);
    ++res.restarts;
  }
}

}  // namespace helmsman::box
