#include "sim/run_driver.hpp"

#include <omp.h>

#include <signal.h>  // sigaction

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <iomanip>
#include <limits>
#include <mutex>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "sim/io/checkpoint.hpp"
#include "sim/run_cadence.hpp"
#include "sim/run_guard.hpp"
#include "sim/scene/damping_report.hpp"
#include "sim/scene/initial_geometry.hpp"
#include "sim/scene/scene_limits.hpp"
#include "sim/io/snapshot_writer.hpp"
#include "sim/observables.hpp"
#include "sim/physics/time_step.hpp"
#include "sim/scene/random_fill.hpp"
#include "sim/scene/scene_parser.hpp"
#include "sim/simulation.hpp"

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
  RestDetector(const Scene& scene, std::optional<double> since) : scene_(scene), since_(since) {}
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
  // Whether update(time, ...) could return true: the run may end at that step, if every watched
  // particle is still slow then.
  bool could_end_at(double time) const {
    if (!enabled() || time < scene_.rest_check_from) return false;
    return time - since_.value_or(time) >= scene_.at_rest_duration;
  }
  std::optional<double> since() const { return since_; }

 private:
  const Scene& scene_;
  std::optional<double> since_;
};

// SIGINT/SIGTERM only raise this flag; the loop checkpoints and stops between steps.
volatile std::sig_atomic_t stop_signal = 0;
extern "C" void request_stop(int signal) { stop_signal = signal; }

// Installed by the first run that asks and restored, exactly as it was (sigaction: its flags too,
// so Python's handler, installed without SA_RESTART, still interrupts blocking calls), by the
// last to finish: runs may overlap in threads of one process (the Python module's), and a signal
// then stops them all.
class StopOnSignals {
 public:
  explicit StopOnSignals(bool enabled) : enabled_(enabled) {
    if (!enabled_) return;
    const std::lock_guard<std::mutex> lock(mutex());
    if (users()++ > 0) return;
    stop_signal = 0;
    struct sigaction ours {};
    ours.sa_handler = request_stop;
    sigemptyset(&ours.sa_mask);
    sigaction(SIGINT, &ours, &previous(0));
    sigaction(SIGTERM, &ours, &previous(1));
  }
  ~StopOnSignals() {
    if (!enabled_) return;
    const std::lock_guard<std::mutex> lock(mutex());
    if (--users() > 0) return;
    sigaction(SIGINT, &previous(0), nullptr);
    sigaction(SIGTERM, &previous(1), nullptr);
  }
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  static int& users() {
    static int n = 0;
    return n;
  }
  static struct sigaction& previous(int which) {
    static struct sigaction saved[2];
    return saved[which];
  }
  bool enabled_;
};

void set_threads(int threads, std::ostream& log) {
  const int cores = omp_get_num_procs();
  if (threads > cores) {
    log << "warning: --threads " << threads << " exceeds the " << cores
        << " cores available; threads beyond the core count only slow the run down\n";
  }
  omp_set_num_threads(threads);
}

void remove_if_there(const std::filesystem::path& file) {
  std::error_code error;
  std::filesystem::remove(file, error);
  if (error) throw std::runtime_error(file.string() + ": cannot remove the stale file: " + error.message());
}

