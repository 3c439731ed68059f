#include "helmsman/output.hpp"

#include <fnmatch.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <thread>
#include <charconv>
#include <boost/filesystem.hpp>
#include <cstdio>
#include <cstring>
#include <iomanip>
#include <sstream>

#include "helmsman/errors.hpp"

namespace helmsman {
namespace {
std::string TmpName(const std::string& path) { return path + ".tmp." + std::to_string(::getpid()); }

// Temporary files being written, for the signal handler: fixed slots whose state is atomic
// (free -> claimed while the path is copied -> ready), so the handler reads them without
// locks or allocation and never sees a half-copied path.
constexpr int kSlots = 64;
constexpr std::size_t kPathMax = 4096;
enum SlotState : int { kFree = 0, kClaimed = 1, kReady = 2 };
struct TmpSlot {
  std::atomic<int> state{kFree};
  char path[kPathMax];
};
TmpSlot g_tmp[kSlots];

int RegisterTmp(const std::string& tmp) {
  if (tmp.size() >= kPathMax) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!g_tmp[i].state.compare_exchange_strong(expected, kClaimed)) continue;
    std::memcpy(g_tmp[i].path, tmp.c_str(), tmp.size() + 1);
    g_tmp[i].state.store(kReady);
    return i;
  }
  return -1;  // more than kSlots at once: that file is simply not cleaned on a signal
}
void UnregisterTmp(int slot) {
  if (slot >= 0) g_tmp[slot].state.store(kFree);
}

extern "C" void CleanupAndDie(int sig) {
  for (auto& t : g_tmp)
    if (t.state.load() == kReady) ::unlink(t.path);
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}
}  // namespace

void InstallInterruptCleanup() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::signal(sig, CleanupAndDie);
}

OutputDir::~OutputDir() {
  if (keep_) return;
  boost::system::error_code ec;
  for (auto it = created_.rbegin(); it != created_.rend(); ++it)
    if (boost::filesystem::is_empty(*it, ec) && !ec) boost::filesystem::remove(*it, ec);
}

void OutputDir::Create() {
  namespace fs = boost::filesystem;
  const fs::path target = fs::absolute(path_);
  if (fs::exists(target) && !fs::is_directory(target))
    throw ConfigError(path_ +
                      ": error: output directory: the path exists and is not a directory; "
                      "give a new or an existing directory");
  std::vector<fs::path> missing;
  for (fs::path p = target; !p.empty() && !fs::exists(p); p = p.parent_path()) missing.push_back(p);
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    boost::system::error_code ec;
    if (!fs::create_directory(*it, ec) && ec)
      throw ConfigError(path_ + ": error: output directory: cannot create " + it->string() + " (" +
                        ec.message() + "); give a writable directory");
    created_.push_back(it->string());
  }
}

std::string OutputDir::File(const std::string& name) {
  Create();
  return (boost::filesystem::path(path_) / name).string();
}

void WriteFileAtomic(const std::string& path, const std::string& text) {
  const std::string tmp = TmpName(path);
  struct Registered {
    int slot;
    ~Registered() { UnregisterTmp(slot); }
  } reg{RegisterTmp(tmp)};
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path + ": cannot write (temporary file " + tmp + ")");
    out << text;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw Error(path + ": write failed");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw Error(path + ": cannot rename " + tmp + " into place");
  }
}

char* FormatShortest(char* out, double v) { return std::to_chars(out, out + 32, v).ptr; }

// The formatting thread of CsvRecorder: blocks of rows arrive in order through `full`, are
// formatted into `text` and written in pieces of about 1 MiB; emptied blocks go back
// through `empty`. A column whose value is bitwise the previous row's reuses that text.
struct CsvRecorder::Writer {
  static constexpr std::size_t kText = 1 << 20;
  static constexpr std::size_t kBlockValues = 1 << 15;  // doubles per block (256 KiB)
  static constexpr std::size_t kMaxQueued = 4;

  std::FILE* file = nullptr;
  std::size_t width = 0;
  std::mutex mu;
  std::condition_variable cv;
  std::deque<std::vector<double>> full, empty;
  bool stop = false, discard = false, failed = false;  // under mu
  std::thread thread;
  // Thread-side state.
  bool write_error = false;
  std::vector<char> text;
  std::size_t used = 0;
  std::vector<std::uint64_t> last_bits;
  std::vector<std::array<char, 32>> last_text;
  std::vector<unsigned char> last_len;

