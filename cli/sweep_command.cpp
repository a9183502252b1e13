// `sandpile sweep SWEEP.toml --out DIR`: every point of a sweep file run and analysed, in
// parallel on this machine, over MPI ranks (--mpi) or one point per call (--point K, Slurm
// arrays); resumable; one results table DIR/results.{csv,json}. See docs/STUDY.md.
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "cli/commands.hpp"
#include "cli/sweep/local_farm.hpp"
#include "cli/sweep/mpi_farm.hpp"
#include "cli/sweep/results_table.hpp"
#include "cli/sweep/sweep_file.hpp"
#include "cli/sweep/sweep_point.hpp"

namespace sandpile::cli {
namespace {

struct SweepArguments {
  std::string file, out;
  bool quick = false, mpi = false, list = false, no_table = false, discard_runs = false;
  std::optional<std::size_t> point;
  int threads = 1;
  int jobs = 0;  // 0: the cores of this machine divided by threads
};

void run_sweep(const SweepArguments& a) {
  const Sweep sweep = load_sweep(a.file, a.quick);
  validate_sweep(sweep);  // every point's scene, before anything runs
  if (a.list) {
    for (const SweepPoint& p : sweep.points) std::cout << p.index << (p.base ? " (base) " : " ") << p.signature() << "\n";
    return;
  }
  const std::filesystem::path out = a.out;
  std::filesystem::create_directories(out / "points");
  const FarmOptions options{a.jobs > 0 ? a.jobs : std::max(1, int(std::thread::hardware_concurrency()) / a.threads),
                            a.threads, !a.discard_runs};
  if (a.point) {
    if (*a.point >= sweep.points.size()) {
      throw std::runtime_error("--point " + std::to_string(*a.point) + ": " + a.file + " has " +
                               std::to_string(sweep.points.size()) + " points (0 to " +
                               std::to_string(sweep.points.size() - 1) + ")");
    }
    const SweepPoint& p = sweep.points[*a.point];
    if (point_finished(out, p)) {
      std::cout << "point " << p.index << " is already finished\n";
    } else {
      run_point(sweep, p, out, PointOptions{a.threads, !a.discard_runs});
      std::cout << "point " << p.index << " done\n";
    }
    if (!a.no_table) write_results_table(sweep, out);
    return;
  }
  std::vector<std::size_t> todo;
  for (const SweepPoint& p : sweep.points) {
    if (!point_finished(out, p)) todo.push_back(p.index);
  }
  const std::size_t finished = sweep.points.size() - todo.size();
  const auto started = std::chrono::system_clock::now();
  const auto clock_start = std::chrono::steady_clock::now();
  std::size_t failed = 0;
  bool table_here = true;
  if (a.mpi) {
    const int rank = mpi_start();
    failed = run_points_over_mpi(sweep, out, todo, options, finished);
    table_here = rank == 0;
    mpi_stop();
  } else {
    std::cout << sweep.name << ": " << sweep.points.size() << " points (" << finished << " finished before), "
              << options.jobs << " at a time with " << options.threads << " thread(s) each\n";
    SweepProgress progress(sweep.points.size(), finished, std::cout);
    failed = run_points_locally(sweep, out, todo, options, progress);
  }
  if (!table_here) return;
  // Each session's wall time, for the study's record of what a chunk cost (docs/STUDY.md).
  {
    const bool fresh = !std::filesystem::exists(out / "sessions.csv");
    std::ofstream sessions(out / "sessions.csv", std::ios::app);
    if (fresh) sessions << "started_utc,wall_seconds,points_run,points_failed,mode,jobs,threads\n";
    const std::time_t t = std::chrono::system_clock::to_time_t(started);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
    sessions << stamp << "," << std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count()
             << "," << todo.size() << "," << failed << "," << (a.mpi ? "mpi" : "local") << ","
             << (a.mpi ? 0 : options.jobs) << "," << options.threads << "\n";
  }
  const TableCounts c = write_results_table(sweep, out);
  std::cout << "wrote " << (out / "results.csv").string() << " and results.json: " << c.finished << " finished, "
            << c.failed << " failed, " << c.pending << " pending\n";
  if (failed > 0 || c.failed > 0) {
    std::cerr << "error: " << c.failed << " point(s) failed; see " << (out / "points").string()
              << "/NNNN/result.json and NNNN.log; rerun the same command to retry them\n";
    set_exit_code(1);
  }
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto args = std::make_shared<SweepArguments>();
  CLI::App* sweep = app.add_subcommand("sweep", "run and analyse every point of a sweep file (data/sweeps/), "
                                                "resumable, into DIR/results.{csv,json}");
  sweep->add_option("sweep", args->file, "sweep file (TOML, docs/STUDY.md)")->required()->check(CLI::ExistingFile);
  sweep->add_option("--out", args->out, "output directory (created; a rerun skips finished points)")->required();
  sweep->add_flag("--quick", args->quick, "the file's [quick] profile: fewer seeds, a small scene (CI)");
  sweep->add_option("--point", args->point, "run only point K (0-based; e.g. $SLURM_ARRAY_TASK_ID)");
  sweep->add_option("--threads", args->threads, "OpenMP threads per point")->check(CLI::Range(1, 1024))->capture_default_str();
  sweep->add_option("--jobs", args->jobs, "points at once on this machine (default: cores / threads)")
      ->check(CLI::Range(1, 4096));
  sweep->add_flag("--mpi", args->mpi, "farm the points over MPI ranks (run under mpirun)");
  sweep->add_flag("--list", args->list, "list the points and their overrides, run nothing");
  sweep->add_flag("--discard-runs", args->discard_runs, "delete each point's run.h5 once analysed");
  sweep->add_flag("--no-table", args->no_table, "with --point: leave the results table alone")->group("");
  sweep->callback([args] { run_reporting_errors([&] { run_sweep(*args); }); });
}

}  // namespace sandpile::cli