// One session of the time loop, fresh or resumed; everything it keeps across a checkpoint is
// in the simulation, the writer and `loop`.
RunSummary run_loop(const Scene& scene, Simulation& sim, SnapshotWriter& writer, RunLoopState loop,
                    const RunOptions& options, std::ostream& log) {
  const OutputFiles files{options.out_dir};
  const double dt = sim.time_step();
  RestDetector rest(scene, loop.rest_since);
  const RunGuard guard(scene, loop.impact_speed);
  const double checkpoint_seconds =
      options.checkpoint_interval.value_or(scene.checkpoint_interval.value_or(scene.output_interval));
  // Sampling times are counted in steps so they do not drift with rounding.
  const RunCadence cadence(scene, dt, checkpoint_seconds);
  const std::uint64_t frame_every = cadence.frame_every, observe_every = cadence.observe_every;
  const std::uint64_t rest_every = cadence.rest_every, checkpoint_every = cadence.checkpoint_every;
  const std::uint64_t last_step = cadence.last_step;

  const auto start = Clock::now();
  const std::uint64_t session_first_step = sim.step();
  // The wall time of this session's writing (snapshots, observables, checkpoints), measured
  // around each write: what the output costs, without the noise of comparing two whole runs.
  double output_seconds = 0.0;
  auto timed = [&](auto&& write) {
    const auto began = Clock::now();
    write();
    output_seconds += seconds_since(began);
  };
  auto save = [&] {
    timed([&] {
      loop.rest_since = rest.since();
      loop.written = writer.counts();
      Checkpoint k{scene.source_text, scene.source_path, sim.export_state(), loop};
      k.loop.wall_seconds = loop.wall_seconds + seconds_since(start);  // earlier sessions and this one
      write_checkpoint(files.checkpoint(), k);
    });
  };
  if (sim.step() == 0 && checkpoint_every > 0) save();  // a run killed at any moment can resume

  auto last_progress = start;
  std::vector<TimelineEntry> timeline;
  bool at_rest = false;
  int interrupted_by = 0;
  bool caller_stops = false, stopped = false;
  while (sim.step() < last_step && !at_rest) {
    if (stop_signal != 0 || caller_stops) {
      interrupted_by = stop_signal;
      stopped = true;
      save();
      break;
    }
    // Decided before the step, so the progress line's observables read fresh contacts too.
    const bool progress_due = options.progress_every_seconds > 0.0 &&
                              std::chrono::duration<double>(Clock::now() - last_progress).count() >=
                                  options.progress_every_seconds;
    // The rest test reads no contacts, but a test that ends the run is followed by the final
    // frame: that step keeps them. time() + dt is the sum the step will form.
    const std::uint64_t next = sim.step() + 1;
    const bool rest_may_end = next % rest_every == 0 && rest.could_end_at(sim.time() + dt);
    sim.advance(progress_due || rest_may_end || guard.wants_contacts() || cadence.reads_contacts_after(next));
    loop.particle_steps += sim.particles().size();
    const std::uint64_t s = sim.step();
    // No bad state reaches run.h5; a step the guard asked to keep is looked at closely.
    if (guard.due(s) || s % frame_every == 0 || guard.wants_contacts()) guard.enforce(sim);
    if (s % frame_every == 0) {
      timeline.push_back({sim.time(), s, loop.wall_seconds + seconds_since(start), sim.particles().size(),
                          sim.steps_on_one_thread(), sim.rebuilds()});
    }
    if (s % rest_every == 0) {
      // Nothing is at rest while spheres are still to pour (a stream held up by an occupied region too).
      const Inserter* stream = sim.inserter();
      const bool pouring = stream && stream->inserted() < stream->planned();
      at_rest = rest.update(sim.time(), pouring ? std::numeric_limits<double>::infinity() : max_watched_speed(sim));
    }
    if (s % observe_every == 0) timed([&] { writer.write_observables(sim, observe(sim)); });
    // A periodic frame this close to the end would nearly repeat the final one.
    if (s % frame_every == 0 && s + frame_every / 2 < last_step && !at_rest) timed([&] { writer.write_frame(sim); });
    // Not once at rest: the loop ends there, and a resumed run would not know it had.
    if (checkpoint_every > 0 && s % checkpoint_every == 0 && !at_rest && s < last_step) save();
    if (progress_due) {
      last_progress = Clock::now();
      const double elapsed = seconds_since(start);
      const Observables o = observe(sim);
      const double rate = double(s - session_first_step) / elapsed;
      const double eta = double(last_step - s) / rate;
      std::ostringstream line;  // its own stream, so the log's number format is untouched
      line << std::fixed << std::setprecision(3) << "t = " << sim.time() << " s  steps/s = "
           << std::setprecision(0) << rate << "  particles = " << o.particle_count
           << "  above plate = " << o.particles_above_plate << std::scientific
           << std::setprecision(3) << "  KE = " << o.kinetic_energy() << " J" << std::fixed
           << std::setprecision(0) << "  ETA <= " << eta << " s\n";
      log << line.str();
      log.flush();
      if (options.on_progress) {
        caller_stops = !options.on_progress({sim.time(), s, rate, o.particle_count, o.particles_above_plate,
                                             o.kinetic_energy(), eta});
      }
    }
  }

  RunSummary summary;
  summary.scene_path = scene.source_path;
  if (scene.fill) {
    summary.diameter = scene.fill->diameter;
    if (scene.fill->size_distribution) summary.size_distribution = describe(*scene.fill->size_distribution);
  }
  summary.effects = sim.effects().describe();
  summary.time_step_choice = loop.time_step_choice;
  summary.threads = options.threads;
  summary.steps = sim.step();
  summary.rebuilds = sim.rebuilds();
  summary.steps_on_one_thread = sim.steps_on_one_thread();
  summary.time_step = dt;
  summary.simulated_time = sim.time();
  summary.wall_seconds = loop.wall_seconds + seconds_since(start);
  summary.output_seconds = output_seconds;
  summary.particle_steps_per_second = double(loop.particle_steps) / std::max(summary.wall_seconds, 1e-9);
  summary.initial_particles = sim.initial_count();
  summary.final_particles = sim.particles().size();
  if (const Inserter* stream = sim.inserter()) {
    summary.insertion = RunSummary::Insertion{stream->planned(), stream->inserted(), scene.insertion->plan.total_mass,
                                              stream->inserted_mass()};
  }
  summary.timeline = std::move(timeline);
  if (session_first_step > 0) summary.resumed_from_step = session_first_step;
  if (stopped) {
    writer.close();
    summary.frames = writer.frames();
    summary.interrupted_by_signal = interrupted_by;
    summary.stopped_by_caller = caller_stops && interrupted_by == 0;
    return summary;
  }

  guard.enforce(sim);
  log << guard.overlap_report() << "\n";
  if (const Inserter* stream = sim.inserter()) {
    log << "insertion: " << stream->inserted() << " of " << stream->planned() << " spheres poured ("
        << stream->inserted_mass() << " of " << scene.insertion->plan.total_mass << " kg)";
    if (stream->inserted() < stream->planned()) {
      log << "; warning: the run ended before the stream did (the region was still occupied, or end_time "
             "came first)";
    }
    log << "\n";
  }
  writer.write_frame(sim);
  const Observables final_state = observe(sim);
  writer.write_observables(sim, final_state);
  writer.close();
  summary.particles_on_plate = final_state.particles_above_plate;
  summary.frames = writer.frames();
  summary.at_rest = at_rest;
  if (at_rest) summary.rest_time = rest.since();
  summary.final_kinetic_energy = final_state.kinetic_energy();
  write_summary_json(summary, files.summary());
  remove_if_there(files.checkpoint());  // the run is complete: nothing left to resume
  return summary;
}

