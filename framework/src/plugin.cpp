#include "helmsman/plugin.hpp"

#include <elf.h>
#include <fcntl.h>
#include <link.h>
#include <sys/stat.h>
#include <unistd.h>

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <boost/filesystem.hpp>
#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "helmsman/config.hpp"

namespace helmsman {
namespace {

// True if [offset, offset + length) lies within a file of `size` bytes (no overflow).
bool Within(std::uint64_t offset, std::uint64_t length, std::uint64_t size) {
  return offset <= size && length <= size - offset;
}

}  // namespace

// dlopen maps the file's segments: a file cut short (a truncated copy) would be mapped past
// its end and the first touch of a missing page kills the process with SIGBUS; a FIFO would
// block the open. Neither gets that far.
std::string LibraryFileProblem(const std::string& path) {
  const std::string too_long = PathLengthProblem(path);
  if (!too_long.empty()) return too_long;
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    return std::string("cannot access the file (") + std::strerror(errno) + ")";
  if (!S_ISREG(st.st_mode)) return std::string("it is ") + FileTypeName(st.st_mode) + ", not a regular file";
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return std::string("cannot open the file (") + std::strerror(errno) + ")";
  struct Close {
    int fd;
    ~Close() { ::close(fd); }
  } closer{fd};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) return "it is not a regular file";
  const std::uint64_t size = static_cast<std::uint64_t>(st.st_size);
  auto read_at = [&](void* buf, std::size_t n, std::uint64_t off) {
    std::size_t got = 0;
    while (got < n) {
      const ssize_t r = ::pread(fd, static_cast<char*>(buf) + got, n - got, static_cast<off_t>(off + got));
      if (r < 0 && errno == EINTR) continue;
      if (r <= 0) return false;
      got += static_cast<std::size_t>(r);
    }
    return true;
  };
  const std::string truncated =
      ", past the end of the file (" + std::to_string(size) + " bytes): the file is truncated";
  ElfW(Ehdr) eh;
  if (size < sizeof eh)
    return "the file has " + std::to_string(size) + " bytes, fewer than an ELF header (" +
           std::to_string(sizeof eh) + "): it is truncated or not a library";
  if (!read_at(&eh, sizeof eh, 0)) return "cannot read the ELF header";
  if (std::memcmp(eh.e_ident, ELFMAG, SELFMAG) != 0) return "not an ELF file (no ELF magic number)";
  const unsigned char own_class = sizeof(void*) == 8 ? ELFCLASS64 : ELFCLASS32;
  if (eh.e_ident[EI_CLASS] != own_class)
    return std::string("an ELF file for ") + (eh.e_ident[EI_CLASS] == ELFCLASS32 ? "32" : "64") +
           "-bit code; this Helmsman is " + (own_class == ELFCLASS64 ? "64" : "32") + "-bit";
#if __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  const unsigned char own_data = ELFDATA2LSB;
#else
  const unsigned char own_data = ELFDATA2MSB;
#endif
  if (eh.e_ident[EI_DATA] != own_data) return "an ELF file of the other byte order";
  if (eh.e_type != ET_DYN)
    return "an ELF file that is not a shared library (e_type " + std::to_string(eh.e_type) + ")";
  if (eh.e_phnum == 0 || eh.e_phentsize != sizeof(ElfW(Phdr)))
    return "an ELF file without valid program headers";
  const std::uint64_t ph_bytes = std::uint64_t{eh.e_phnum} * eh.e_phentsize;
  if (!Within(eh.e_phoff, ph_bytes, size))
    return "its program headers end at byte " + std::to_string(eh.e_phoff + ph_bytes) + truncated;
  if (eh.e_shnum != 0) {
    const std::uint64_t sh_bytes = std::uint64_t{eh.e_shnum} * eh.e_shentsize;
    if (!Within(eh.e_shoff, sh_bytes, size))
      return "its section headers end at byte " + std::to_string(eh.e_shoff + sh_bytes) + truncated;
  }
  std::vector<ElfW(Phdr)> ph(eh.e_phnum);
  if (!read_at(ph.data(), ph_bytes, eh.e_phoff)) return "cannot read the program headers";
  for (std::size_t i = 0; i < ph.size(); ++i) {
    if (ph[i].p_filesz == 0) continue;
    if (!Within(ph[i].p_offset, ph[i].p_filesz, size))
      return "its segment " + std::to_string(i) + " ends at byte " +
             std::to_string(ph[i].p_offset + ph[i].p_filesz) + truncated;
  }
  return "";
}

