#pragma once
// One session of a sweep on this machine: the points not yet finished are run (up to `jobs` at a
// time), the session's wall time is appended to DIR/sessions.csv (the study's record of what each
// chunk cost), and the results table is rewritten. Shared by `sandpile sweep` and `sandpile study`.
#include <chrono>
#include <filesystem>
#include <iosfwd>
#include <string>

#include "cli/sweep/local_farm.hpp"
#include "cli/sweep/results_table.hpp"
#include "cli/sweep/sweep_file.hpp"

namespace sandpile {

struct SweepSessionOutcome {
  std::size_t points_run = 0, points_failed = 0;
  TableCounts table;
};

// The indices of the points without a finished result in `out`.
std::vector<std::size_t> unfinished_points(const Sweep& sweep, const std::filesystem::path& out);

SweepSessionOutcome run_sweep_session(const Sweep& sweep, const std::filesystem::path& out,
                                      const FarmOptions& options, std::ostream& log);

// Appends one line to DIR/sessions.csv (made with its header when new).
void record_session(const std::filesystem::path& out, std::chrono::system_clock::time_point started,
                    double wall_seconds, std::size_t points_run, std::size_t points_failed, const std::string& mode,
                    int jobs, int threads);

}  // namespace sandpile
