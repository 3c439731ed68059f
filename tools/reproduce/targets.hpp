// The validation targets of `helmsman reproduce`: one measurement per id V01-V49 of
// configs/uhrin1976/validation-targets.csv. The measurements live in
//   targets_optimisation.cpp  Chapter III's optimisations (FEA, FEB, FEC, the switching
//                             curve, BOXPLX and its random stream),
//   targets_ras.cpp           the RAS closed loop of Programs #5-#10 and Appendix C,
//   targets_model.cpp         the models and numerics under them (the reference ship,
//                             waves, FAMIC, the integrator, the rudder servo),
// each with its tolerance and why it is that size. Lengths and speeds come from the
// scenarios the targets run (Scenario::length_ft(), the hull's speed_kt()).
#pragma once
#include <map>
#include <string>
#include <vector>

namespace helmsman::reproduce {

class Context;

// One row of reproduction.csv.
struct Row {
  std::string id, quantity, thesis_value, measured_value, unit, tolerance, status, note;
  double value = 0.0 / 0.0;             // the primary measured number (for tests), NaN if none
  std::map<std::string, double> extra;  // secondary measured numbers by name (for tests)
};

// The validation targets file, as rows with id/quantity/thesis_value/unit filled in.
std::vector<Row> LoadTargets(const std::string& csv_path);

// Measures one target id; returns false if this id is not measured (yet).
bool Measure(Context& c, Row& row);

// The optimisations of the optimiser comparison (writers.hpp, CompareOptimizers), in the
// order of its table: FEA and FEB, each with BOXPLX and four NLopt algorithms.
struct ComparedOptimisation {
  std::string problem;         // "FEA"
  std::string file;            // configs/optimize/fea_approach.yaml
  std::string algorithm;       // "nlopt:LN_SBPLX"
  std::string optimizer_yaml;  // "type: nlopt:LN_SBPLX\n"; "" = the file's own (BOXPLX)
};
const std::vector<ComparedOptimisation>& ComparedOptimisations();
constexpr long kComparisonBudget = 400;  // evaluations of each compared optimisation

}  // namespace helmsman::reproduce
