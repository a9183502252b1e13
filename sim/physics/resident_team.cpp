#include "sim/physics/resident_team.hpp"

#include <immintrin.h>

namespace sandpile {
namespace {

// A wait that spins at first, then gives its core away between looks: a team of more threads
// than cores must let the member it waits for run (a pure spin left a three-member barrier on
// two cores some 8 ms per round).
class Backoff {
 public:
  void operator()() {
    if (++spins_ < kSpinsBeforeYield) {
      _mm_pause();
    } else {
      std::this_thread::yield();
    }
  }

 private:
  static constexpr int kSpinsBeforeYield = 4096;  // tens of µs: longer than a step's barrier waits
  int spins_ = 0;
};

}  // namespace

ResidentTeam::ResidentTeam(int size) : size_(size < 1 ? 1 : size) {
  workers_.reserve(std::size_t(size_ - 1));
  for (int rank = 1; rank < size_; ++rank) workers_.emplace_back([this, rank] { serve(rank); });
}

ResidentTeam::~ResidentTeam() {
  {
    const std::lock_guard<std::mutex> lock(sleep_mutex_);
    stopping_ = true;
    job_.fetch_add(1);
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ResidentTeam::run_erased(Call call, void* body) noexcept {
  call_ = call, body_ = body;
  finished_expected_ += std::uint64_t(size_ - 1);
  job_.fetch_add(1);  // seq_cst: ordered before the sleepers_ load below
  if (sleepers_.load() > 0) {
    // A member that counted itself a sleeper checks job_ under the mutex before it waits, so
    // taking the mutex here means it either saw the new job or is waiting for this notify.
    { const std::lock_guard<std::mutex> lock(sleep_mutex_); }
    wake_.notify_all();
  }
  call(body, 0);
  Backoff backoff;
  while (finished_.load(std::memory_order_acquire) < finished_expected_) backoff();
}

std::uint64_t ResidentTeam::wait_for_job(std::uint64_t seen) {
  using clock = std::chrono::steady_clock;
  const clock::time_point since = clock::now();
  Backoff backoff;
  for (int looks = 1;; ++looks) {
    const std::uint64_t job = job_.load(std::memory_order_acquire);
    if (job != seen) return job;
    backoff();
    if (looks % 256 == 0 && clock::now() - since > kSpinBeforeSleep) break;
  }
  std::unique_lock<std::mutex> lock(sleep_mutex_);
  sleepers_.fetch_add(1);  // seq_cst, before the load of job_ in the wait's predicate
  wake_.wait(lock, [&] { return job_.load() != seen; });
  sleepers_.fetch_sub(1);
  return job_.load(std::memory_order_acquire);
}

void ResidentTeam::serve(int rank) {
  std::uint64_t seen = 0;
  for (;;) {
    seen = wait_for_job(seen);
    if (stopping_) {
      // stopping_ is written under the mutex before the last job_ bump; a member that saw that
      // job spinning reads it after the acquire load of job_, which orders it.
      return;
    }
    call_(body_, rank);
    finished_.fetch_add(1, std::memory_order_release);
  }
}

void ResidentTeam::barrier() {
  if (size_ == 1) return;
  const std::uint64_t round = barrier_round_.load(std::memory_order_acquire);
  if (arrived_.fetch_add(1, std::memory_order_acq_rel) == size_ - 1) {
    arrived_.store(0, std::memory_order_relaxed);  // before the round moves on: the next barrier starts at 0
    barrier_round_.store(round + 1, std::memory_order_release);
    return;
  }
  Backoff backoff;
  while (barrier_round_.load(std::memory_order_acquire) == round) backoff();
}

}  // namespace sandpile
