// HDF5 output (Debian's libhdf5, C API): Hdf5File and Hdf5Recorder (helmsman/output.hpp).
#include <hdf5.h>

#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>

#include "helmsman/errors.hpp"
#include "helmsman/output.hpp"

#ifndef HELMSMAN_VERSION
#define HELMSMAN_VERSION "unknown"
#endif

namespace helmsman {
namespace {

// The serial HDF5 library is not thread-safe: every call of this file holds this lock.
std::recursive_mutex& Hdf5Lock() {
  static std::recursive_mutex mu;
  return mu;
}

constexpr unsigned kDeflateLevel = 1;  // fast; with the shuffle filter most of the gain of 9

// Closes an HDF5 identifier at the end of a scope.
struct Id {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Id() {
    if (id >= 0) close(id);
  }
};

// A variable-length UTF-8 string type.
hid_t StringType() {
  const hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  H5Tset_cset(t, H5T_CSET_UTF8);
  return t;
}

}  // namespace

struct Hdf5File::Impl {
  std::string path;
  TemporaryName tmp;
  hid_t file = -1, lcpl = -1;
  std::vector<hid_t> series;
  std::vector<hsize_t> sizes;

  explicit Impl(std::string p) : path(std::move(p)), tmp(path) {}
  [[noreturn]] void Fail(const std::string& what) const {
    throw Error(path + ": HDF5 output: " + what + " (temporary file " + tmp.path() + ")");
  }
  void Check(herr_t e, const std::string& what) const {
    if (e < 0) Fail(what);
  }
  void CheckName(const std::string& name) const {
    if (name.empty() || name.front() == '/' || name.back() == '/' || name.find("//") != std::string::npos ||
        name == "." || name.find("/./") != std::string::npos)
      throw Error(path + ": HDF5 output: '" + name +
                  "' cannot name a dataset; a name has no empty part and no '.' part between '/'");
  }
  void Close() {
    for (hid_t d : series) H5Dclose(d);
    series.clear();
    if (lcpl >= 0) H5Pclose(lcpl);
    lcpl = -1;
  }
};

Hdf5File::Hdf5File(std::string path) : impl_(std::make_unique<Impl>(std::move(path))) {
  std::lock_guard<std::recursive_mutex> lock(Hdf5Lock());
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported as exceptions here
  impl_->file = H5Fcreate(impl_->tmp.path().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (impl_->file < 0) impl_->Fail("cannot create the file");
  impl_->lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(impl_->lcpl, 1);
  H5Pset_char_encoding(impl_->lcpl, H5T_CSET_UTF8);
  Attribute("/", "helmsman_version", std::string(HELMSMAN_VERSION));
}

Hdf5File::~Hdf5File() {
  std::lock_guard<std::recursive_mutex> lock(Hdf5Lock());
  if (impl_->file < 0) return;  // committed
  impl_->Close();
  H5Fclose(impl_->file);
  std::remove(impl_->tmp.path().c_str());
}

int Hdf5File::Series(const std::string& name, const std::string& unit) {
  std::lock_guard<std::recursive_mutex> lock(Hdf5Lock());
  Impl& m = *impl_;
  m.CheckName(name);
  const hsize_t zero = 0, unlimited = H5S_UNLIMITED, chunk = Hdf5Recorder::kChunk;
  Id space{H5Screate_simple(1, &zero, &unlimited), H5Sclose};
  Id dcpl{H5Pcreate(H5P_DATASET_CREATE), H5Pclose};
  m.Check(H5Pset_chunk(dcpl.id, 1, &chunk), "chunk size");
  m.Check(H5Pset_shuffle(dcpl.id), "shuffle filter");
  m.Check(H5Pset_deflate(dcpl.id, kDeflateLevel), "deflate filter");
  m.Check(H5Pset_fill_time(dcpl.id, H5D_FILL_TIME_NEVER), "fill time");  // every value is written
  const hid_t d = H5Dcreate2(m.file, name.c_str(), H5T_IEEE_F64LE, space.id, m.lcpl, dcpl.id, H5P_DEFAULT);
  if (d < 0) m.Fail("cannot create the dataset '" + name + "' (a duplicate name?)");
  m.series.push_back(d);
  m.sizes.push_back(0);
  if (!unit.empty()) Attribute(name, "units", unit);
  return static_cast<int>(m.series.size() - 1);
}

void Hdf5File::Append(int series, const double* values, std::size_t n) {
  if (n == 0) return;
  std::lock_guard<std::recursive_mutex> lock(Hdf5Lock());
  Impl& m = *impl_;
  const hid_t d = m.series.at(static_cast<std::size_t>(series));
  hsize_t& size = m.sizes[static_cast<std::size_t>(series)];
  const hsize_t count = n, grown = size + n;
  m.Check(H5Dset_extent(d, &grown), "cannot extend a dataset");
  Id fspace{H5Dget_space(d), H5Sclose};
  Id mspace{H5Screate_simple(1, &count, nullptr), H5Sclose};
  m.Check(H5Sselect_hyperslab(fspace.id, H5S_SELECT_SET, &size, nullptr, &count, nullptr), "selection");
  m.Check(H5Dwrite(d, H5T_NATIVE_DOUBLE, mspace.id, fspace.id, H5P_DEFAULT, values), "write failed");
  size = grown;
}

void Hdf5File::Numbers(const std::string& name, const std::vector<double>& values, const std::string& unit) {
  std::lock_guard<std::recursive_mutex> lock(Hdf5Lock());
  Append(Series(name, unit), values.data(), values.size());
}

void Hdf5File::Texts(const std::string& name, const std::vector<std::string>& values) {
  std::lock_guard<std::recursive_mutex> lock(Hdf5Lock());
  Impl& m = *impl_;
  m.CheckName(name);
  const hsize_t n = values.size();
  Id type{StringType(), H5Tclose};
  Id space{H5Screate_simple(1, &n, nullptr), H5Sclose};
  Id d{H5Dcreate2(m.file, name.c_str(), type.id, space.id, m.lcpl, H5P_DEFAULT, H5P_DEFAULT), H5Dclose};
  if (d.id < 0) m.Fail("cannot create the dataset '" + name + "' (a duplicate name?)");
  std::vector<const char*> p;
  for (const auto& v : values) p.push_back(v.c_str());
  if (n) m.Check(H5Dwrite(d.id, type.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()), "write failed");
}

void Hdf5File::Attribute(const std::string& object, const std::string& name, const std::string& value) {
  std::lock_guard<std::recursive_mutex> lock(Hdf5Lock());
  Impl& m = *impl_;
  Id obj{H5Oopen(m.file, object.c_str(), H5P_DEFAULT), H5Oclose};
  if (obj.id < 0) m.Fail("no object '" + object + "' for the attribute '" + name + "'");
  Id type{StringType(), H5Tclose};
  Id space{H5Screate(H5S_SCALAR), H5Sclose};
  Id a{H5Acreate2(obj.id, name.c_str(), type.id, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (a.id < 0) m.Fail("cannot create the attribute '" + name + "' of '" + object + "'");
  const char* p = value.c_str();
  m.Check(H5Awrite(a.id, type.id, &p), "attribute write failed");
}

void Hdf5File::Attribute(const std::string& object, const std::string& name,
                         const std::vector<std::string>& values) {
  std::lock_guard<std::recursive_mutex> lock(Hdf5Lock());
  Impl& m = *impl_;
  Id obj{H5Oopen(m.file, object.c_str(), H5P_DEFAULT), H5Oclose};
  if (obj.id < 0) m.Fail("no object '" + object + "' for the attribute '" + name + "'");
  const hsize_t n = values.size();
  Id type{StringType(), H5Tclose};
  Id space{H5Screate_simple(1, &n, nullptr), H5Sclose};
  Id a{H5Acreate2(obj.id, name.c_str(), type.id, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (a.id < 0) m.Fail("cannot create the attribute '" + name + "' of '" + object + "'");
  std::vector<const char*> p;
  for (const auto& v : values) p.push_back(v.c_str());
  if (n) m.Check(H5Awrite(a.id, type.id, p.data()), "attribute write failed");
}

void Hdf5File::Commit() {
  std::lock_guard<std::recursive_mutex> lock(Hdf5Lock());
  Impl& m = *impl_;
  m.Close();
  const herr_t e = H5Fclose(m.file);
  m.file = -1;
  if (e < 0 || std::rename(m.tmp.path().c_str(), m.path.c_str()) != 0) {
    std::remove(m.tmp.path().c_str());
    throw Error(m.path + ": HDF5 output: cannot finish writing");
  }
}

// The appending thread of Hdf5Recorder: full blocks arrive in order through `full` with their
// row counts and are appended column by column; emptied blocks go back through `empty`.
struct Hdf5Recorder::Writer {
  static constexpr std::size_t kMaxQueued = 2;
  Hdf5File* file = nullptr;
  std::vector<int> series;
  std::size_t width = 0;
  std::mutex mu;
  std::condition_variable cv;
  std::deque<std::pair<std::vector<double>, std::size_t>> full;
  std::deque<std::vector<double>> empty;
  bool stop = false, discard = false;
  std::exception_ptr error;  // under mu
  std::thread thread;

  void Run() {
    for (;;) {
      std::pair<std::vector<double>, std::size_t> b;
      {
        std::unique_lock<std::mutex> lock(mu);
        cv.wait(lock, [&] { return !full.empty() || stop; });
        if (full.empty() || discard || error) break;  // stop: everything queued is written
        b = std::move(full.front());
        full.pop_front();
      }
      cv.notify_all();
      try {
        for (std::size_t c = 0; c < width; ++c)
          file->Append(series[c], b.first.data() + c * kChunk, b.second);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        error = std::current_exception();
      }
      {
        std::lock_guard<std::mutex> lock(mu);
        empty.push_back(std::move(b.first));
      }
      cv.notify_all();
    }
  }
};

Hdf5Recorder::Hdf5Recorder(std::string path, std::map<std::string, std::string> attributes,
                           std::map<std::string, std::string> units)
    : path_(std::move(path)), attributes_(std::move(attributes)), units_(std::move(units)) {}

Hdf5Recorder::~Hdf5Recorder() {
  if (writer_) Stop(true);  // an unfinished file_ removes its temporary file
}

void Hdf5Recorder::Begin(const std::vector<std::string>& columns) {
  for (const auto& c : columns)
    if (c.find('/') != std::string::npos)
      throw Error(path_ + ": HDF5 output: the column '" + c +
                  "' has a '/', which HDF5 reads as a group; use --format csv");
  file_ = std::make_unique<Hdf5File>(path_);
  file_->Attribute("/", "columns", columns);
  for (const auto& [k, v] : attributes_) file_->Attribute("/", k, v);
  auto w = std::make_unique<Writer>();
  w->file = file_.get();
  for (const auto& c : columns) w->series.push_back(file_->Series(c, ColumnUnit(c, units_)));
  width_ = w->width = columns.size();
  block_.assign(width_ * kChunk, 0.0);
  rows_ = 0;
  Writer* wp = w.get();
  w->thread = std::thread([wp] { wp->Run(); });
  writer_ = std::move(w);
}

void Hdf5Recorder::Row(const std::vector<double>& values) {
  if (!writer_) throw InternalError(path_ + ": Hdf5Recorder::Row() before Begin()");
  if (values.size() != width_)
    throw InternalError(path_ + ": a row of " + std::to_string(values.size()) + " values for " +
                        std::to_string(width_) + " columns");
  for (std::size_t c = 0; c < width_; ++c) block_[c * kChunk + rows_] = values[c];
  if (++rows_ == kChunk) Hand(false);
}

// Queues the block (waiting while the writer is kMaxQueued blocks behind) and takes an
// emptied one; rethrows the writer's error.
void Hdf5Recorder::Hand(bool last) {
  Writer& w = *writer_;
  std::vector<double> next;
  {
    std::unique_lock<std::mutex> lock(w.mu);
    w.cv.wait(lock, [&] { return w.full.size() < Writer::kMaxQueued || w.error; });
    if (w.error) std::rethrow_exception(w.error);
    if (rows_) w.full.emplace_back(std::move(block_), rows_);
    if (!w.empty.empty()) {
      next = std::move(w.empty.front());
      w.empty.pop_front();
    }
  }
  w.cv.notify_all();
  rows_ = 0;
  if (last) return;
  block_ = std::move(next);
  block_.resize(width_ * kChunk);
}

void Hdf5Recorder::Stop(bool discard) {
  Writer& w = *writer_;
  {
    std::lock_guard<std::mutex> lock(w.mu);
    w.stop = true;
    w.discard = discard;
  }
  w.cv.notify_all();
  if (w.thread.joinable()) w.thread.join();
}

void Hdf5Recorder::End() {
  if (!writer_) throw InternalError(path_ + ": Hdf5Recorder::End() before Begin()");
  try {
    Hand(true);
  } catch (...) {
    Abort();
    throw;
  }
  Stop(false);
  const std::exception_ptr error = writer_->error;
  writer_.reset();
  if (error) {
    file_.reset();
    std::rethrow_exception(error);
  }
  file_->Commit();
  file_.reset();
}

void Hdf5Recorder::Abort() {
  if (writer_) Stop(true);
  writer_.reset();
  file_.reset();
}

}  // namespace helmsman
