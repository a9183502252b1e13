// What thread synchronisation costs on this machine, the floor under a small scene's step on
// two threads: waking an OpenMP team for an empty parallel region, one barrier inside it, the
// same two on the ResidentTeam the simulation steps on (sim/physics/resident_team.hpp), a cache
// line passed from one core to the other and back, and one system call (libgomp's barriers end in
// a futex call); and what libgomp charges a "team" of one thread for a region with one barrier
// (why sim/physics/parallel.hpp runs one thread without a team). Each is the median over --repeats
// timings of --rounds operations. Writes one "name: microseconds" line each (performance_study
// keeps them in data/performance/team_cost.txt for docs/PERFORMANCE.md). Not part of the test run.
#include <omp.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <functional>
#include <vector>

#include "sim/physics/resident_team.hpp"

namespace {

double median_microseconds(int repeats, int rounds, const std::function<void()>& timed) {
  std::vector<double> each;
  for (int r = 0; r < repeats; ++r) {
    const double start = omp_get_wtime();
    timed();
    each.push_back((omp_get_wtime() - start) / rounds * 1e6);
  }
  std::nth_element(each.begin(), each.begin() + each.size() / 2, each.end());
  return each[each.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"thread synchronisation costs: parallel region, barrier, cross-core round trip"};
  int threads = 2, rounds = 100000, repeats = 5;
  app.add_option("--threads", threads)->capture_default_str()->check(CLI::Range(2, 1024));
  app.add_option("--rounds", rounds)->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--repeats", repeats)->capture_default_str()->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  const double region = median_microseconds(repeats, rounds, [&] {
    for (int r = 0; r < rounds; ++r) {
#pragma omp parallel num_threads(threads)
      { asm volatile("" ::: "memory"); }
    }
  });
  const double barrier = median_microseconds(repeats, rounds, [&] {
#pragma omp parallel num_threads(threads)
    for (int r = 0; r < rounds; ++r) {
#pragma omp barrier
    }
  });
  // Two threads hand a counter back and forth: one round trip is two cache-line transfers.
  const double round_trip = median_microseconds(repeats, rounds, [&] {
    std::atomic<int> turn{0};
#pragma omp parallel num_threads(2)
    {
      const int me = omp_get_thread_num();
      for (int r = 0; r < rounds; ++r) {
        while (turn.load(std::memory_order_acquire) != 2 * r + me) {
        }
        turn.store(2 * r + me + 1, std::memory_order_release);
      }
    }
  });
  // A region and a barrier on a team of one, as `omp parallel num_threads(1)` runs them.
  const double region_of_one = median_microseconds(repeats, rounds, [&] {
    for (int r = 0; r < rounds; ++r) {
#pragma omp parallel num_threads(1)
      {
#pragma omp barrier
      }
    }
  });
  sandpile::ResidentTeam resident(threads);
  const double resident_job = median_microseconds(repeats, rounds, [&] {
    auto nothing = [](int) { asm volatile("" ::: "memory"); };
    for (int r = 0; r < rounds; ++r) resident.run(nothing);
  });
  const double resident_barrier = median_microseconds(repeats, rounds, [&] {
    auto meet = [&](int) {
      for (int r = 0; r < rounds; ++r) resident.barrier();
    };
    resident.run(meet);
  });
  // The cheapest system call, which the machine's hypervisor charges as much as a futex call.
  const double system_call = median_microseconds(repeats, rounds, [&] {
    for (int r = 0; r < rounds; ++r) syscall(SYS_getppid);
  });
  std::printf("threads: %d\n", threads);
  std::printf("empty parallel region: %.3g\n", region);
  std::printf("barrier: %.3g\n", barrier);
  std::printf("cross-core round trip: %.3g\n", round_trip);
  std::printf("region with a barrier, team of one: %.3g\n", region_of_one);
  std::printf("resident team, empty job: %.3g\n", resident_job);
  std::printf("resident team, barrier: %.3g\n", resident_barrier);
  std::printf("system call: %.3g\n", system_call);
  return 0;
}
