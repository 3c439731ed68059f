// Harness: the CSV table readers. The input is written to a .csv file and read by ONE reader
// of the tree, chosen by its first line, a CSV comment (every reader skips it, so the file is
// the real file the line was put on; make_corpus.py tags each seed for its readers):
//   "# fuzz: slopes_y"   SLOPES Y-force table   slopes::LoadTables(input, N table, coded grid)
//   "# fuzz: slopes_n"   SLOPES N-moment table  slopes::LoadTables(Y table, input, physical grid)
//   "# fuzz: uncertain"  SLOPES uncertain cells slopes::LoadUncertainCells (plugins/interaction_slopes)
//   "# fuzz: famic"      FAMIC coefficients     famic::LoadCoefficients (plugins/interaction_famic)
//   "# fuzz: fit_switching", "# fuzz: fit_slopes", "# fuzz: fit_famic"
//                        the three data sets of `helmsman fit` (tools/fit)
//   "# fuzz: targets"    the validation targets of `helmsman reproduce`
//   anything else        helmsman::CsvTable::Read, every cell (the first 256) as a number and
//                        an integer, as the readers ask for them.
// One reader per input rather than all nine: each reads the file again, so nine readers made
// an input nine times as slow, and the fuzzer learns the tag like any other token.
#include <cstdint>
#include <cstring>
#include <string>

#include "famic_model.hpp"
#include "fit_data.hpp"
#include "fuzz_support.hpp"
#include "helmsman/csv.hpp"
#include "reproduce.hpp"
#include "slopes_model.hpp"

namespace {
using helmsman_fuzz::Expect;

struct Paths {
  std::string input, slopes_y, slopes_n;
};

const Paths& Setup() {
  static const Paths p = [] {
    Paths out;
    out.input = helmsman_fuzz::MakeDir("csv") + "/input.csv";
    const std::string data = helmsman_fuzz::SourceDir() + "/plugins/interaction_slopes/data/";
    out.slopes_y = data + "slopes_Y_force.csv";
    out.slopes_n = data + "slopes_N_moment.csv";
    return out;
  }();
  return p;
}

// The first 256 cells through CsvTable::Number and CsvTable::Integer (each may refuse it;
// a refusal is an exception, and thousands of them per input would slow the fuzzer down
// more than they add).
void EveryCell(const helmsman::CsvTable& t) {
  std::size_t cells = 0;
  for (const auto& row : t.rows)
    for (std::size_t c = 0; c < row.fields.size() && cells < 256; ++c, ++cells) {
      Expect([&] { t.Number(row, c); });
      Expect([&] { t.Integer(row, c, -1000, 1000); });
    }
}

// True if the input's first line is "# fuzz: <tag>" (with a line end or nothing after it).
bool Tagged(const std::uint8_t* data, std::size_t size, const char* tag) {
  static const char kPrefix[] = "# fuzz: ";
  const std::size_t np = sizeof kPrefix - 1, nt = std::strlen(tag);
  if (size < np + nt || std::memcmp(data, kPrefix, np) != 0 || std::memcmp(data + np, tag, nt) != 0)
    return false;
  return size == np + nt || data[np + nt] == '\n' || data[np + nt] == '\r';
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  Setup();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  helmsman_fuzz::LeakIfSelfTest();
  const Paths& p = Setup();
  helmsman_fuzz::WriteFile(p.input, data, size);
  namespace slopes = helmsman::slopes;
  auto is = [&](const char* tag) { return Tagged(data, size, tag); };
  if (is("slopes_y")) {
    Expect([&] { slopes::LoadTables(p.input, p.slopes_n, slopes::Grid::kCoded); });
  } else if (is("slopes_n")) {
    Expect([&] { slopes::LoadTables(p.slopes_y, p.input, slopes::Grid::kPhysical); });
  } else if (is("uncertain")) {
    Expect([&] { slopes::LoadUncertainCells(p.input); });
  } else if (is("famic")) {
    Expect([&] { helmsman::famic::LoadCoefficients(p.input); });
  } else if (is("fit_switching")) {
    Expect([&] { helmsman::fit::LoadSwitchingPoints(p.input); });
  } else if (is("fit_slopes")) {
    Expect([&] { helmsman::fit::LoadSlopesTable(p.input); });
  } else if (is("fit_famic")) {
    Expect([&] { helmsman::fit::LoadFamicCoefficients(p.input); });
  } else if (is("targets")) {
    Expect([&] { helmsman::reproduce::LoadTargets(p.input); });
  } else {
    Expect([&] { EveryCell(helmsman::CsvTable::Read(p.input)); });
  }
  return 0;
}
