#pragma once
// What a finished run reports (summary.json, and the last lines printed).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sandpile {

// Where a run's wall time went: one entry each output interval of simulated time.
struct TimelineEntry {
  double time = 0.0;          // simulated (s)
  std::uint64_t step = 0;
  double wall_seconds = 0.0;  // since the run began, earlier sessions of a resumed run included
  std::size_t particles = 0;
  std::uint64_t steps_on_one_thread = 0;  // of this session so far
  std::uint64_t rebuilds = 0;             // neighbour-list rebuilds since the run began
};

struct RunSummary {
  std::string scene_path;
  std::optional<double> diameter;  // the scene's d (d50 with a size distribution); none without a fill
  std::string size_distribution;   // sim/scene/size_distribution.hpp describe(); empty for one size
  std::string effects;
  std::string time_step_choice;
  int threads = 1;
  std::uint64_t steps = 0;
  std::uint64_t rebuilds = 0;
  std::uint64_t steps_on_one_thread = 0;  // of this session, where one thread timed faster than the team
  double time_step = 0.0;
  double simulated_time = 0.0;
  double wall_seconds = 0.0;
  double output_seconds = 0.0;  // of this session's wall time, spent writing run.h5 and checkpoints
  double particle_steps_per_second = 0.0;
  std::size_t initial_particles = 0;
  std::size_t final_particles = 0;
  // An [insertion]'s stream: how many spheres it was to pour, how many it poured, and their mass.
  struct Insertion {
    std::size_t planned = 0, inserted = 0;
    double planned_mass_kg = 0.0, inserted_mass_kg = 0.0;
  };
  std::optional<Insertion> insertion;
  std::size_t particles_on_plate = 0;
  std::size_t frames = 0;
  bool at_rest = false;
  std::optional<double> rest_time;  // when the watched particles became (and stayed) slow
  double final_kinetic_energy = 0.0;
  std::optional<std::uint64_t> resumed_from_step;  // set when the run was continued from a checkpoint
  std::vector<TimelineEntry> timeline;  // of the last session
  int interrupted_by_signal = 0;  // SIGINT/SIGTERM stopped the run at a checkpoint (no summary.json then)
  bool stopped_by_caller = false;  // RunOptions::on_progress asked to stop: likewise at a checkpoint
};

void write_summary_json(const RunSummary& summary, const std::filesystem::path& path);

}  // namespace sandpile
