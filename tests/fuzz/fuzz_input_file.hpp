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
  static const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("sandpile-fuzz-" + std::to_string(getpid()) + ".dump");
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return path;
}

}  // namespace sandpile::fuzz
