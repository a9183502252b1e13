#pragma once
// Files the reader tests write for themselves, under the temp directory and named by process id,
// so parallel test processes never share one.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace sandpile::testing {

inline std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("sandpile-" + std::to_string(getpid()) + "-" + name);
}

inline std::filesystem::path write_file(const std::string& name, const std::string& text) {
  const auto path = temp_path(name);
  std::ofstream(path) << text;
  return path;
}

}  // namespace sandpile::testing
