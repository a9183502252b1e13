#pragma once
// The dump readers take a path: each fuzz input is written to one scratch file per process.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace sandpile::fuzz {

inline std::filesystem::path write_input(const std::uint8_t* data, std::size_t size) {
  // In memory (/dev/shm) where there is one: the readers' file I/O dominates an execution.
  static const std::filesystem::path dir =
      std::filesystem::is_directory("/dev/shm") ? std::filesystem::path("/dev/shm") : std::filesystem::temp_directory_path();
  static const std::filesystem::path path = dir / ("sandpile-fuzz-" + std::to_string(getpid()) + ".dump");
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return path;
}

}  // namespace sandpile::fuzz
