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
#include "cli/sweep/sweep_session.hpp"

namespace sandpile::cli {
namespace {

struct SweepArguments {
  std::string file, out;
  bool quick = false, mpi = false, list = false, no_table = false, discard_runs = false;
  std::optional<std::size_t> point;
  int threads = 1;
  int jobs = 0;  // 0: the cores of this machine divided by threads
};

void report_table(const std::filesystem::path& out, std::size_t failed, const TableCounts& c) {
  std::cout << "wrote " << (out / "results.csv").string() << " and results.json: " << c.finished << " finished, "
            << c.failed << " failed, " << c.pending << " pending\n";
  if (failed > 0 || c.failed > 0) {
    std::cerr << "error: " << c.failed << " point(s) failed; see " << (out / "points").string()
              << "/NNNN/result.json and NNNN.log; rerun the same command to retry them\n";
    set_exit_code(1);
  }
}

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
  if (!a.mpi) {
    const SweepSessionOutcome o = run_sweep_session(sweep, out, options, std::cout);
    report_table(out, o.points_failed, o.table);
    return;
  }
  const std::vector<std::size_t> todo = unfinished_points(sweep, out);
  const auto started = std::chrono::system_clock::now();
  const auto clock_start = std::chrono::steady_clock::now();
  const int rank = mpi_start();
  const std::size_t failed = run_points_over_mpi(sweep, out, todo, options, sweep.points.size() - todo.size());
  mpi_stop();
  if (rank != 0) return;  // rank 0 writes the record and the table
  record_session(out, started, std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count(),
                 todo.size(), failed, "mpi", 0, options.threads);
  report_table(out, failed, write_results_table(sweep, out));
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
