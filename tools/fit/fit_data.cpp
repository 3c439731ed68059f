#include "fit_data.hpp"

#include <cmath>
#include <cstdlib>
#include <set>

#include "helmsman/csv.hpp"

namespace helmsman::fit {

// The files are read by helmsman/csv.hpp; its errors (CsvError, a ConfigError) read
// FILE:LINE: COLUMN: what is wrong; what is allowed.

SwitchingPoints LoadSwitchingPoints(const std::string& path) {
  const CsvTable t = CsvTable::Read(path);
  const std::string need = "the header needs columns dS and SW (optional: SPD02, SPD01, set)";
  const std::size_t cds = t.Column("dS", need), csw = t.Column("SW", need);
  const int c2 = t.Find("SPD02"), c1 = t.Find("SPD01"), cset = t.Find("set");
  SwitchingPoints p;
  p.file = path;
  std::set<double> seen;
  for (const CsvRow& r : t.rows) {
    const double ds = t.Number(r, cds), sw = t.Number(r, csw);
    if (c2 >= 0 && c1 >= 0) {
      const double d = t.Number(r, static_cast<std::size_t>(c2)) - t.Number(r, static_cast<std::size_t>(c1));
      if (std::fabs(d - ds) > 1e-9)
        t.Fail(r.line, "dS", "dS = " + r.fields[cds] + " but SPD02 - SPD01 = " + std::to_string(d),
               "dS must equal SPD02 - SPD01");
    }
    bool check = false;
    if (cset >= 0) {
      const std::string& s = r.fields[static_cast<std::size_t>(cset)];
      if (s == "check")
        check = true;
      else if (s != "fit")
        t.Fail(r.line, "set", "'" + s + "' is not a point set", "allowed: fit, check");
    }
    if (check) {
      p.check_dS.push_back(ds);
      p.check_SW.push_back(sw);
    } else {
      if (!seen.insert(ds).second)
        t.Fail(r.line, "dS", "duplicate fit abscissa", "fit points need distinct dS");
      p.dS.push_back(ds);
      p.SW.push_back(sw);
    }
  }
  if (p.dS.size() < 2)
    t.Fail(t.last_line, "", "only " + std::to_string(p.dS.size()) + " fit points",
           "need at least 2 fit rows");
  return p;
}

SlopesTable LoadSlopesTable(const std::string& path) {
  const CsvTable t = CsvTable::Read(path);
  const std::string need = "the header is I,X_norm,J01_Y0.10,...,J16_Y0.40";
  const std::size_t ci = t.Column("I", need);
  SlopesTable s;
  s.file = path;
  std::vector<std::size_t> cols;
  for (std::size_t c = 0; c < t.header.size(); ++c) {
    const std::string& h = t.header[c];
    if (h == "I" || h == "X_norm") continue;
    if (h.size() < 4 || h[0] != 'J' || h.find("_Y") == std::string::npos)
      t.Fail(t.header_line, h, "not a SLOPES column name", "allowed: I, X_norm, Jnn_Yd.dd");
    const int j = std::atoi(h.substr(1, 2).c_str());
    if (j != static_cast<int>(cols.size()) + 1)
      t.Fail(t.header_line, h, "column out of order",
             "DY columns must be J01, J02, ... in order (expected J" + std::to_string(cols.size() + 1) + ")");
    cols.push_back(c);
    s.column_names.push_back(h);
  }
  if (cols.empty()) t.Fail(t.header_line, "", "no DY columns", need);
  if (t.rows.size() != 23)
    t.Fail(t.rows.size() > 23 ? t.rows[23].line : t.last_line, "I",
           std::to_string(t.rows.size()) + " data rows",
           "the SLOPES grid has exactly 23 rows, I = 1..23 (DX = -550..+550 ft)");
  s.values.assign(cols.size(), std::vector<double>(23));
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double iv = t.Number(t.rows[r], ci, "an integer row index 1..23");
    if (iv != static_cast<double>(r + 1))
      t.Fail(t.rows[r].line, "I", "row index " + t.rows[r].fields[ci],
             "rows must be I = 1..23 in order (expected " + std::to_string(r + 1) + ")");
    s.I.push_back(static_cast<int>(r + 1));
    for (std::size_t j = 0; j < cols.size(); ++j)
      s.values[j][r] = t.Number(t.rows[r], cols[j], "a finite number (units of 1e-5)");
  }
  return s;
}

std::map<std::string, std::vector<double>> LoadFamicCoefficients(const std::string& path) {
  const CsvTable t = CsvTable::Read(path);
  const std::string need = "the header needs columns curve, power, coefficient";
  const std::size_t cc = t.Column("curve", need), cp = t.Column("power", need),
                    cv = t.Column("coefficient", need);
  std::map<std::string, std::vector<double>> out;
  for (const CsvRow& r : t.rows) {
    const double p = t.Number(r, cp, "an integer power 0..18");
    if (p < 0 || p > 18 || p != std::floor(p))
      t.Fail(r.line, "power", "power " + r.fields[cp], "an integer power 0..18");
    auto& c = out[r.fields[cc]];
    const std::size_t k = static_cast<std::size_t>(p);
    if (c.size() <= k) c.resize(k + 1, 0.0);
    c[k] = t.Number(r, cv);
  }
  return out;
}

}  // namespace helmsman::fit