  void Put(const char* p, std::size_t n) {
    if (text.size() - used < n) Drain();
    std::memcpy(text.data() + used, p, n);
    used += n;
  }
  void Drain() {
    if (used && !write_error && std::fwrite(text.data(), 1, used, file) != used) write_error = true;
    used = 0;
  }
  void Format(const std::vector<double>& b) {
    const std::size_t rows = width ? b.size() / width : 0;
    for (std::size_t r = 0; r < rows; ++r) {
      if (text.size() - used < 33 * width + 1) Drain();
      char* p = text.data() + used;
      const double* v = b.data() + r * width;
      for (std::size_t i = 0; i < width; ++i) {
        if (i) *p++ = ',';
        std::uint64_t bits;
        std::memcpy(&bits, &v[i], sizeof bits);
        if (bits != last_bits[i] || last_len[i] == 0) {
          char* e = FormatShortest(last_text[i].data(), v[i]);
          last_len[i] = static_cast<unsigned char>(e - last_text[i].data());
          last_bits[i] = bits;
        }
        // All 32 bytes (the row has room for 33 a column): a copy of known size is two
        // register moves, where one of last_len[i] bytes compiled to `rep movsq`, which
        // was half of this loop's time.
        std::memcpy(p, last_text[i].data(), sizeof last_text[i]);
        p += last_len[i];
      }
      *p++ = '\n';
      used = static_cast<std::size_t>(p - text.data());
    }
  }
  void Run() {
    for (;;) {
      std::vector<double> b;
      {
        std::unique_lock<std::mutex> lock(mu);
        cv.wait(lock, [&] { return !full.empty() || stop; });
        if (full.empty() || discard) break;  // stop: everything queued has been written
        b = std::move(full.front());
        full.pop_front();
      }
      cv.notify_all();
      if (!write_error) Format(b);
      b.clear();
      {
        std::lock_guard<std::mutex> lock(mu);
        empty.push_back(std::move(b));
        failed = failed || write_error;
      }
      cv.notify_all();
    }
    if (!discard) Drain();
    std::lock_guard<std::mutex> lock(mu);
    failed = failed || write_error;
  }
};

CsvRecorder::CsvRecorder(std::string path) : path_(std::move(path)), tmp_(TmpName(path_)) {}

CsvRecorder::~CsvRecorder() {
  if (writer_) Abort();
}

void CsvRecorder::Begin(const std::vector<std::string>& columns) {
  slot_ = RegisterTmp(tmp_);
  std::FILE* f = std::fopen(tmp_.c_str(), "wb");
  if (!f) {
    UnregisterTmp(slot_);
    slot_ = -1;
    throw Error(path_ + ": cannot write (temporary file " + tmp_ + ")");
  }
  std::setvbuf(f, nullptr, _IONBF, 0);  // the writer buffers
  auto w = std::make_unique<Writer>();
  w->file = f;
  width_ = w->width = columns.size();
  w->text.assign(std::max(Writer::kText, 64 * (columns.size() + 1)), '\0');
  w->last_bits.assign(width_, 0);
  w->last_text.resize(width_);
  w->last_len.assign(width_, 0);
  std::string head;
  for (std::size_t i = 0; i < columns.size(); ++i) head += (i ? "," : "") + columns[i];
  head += "\n";
  w->Put(head.data(), head.size());
  w->Drain();
  Writer* wp = w.get();
  w->thread = std::thread([wp] { wp->Run(); });
  writer_ = std::move(w);
  block_.clear();
  block_.reserve(std::max(Writer::kBlockValues, width_));
}

void CsvRecorder::Row(const std::vector<double>& values) {
  if (!writer_) throw InternalError(path_ + ": CsvRecorder::Row() before Begin()");
  if (values.size() != width_)
    throw InternalError(path_ + ": a row of " + std::to_string(values.size()) + " values for " +
                        std::to_string(width_) + " columns");
  block_.insert(block_.end(), values.begin(), values.end());
  if (block_.size() + width_ <= std::max(Writer::kBlockValues, width_)) return;
  Writer& w = *writer_;
  std::vector<double> next;
  {
    std::unique_lock<std::mutex> lock(w.mu);
    w.cv.wait(lock, [&] { return w.full.size() < Writer::kMaxQueued || w.failed; });
    if (w.failed) throw Error(path_ + ": write failed (temporary file " + tmp_ + ")");
    w.full.push_back(std::move(block_));
    if (!w.empty.empty()) {
      next = std::move(w.empty.front());
      w.empty.pop_front();
    }
  }
  w.cv.notify_all();
  block_ = std::move(next);
  block_.clear();
  block_.reserve(std::max(Writer::kBlockValues, width_));
}

