#include "fuzz_support.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace helmsman_fuzz {
namespace fs = std::filesystem;

namespace {

// The directory and the links made in it; the destructor (at exit) unlinks the links first,
// then removes the rest (std::filesystem::remove_all does not follow links either).
struct Work {
  std::string dir;
  std::vector<std::string> links;
  Work() {
    // In memory (/dev/shm, a tmpfs) where there is one: every input is written to a file, and
    // on a disk file system (/tmp here is ext4) the writes cost more than small loads.
    std::error_code ec;
    std::string tmpl =
        fs::is_directory("/dev/shm", ec) && ::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    tmpl += "/helmsman-fuzz-XXXXXX";
    if (::mkdtemp(tmpl.data()) == nullptr)
      throw std::runtime_error("fuzz: cannot make a temporary directory");
    dir = tmpl;
  }
  ~Work() {
    std::error_code ec;
    for (const auto& l : links) fs::remove(l, ec);
    fs::remove_all(dir, ec);
  }
};

Work& TheWork() {
  static Work w;
  return w;
}

}  // namespace

const std::string& WorkDir() { return TheWork().dir; }

std::string MakeDir(const std::string& rel) {
  const std::string d = WorkDir() + "/" + rel;
  fs::create_directories(d);
  return d;
}

void Link(const std::string& target, const std::string& link) {
  std::error_code ec;
  if (fs::is_symlink(link, ec)) return;
  fs::create_symlink(target, link);
  TheWork().links.push_back(link);
}

void WriteFile(const std::string& path, const std::uint8_t* data, std::size_t size) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("fuzz: cannot write " + path);
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n <= 0) {
      ::close(fd);
      throw std::runtime_error("fuzz: cannot write " + path);
    }
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
}

helmsman::PluginHost& Host() {
  static helmsman::PluginHost* host = [] {
    auto* h = new helmsman::PluginHost();
    h->LoadDirectory(PluginDir());
    return h;
  }();
  return *host;
}

void LeakIfSelfTest() {
  static const bool leak = std::getenv("HELMSMAN_FUZZ_LEAK_SELFTEST") != nullptr;
  if (!leak) return;
  char* lost = new char[64];
  Use(lost);  // so that the allocation cannot be optimised away
}

}  // namespace helmsman_fuzz
