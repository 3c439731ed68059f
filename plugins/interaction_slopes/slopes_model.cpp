// SLOPES kernel: table loading, the legacy listing (seed lines 5015-5064) and the
// repaired bilinear mode (digest dynamics-and-environment.md 5.3). See README.md for
// every decision on a reconstructed or ambiguous point (S1..S15).
#include "slopes_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace helmsman {
namespace slopes {
namespace {

// CSV reading: helmsman/csv.hpp (CsvTable; errors FILE:LINE: COLUMN: what; allowed).
using helmsman::CsvRow;
using helmsman::CsvTable;

[[noreturn]] void Fail(const std::string& path, int line, const std::string& column, const std::string& what,
                       const std::string& allowed) {
  CsvTable::Fail(path, line, column, what, allowed);
}

// Coded grid values X(I) = -1.1 + 0.1(I-1), Y(J) = 0.10 + 0.02(J-1) (they also label
// the CSV columns). Written as integer / power of ten so every node is the double
// nearest its decimal value (X(12) = 0 exactly) whatever the FMA contraction.
double CodedX(int I) { return (I - 12) / 10.0; }
double CodedY(int J) { return (8 + 2 * J) / 100.0; }

std::string YColumnName(int J) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "J%02d_Y%.2f", J, CodedY(J));
  return buf;
}

// Reads one 23 x 16 SLOPES table (Z or W), units of 1e-5.
std::vector<std::vector<double>> ReadTable(const std::string& path) {
  const CsvTable f = CsvTable::Read(path);
  const std::string layout = "the header must be I,X_norm,J01_Y0.10,...,J16_Y0.40 (23 rows x 16 DY columns)";
  // Exactly the 2 + 16 expected columns, in any order.
  for (const auto& name : f.header) {
    bool known = name == "I" || name == "X_norm";
    for (int J = 1; J <= kNumY && !known; ++J) known = name == YColumnName(J);
    if (!known) Fail(path, f.header_line, name.empty() ? "(empty name)" : name, "unexpected column", layout);
  }
  const std::size_t cI = f.Column("I", layout);
  const std::size_t cX = f.Column("X_norm", layout);
  std::vector<std::size_t> cJ;
  for (int J = 1; J <= kNumY; ++J) cJ.push_back(f.Column(YColumnName(J), layout));
  if (f.header.size() != 2 + kNumY)
    Fail(path, f.header_line, "header",
         std::to_string(f.header.size() - 2) + " DY columns (a column is repeated)",
         "exactly 16 DY columns J01..J16 are allowed");

  std::vector<std::vector<double>> T;
  for (const CsvRow& row : f.rows) {
    const int I = static_cast<int>(T.size()) + 1;
    if (I > kNumX)
      Fail(path, row.line, "I", "more than 23 data rows", "a SLOPES table has exactly 23 rows (I = 1..23)");
    const int got = f.Integer(row, cI, -1000000, 1000000);
    if (got != I)
      Fail(path, row.line, "I", "row index " + std::to_string(got) + " out of order",
           "rows must be I = 1..23 in order; expected " + std::to_string(I));
    const double xn = f.Number(row, cX);
    if (std::fabs(xn - CodedX(I)) > 1e-6) {
      std::ostringstream want;
      want << "X_norm must be -1.1 + 0.1(I-1) = " << CodedX(I) << " for I = " << I;
      Fail(path, row.line, "X_norm", "'" + row.fields[cX] + "' does not match the grid", want.str());
    }
    std::vector<double> r;
    for (std::size_t c : cJ) r.push_back(f.Number(row, c));
    T.push_back(std::move(r));
  }
  if (static_cast<int>(T.size()) != kNumX)
    Fail(path, f.rows.empty() ? f.header_line : f.rows.back().line, "I",
         "only " + std::to_string(T.size()) + " data rows", "a SLOPES table has exactly 23 rows (I = 1..23)");
  return T;
}

// ---------------------------------------------------------------------------------
// IBM System/360 short hexadecimal floating point (the thesis machine: IBM 360/67,
// "single precision 7 digit", seed line 5747). Value = sign * frac * 2^-24 * 16^exp,
// frac a 24-bit integer with a non-zero leading hex digit (6 hex digits).
// Arithmetic truncates (Principles of Operation: AE keeps one guard digit, DE truncates).
// ---------------------------------------------------------------------------------
struct IbmShort {
  bool neg = false;
  std::int64_t frac = 0;  // 0 or in [0x100000, 0xFFFFFF]
  int exp = 0;
};

