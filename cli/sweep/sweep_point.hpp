#pragma once
// One point of a sweep: its run and its analysis (angle by the default tail criterion with its
// window sensitivity, spheres on the plate, time to rest, final F_t and M), written as
// DIR/points/NNNN/result.json atomically, so a point is finished exactly when that file exists.
#include <filesystem>
#include <string>

#include "cli/sweep/sweep_file.hpp"

namespace sandpile {

std::filesystem::path point_directory(const std::filesystem::path& out, std::size_t index);
std::filesystem::path point_result(const std::filesystem::path& out, std::size_t index);
// True when the point's result exists and was made from the same overrides.
bool point_finished(const std::filesystem::path& out, const SweepPoint& point);

struct PointOptions {
  int threads = 1;
  bool keep_run = true;  // false: delete run.h5 once analysed (large sweeps)
};

// Runs the point from scratch (an earlier half-finished attempt is removed first) and writes
// its result; a failure is written as result.json with status "failed" and rethrown.
void run_point(const Sweep& sweep, const SweepPoint& point, const std::filesystem::path& out,
               const PointOptions& options);

// Writes `text` to `path` through a temporary file and a rename: readers see all or nothing.
void write_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace sandpile