void print_header(const Scene& scene, const Simulation& sim, const RunLoopState& loop, int threads,
                  std::ostream& log) {
  log << "scene: " << scene.source_path << "\n"
      << "particles: " << sim.particles().size();
  if (const Inserter* stream = sim.inserter()) {
    log << " (and " << stream->planned() - stream->inserted() << " still to pour from the [insertion] stream)";
  }
  log << ", threads: " << threads << "\n";
  if (scene.fill && scene.fill->size_distribution) {
    double smallest = 0.0, largest = 0.0;
    const auto& radius = sim.particles().radius;
    if (!radius.empty()) {
      smallest = 2.0 * *std::min_element(radius.begin(), radius.end());
      largest = 2.0 * *std::max_element(radius.begin(), radius.end());
    }
    log << "sizes: " << describe(*scene.fill->size_distribution) << "; drawn " << smallest << " to " << largest
        << " m; the scene's d is d50 = " << scene.fill->diameter << " m\n";
  }
  log << "effects: " << sim.effects().describe() << "\n"
      << "damping: " << describe_damping(scene) << "\n"
      << "time step: " << sim.time_step() << " s (" << loop.time_step_choice << ")\n"
      << "guard: " << RunGuard(scene, loop.impact_speed).describe() << "\n";
}

}  // namespace

