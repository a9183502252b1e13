#pragma once
// Progress of a sweep: points done, running and failed, and an ETA from this session's pace.
#include <chrono>
#include <cstddef>
#include <iosfwd>

namespace sandpile {

class SweepProgress {
 public:
  SweepProgress(std::size_t total, std::size_t already_finished, std::ostream& log);
  void started() { ++running_; }
  void finished(bool ok);  // call report() once the freed slot is refilled
  void report() const;
  std::size_t failed() const { return failed_; }

 private:
  std::size_t total_, done_, done_now_ = 0, failed_ = 0, running_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::ostream& log_;
};

}  // namespace sandpile