// ---------------------------------------------------------------------------------------
// Registry

void Registry::AddEntry(const std::string& iface, const std::string& type, const std::string& summary,
                        std::shared_ptr<void> f) {
  auto key = std::make_pair(iface, type);
  auto it = index_.find(key);
  if (it != index_.end()) {
    throw PluginError(current_library_ + ": duplicate type: " + iface + " '" + type +
                      "' is already registered by " + entries_[it->second].library +
                      "; remove one of the two libraries or rename the type");
  }
  index_[key] = entries_.size();
  entries_.push_back(Entry{iface, type, current_library_, summary, std::move(f)});
}

void Registry::TruncateTo(std::size_t n) {
  while (entries_.size() > n) {
    index_.erase({entries_.back().interface_name, entries_.back().type_name});
    entries_.pop_back();
  }
}

bool Registry::Has(const std::string& iface, const std::string& type) const {
  return index_.count({iface, type}) > 0;
}

std::vector<std::string> Registry::Known(const std::string& iface) const {
  std::vector<std::string> out;
  for (const auto& e : entries_)
    if (e.interface_name == iface) out.push_back(e.type_name);
  std::sort(out.begin(), out.end());
  return out;
}

const Registry::Entry& Registry::Find(const std::string& iface, const std::string& type,
                                      const ConfigNode& where) const {
  auto it = index_.find({iface, type});
  if (it == index_.end()) {
    std::string known;
    for (const auto& k : Known(iface)) known += (known.empty() ? "" : ", ") + k;
    where.Fail("unknown " + iface + " type '" + type + "'",
               "known types: " + (known.empty() ? std::string("(none loaded)") : known));
  }
  return entries_[it->second];
}

// ---------------------------------------------------------------------------------------
// PluginHost

struct PluginHost::Impl {
  std::vector<boost::dll::shared_library> libs;
};

PluginHost::PluginHost() : impl_(new Impl) { RegisterBuiltins(registry_); }

PluginHost::~PluginHost() = default;

