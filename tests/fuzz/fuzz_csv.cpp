// Harness: the CSV table readers. The input is written to a .csv file and read by every
// reader of the tree: helmsman::CsvTable (with every cell as a number and an integer, as
// the readers ask for them), the SLOPES tables and uncertain cells (plugins/
// interaction_slopes), the FAMIC coefficients (plugins/interaction_famic), the three data
// sets of `helmsman fit` (tools/fit) and the validation targets of `helmsman reproduce`.
#include <cstdint>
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

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  Setup();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  helmsman_fuzz::LeakIfSelfTest();
  const Paths& p = Setup();
  helmsman_fuzz::WriteFile(p.input, data, size);
  Expect([&] { EveryCell(helmsman::CsvTable::Read(p.input)); });
  namespace slopes = helmsman::slopes;
  Expect([&] { slopes::LoadTables(p.input, p.slopes_n, slopes::Grid::kCoded); });
  Expect([&] { slopes::LoadTables(p.slopes_y, p.input, slopes::Grid::kPhysical); });
  Expect([&] { slopes::LoadUncertainCells(p.input); });
  Expect([&] { helmsman::famic::LoadCoefficients(p.input); });
  Expect([&] { helmsman::fit::LoadSwitchingPoints(p.input); });
  Expect([&] { helmsman::fit::LoadSlopesTable(p.input); });
  Expect([&] { helmsman::fit::LoadFamicCoefficients(p.input); });
  Expect([&] { helmsman::reproduce::LoadTargets(p.input); });
  return 0;
}
