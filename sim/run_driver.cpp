#include "sim/run_driver.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "sim/observables.hpp"
#include "sim/run_guard.hpp"
#include "sim/scene/initial_geometry.hpp"
#include "sim/scene/scene_limits.hpp"
#include "sim/scene/random_fill.hpp"
#include "sim/simulation.hpp"
#include "sim/io/snapshot_writer.hpp"
#include "sim/physics/time_step.hpp"

namespace sandpile {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Rest means: the watched particles have all been slower than the threshold for a while,
// checked every millisecond of simulated time from rest_check_from on.
class RestDetector {
 public:
  explicit RestDetector(const Scene& scene) : scene_(scene) {}
  bool enabled() const { return scene_.at_rest_speed > 0.0; }
  // Returns true once rest has lasted at_rest_duration.
  bool update(double time, double max_watched_speed) {
    if (!enabled() || time < scene_.rest_check_from) return false;
    if (max_watched_speed >= scene_.at_rest_speed) {
      since_.reset();
      return false;
    }
    if (!since_) since_ = time;
    return time - *since_ >= scene_.at_rest_duration;
  }
  std::optional<double> since() const { return since_; }

 private:
  const Scene& scene_;
  std::optional<double> since_;
};

}  // namespace

void require_writable_directory(const std::filesystem::path& dir) {
  std::error_code error;
  if (!std::filesystem::is_directory(dir, error)) {
    throw std::runtime_error(dir.string() + ": output directory does not exist (create it first, "
                             "e.g. mkdir -p " + dir.string() + ")");
  }
  const auto probe = dir / ".sandpile-write-test";
  {
    std::ofstream out(probe);
    if (!out) throw std::runtime_error(dir.string() + ": output directory is not writable");
  }
  std::filesystem::remove(probe, error);
}

RunSummary run_scene(const Scene& scene, const RunOptions& options, std::ostream& log) {
  require_writable_directory(options.out_dir);
  omp_set_num_threads(options.threads);
  for (const std::string& w : scene.warnings) log << "warning: " << w << "\n";

  std::vector<ParticleSpec> particles = initial_particles(scene);
  const GeometryReport geometry = check_initial_geometry(scene, particles);
  const TimeStepChoice dt = choose_time_step(scene, particles);
  check_step_count(scene, dt.time_step);
  Simulation sim(scene, particles, dt.time_step);
  const RunGuard guard(scene, dt.impact_speed);

  log << "scene: " << scene.source_path << "\n"
      << "particles: " << sim.particles().size() << ", threads: " << options.threads << "\n"
      << "effects: " << sim.effects().describe() << "\n"
      << "time step: " << dt.time_step << " s (" << dt.explanation << ")\n"
      << "guard: " << guard.describe() << "\n";
  if (geometry.moved) {
    log << "start: separated overlapping spheres: " << geometry.moved << " moved, at most "
        << geometry.largest_move << " m; largest overlap left " << geometry.largest_overlap << " m\n";
  }

  SnapshotWriter writer(options.out_dir / "run.h5", sim, dt.explanation, scene.output_contacts);
  RestDetector rest(scene);
  const double check_every = 1e-3;
  // Sampling times are counted in steps so they do not drift with rounding.
  auto steps_for = [&](double seconds) {
    return std::max<std::uint64_t>(1, std::uint64_t(std::llround(seconds / dt.time_step)));
  };
  const std::uint64_t frame_every = steps_for(scene.output_interval);
  const std::uint64_t observe_every = steps_for(scene.observables_interval);
  const std::uint64_t rest_every = steps_for(check_every);
  const std::uint64_t last_step = std::uint64_t(std::ceil(scene.end_time / dt.time_step - 1e-9));

  writer.write_frame(sim);
  writer.write_observables(sim, observe(sim));
  const auto start = Clock::now();
  auto last_progress = start;
  bool at_rest = false;
  std::uint64_t particle_steps = 0;
  while (sim.step() < last_step && !at_rest) {
    sim.advance();
    particle_steps += sim.particles().size();
    const std::uint64_t s = sim.step();
    if (guard.due(s) || s % frame_every == 0) guard.enforce(sim);  // no bad state reaches run.h5
    if (s % rest_every == 0) at_rest = rest.update(sim.time(), max_watched_speed(sim));
    if (s % observe_every == 0) writer.write_observables(sim, observe(sim));
    // A periodic frame this close to the end would nearly repeat the final one.
    if (s % frame_every == 0 && s + frame_every / 2 < last_step && !at_rest) writer.write_frame(sim);
    if (options.progress_every_seconds > 0.0 &&
        std::chrono::duration<double>(Clock::now() - last_progress).count() >=
            options.progress_every_seconds) {
      last_progress = Clock::now();
      const double elapsed = seconds_since(start);
      const Observables o = observe(sim);
      const double rate = double(s) / elapsed;
      std::ostringstream line;  // its own stream, so the log's number format is untouched
      line << std::fixed << std::setprecision(3) << "t = " << sim.time() << " s  steps/s = "
           << std::setprecision(0) << rate << "  particles = " << o.particle_count
           << "  above plate = " << o.particles_above_plate << std::scientific
           << std::setprecision(3) << "  KE = " << o.kinetic_energy() << " J" << std::fixed
           << std::setprecision(0) << "  ETA <= " << double(last_step - s) / rate << " s\n";
      log << line.str();
      log.flush();
    }
  }
  guard.enforce(sim);
  log << guard.overlap_report() << "\n";
  writer.write_frame(sim);
  const Observables final_state = observe(sim);
  writer.write_observables(sim, final_state);

  RunSummary summary;
  summary.scene_path = scene.source_path;
  summary.effects = sim.effects().describe();
  summary.time_step_choice = dt.explanation;
  summary.threads = options.threads;
  summary.steps = sim.step();
  summary.rebuilds = sim.rebuilds();
  summary.time_step = dt.time_step;
  summary.simulated_time = sim.time();
  summary.wall_seconds = seconds_since(start);
  summary.particle_steps_per_second = double(particle_steps) / std::max(summary.wall_seconds, 1e-9);
  summary.initial_particles = sim.initial_count();
  summary.final_particles = sim.particles().size();
  summary.particles_on_plate = final_state.particles_above_plate;
  summary.frames = writer.frames();
  summary.at_rest = at_rest;
  if (at_rest) summary.rest_time = rest.since();
  summary.final_kinetic_energy = final_state.kinetic_energy();
  write_summary_json(summary, options.out_dir / "summary.json");
  return summary;
}

}  // namespace sandpile
