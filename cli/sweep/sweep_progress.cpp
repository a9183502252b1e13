#include "cli/sweep/sweep_progress.hpp"

#include <iomanip>
#include <ostream>
#include <sstream>

namespace sandpile {

SweepProgress::SweepProgress(std::size_t total, std::size_t already_finished, std::ostream& log)
    : total_(total), done_(already_finished), log_(log) {}

void SweepProgress::finished(bool ok) {
  if (running_ > 0) --running_;
  if (ok) ++done_, ++done_now_;
  else ++failed_;
}

void SweepProgress::report() const {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::ostringstream line;
  line << "sweep: " << done_ << "/" << total_ << " done, " << running_ << " running, " << failed_ << " failed";
  const std::size_t left = total_ - done_ - failed_;
  if (done_now_ > 0 && left > 0) {
    // Points finished per second of wall time in this session, with the parallelism it had.
    line << ", ETA " << std::fixed << std::setprecision(0) << elapsed / double(done_now_) * double(left) << " s";
  }
  line << " (" << std::fixed << std::setprecision(0) << elapsed << " s elapsed)\n";
  log_ << line.str();
  log_.flush();
}

}  // namespace sandpile
