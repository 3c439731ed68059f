// What the measurements of targets_*.cpp share: their tables, the row verdict and the
// helpers that read a recorded run (internal to tools/reproduce).
#pragma once
#include <string>
#include <vector>

#include "runner.hpp"
#include "targets.hpp"

namespace helmsman::reproduce {

using MeasureFn = void (*)(Context&, Row&);
struct Target {
  const char* id;
  MeasureFn measure;
};
std::vector<Target> OptimisationTargets();  // targets_optimisation.cpp
std::vector<Target> RasTargets();           // targets_ras.cpp
std::vector<Target> ModelTargets();         // targets_model.cpp

// The measured text, the tolerance, the verdict (pass or deviates) and the note of a row.
void Set(Row& r, const std::string& measured, const std::string& tol, bool pass, const std::string& note);

double MaxAbs(const std::vector<double>& v);
// max |v - target|
double MaxDev(const std::vector<double>& v, double target);
// The samples of column `col` with a <= T <= b.
std::vector<double> Window(const Run& r, const std::string& col, double a, double b);

// The vessel `name` of a run's scenario (InternalError if it has none).
const Vessel& VesselNamed(const Run& r, const std::string& name);

}  // namespace helmsman::reproduce
