// Internal helpers for the HDF5 C API shared by the policy loader and writer (not a public API).
#pragma once

#include <hdf5.h>

#include <mutex>
#include <string>

namespace sa::policies::h5 {

/// Owns an HDF5 identifier and closes it with the right function.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      Reset();
      id_ = o.id_;
      closer_ = o.closer_;
      o.id_ = -1;
    }
    return *this;
  }
  ~Handle() { Reset(); }
  void Reset() {
    if (id_ >= 0 && closer_) closer_(id_);
    id_ = -1;
  }
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_ = -1;
  Closer closer_ = nullptr;
};

/// The serial HDF5 library is not thread-safe: every use in this project takes this lock. The
/// first call also switches off HDF5's automatic error-stack printing (our messages name the file
/// and dataset instead).
std::unique_lock<std::recursive_mutex> Lock();

/// The most specific message on HDF5's current error stack ("" if none), e.g. "truncated file".
std::string LastError();

}  // namespace sa::policies::h5
