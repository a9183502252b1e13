#pragma once
// One run per output directory: an exclusive flock on DIR/.sandpile.lock held for the whole run
// (the kernel drops it when the process dies, even by SIGKILL), and the file names a run owns.
#include <filesystem>

namespace sandpile {

struct OutputFiles {
  std::filesystem::path dir;
  std::filesystem::path run() const { return dir / "run.h5"; }
  std::filesystem::path summary() const { return dir / "summary.json"; }
  std::filesystem::path checkpoint() const { return dir / "checkpoint.h5"; }
  std::filesystem::path lock() const { return dir / ".sandpile.lock"; }
};

class OutputLock {
 public:
  // Throws std::runtime_error if another process holds the directory (naming its pid).
  explicit OutputLock(const std::filesystem::path& dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

// Checks that `dir` exists and is writable; throws std::runtime_error saying what is wrong.
void require_writable_directory(const std::filesystem::path& dir);

}  // namespace sandpile
