// The figures of `helmsman reproduce`, plotted while the rest is computed by long-lived
// Python processes (tools/reproduce/plot_runs.py: matplotlib is imported once per process,
// not once per run). Internal to tools/reproduce (writers.cpp).
#pragma once
#include <cstdio>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace helmsman::reproduce {

class FigurePlotter {
 public:
  // `jobs` processes of /usr/bin/python3 `script`, their answers in status_dir/.plot_job<k>.status.
  FigurePlotter(std::string script, std::string status_dir, int jobs);
  ~FigurePlotter();
  FigurePlotter(const FigurePlotter&) = delete;
  FigurePlotter& operator=(const FigurePlotter&) = delete;

  // Starts the processes (they import matplotlib while the first runs are computed).
  void Start();
  // One request ("run DIR" or "optim DIR"); thread-safe.
  void Submit(const std::string& request);
  // Closes the requests, waits for the processes and returns each target's outcome
  // (true: plotted; false: failed, its log says why).
  std::map<std::string, bool> Finish();

 private:
  struct Job {
    std::FILE* in = nullptr;
    std::string status;
  };
  void StartLocked();
  static void Write(Job& j, const std::string& text);

  std::string script_, status_dir_;
  int jobs_;
  std::mutex mu_;
  std::vector<Job> jobs_open_;
  std::size_t next_ = 0;
  bool finished_ = false;
  std::map<std::string, bool> status_;
};

}  // namespace helmsman::reproduce