double ToDouble(const IbmShort& a) {
  const double v = std::ldexp(static_cast<double>(a.frac), 4 * a.exp - 24);
  return a.neg ? -v : v;
}

// Store a value in a REAL*4 variable: truncation of the magnitude to 6 hex digits.
IbmShort FromDouble(double x) {
  IbmShort r;
  if (x == 0) return r;
  r.neg = x < 0;
  int bexp = 0;
  std::frexp(std::fabs(x), &bexp);                        // |x| in [2^(bexp-1), 2^bexp)
  r.exp = (bexp >= 0) ? (bexp + 3) / 4 : -((-bexp) / 4);  // ceil(bexp / 4)
  r.frac = static_cast<std::int64_t>(std::floor(std::ldexp(std::fabs(x), 24 - 4 * r.exp)));
  return r;
}

// AE/SE: align to the larger exponent keeping one guard hex digit, add, normalize,
// truncate to 6 digits.
IbmShort Add(IbmShort a, IbmShort b) {
  if (a.frac == 0) return b;
  if (b.frac == 0) return a;
  if (a.exp < b.exp) std::swap(a, b);
  const int shift = a.exp - b.exp;      // hex digits
  const std::int64_t A7 = a.frac << 4;  // 7 digits: 6 + guard
  const std::int64_t B7 = shift > 7 ? 0 : ((b.frac << 4) >> (4 * shift));
  std::int64_t S = (a.neg ? -A7 : A7) + (b.neg ? -B7 : B7);
  IbmShort r;
  if (S == 0) return r;
  r.neg = S < 0;
  std::int64_t M = S < 0 ? -S : S;
  int e = a.exp;
  if (M >= (std::int64_t{1} << 28)) {  // carry out of the 7-digit field
    M >>= 4;
    ++e;
  }
  while (M < (std::int64_t{1} << 24)) {  // leading digit zero: normalize left
    M <<= 4;
    --e;
  }
  r.frac = M >> 4;  // drop the guard digit (truncation)
  r.exp = e;
  return r;
}

IbmShort Negate(IbmShort a) {
  a.neg = !a.neg;
  return a;
}

// DE: truncated 6-digit quotient.
IbmShort Div(const IbmShort& a, const IbmShort& b) {
  if (b.frac == 0) throw std::logic_error("slopes: IBM short division by zero");
  IbmShort r;
  if (a.frac == 0) return r;
  r.neg = a.neg != b.neg;
  if (a.frac < b.frac) {
    r.frac = (a.frac << 24) / b.frac;
    r.exp = a.exp - b.exp;
  } else {
    r.frac = (a.frac << 20) / b.frac;
    r.exp = a.exp - b.exp + 1;
  }
  return r;
}

// ---------------------------------------------------------------------------------
// Table access
// ---------------------------------------------------------------------------------

// Z(i,j) with Fortran column-major aliasing for the one out-of-bounds access of the
// listing: Z(24,J) (K+1 when I = 1) is the storage cell of Z(1,J+1) (decision S7).
double LegacyAt(const std::vector<std::vector<double>>& T, int i, int j) {
  const int linear = (i - 1) + kNumX * (j - 1);
  const int ii = linear % kNumX, jj = linear / kNumX;
  if (i < 1 || j < 1 || jj >= kNumY) throw std::logic_error("slopes: table access outside the Z/W storage");
  return T[ii][jj];
}

// Position p = (v - v0)/step -> cell index in [0, n-2] and weight in [0, 1].
void Locate(double v, double v0, double step, int n, int& i, double& t) {
  const double p = (v - v0) / step;
  i = static_cast<int>(std::floor(p));
  i = std::clamp(i, 0, n - 2);
  t = std::clamp(p - i, 0.0, 1.0);
}

double BilinearAt(const Table& tb, const std::vector<std::vector<double>>& T, double x, double y) {
  int i = 0, j = 0;
  double tx = 0, ty = 0;
  Locate(x, tb.x.front(), tb.x_step, kNumX, i, tx);
  Locate(y, tb.y.front(), tb.y_step, kNumY, j, ty);
  return (1 - tx) * (1 - ty) * T[i][j] + tx * (1 - ty) * T[i + 1][j] + (1 - tx) * ty * T[i][j + 1] +
         tx * ty * T[i + 1][j + 1];
}

