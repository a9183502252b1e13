#pragma once
// Runs a scene to its end or to rest: snapshots at the output interval, observables, the
// rest criterion, checkpoints, progress lines, and the summary. One run per output directory
// (locked); an interrupted run continues from its checkpoint with resume_run.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>

#include "sim/io/output_directory.hpp"
#include "sim/io/run_summary.hpp"
#include "sim/scene/scene.hpp"

namespace sandpile {

// What a progress line says, for a caller that wants it as numbers (the Python module).
struct RunProgress {
  double time = 0.0;  // simulated, s
  std::uint64_t step = 0;
  double steps_per_second = 0.0;  // of this session
  std::size_t particles = 0;
  std::size_t above_plate = 0;
  double kinetic_energy = 0.0;    // J
  double eta_seconds = 0.0;       // an upper bound: the run may come to rest sooner
};

struct RunOptions {
  std::filesystem::path out_dir;
  int threads = 1;
  double progress_every_seconds = 5.0;  // wall time between progress lines; <= 0: none
  bool force = false;                   // overwrite an existing run.h5 (else refuse)
  // Simulated seconds between checkpoints; default: the scene's checkpoint_interval, else its
  // output interval. 0: none (SIGINT and SIGTERM still write one).
  std::optional<double> checkpoint_interval;
  bool stop_on_signals = false;  // SIGINT/SIGTERM: write a checkpoint, return interrupted
  // Called with every progress line (so only when progress_every_seconds > 0). Returning false
  // stops the run at a checkpoint, as SIGINT does (summary.stopped_by_caller).
  std::function<bool(const RunProgress&)> on_progress;
};

// Throws SceneError for a scene that cannot run and std::runtime_error for output problems
// (an existing run.h5 without force, a directory another run holds, a full disk).
RunSummary run_scene(const Scene& scene, const RunOptions& options, std::ostream& log);

// Continues the interrupted run in options.out_dir from its checkpoint: the scene is the one
// stored there, run.h5 is cut back to what the checkpoint vouches for and continued, and the
// result is bit-identical to a run that was never interrupted.
RunSummary resume_run(const RunOptions& options, std::ostream& log);

}  // namespace sandpile
