// Output files, written atomically: to "<file>.tmp.<pid>" then renamed, so an
// interrupted run never leaves a half-written file under the final name.
#pragma once
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "helmsman/model.hpp"
#include "helmsman/json.hpp"  // JsonEscape, FormatShortest (used with the writers here)

namespace helmsman {

// Writes `text` to `path` atomically.
void WriteFileAtomic(const std::string& path, const std::string& text);

// The output directory of one command. It is created on demand (File(), Create()); if the
// command does not finish (the object is destroyed without Keep(), e.g. by an exception),
// the directories it created are removed again if they are empty, so a failed command
// leaves nothing behind. A path that exists and is not a directory is a ConfigError.
class OutputDir {
 public:
  explicit OutputDir(std::string path) : path_(std::move(path)) {}
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;
  ~OutputDir();
  const std::string& path() const { return path_; }
  void Create();                              // the directory and its missing parents
  std::string File(const std::string& name);  // Create(), then path/name
  void Keep() { keep_ = true; }               // the command succeeded

 private:
  std::string path_;
  std::vector<std::string> created_;  // outermost first
  bool keep_ = false;
};

// On SIGINT, SIGTERM or SIGHUP: removes the temporary files of the atomic writers that are
// in progress, then dies of the signal as usual. Call once from main().
void InstallInterruptCleanup();

// CSV recorder: header row, then one row per Row(); renamed into place by End().
// Numbers are written in the shortest form that reads back to the same double
// (std::to_chars). Row() only copies the values into a block; a second thread formats the
// blocks in order and writes them to the file in large pieces, so a run that records every
// step spends little of its own time on the CSV. A write error is reported by the next
// Row() or by End().
class CsvRecorder : public Recorder {
 public:
  explicit CsvRecorder(std::string path);
  ~CsvRecorder() override;
  void Begin(const std::vector<std::string>& columns) override;
  void Row(const std::vector<double>& values) override;
  void End() override;
  void Abort() override;

 private:
  struct Writer;  // the formatting thread (output.cpp)
  void Stop(bool discard);
  std::string path_, tmp_;
  std::unique_ptr<Writer> writer_;
  std::vector<double> block_;  // rows not yet handed to the writer
  std::size_t width_ = 0;
  int slot_ = -1;  // InstallInterruptCleanup's record of tmp_
};

// Writes `v` in the shortest round-trip form (as CsvRecorder writes it) at `out`; returns
// the end. `out` must have room for 32 characters.
char* FormatShortest(char* out, double v);

// In-memory recorder (tests, optimisation objectives).
class MemoryRecorder : public Recorder {
 public:
  void Begin(const std::vector<std::string>& columns) override { columns_ = columns; }
  void Row(const std::vector<double>& values) override { rows_.push_back(values); }
  void End() override {}
  void Abort() override {}
  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<std::vector<double>>& rows() const { return rows_; }
  // The whole column `name`; InternalError if absent.
  std::vector<double> Column(const std::string& name) const;

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> rows_;
};

// The temporary name "<path>.tmp.<pid>" of an atomic write, registered with
// InstallInterruptCleanup while the object lives (a signal removes the file).
class TemporaryName {
 public:
  explicit TemporaryName(const std::string& path);
  TemporaryName(const TemporaryName&) = delete;
  TemporaryName& operator=(const TemporaryName&) = delete;
  ~TemporaryName();
  const std::string& path() const { return tmp_; }

 private:
  std::string tmp_;
  int slot_ = -1;
};

// Column selection by glob patterns (fnmatch: `*` matches any text, dots included; `?` one
// character; `[...]` a set): the indices, in recorded order, of the columns that match any
// pattern. Each pattern that matches no column is listed in `unmatched` (its index in
// `patterns`), for the caller's file:line:col error.
std::vector<std::size_t> SelectColumns(const std::vector<std::string>& columns,
                                       const std::vector<std::string>& patterns,
                                       std::vector<std::size_t>* unmatched);

// A short list of `columns` for error messages ("t_s, T, A.x_L, ... (42 columns)").
std::string ListColumns(const std::vector<std::string>& columns);

// Passes only the columns `keep` (indices, e.g. from SelectColumns) to another recorder.
class ColumnFilter : public Recorder {
 public:
  ColumnFilter(Recorder& inner, std::vector<std::size_t> keep) : inner_(inner), keep_(std::move(keep)) {}
  void Begin(const std::vector<std::string>& columns) override;
  void Row(const std::vector<double>& values) override;
  void End() override { inner_.End(); }
  void Abort() override { inner_.Abort(); }

