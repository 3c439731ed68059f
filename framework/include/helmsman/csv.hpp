// The one CSV reader of Helmsman's data files (interaction tables, fit inputs, the
// validation targets). Header-only apart from the error classes, whose destructors live in
// libhelmsman (errors.hpp explains why), so a user links helmsman_core.
//
// Rules: RFC 4180 quoting ("" for a quote; no multi-line fields); fields are trimmed of
// spaces and tabs; blank lines and lines whose first non-blank character is '#' are
// skipped; CRLF line ends are accepted; the first other line is the header, whose names
// must be non-empty and unique; every row has one field per header column.
//
// Every error is a CsvError (a ConfigError) reading
//   FILE:LINE: COLUMN: what is wrong; what is allowed
// with 1-based file lines ("FILE: cannot be opened for reading; ..." when there is no line).
#pragma once
#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "helmsman/errors.hpp"

namespace helmsman {

class CsvError : public ConfigError {
 public:
  using ConfigError::ConfigError;
  ~CsvError() override;  // in libhelmsman (src/errors.cpp), as for every error class
};

// Quotes a field for writing if it holds a comma, a quote or a line break.
inline std::string CsvQuote(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) o += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

struct CsvRow {
  int line = 0;  // 1-based line in the file
  std::vector<std::string> fields;
};

class CsvTable {
 public:
  std::string path;
  std::vector<std::string> header;
  int header_line = 0;
  std::vector<CsvRow> rows;
  int last_line = 0;  // the file's last line (for "missing ..." errors at the end)

  static CsvTable Read(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
      throw CsvError(path + ": is a directory; give a CSV file");
    std::ifstream in(path);
    if (!in) throw CsvError(path + ": cannot be opened for reading; give a readable CSV file");
    CsvTable t;
    t.path = path;
    std::string text;
    int line = 0;
    while (std::getline(in, text)) {
      ++line;
      if (!text.empty() && text.back() == '\r') text.pop_back();
      const std::string s = Trim(text);
      if (s.empty() || s[0] == '#') continue;
      auto fields = Split(text, path, line);
      if (t.header_line == 0) {
        std::set<std::string> seen;
        for (const auto& h : fields) {
          if (h.empty()) Fail(path, line, "header", "empty column name", "every column needs a name");
          if (!seen.insert(h).second)
            Fail(path, line, h, "duplicate column name", "column names must be unique");
        }
        t.header = std::move(fields);
        t.header_line = line;
        continue;
      }
      if (fields.size() != t.header.size()) {
        const std::string col = fields.size() < t.header.size()
                                    ? t.header[fields.size()]
                                    : "field " + std::to_string(t.header.size() + 1);
        Fail(path, line, col,
             "ragged row: " + std::to_string(fields.size()) + " fields, the header has " +
                 std::to_string(t.header.size()),
             "every row needs exactly one field per header column (quote fields that contain commas)");
      }
      t.rows.push_back({line, std::move(fields)});
    }
    t.last_line = line;
    if (t.header_line == 0)
      Fail(path, line > 0 ? line : 1, "header", "file is empty", "a header line is required");
    return t;
  }

  // Column index by name, or -1.
  int Find(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    return -1;
  }
  // Column index by name; a missing column is an error at the header line.
  std::size_t Column(const std::string& name, const std::string& allowed) const {
    const int c = Find(name);
    if (c < 0) Fail(path, header_line, name, "missing column", allowed);
    return static_cast<std::size_t>(c);
  }

  // The field as a finite number.
  double Number(const CsvRow& row, std::size_t col,
                const std::string& allowed = "a cell must be a finite decimal number") const {
    const std::string& s = row.fields.at(col);
    const std::string& name = header.at(col);
    if (s.empty()) Fail(path, row.line, name, "empty cell", allowed);
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size()) Fail(path, row.line, name, "'" + s + "' is not a number", allowed);
    if (!std::isfinite(v)) Fail(path, row.line, name, "'" + s + "' is not finite (NaN or infinity)", allowed);
    if (errno == ERANGE && v != 0)
      Fail(path, row.line, name, "'" + s + "' is out of the range of a double", allowed);
    return v;
  }
  // The field as an integer in [lo, hi].
  int Integer(const CsvRow& row, std::size_t col, int lo, int hi) const {
    const double v = Number(row, col);
    if (v != std::floor(v) || v < lo || v > hi)
      Fail(path, row.line, header[col], "'" + row.fields[col] + "' is out of range",
           "an integer " + std::to_string(lo) + ".." + std::to_string(hi) + " is required");
    return static_cast<int>(v);
  }

  // An error at a line of this file.
  [[noreturn]] void Fail(int line, const std::string& column, const std::string& what,
                         const std::string& allowed) const {
    Fail(path, line, column, what, allowed);
  }
  [[noreturn]] static void Fail(const std::string& path, int line, const std::string& column,
                                const std::string& what, const std::string& allowed) {
    std::ostringstream os;
    os << path << ':' << line << ": " << (column.empty() ? "" : column + ": ") << what << "; " << allowed;
    throw CsvError(os.str());
  }

 private:
  static std::string Trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return "";
    const auto e = s.find_last_not_of(" \t");
    return s.substr(b, e - b + 1);
  }
  static std::vector<std::string> Split(const std::string& text, const std::string& path, int line) {
    std::vector<std::string> out;
    std::string cur;
    bool quoted = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
      const char c = text[i];
      if (quoted) {
        if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
          cur += '"';
          ++i;
        } else if (c == '"') {
          quoted = false;
        } else {
          cur += c;
        }
      } else if (c == '"') {
        quoted = true;
      } else if (c == ',') {
        out.push_back(Trim(cur));
        cur.clear();
      } else {
        cur += c;
      }
    }
    if (quoted)
      Fail(path, line, "field " + std::to_string(out.size() + 1), "unterminated quote",
           "quoted fields must close on the same line");
    out.push_back(Trim(cur));
    return out;
  }
};

}  // namespace helmsman
