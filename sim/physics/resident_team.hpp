#pragma once
// A thread team that stays awake between a simulation's steps, and meets at its barriers without
// a system call.
//
// Why not OpenMP's team: libgomp's barrier ends with a futex wake by the last thread to arrive,
// whether anyone sleeps or not, and a parallel region starts and ends with one more each. On this
// project's machine a system call costs about 1 µs (a virtual machine traps each one), so a
// step on two threads paid some 5 µs for its region and its two barriers: a fifth of a step of
// the few hundred spheres left after the discharge (docs/PERFORMANCE.md, "What a thread team
// costs"). Here the members spin on a shared counter instead, and only a member that has waited
// longer than kSpinBeforeSleep for work (the run is writing output, or the team-size tuner runs
// one thread) goes to sleep, to be woken by the next job.
//
// Used through in_team() (sim/physics/parallel.hpp) while a Simulation has it installed; a body
// asks team_rank(), team_size() and team_barrier() rather than OpenMP.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "sim/physics/row_vector.hpp"  // kCacheLine

namespace sandpile {

class ResidentTeam {
 public:
  // A member waiting for work longer than this sleeps until the next job.
  static constexpr std::chrono::microseconds kSpinBeforeSleep{2000};

  // `size` members: the calling thread of run() and size - 1 threads started here.
  explicit ResidentTeam(int size);
  ~ResidentTeam();
  ResidentTeam(const ResidentTeam&) = delete;
  ResidentTeam& operator=(const ResidentTeam&) = delete;

  int size() const { return size_; }

  // body(rank) on every member, the caller as rank 0; returns once every member has finished it.
  // An exception that leaves body() ends the program, as it does from an OpenMP region: the other
  // members could be waiting for it at a barrier.
  template <class Body>
  void run(Body& body) noexcept {
    run_erased([](void* b, int rank) { (*static_cast<Body*>(b))(rank); }, &body);
  }
  // Waits until every member has arrived; what each wrote before is then visible to all.
  void barrier();

 private:
  using Call = void (*)(void*, int);
  void run_erased(Call call, void* body) noexcept;
  void serve(int rank);
  // Waits for a job later than `seen`, spinning at first, then asleep; returns its number.
  std::uint64_t wait_for_job(std::uint64_t seen);

  const int size_;
  bool stopping_ = false;
  alignas(kCacheLine) std::atomic<std::uint64_t> job_{0};  // the number of the latest job
  // The current job, written before job_ moves on, in job_'s cache line: a member that sees the
  // new number has them in the same transfer from the other core, not in a second one after it.
  Call call_ = nullptr;
  void* body_ = nullptr;
  // How many times a worker (not rank 0) has finished a job, over the team's life: rank 0 waits
  // for its count to reach size - 1 more, and never writes the line the workers count in (a
  // reset to 0 with each job took it back from the last worker's core, a round trip before the
  // job could even be posted).
  alignas(kCacheLine) std::atomic<std::uint64_t> finished_{0};
  alignas(kCacheLine) std::uint64_t finished_expected_ = 0;  // rank 0's own, on a line no worker reads
  alignas(kCacheLine) std::atomic<int> arrived_{0};  // members at the current barrier
  alignas(kCacheLine) std::atomic<std::uint64_t> barrier_round_{0};
  alignas(kCacheLine) std::atomic<int> sleepers_{0};
  std::mutex sleep_mutex_;
  std::condition_variable wake_;
  std::vector<std::thread> workers_;
};

// The ResidentTeam of one owner (a Simulation), started on first use. A copy of the owner starts
// a team of its own: two simulations stepped side by side must not share one.
class ResidentTeamSlot {
 public:
  ResidentTeamSlot() = default;
  ResidentTeamSlot(const ResidentTeamSlot&) {}
  ResidentTeamSlot& operator=(const ResidentTeamSlot&) {
    team_.reset();
    return *this;
  }
  ResidentTeamSlot(ResidentTeamSlot&&) noexcept = default;
  ResidentTeamSlot& operator=(ResidentTeamSlot&&) noexcept = default;

  // The team of `size` threads (another size ends the old team first).
  ResidentTeam* get(int size) {
    if (!team_ || team_->size() != size) {
      team_.reset();
      team_ = std::make_unique<ResidentTeam>(size);
    }
    return team_.get();
  }

 private:
  std::unique_ptr<ResidentTeam> team_;
};

}  // namespace sandpile
