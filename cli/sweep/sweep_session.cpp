#include "cli/sweep/sweep_session.hpp"

#include <ctime>
#include <fstream>
#include <ostream>

#include "cli/sweep/sweep_point.hpp"
#include "cli/sweep/sweep_progress.hpp"

namespace sandpile {

std::vector<std::size_t> unfinished_points(const Sweep& sweep, const std::filesystem::path& out) {
  std::vector<std::size_t> todo;
  for (const SweepPoint& p : sweep.points) {
    if (!point_finished(out, p)) todo.push_back(p.index);
  }
  return todo;
}

SweepSessionOutcome run_sweep_session(const Sweep& sweep, const std::filesystem::path& out,
                                      const FarmOptions& options, std::ostream& log) {
  std::filesystem::create_directories(out / "points");
  const std::vector<std::size_t> todo = unfinished_points(sweep, out);
  const std::size_t finished = sweep.points.size() - todo.size();
  const auto started = std::chrono::system_clock::now();
  const auto clock_start = std::chrono::steady_clock::now();
  log << sweep.name << ": " << sweep.points.size() << " points (" << finished << " finished before), "
      << options.jobs << " at a time with " << options.threads << " thread(s) each\n";
  SweepProgress progress(sweep.points.size(), finished, log);
  SweepSessionOutcome outcome;
  outcome.points_run = todo.size();
  outcome.points_failed = run_points_locally(sweep, out, todo, options, progress);
  record_session(out, started, std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count(),
                 todo.size(), outcome.points_failed, "local", options.jobs, options.threads);
  outcome.table = write_results_table(sweep, out);
  return outcome;
}

void record_session(const std::filesystem::path& out, std::chrono::system_clock::time_point started,
                    double wall_seconds, std::size_t points_run, std::size_t points_failed, const std::string& mode,
                    int jobs, int threads) {
  const bool fresh = !std::filesystem::exists(out / "sessions.csv");
  std::ofstream sessions(out / "sessions.csv", std::ios::app);
  if (fresh) sessions << "started_utc,wall_seconds,points_run,points_failed,mode,jobs,threads\n";
  const std::time_t t = std::chrono::system_clock::to_time_t(started);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  sessions << stamp << "," << wall_seconds << "," << points_run << "," << points_failed << "," << mode << "," << jobs
           << "," << threads << "\n";
}

}  // namespace sandpile