void PluginHost::LoadLibrary(const std::string& path) {
  const std::string bad = LibraryFileProblem(path);
  if (!bad.empty())
    throw PluginError(path + ": cannot load library: " + bad +
                      "; check that it was built for this Helmsman (rebuild or reinstall it)");
  boost::dll::shared_library lib;
  try {
    lib.load(path, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    // Boost's text is "... (dlerror system message: WHY): <errno text>"; the errno text is
    // whatever errno held (often unrelated), so only dlerror's WHY is shown.
    std::string why = e.what();
    const std::string tag = "dlerror system message: ";
    const auto a = why.find(tag);
    const auto b = why.rfind(')');
    if (a != std::string::npos && b != std::string::npos && b > a)
      why = why.substr(a + tag.size(), b - a - tag.size());
    throw PluginError(path + ": cannot load library: " + why + "; check that it was built for this Helmsman");
  }
  if (!lib.has("helmsman_plugin_manifest")) {
    throw PluginError(path +
                      ": not a Helmsman plugin: no 'helmsman_plugin_manifest' symbol; "
                      "define one with HELMSMAN_PLUGIN(name, version, register_fn)");
  }
  auto get = lib.get<const PluginManifest*()>("helmsman_plugin_manifest");
  const PluginManifest* m = get();
  if (m == nullptr) throw PluginError(path + ": helmsman_plugin_manifest() returned null");
  if (m->abi_version != HELMSMAN_PLUGIN_ABI_VERSION) {
    throw PluginError(path + ": built against plugin ABI " + std::to_string(m->abi_version) +
                      ", framework is ABI " + std::to_string(HELMSMAN_PLUGIN_ABI_VERSION) +
                      "; rebuild the plugin");
  }
  if (m->registry_size != sizeof(Registry)) {
    throw PluginError(path + ": plugin saw sizeof(Registry) = " + std::to_string(m->registry_size) +
                      ", framework has " + std::to_string(sizeof(Registry)) + "; rebuild the plugin");
  }
  const std::string fp = m->build_fingerprint ? m->build_fingerprint : "";
  if (fp != HELMSMAN_BUILD_FINGERPRINT) {
    throw PluginError(path + ": build fingerprint '" + fp + "' differs from the framework's '" +
                      HELMSMAN_BUILD_FINGERPRINT + "'; rebuild the plugin with the same compiler");
  }
  if (m->register_types == nullptr) throw PluginError(path + ": manifest has no register function");
  registry_.SetCurrentLibrary(path);
  const std::size_t before = registry_.size();
  try {
    m->register_types(registry_);
  } catch (const std::exception& e) {
    // Roll back while the library (which owns the factories' code) is still loaded.
    registry_.TruncateTo(before);
    registry_.SetCurrentLibrary("built-in");
    if (dynamic_cast<const PluginError*>(&e)) throw;
    throw PluginError(path + ": registration failed: " + e.what());
  }
  registry_.SetCurrentLibrary("built-in");
  infos_.push_back(
      {path, m->library_name ? m->library_name : "?", m->library_version ? m->library_version : "?"});
  impl_->libs.push_back(std::move(lib));
}

void PluginHost::LoadDirectory(const std::string& dir) {
  namespace fs = boost::filesystem;
  const std::string too_long = PathLengthProblem(dir);
  if (!too_long.empty()) throw PluginError(dir + ": plugin directory: " + too_long);
  boost::system::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw PluginError(dir +
                      ": plugin directory does not exist; build the plugins first "
                      "(tools/setup) or pass an existing --plugin-dir");
  }
  std::vector<std::string> files;
  fs::directory_iterator it(dir, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    const fs::path p = it->path();
    const std::string n = p.filename().string();
    if (n.rfind("libhelmsman_plugin_", 0) != 0 || p.extension() != ".so") continue;
    // Only regular files (or links to them) are libraries: a FIFO would block dlopen, a
    // directory or device cannot be one. Anything else is skipped with a warning.
    struct stat st {};
    if (::stat(p.c_str(), &st) != 0) {
      warnings_.push_back(p.string() + ": skipped: cannot access it (" + std::strerror(errno) + ")");
      continue;
    }
    if (!S_ISREG(st.st_mode)) {
      warnings_.push_back(p.string() + ": skipped: it is " + FileTypeName(st.st_mode) +
                          ", not a regular file");
      continue;
    }
    files.push_back(p.string());
  }
  if (ec) throw PluginError(dir + ": cannot read the plugin directory (" + ec.message() + ")");
  std::sort(files.begin(), files.end());
  for (const auto& f : files) LoadLibrary(f);
}

void PluginHost::LoadSearchPath(const std::vector<std::string>& extra) {
  LoadDirectory(DefaultPluginDir());
  if (const char* env = std::getenv("HELMSMAN_PLUGIN_PATH")) {
    std::string path(env), d;
    for (std::size_t i = 0; i <= path.size(); ++i) {
      if (i == path.size() || path[i] == ':') {
        if (!d.empty()) LoadDirectory(d);
        d.clear();
      } else {
        d += path[i];
      }
    }
  }
  for (const auto& d : extra) LoadDirectory(d);
}

std::string FindPluginData(const ConfigNode& n, const std::string& key, const std::string& file_name,
                           const std::string& source_data_dir, const std::string& plugin_name) {
  namespace fs = boost::filesystem;
  if (n.Has(key)) return n.Path(key);
  const fs::path src = fs::path(source_data_dir) / file_name;
  if (fs::exists(src)) return src.string();
  // libhelmsman.so sits in <prefix>/<libdir>; HELMSMAN_LIB_TO_DATA is the relative path
  // from there to <prefix>/share/helmsman (set by framework/CMakeLists.txt, so that a
  // multiarch libdir such as lib/x86_64-linux-gnu works too).
  const fs::path inst =
      (boost::dll::this_line_location().parent_path() / HELMSMAN_LIB_TO_DATA / plugin_name / file_name)
          .lexically_normal();
  if (fs::exists(inst)) return inst.string();
  n.Fail("cannot find the data file '" + file_name + "' (looked in " + src.parent_path().string() + " and " +
             inst.parent_path().string() + ")",
         "give its path as '" + key + ":'");
}

std::string PluginHost::DefaultPluginDir() {
  auto exe = boost::dll::program_location();
  return (exe.parent_path().parent_path() / "lib" / "helmsman" / "plugins").string();
}

}  // namespace helmsman