 private:
  Recorder& inner_;
  std::vector<std::size_t> keep_;
  std::vector<double> row_;
};

// The unit of a recorded column, from its name (README.md "CSV columns"): t_s "s", T "1"
// (t u1 / L), <v>.x_L/y_L and ADX/ADY "L", <v>.u/v "u1", <v>.r "rad/T", and by the suffix of
// its last part: _deg "deg", _deg_s "deg/s", _rad "rad", _s "s", _L "L", _kt "kn", _m "m",
// _m_s "m/s", _rps "1/s", _N "N"; `known` (e.g. the declared units of channels and states,
// by column name) comes first. "" when the name tells no unit.
std::string ColumnUnit(const std::string& column, const std::map<std::string, std::string>& known = {});

// An HDF5 file (Debian's libhdf5, C API), written atomically: to "<path>.tmp.<pid>", renamed
// into place by Commit(); destroyed without Commit(), it removes the temporary file. Every
// dataset is 1-D, float64 (or variable-length UTF-8 strings), chunked and compressed
// (shuffle + deflate); a name "group/name" creates the group. h5py reads it as
// f["A.x_L"][:]. The root attribute "helmsman_version" is always written. HDF5 calls are serialised by one
// lock (the Debian library is not thread-safe). A dataset name must not contain '/' except as a group
// separator.
class Hdf5File {
 public:
  explicit Hdf5File(std::string path);
  Hdf5File(const Hdf5File&) = delete;
  Hdf5File& operator=(const Hdf5File&) = delete;
  ~Hdf5File();
  // An extendable float64 dataset, empty; returns its handle for Append(). `unit` (if not
  // empty) becomes the string attribute "units".
  int Series(const std::string& name, const std::string& unit);
  void Append(int series, const double* values, std::size_t n);
  // A complete dataset.
  void Numbers(const std::string& name, const std::vector<double>& values, const std::string& unit = "");
  void Texts(const std::string& name, const std::vector<std::string>& values);
  // String attributes of the object `object` ("/" = the file, or a group or dataset name).
  void Attribute(const std::string& object, const std::string& name, const std::string& value);
  void Attribute(const std::string& object, const std::string& name, const std::vector<std::string>& values);
  void Commit();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// HDF5 recorder (helmsman run --format hdf5): one float64 dataset per column at the root,
// named exactly like the CSV column, with a "units" attribute where ColumnUnit() knows one;
// the root attributes "columns" (the names in the CSV's order), "helmsman_version" and
// `attributes` (e.g. scenario, scenario_file, scenario_yaml, overrides). Row() only copies
// the values into a block of kChunk rows; a second thread compresses and appends the full
// blocks, column by column, so the run spends little of its own time on the file. A write
// error is reported by the next Row() or by End(), which renames the file into place.
class Hdf5Recorder : public Recorder {
 public:
  static constexpr std::size_t kChunk = 8192;  // rows per chunk and per append
  Hdf5Recorder(std::string path, std::map<std::string, std::string> attributes,
               std::map<std::string, std::string> units = {});
  ~Hdf5Recorder() override;
  void Begin(const std::vector<std::string>& columns) override;
  void Row(const std::vector<double>& values) override;
  void End() override;
  void Abort() override;

 private:
  struct Writer;  // the appending thread (hdf5_output.cpp)
  void Hand(bool last);
  void Stop(bool discard);
  std::string path_;
  std::map<std::string, std::string> attributes_, units_;
  std::unique_ptr<Hdf5File> file_;
  std::unique_ptr<Writer> writer_;
  std::vector<double> block_;  // column-major: column c's rows at c * kChunk
  std::size_t rows_ = 0, width_ = 0;
};

}  // namespace helmsman
