// The table of the validation targets and the helpers the measurements share.
#include <algorithm>
#include <cmath>

#include "helmsman/csv.hpp"
#include "helmsman/errors.hpp"
#include "target_support.hpp"

namespace helmsman::reproduce {

void Set(Row& r, const std::string& measured, const std::string& tol, bool pass, const std::string& note) {
  r.measured_value = measured;
  r.tolerance = tol;
  r.status = pass ? "pass" : "deviates";
  r.note = note;
}

double MaxAbs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

double MaxDev(const std::vector<double>& v, double target) {
  double m = 0;
  for (double x : v) m = std::max(m, std::fabs(x - target));
  return m;
}

std::vector<double> Window(const Run& r, const std::string& col, double a, double b) {
  auto T = r.Col("T");
  auto v = r.Col(col);
  std::vector<double> out;
  for (std::size_t i = 0; i < T.size(); ++i)
    if (T[i] >= a - 1e-9 && T[i] <= b + 1e-9) out.push_back(v[i]);
  return out;
}

const Vessel& VesselNamed(const Run& r, const std::string& name) {
  const std::size_t i = r.scenario->VesselIndex(name);
  if (i == std::string::npos)
    throw InternalError("reproduce: scenario " + r.scenario->name() + " has no vessel " + name);
  return r.scenario->vessels()[i];
}

std::vector<Row> LoadTargets(const std::string& path) {
  const CsvTable t = CsvTable::Read(path);
  const std::string need = "the columns of validation-targets.csv (id, quantity, thesis_value, units, ...)";
  const std::size_t ci = t.Column("id", need), cq = t.Column("quantity", need),
                    cv = t.Column("thesis_value", need), cu = t.Column("units", need);
  std::vector<Row> rows;
  for (const CsvRow& f : t.rows) {
    Row r;
    r.id = f.fields[ci];
    r.quantity = f.fields[cq];
    r.thesis_value = f.fields[cv];
    r.unit = f.fields[cu];
    rows.push_back(r);
  }
  return rows;
}

namespace {
const std::map<std::string, MeasureFn>& Table() {
  static const std::map<std::string, MeasureFn> t = [] {
    std::map<std::string, MeasureFn> m;
    for (const auto& group : {OptimisationTargets(), RasTargets(), ModelTargets()})
      for (const Target& target : group) m.emplace(target.id, target.measure);
    return m;
  }();
  return t;
}
}  // namespace

bool Measure(Context& c, Row& row) {
  auto it = Table().find(row.id);
  if (it == Table().end()) return false;
  it->second(c, row);
  return true;
}

}  // namespace helmsman::reproduce