Forces EvaluateLegacy(const Table& tb, double DX, double DY, FixArithmetic fix) {
  Forces f;
  // Seed lines 5015-5016: outside the data, all four outputs are 0 (label 1).
  if (std::fabs(DY) >= tb.dy_cutoff) return f;
  if (std::fabs(DX) > tb.dx_cutoff) return f;
  // Seed lines 5017-5021 (I line reconstructed, decision S1) and the clamps.
  const LegacyIndex c = LegacyCell(tb, DX, DY, fix);
  const int I = c.I, J = c.J;
  const int K = 24 - I;  // seed line 5022: mirror index, X(K) = -X(I)
  const auto& Z = tb.Z;
  const auto& W = tb.W;
  const double DELX = DX - tb.x[I - 1];             // seed line 5023 (not divided by 0.1)
  const double DELY = std::fabs(DY) - tb.y[J - 1];  // seed line 5024 (not divided by 0.02)
  const double DELK = -DX - tb.x[K - 1];            // seed line 5025, minus restored (S2)
  if (I == 23 || J == 16) {                         // seed line 5026 -> label 2
    f.YY1 = LegacyAt(Z, I, J) * 1e-5;               // seed lines 5042-5045
    f.YY2 = -LegacyAt(Z, K, J) * 1e-5;
    f.YN1 = LegacyAt(W, I, J) * 1e-5;
    f.YN2 = -LegacyAt(W, K, J) * 1e-5;
  } else {
    // Seed lines 5027-5030 (parenthesization and the I/K typo of 5029 repaired, S3/S4).
    const double DYD1 = DELX * (LegacyAt(Z, I + 1, J) - LegacyAt(Z, I, J)) +
                        DELY * (LegacyAt(Z, I, J + 1) - LegacyAt(Z, I, J));
    const double DYD2 = DELK * (LegacyAt(Z, K + 1, J) - LegacyAt(Z, K, J)) +
                        DELY * (LegacyAt(Z, K, J + 1) - LegacyAt(Z, K, J));
    const double DYND1 = DELX * (LegacyAt(W, I + 1, J) - LegacyAt(W, I, J)) +
                         DELY * (LegacyAt(W, I, J + 1) - LegacyAt(W, I, J));
    const double DYND2 = DELK * (LegacyAt(W, K + 1, J) - LegacyAt(W, K, J)) +
                         DELY * (LegacyAt(W, K, J + 1) - LegacyAt(W, K, J));
    f.YY1 = (LegacyAt(Z, I, J) + DYD1) * 1e-5;  // seed lines 5031-5034
    f.YY2 = -(LegacyAt(Z, K, J) + DYD2) * 1e-5;
    f.YN1 = (LegacyAt(W, I, J) + DYND1) * 1e-5;
    f.YN2 = -(LegacyAt(W, K, J) + DYND2) * 1e-5;
  }
  if (DY < 0) {  // seed lines 5035/5046 -> label 3 (garbled, seed 5058-5063; S6)
    f.YY1 = -f.YY1;
    f.YY2 = -f.YY2;
    f.YN1 = -f.YN1;
    f.YN2 = -f.YN2;
  }
  return f;
}

Forces EvaluateBilinear(const Table& tb, double ADX, double ADY) {
  Forces f;
  if (std::fabs(ADY) >= tb.dy_cutoff) return f;  // same cut-offs as the listing
  if (std::fabs(ADX) > tb.dx_cutoff) return f;
  const double s = ADY < 0 ? -1.0 : 1.0;  // as the listing: flip only for DY < 0
  const double y = std::clamp(std::fabs(ADY), tb.y.front(), tb.y.back());
  const double xa = std::clamp(ADX, tb.x.front(), tb.x.back());   // ship A: partner +ADX
  const double xb = std::clamp(-ADX, tb.x.front(), tb.x.back());  // ship B: partner -ADX
  f.YY1 = s * BilinearAt(tb, tb.Z, xa, y) * 1e-5;
  f.YY2 = -s * BilinearAt(tb, tb.Z, xb, y) * 1e-5;
  f.YN1 = s * BilinearAt(tb, tb.W, xa, y) * 1e-5;
  f.YN2 = -s * BilinearAt(tb, tb.W, xb, y) * 1e-5;
  return f;
}

}  // namespace