RunSummary run_scene(const Scene& scene, const RunOptions& options, std::ostream& log) {
  const StopOnSignals signals(options.stop_on_signals);  // early: a signal during the fill still checkpoints
  require_writable_directory(options.out_dir);
  const OutputLock lock(options.out_dir);
  const OutputFiles files{options.out_dir};
  std::error_code error;
  if (std::filesystem::exists(files.run(), error) && !options.force) {
    throw std::runtime_error(files.run().string() + " already exists: give --force to overwrite it, --resume to "
                             "continue an interrupted run, or another --out");
  }
  // Whatever an earlier run left here is not this run's: a failed run must not leave its partial
  // run.h5 beside an old summary.
  for (const auto& stale : {files.summary(), files.checkpoint(), files.run()}) remove_if_there(stale);
  set_threads(options.threads, log);
  for (const std::string& w : scene.warnings) log << "warning: " << w << "\n";

  std::vector<ParticleSpec> particles = initial_particles(scene);
  const GeometryReport geometry = check_initial_geometry(scene, particles);
  const TimeStepChoice dt = choose_time_step(scene, particles);
  check_step_count(scene, dt.time_step);
  Simulation sim(scene, particles, dt.time_step);
  RunLoopState loop;
  loop.time_step_choice = dt.explanation;
  loop.threads = options.threads;
  loop.impact_speed = dt.impact_speed;
  print_header(scene, sim, loop, options.threads, log);
  if (geometry.moved) {
    log << "start: separated overlapping spheres: " << geometry.moved << " moved, at most "
        << geometry.largest_move << " m; largest overlap left " << geometry.largest_overlap << " m\n";
  }

  SnapshotWriter writer(files.run(), sim, dt.explanation, scene.output_contacts);
  writer.write_frame(sim);
  writer.write_observables(sim, observe(sim));
  return run_loop(scene, sim, writer, loop, options, log);
}

RunSummary resume_run(const RunOptions& options, std::ostream& log) {
  const StopOnSignals signals(options.stop_on_signals);
  std::error_code error;
  if (!std::filesystem::is_directory(options.out_dir, error)) {
    throw std::runtime_error(options.out_dir.string() + ": no such run directory to resume");
  }
  require_writable_directory(options.out_dir);
  const OutputLock lock(options.out_dir);
  const OutputFiles files{options.out_dir};
  if (!std::filesystem::exists(files.checkpoint(), error)) {
    if (std::filesystem::exists(files.summary(), error)) {
      throw std::runtime_error(options.out_dir.string() + ": the run there finished (summary.json); nothing to resume");
    }
    throw std::runtime_error(files.checkpoint().string() + ": no checkpoint to resume from (the run stopped before "
                             "its first one, or checkpoints were off): start it again with --force");
  }
  if (!std::filesystem::exists(files.run(), error)) {
    throw std::runtime_error(files.run().string() + ": missing, so the checkpoint has no frames to continue");
  }
  const Checkpoint checkpoint = read_checkpoint(files.checkpoint());
  Scene scene = parse_scene(checkpoint.scene_toml, checkpoint.scene_path);
  remove_if_there(files.summary());
  set_threads(options.threads, log);
  if (options.threads != checkpoint.loop.threads) {
    log << "warning: the run was started with --threads " << checkpoint.loop.threads
        << "; bit-identical continuation is promised for the same thread count\n";
  }

  // Any particles of the right size build the simulation; the checkpoint's state then replaces them.
  const SimulationState& state = checkpoint.simulation;
  std::vector<ParticleSpec> particles;
  for (std::size_t i = 0; i < state.particles.size(); ++i) {
    particles.push_back(ParticleSpec{state.particles.position[i], state.particles.velocity[i],
                                     state.particles.angular_velocity[i], 2.0 * state.particles.radius[i]});
  }
  Simulation sim(scene, particles, state.time_step);
  try {
    sim.import_state(state);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(files.checkpoint().string() + ": " + e.what());
  }
  print_header(scene, sim, checkpoint.loop, options.threads, log);
  log << "resuming at step " << sim.step() << ", t = " << sim.time() << " s (" << checkpoint.loop.written.frames
      << " frames kept)\n";

  SnapshotWriter writer(files.run(), checkpoint.loop.written, scene.output_contacts);
  return run_loop(scene, sim, writer, checkpoint.loop, options, log);
}

}  // namespace sandpile
