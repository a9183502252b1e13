#pragma once
// Runs a scene to its end or to rest: snapshots at the output interval, observables, the
// rest criterion, progress lines, and the summary.
#include <filesystem>
#include <iosfwd>

#include "sim/io/run_summary.hpp"
#include "sim/scene/scene.hpp"

namespace sandpile {

struct RunOptions {
  std::filesystem::path out_dir;
  int threads = 1;
  double progress_every_seconds = 5.0;  // wall time between progress lines; <= 0: none
};

// Throws SceneError for a scene that cannot run and std::runtime_error for output problems.
RunSummary run_scene(const Scene& scene, const RunOptions& options, std::ostream& log);

// Checks that `dir` exists and is writable; throws std::runtime_error saying what is wrong.
void require_writable_directory(const std::filesystem::path& dir);

}  // namespace sandpile
