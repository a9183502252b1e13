#pragma once
// A run's checkpoint (docs/FORMAT.md): the simulation's whole state, the run loop's own clocks
// and how far run.h5 had got, so `sandpile run --resume DIR` continues bit for bit. Written to a
// temporary file, synced and renamed over the old one: a checkpoint on disk is always whole.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "sim/io/snapshot_writer.hpp"
#include "sim/simulation.hpp"

namespace sandpile {

// What the run loop keeps beside the simulation.
struct RunLoopState {
  std::optional<double> rest_since;    // the rest detector's clock
  std::uint64_t particle_steps = 0;    // for the summary's throughput
  double wall_seconds = 0.0;           // spent so far, over all sessions
  std::uint64_t first_step = 0;        // step the first session started at (0)
  SnapshotCounts written;              // how far run.h5 is vouched for
  std::string time_step_choice;        // explanation of dt, for the summary
  int threads = 1;                     // the thread count results are reproducible for
  double impact_speed = 0.0;           // m/s, that dt was chosen for: the run guard's speed bound
};

struct Checkpoint {
  std::string scene_toml, scene_path;  // the scene as run (its text, parsed again on resume)
  SimulationState simulation;
  RunLoopState loop;
};

// Writes `file` atomically (FILE.partial, fsync, rename, fsync of the directory).
void write_checkpoint(const std::filesystem::path& file, const Checkpoint& checkpoint);
// Throws std::runtime_error naming the file and what is wrong (missing, damaged, other version).
Checkpoint read_checkpoint(const std::filesystem::path& file);

}  // namespace sandpile
