// SLOPES: ship-ship interaction forces by table look-up (Uhrin 1976, Appendix A,
// subroutine SLOPES, seed lines 4164-5064; algorithm seed lines 5015-5064).
//
// Physics kernel independent of the framework library: it includes only the header-only
// helmsman/csv.hpp (its DataError is a CsvError, a ConfigError) and links nothing of the
// core; the plugin wrapper adds the scenario context to DataError messages and reads the
// YAML parameters (grid, interpolation, apply_to, length_ft; see README.md).
//
// Conventions (README.md, "Frames and signs"):
//  * ADX, ADY: position of ship B (control, index 2) relative to ship A (reference,
//    index 1), resolved in ship A's heading axes (see trans.hpp), in ship lengths L.
//    ADX > 0 when B is ahead of A, ADY > 0 when B is on A's starboard side.
//  * Table Z(I,J) = lateral force, W(I,J) = yaw moment on a ship whose partner is X(I)
//    ahead at lateral distance Y(J); units of 1e-5 in the prime system.
//  * Outputs in prime units (table value * 1e-5). YY2/YN2 act on ship B (control),
//    YY1/YN1 on ship A (reference).
#pragma once
#include <stdexcept>

#include "helmsman/csv.hpp"
#include <string>
#include <vector>

namespace helmsman {
namespace slopes {

// Bad data file. what() = "FILE:LINE: COLUMN: what is wrong; what is allowed".
using DataError = helmsman::CsvError;

// Where the table nodes sit (digest 5.2; the X(I), Y(J) definitions are lost with the
// header cards SLOP0010-0900).
enum class Grid {
  kCoded,     // X(I) = -1.1 + 0.1(I-1), Y(J) = 0.10 + 0.02(J-1)  [ship lengths], as coded
  kPhysical,  // X(I) = (-550 + 50(I-1))/L, Y(J) = (50 + 10(J-1))/L  [feet / length_ft]
};

enum class Interp {
  kLegacy,    // the listing, seed lines 5015-5064 (FIX truncation, undivided increments)
  kBilinear,  // repaired: true bilinear interpolation (digest 5.3, "corrected")
};

// Arithmetic used to emulate the single-precision FIX of the index computation in
// legacy mode (README.md, decision S9). Only the two index quotients use it.
enum class FixArithmetic {
  kIbm360,      // IBM System/360 short hexadecimal floating point, truncating (default)
  kIeeeSingle,  // IEEE-754 binary32, round to nearest (a modern Fortran REAL)
};

constexpr int kNumX = 23;                  // I = 1..23 (DX)
constexpr int kNumY = 16;                  // J = 1..16 (DY)
constexpr double kThesisLengthFt = 527.8;  // seed lines 78, 309

struct Table {
  std::vector<double> x, y;               // node positions [L]: x[I-1] = X(I), y[J-1] = Y(J)
  std::vector<std::vector<double>> Z, W;  // Z[I-1][J-1], W[I-1][J-1] in units of 1e-5
  Grid grid = Grid::kCoded;
  double length_ft = kThesisLengthFt;  // ship length used by the physical grid [ft]
  double x_step = 0.1, y_step = 0.02;  // node spacing [L]
  double dy_cutoff = 0.4734;           // |ADY| >= dy_cutoff gives zero   [L] (seed 5015)
  double dx_cutoff = 1.15;             // |ADX| >  dx_cutoff gives zero   [L] (seed 5016)
};

// Reads the Z (lateral force) and W (yaw moment) tables and builds the grid.
// CSV format: header I,X_norm,J01_Y0.10,...,J16_Y0.40 and 23 rows I = 1..23.
// Throws DataError for a bad file, std::invalid_argument for a bad length_ft.
// length_ft is used by Grid::kPhysical only (the coded grid is in ship lengths).
Table LoadTables(const std::string& y_csv, const std::string& n_csv, Grid grid,
                 double length_ft = kThesisLengthFt);

// Forces/moments in prime units (table value * 1e-5).
struct Forces {
  double YY1 = 0, YY2 = 0;  // lateral force on ship A (reference) / ship B (control)
  double YN1 = 0, YN2 = 0;  // yaw moment on ship A / ship B
};

// SLOPES(ADX, ADY, YY1, YY2, YN1, YN2). ADX, ADY are the TRANS outputs [L].
// `fix` selects the arithmetic of the legacy index computation (ignored by kBilinear).
Forces Evaluate(const Table& table, Interp interp, double ADX, double ADY,
                FixArithmetic fix = FixArithmetic::kIbm360);

// The legacy cell indices I, J (1-based, after the listing's clamps), exposed so tests
// and docs can show where FIX lands at grid points.
struct LegacyIndex {
  int I = 0, J = 0;
};
LegacyIndex LegacyCell(const Table& table, double DX, double DY, FixArithmetic fix);

// FIX(a/b) with a = x - x0 computed the way the listing's single-precision code does
// (x, x0, b first stored as single-precision values). Exposed for tests.
int FixQuotient(double x, double x0, double step, FixArithmetic fix);

// One row of slopes_uncertain_cells.csv (cells not taken verbatim from the OCR).
struct UncertainCell {
  char table = 'Z';       // 'Z' (Y force) or 'W' (N moment)
  int I = 0, J = 0;       // 1-based
  double value_used = 0;  // the value the table holds (units of 1e-5)
  std::string category;
};
std::vector<UncertainCell> LoadUncertainCells(const std::string& csv);

}  // namespace slopes
}  // namespace helmsman