void CsvRecorder::Stop(bool discard) {
  Writer& w = *writer_;
  {
    std::lock_guard<std::mutex> lock(w.mu);
    if (!discard && !block_.empty()) w.full.push_back(std::move(block_));
    w.stop = true;
    w.discard = discard;
  }
  w.cv.notify_all();
  if (w.thread.joinable()) w.thread.join();
  block_.clear();
}

void CsvRecorder::End() {
  if (!writer_) throw InternalError(path_ + ": CsvRecorder::End() before Begin()");
  Stop(false);
  bool ok = !writer_->failed;
  if (std::fclose(writer_->file) != 0) ok = false;
  writer_.reset();
  ok = ok && std::rename(tmp_.c_str(), path_.c_str()) == 0;
  if (!ok) std::remove(tmp_.c_str());
  UnregisterTmp(slot_);
  slot_ = -1;
  if (!ok) throw Error(path_ + ": cannot finish writing");
}

void CsvRecorder::Abort() {
  if (writer_) {
    Stop(true);
    std::fclose(writer_->file);
    writer_.reset();
  }
  std::remove(tmp_.c_str());
  UnregisterTmp(slot_);
  slot_ = -1;
}

TemporaryName::TemporaryName(const std::string& path) : tmp_(TmpName(path)), slot_(RegisterTmp(tmp_)) {}
TemporaryName::~TemporaryName() { UnregisterTmp(slot_); }

std::vector<std::size_t> SelectColumns(const std::vector<std::string>& columns,
                                       const std::vector<std::string>& patterns,
                                       std::vector<std::size_t>* unmatched) {
  std::vector<char> hit(patterns.size(), 0);
  std::vector<std::size_t> keep;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    bool any = false;
    for (std::size_t p = 0; p < patterns.size(); ++p)
      if (::fnmatch(patterns[p].c_str(), columns[c].c_str(), 0) == 0) {
        hit[p] = 1;
        any = true;
      }
    if (any) keep.push_back(c);
  }
  if (unmatched) {
    unmatched->clear();
    for (std::size_t p = 0; p < patterns.size(); ++p)
      if (!hit[p]) unmatched->push_back(p);
  }
  return keep;
}

std::string ListColumns(const std::vector<std::string>& columns) {
  constexpr std::size_t kShown = 12;
  std::string out;
  for (std::size_t i = 0; i < columns.size() && i < kShown; ++i) out += (i ? ", " : "") + columns[i];
  if (columns.size() > kShown) out += ", ... (" + std::to_string(columns.size()) + " columns)";
  return out;
}

void ColumnFilter::Begin(const std::vector<std::string>& columns) {
  std::vector<std::string> names;
  for (std::size_t k : keep_) names.push_back(columns.at(k));
  row_.assign(keep_.size(), 0.0);
  inner_.Begin(names);
}

void ColumnFilter::Row(const std::vector<double>& values) {
  for (std::size_t i = 0; i < keep_.size(); ++i) row_[i] = values[keep_[i]];
  inner_.Row(row_);
}

std::string ColumnUnit(const std::string& column, const std::map<std::string, std::string>& known) {
  const auto it = known.find(column);
  if (it != known.end()) return it->second;
  if (column == "t_s") return "s";
  if (column == "T") return "1";  // t u1 / L
  const std::size_t dot = column.rfind('.');
  const std::string last = dot == std::string::npos ? column : column.substr(dot + 1);
  const bool vessel_field = dot != std::string::npos && column.find('.') == dot;  // "<v>.<field>"
  if (vessel_field && (last == "u" || last == "v")) return "u1";
  if (vessel_field && last == "r") return "rad/T";
  if (column.rfind("rel.", 0) == 0 && (last == "ADX" || last == "ADY")) return "L";
  static const std::pair<const char*, const char*> kSuffixes[] = {
      {"_deg_s", "deg/s"}, {"_rad_s", "rad/s"}, {"_m_s", "m/s"}, {"_deg", "deg"},
      {"_rad", "rad"},     {"_kt", "kn"},       {"_rps", "1/s"}, {"_L", "L"},
      {"_m", "m"},         {"_s", "s"},         {"_N", "N"}};
  for (const auto& [suffix, unit] : kSuffixes) {
    const std::size_t n = std::strlen(suffix);
    if (last.size() > n && last.compare(last.size() - n, n, suffix) == 0) return unit;
  }
  return "";
}

std::vector<double> MemoryRecorder::Column(const std::string& name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i] == name) {
      std::vector<double> c;
      c.reserve(rows_.size());
      for (const auto& r : rows_) c.push_back(r[i]);
      return c;
    }
  }
  throw InternalError("no recorded column '" + name + "'");
}

}  // namespace helmsman
