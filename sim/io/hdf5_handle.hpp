#pragma once
// Owners for HDF5 handles (each closed on every path out, exceptions included) and checked calls
// that turn a failure into an exception carrying HDF5's own reason in one line. Included only
// by the few .cpp files that talk to HDF5 (snapshots, checkpoints, the run-file reader).
#include <hdf5.h>

#include <cerrno>
#include <stdexcept>
#include <string>
#include <utility>

namespace sandpile::hdf5 {

// A failed HDF5 call. disk_full is set when the operating system refused a write for lack of
// space (or a file size limit), so callers can say so in one line.
class Error : public std::runtime_error {
 public:
  Error(const std::string& what, bool disk_full, bool damaged)
      : std::runtime_error(what), disk_full_(disk_full), damaged_(damaged) {}
  bool disk_full() const { return disk_full_; }
  bool damaged() const { return damaged_; }  // a checksum did not match: the file is corrupt

 private:
  bool disk_full_, damaged_;
};

// HDF5 prints its whole error stack to stderr by default (hundreds of lines for one full disk).
// We report errors as exceptions instead, so that printing is switched off for the process.
inline void silence_error_printing() {
  static const bool done = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)done;
}

namespace detail {

struct StackSummary {
  std::string innermost;  // the deepest description: usually the real reason
  bool disk_full = false, damaged = false;
};

inline herr_t visit_error(unsigned depth, const H5E_error2_t* error, void* data) {
  auto* summary = static_cast<StackSummary*>(data);
  const std::string text = error->desc ? error->desc : "";
  if (depth == 0 || summary->innermost.empty()) summary->innermost = text;
  if (text.find("No space left") != std::string::npos || text.find("errno = 28,") != std::string::npos ||
      text.find("File too large") != std::string::npos || text.find("errno = 27,") != std::string::npos) {
    summary->disk_full = true;
  }
  if (text.find("checksum") != std::string::npos || text.find("Fletcher32") != std::string::npos) {
    summary->damaged = true;
  }
  return 0;
}

}  // namespace detail

// Reads the current error stack (then clears it) into an exception about `what`.
inline Error error_for(const std::string& what) {
  const int saved_errno = errno;
  detail::StackSummary summary;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, detail::visit_error, &summary);
  H5Eclear2(H5E_DEFAULT);
  if (saved_errno == ENOSPC || saved_errno == EFBIG) summary.disk_full = true;
  std::string message = what + " failed";
  if (summary.disk_full) message = "disk full (" + what + " failed)";
  else if (!summary.innermost.empty()) message += ": " + summary.innermost;
  return Error(message, summary.disk_full, summary.damaged);
}

inline hid_t check(hid_t id, const std::string& what) {
  if (id < 0) throw error_for(what);
  return id;
}
inline void check(herr_t status, const std::string& what) {
  if (status < 0) throw error_for(what);
}
inline bool check_tri(htri_t answer, const std::string& what) {
  if (answer < 0) throw error_for(what);
  return answer > 0;
}

// Owns one hid_t and closes it with Close. Move-only.
template <herr_t (*Close)(hid_t)>
class Handle {
 public:
  Handle() = default;
  // Takes ownership of the result of an HDF5 call; throws naming `what` if the call failed.
  Handle(hid_t id, const std::string& what) : id_(check(id, what)) {}
  ~Handle() { reset(); }
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, -1)) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, -1);
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  hid_t get() const { return id_; }
  operator hid_t() const { return id_; }
  bool valid() const { return id_ >= 0; }
  // Closes now, reporting a failure (a file's close writes its last metadata).
  void close(const std::string& what) {
    if (id_ < 0) return;
    const hid_t id = std::exchange(id_, -1);
    check(Close(id), what);
  }
  void reset() {
    if (id_ >= 0) Close(std::exchange(id_, -1));  // on unwinding: nothing more to report
  }

 private:
  hid_t id_ = -1;
};

using File = Handle<H5Fclose>;
using Group = Handle<H5Gclose>;
using Dataset = Handle<H5Dclose>;
using Space = Handle<H5Sclose>;
using Type = Handle<H5Tclose>;
using Attribute = Handle<H5Aclose>;
using Properties = Handle<H5Pclose>;

}  // namespace sandpile::hdf5
