#pragma once
// An output directory a command made for itself, taken away again when the command fails before
// writing anything into it: a refused input leaves nothing behind (tests/bad_input checks it).
// A directory that was there before, or that holds anything but a run's lock file, is kept.
#include <exception>
#include <filesystem>
#include <system_error>
#include <utility>

#include "sim/io/output_directory.hpp"

namespace sandpile::cli {

class MadeDirectory {
 public:
  // Call before the command creates `dir`.
  explicit MadeDirectory(std::filesystem::path dir)
      : dir_(std::move(dir)), existed_(std::filesystem::exists(dir_, ignored_)), failures_(std::uncaught_exceptions()) {}
  ~MadeDirectory() {
    if (existed_ || std::uncaught_exceptions() <= failures_) return;  // there before, or no failure
    std::error_code error;
    const std::filesystem::path lock = OutputFiles{dir_}.lock();
    for (std::filesystem::directory_iterator it(dir_, error), end; !error && it != end; it.increment(error)) {
      if (it->path() != lock) return;  // something was written: keep it
    }
    if (error) return;  // unreadable: leave it as it is
    std::filesystem::remove(lock, error);
    std::filesystem::remove(dir_, error);
  }
  MadeDirectory(const MadeDirectory&) = delete;
  MadeDirectory& operator=(const MadeDirectory&) = delete;

 private:
  std::error_code ignored_;
  std::filesystem::path dir_;
  bool existed_;
  int failures_;
};

}  // namespace sandpile::cli
