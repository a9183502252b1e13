#include "cli/sweep/mpi_farm.hpp"

#include <iostream>
#include <stdexcept>

#include "cli/sweep/sweep_point.hpp"
#include "cli/sweep/sweep_progress.hpp"

#ifdef SANDPILE_HAVE_MPI
#include <mpi.h>
#endif

namespace sandpile {

#ifdef SANDPILE_HAVE_MPI
namespace {
constexpr int kAsk = 1, kWork = 2;
constexpr long kStop = -1;
}  // namespace

bool mpi_available() { return true; }

int mpi_start() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);  // OpenMP inside, MPI from one thread
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

void mpi_stop() { MPI_Finalize(); }

std::size_t run_points_over_mpi(const Sweep& sweep, const std::filesystem::path& out,
                                const std::vector<std::size_t>& todo, const FarmOptions& options,
                                std::size_t already_finished) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const PointOptions point_options{options.threads, options.keep_runs};
  if (size == 1) {  // one rank: it does the work itself
    SweepProgress progress(sweep.points.size(), already_finished, std::cout);
    for (std::size_t index : todo) {
      progress.started();
      bool ok = true;
      try {
        run_point(sweep, sweep.points[index], out, point_options);
      } catch (const std::exception& e) {
        std::cerr << "point " << index << " failed: " << e.what() << "\n";
        ok = false;
      }
      progress.finished(ok);
      progress.report();
    }
    return progress.failed();
  }
  if (rank == 0) {
    SweepProgress progress(sweep.points.size(), already_finished, std::cout);
    std::size_t next = 0;
    int stopped = 0;
    bool first_report = true;
    while (stopped < size - 1) {
      long report = 0;  // 0: ready for the first point, 1: the last one succeeded, 2: it failed
      MPI_Status status;
      MPI_Recv(&report, 1, MPI_LONG, MPI_ANY_SOURCE, kAsk, MPI_COMM_WORLD, &status);
      if (report != 0) progress.finished(report == 1);
      long work = kStop;
      if (next < todo.size()) {
        work = long(todo[next++]);
        progress.started();
      } else {
        ++stopped;
      }
      MPI_Send(&work, 1, MPI_LONG, status.MPI_SOURCE, kWork, MPI_COMM_WORLD);
      if (report != 0 || first_report) progress.report(), first_report = false;
    }
    return progress.failed();
  }
  long report = 0;
  for (;;) {
    MPI_Send(&report, 1, MPI_LONG, 0, kAsk, MPI_COMM_WORLD);
    long work = kStop;
    MPI_Recv(&work, 1, MPI_LONG, 0, kWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (work == kStop) break;
    try {
      run_point(sweep, sweep.points[std::size_t(work)], out, point_options);
      report = 1;
    } catch (const std::exception& e) {
      std::cerr << "rank " << rank << ": point " << work << " failed: " << e.what() << "\n";
      report = 2;
    }
  }
  return 0;
}

#else

bool mpi_available() { return false; }

const char* const kNoMpi =
      "--mpi: this sandpile was built without MPI. Install Open MPI (Debian: apt-get install "
      "libopenmpi-dev openmpi-bin), re-run cmake and build again; or run the sweep without --mpi "
      "(all cores of this machine) or one point per job with --point K";

int mpi_start() { throw std::runtime_error(kNoMpi); }

void mpi_stop() {}

std::size_t run_points_over_mpi(const Sweep&, const std::filesystem::path&, const std::vector<std::size_t>&,
                                const FarmOptions&, std::size_t) {
  throw std::runtime_error(kNoMpi);
}

#endif

}  // namespace sandpile
