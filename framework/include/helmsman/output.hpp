// Output files, written atomically: to "<file>.tmp.<pid>" then renamed, so an
// interrupted run never leaves a half-written file under the final name.
#pragma once
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "helmsman/model.hpp"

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

// Minimal JSON string escaping for summary files.
std::string JsonEscape(const std::string& s);

}  // namespace helmsman
