#include "analysis/formats/line_source.hpp"

#include <zlib.h>

#include <stdexcept>

namespace sandpile {

struct LineSource::Impl {
  std::filesystem::path path;
  gzFile file = nullptr;
  ~Impl() {
    if (file) gzclose(file);
  }
};

LineSource::LineSource(const std::filesystem::path& path, const std::string& what) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  // gzopen would open a directory without complaint; only regular files are read.
  if (std::filesystem::is_directory(path)) throw std::runtime_error(path.string() + ": is a directory, not a " + what);
  if (std::filesystem::is_regular_file(path)) impl_->file = gzopen(path.c_str(), "rb");
  if (!impl_->file) throw std::runtime_error(path.string() + ": cannot open the " + what);
  gzbuffer(impl_->file, 1 << 17);
}

LineSource::~LineSource() = default;

bool LineSource::next(std::string& line) {
  line.clear();
  char buffer[4096];
  while (true) {
    if (!gzgets(impl_->file, buffer, sizeof buffer)) {
      int code = Z_OK;
      const char* message = gzerror(impl_->file, &code);
      if (code != Z_OK && code != Z_STREAM_END) {
        throw std::runtime_error(impl_->path.string() + ": cannot read the file (" + message + ")");
      }
      if (line.empty()) return false;
      break;  // a last line without a newline
    }
    line += buffer;
    if (!line.empty() && line.back() == '\n') {
      line.pop_back();
      break;
    }
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

}  // namespace sandpile
