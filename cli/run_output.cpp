#include "cli/run_output.hpp"

#include <stdexcept>

namespace sandpile::cli {

std::filesystem::path output_directory_of(const std::string& scene, const std::string& out) {
  return out.empty() ? std::filesystem::path("out") / std::filesystem::path(scene).stem() : std::filesystem::path(out);
}

std::filesystem::path prepare_output_directory(const std::string& scene, const std::string& out) {
  const std::filesystem::path dir = output_directory_of(scene, out);
  if (!out.empty() && std::filesystem::exists(dir) && !std::filesystem::is_directory(dir)) {
    throw std::runtime_error(out + ": is a file, not a directory; --out names the directory that "
                             "run.h5 and summary.json are written into");
  }
  if (out.empty()) {
    std::filesystem::create_directories(dir);
  } else if (!std::filesystem::exists(dir) && std::filesystem::is_directory(dir.parent_path().empty() ? "." : dir.parent_path())) {
    std::filesystem::create_directory(dir);
  }
  return dir;
}

}  // namespace sandpile::cli
