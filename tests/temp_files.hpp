#pragma once
// Files the reader tests write for themselves, under the temp directory and named by process id,
// so parallel test processes never share one, and removed when the process ends.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

namespace sandpile::testing {

// Every path temp_path() hands out is removed, with all under it, when the test process ends
// normally, so repeated test runs leave nothing behind in the temp directory. Only the process
// that made the registry removes anything: a forked child that ends by returning from main
// (a test that failed inside it) must not delete its parent's files. SANDPILE_KEEP_TEST_FILES=1
// keeps them, for a look after a failure.
class TempPathRegistry {
 public:
  void add(const std::filesystem::path& path) { paths_.push_back(path); }
  ~TempPathRegistry() {
    const char* keep = std::getenv("SANDPILE_KEEP_TEST_FILES");
    if (getpid() != owner_ || (keep && std::string(keep) != "0" && std::string(keep) != "")) return;
    std::error_code ignored;  // already removed by the test, or never created
    for (const auto& path : paths_) std::filesystem::remove_all(path, ignored);
  }

 private:
  pid_t owner_ = getpid();
  std::vector<std::filesystem::path> paths_;
};

inline TempPathRegistry& temp_path_registry() {
  static TempPathRegistry registry;
  return registry;
}

inline std::filesystem::path temp_path(const std::string& name) {
  auto path = std::filesystem::temp_directory_path() / ("sandpile-" + std::to_string(getpid()) + "-" + name);
  temp_path_registry().add(path);
  return path;
}

inline std::filesystem::path write_file(const std::string& name, const std::string& text) {
  const auto path = temp_path(name);
  std::ofstream(path) << text;
  return path;
}

}  // namespace sandpile::testing
