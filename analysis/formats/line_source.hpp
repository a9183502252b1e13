#pragma once
// Text files read line by line, plain or gzip-compressed (.gz) alike: zlib's gzread passes an
// uncompressed file through unchanged, so the dump readers need no second code path.
#include <filesystem>
#include <memory>
#include <string>

namespace sandpile {

class LineSource {
 public:
  // Throws std::runtime_error "PATH: cannot open the WHAT" when it cannot be opened.
  explicit LineSource(const std::filesystem::path& path, const std::string& what = "dump file");
  ~LineSource();
  LineSource(const LineSource&) = delete;
  LineSource& operator=(const LineSource&) = delete;

  // The next line without its end-of-line characters (\n, \r\n); false at the end of the file.
  // Throws naming the file on a read error (a corrupt or truncated .gz).
  bool next(std::string& line);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sandpile