int FixQuotient(double x, double x0, double step, FixArithmetic fix) {
  if (fix == FixArithmetic::kIbm360) {
    const IbmShort a = Add(FromDouble(x), Negate(FromDouble(x0)));
    return static_cast<int>(std::trunc(ToDouble(Div(a, FromDouble(step)))));
  }
  // IEEE binary32; volatile keeps every intermediate in single precision.
  volatile float xs = static_cast<float>(x);
  volatile float x0s = static_cast<float>(x0);
  volatile float ss = static_cast<float>(step);
  volatile float a = xs - x0s;
  volatile float q = a / ss;
  return static_cast<int>(std::trunc(static_cast<float>(q)));
}

LegacyIndex LegacyCell(const Table& tb, double DX, double DY, FixArithmetic fix) {
  // I = FIX((DX+1.1)/.1)+1 (reconstructed, S1); J = FIX((ABS(DY)-.1)/.02)+1 (seed 5017).
  // For the coded grid x0 = -1.1, x_step = .1, y0 = .1, y_step = .02: the listing's
  // constants. For the physical grid the same form with x0 = -550/L, 50/L, 50/L, 10/L.
  LegacyIndex c;
  c.I = FixQuotient(DX, tb.x.front(), tb.x_step, fix) + 1;
  c.J = FixQuotient(std::fabs(DY), tb.y.front(), tb.y_step, fix) + 1;
  if (c.J < 1) c.J = 1;  // seed lines 5018-5021
  if (c.I < 1) c.I = 1;
  if (c.I > kNumX) c.I = kNumX;
  if (c.J > kNumY) c.J = kNumY;
  return c;
}

Table LoadTables(const std::string& y_csv, const std::string& n_csv, Grid grid, double length_ft) {
  if (!(std::isfinite(length_ft) && length_ft > 0))
    throw std::invalid_argument("slopes: length_ft must be a positive number of feet");
  Table t;
  t.Z = ReadTable(y_csv);
  t.W = ReadTable(n_csv);
  t.grid = grid;
  t.length_ft = length_ft;
  if (grid == Grid::kCoded) {
    for (int I = 1; I <= kNumX; ++I) t.x.push_back(CodedX(I));
    for (int J = 1; J <= kNumY; ++J) t.y.push_back(CodedY(J));
    t.x_step = 0.1;
    t.y_step = 0.02;
    t.dy_cutoff = 0.4734;  // seed line 5015
    t.dx_cutoff = 1.15;    // seed line 5016
  } else {
    for (int I = 1; I <= kNumX; ++I) t.x.push_back((-550.0 + 50.0 * (I - 1)) / length_ft);
    for (int J = 1; J <= kNumY; ++J) t.y.push_back((50.0 + 10.0 * (J - 1)) / length_ft);
    t.x_step = 50.0 / length_ft;
    t.y_step = 10.0 / length_ft;
    // The thesis cut-offs kept in feet (249.9 ft, 607.0 ft): identical to 0.4734 and
    // 1.15 for L = 527.8 ft (decision S10).
    t.dy_cutoff = 0.4734 * kThesisLengthFt / length_ft;
    t.dx_cutoff = 1.15 * kThesisLengthFt / length_ft;
  }
  return t;
}

Forces Evaluate(const Table& table, Interp interp, double ADX, double ADY, FixArithmetic fix) {
  if (interp == Interp::kLegacy) return EvaluateLegacy(table, ADX, ADY, fix);
  return EvaluateBilinear(table, ADX, ADY);
}

std::vector<UncertainCell> LoadUncertainCells(const std::string& csv) {
  const CsvTable f = CsvTable::Read(csv);
  const std::string layout = "required columns: table, I, J, value_used, category";
  const std::size_t cT = f.Column("table", layout);
  const std::size_t cI = f.Column("I", layout);
  const std::size_t cJ = f.Column("J", layout);
  const std::size_t cV = f.Column("value_used", layout);
  const std::size_t cC = f.Column("category", layout);
  std::vector<UncertainCell> out;
  for (const CsvRow& row : f.rows) {
    UncertainCell u;
    const std::string& t = row.fields[cT];
    if (t == "Y_force_Z") {
      u.table = 'Z';
    } else if (t == "N_moment_W") {
      u.table = 'W';
    } else {
      Fail(csv, row.line, "table", "'" + t + "' is not a SLOPES table", "allowed: Y_force_Z, N_moment_W");
    }
    u.I = f.Integer(row, cI, 1, kNumX);
    u.J = f.Integer(row, cJ, 1, kNumY);
    u.value_used = f.Number(row, cV);
    u.category = row.fields[cC];
    out.push_back(u);
  }
  return out;
}

}  // namespace slopes
}  // namespace helmsman
