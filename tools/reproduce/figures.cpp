#include "figures.hpp"

#include <boost/filesystem.hpp>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <fstream>

namespace helmsman::reproduce {
namespace fs = boost::filesystem;

namespace {
std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}
}  // namespace

FigurePlotter::FigurePlotter(std::string script, std::string status_dir, int jobs)
    : script_(std::move(script)), status_dir_(std::move(status_dir)), jobs_(std::max(1, jobs)) {}

FigurePlotter::~FigurePlotter() { Finish(); }

void FigurePlotter::Start() {
  std::lock_guard<std::mutex> lock(mu_);
  if (jobs_open_.empty() && !finished_) StartLocked();
}

void FigurePlotter::Submit(const std::string& request) {
  std::lock_guard<std::mutex> lock(mu_);
  if (finished_) return;
  if (jobs_open_.empty()) StartLocked();
  Job& j = jobs_open_[next_++ % jobs_open_.size()];
  if (j.in) Write(j, request + "\n");
}

std::map<std::string, bool> FigurePlotter::Finish() {
  std::lock_guard<std::mutex> lock(mu_);
  if (finished_) return status_;
  finished_ = true;
  for (Job& j : jobs_open_) {
    if (j.in) pclose(j.in);
    j.in = nullptr;
    std::ifstream f(j.status);
    std::string line;
    while (std::getline(f, line)) {
      if (line.rfind("ok ", 0) == 0)
        status_[line.substr(3)] = true;
      else if (line.rfind("failed ", 0) == 0)
        status_[line.substr(7)] = false;
    }
    boost::system::error_code ec;
    fs::remove(j.status, ec);
  }
  return status_;
}

void FigurePlotter::StartLocked() {
  for (int k = 0; k < jobs_; ++k) {
    Job j;
    j.status = (fs::path(status_dir_) / (".plot_job" + std::to_string(k) + ".status")).string();
    const std::string cmd = "/usr/bin/python3 " + Quote(script_) + " > " + Quote(j.status) + " 2>&1";
    j.in = popen(cmd.c_str(), "w");
    jobs_open_.push_back(j);
  }
}

// A write to a process that has died must not kill us with SIGPIPE: the signal is blocked
// in this thread for the write, and a pending one is consumed.
void FigurePlotter::Write(Job& j, const std::string& text) {
  sigset_t pipe_set, old;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old);
  const int fd = fileno(j.in);
  std::size_t done = 0;
  bool broken = false;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      broken = true;
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  if (broken) {
    const timespec zero{0, 0};
    sigtimedwait(&pipe_set, nullptr, &zero);
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
}

}  // namespace helmsman::reproduce
