// Shared helpers of the Helmsman tests: paths handed in by CMake, a plugin host with the
// real plugins of this build tree, scenario runs into memory, temporary directories and
// running the CLI.
#pragma once
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <boost/filesystem.hpp>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "helmsman/errors.hpp"
#include "helmsman/output.hpp"
#include "helmsman/plugin.hpp"
#include "helmsman/scenario.hpp"
#include "helmsman/simulator.hpp"

#ifndef HELMSMAN_SOURCE_DIR
#error "HELMSMAN_SOURCE_DIR must be defined by tests/CMakeLists.txt"
#endif
#ifndef HELMSMAN_PLUGIN_DIR
#error "HELMSMAN_PLUGIN_DIR must be defined by tests/CMakeLists.txt"
#endif

namespace helmsman_test {

namespace fs = boost::filesystem;

inline std::string SourcePath(const std::string& rel) {
  return (fs::path(HELMSMAN_SOURCE_DIR) / rel).lexically_normal().string();
}
// tests/data/<name>
inline std::string DataPath(const std::string& name) { return SourcePath("tests/data/" + name); }
inline std::string MarinerHull() { return SourcePath("hulls/mariner/mariner.yaml"); }

// One plugin host per test process with the three real plugins of this build tree (never
// the test plugins). Intentionally leaked: scenarios hold objects whose code lives in the
// plugin libraries, and no static scenario may outlive an unloaded library.
inline helmsman::PluginHost& Host() {
  static helmsman::PluginHost* host = [] {
    auto* h = new helmsman::PluginHost();
    h->LoadDirectory(HELMSMAN_PLUGIN_DIR);
    return h;
  }();
  return *host;
}

// A loaded scenario, its run data, the recorded rows and the result.
struct RunOutput {
  std::unique_ptr<helmsman::Scenario> scenario;
  std::unique_ptr<helmsman::ScenarioData> data;
  helmsman::MemoryRecorder rec;
  helmsman::RunResult result;
  std::vector<double> Col(const std::string& name) const { return rec.Column(name); }
};

inline std::unique_ptr<RunOutput> RunScenario(const std::string& path,
                                              const std::vector<std::string>& overrides = {}) {
  auto out = std::make_unique<RunOutput>();
  out->scenario = helmsman::Scenario::Load(path, Host(), overrides);
  out->data = out->scenario->AllocateData();
  out->result = helmsman::Simulate(*out->scenario, *out->data, &out->rec);
  return out;
}

// The what() of the exception `f` throws as type E; "" (and a test failure) otherwise.
template <class E>
std::string MessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw the wrong exception type: " << e.what();
    return "";
  }
  ADD_FAILURE() << "did not throw";
  return "";
}

// A fresh directory, removed with everything in it at the end of the test.
class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() / fs::unique_path("helmsman-test-%%%%-%%%%-%%%%");
    fs::create_directories(path_);
  }
  ~TempDir() {
    boost::system::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string str() const { return path_.string(); }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }
  // Names of all entries (recursively), sorted.
  std::vector<std::string> Entries() const {
    std::vector<std::string> out;
    for (fs::recursive_directory_iterator it(path_), end; it != end; ++it)
      out.push_back(it->path().lexically_relative(path_).string());
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  fs::path path_;
};

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void WriteFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

// Runs a shell command line; returns its exit code and what it wrote to stdout/stderr.
struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};
inline std::string ShellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
inline CommandResult RunCommand(const std::string& cmdline, const std::string& cwd) {
  TempDir io;
  const std::string o = io / "stdout", e = io / "stderr";
  // The CLI also reads HELMSMAN_PLUGIN_PATH; unset it so only the build tree's plugins load.
  const std::string full = "cd " + ShellQuote(cwd) + " && env -u HELMSMAN_PLUGIN_PATH " + cmdline + " >" +
                           ShellQuote(o) + " 2>" + ShellQuote(e);
  CommandResult r;
  const int status = std::system(full.c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  r.out = ReadFile(o);
  r.err = ReadFile(e);
  return r;
}

inline bool Contains(const std::string& hay, const std::string& needle) {
  return hay.find(needle) != std::string::npos;
}

// A few fields of a JSON file, read with the system Python (the JSON must parse):
// JsonFields(f, "d['a'], d['b']") prints them space-separated with a newline.
inline std::string JsonFields(const std::string& file, const std::string& expr) {
  TempDir cwd;
  auto r = RunCommand("/usr/bin/python3 -c " +
                          ShellQuote("import json,sys; d=json.load(open(sys.argv[1])); print(" + expr + ")") +
                          " " + ShellQuote(file),
                      cwd.str());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.out;
}

}  // namespace helmsman_test
