#include "sim/io/output_directory.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

namespace sandpile {

OutputLock::OutputLock(const std::filesystem::path& dir) {
  const std::filesystem::path path = OutputFiles{dir}.lock();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(path.string() + ": cannot create the lock file: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int saved = errno;
    char holder[32] = {0};
    const ssize_t got = ::pread(fd_, holder, sizeof holder - 1, 0);
    ::close(fd_);
    fd_ = -1;
    if (saved == EWOULDBLOCK) {
      const std::string pid = got > 0 ? std::string(holder, std::size_t(got)) : std::string("?");
      throw std::runtime_error(dir.string() + ": another sandpile run (pid " + pid.substr(0, pid.find('\n')) +
                               ") is writing into this directory; wait for it or choose another --out");
    }
    throw std::runtime_error(path.string() + ": cannot lock: " + std::strerror(saved));
  }
  // Who holds it, for the message above; not needed for the lock itself.
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) == 0) (void)!::pwrite(fd_, pid.data(), pid.size(), 0);
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the flock
}

void require_writable_directory(const std::filesystem::path& dir) {
  std::error_code error;
  if (std::filesystem::exists(dir, error) && !std::filesystem::is_directory(dir, error)) {
    throw std::runtime_error(dir.string() + ": output directory is a file, not a directory");
  }
  if (!std::filesystem::is_directory(dir, error)) {
    throw std::runtime_error(dir.string() + ": output directory does not exist (create it first, "
                             "e.g. mkdir -p " + dir.string() + ")");
  }
  // A real file, not access(2): root passes access() for directories it cannot write (/proc).
  const auto probe = dir / ".sandpile-write-test";
  {
    std::ofstream out(probe);
    if (!out) throw std::runtime_error(dir.string() + ": output directory is not writable");
  }
  std::filesystem::remove(probe, error);
}

}  // namespace sandpile
