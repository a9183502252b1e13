#pragma once
// Thread teams for the step's loops, and the smallest loop worth one.
#include <omp.h>

#include <cstdint>

namespace sandpile {

// Loops shorter than this run on one thread: waking a team costs more than the work of about a
// hundred rows, and tiny scenes (the physics tests) would only pay for the barrier. 128 rather than
// 512 lets the ~420-sphere heap left after the discharge use the team (docs/PERFORMANCE.md,
// "Optimisations tried").
constexpr std::int64_t kMinParallelLoop = 128;

// Caps omp_get_max_threads() of the calling thread at `threads` while it lives, so every loop of
// a step (the rebuild's too) follows one choice of team.
class ThreadCap {
 public:
  explicit ThreadCap(int threads) : saved_(omp_get_max_threads()), capped_(threads < saved_) {
    if (capped_) omp_set_num_threads(threads);
  }
  ~ThreadCap() {
    if (capped_) omp_set_num_threads(saved_);
  }
  ThreadCap(const ThreadCap&) = delete;
  ThreadCap& operator=(const ThreadCap&) = delete;

 private:
  int saved_;
  bool capped_;
};

// Runs body() on a team of `threads`, or on the calling thread alone when that is one: libgomp
// runs a team of one as a team, and each of its barriers and its end then cost a futex call
// (about 1 µs each here: bench_team_cost). Outside a team, `omp barrier` is a no-op and the
// thread is number 0 of 1, so body() need not know which way it runs. Inside someone else's
// team (a caller that runs simulations side by side on its threads) body() gets a team of its
// own even so: its barriers would otherwise bind to the caller's team and wait for threads
// that never come.
template <class Body>
void in_team(int threads, Body&& body) {
  if (threads <= 1 && omp_get_level() == 0) {
    body();
    return;
  }
#pragma omp parallel num_threads(threads)
  body();
}

// body(begin, end) once for each thread of the team, on contiguous blocks that tile [0, n) in
// order, or body(0, n) on the calling thread alone for a short loop or a single thread (as
// parallel_for): for loops that work on a block at once (a vectorised kick).
template <class Body>
void parallel_blocks(std::int64_t n, Body&& body) {
  if (n < kMinParallelLoop || omp_get_max_threads() <= 1) {
    body(std::int64_t(0), n);
    return;
  }
#pragma omp parallel
  {
    const std::int64_t team = omp_get_num_threads(), rank = omp_get_thread_num();
    body(n * rank / team, n * (rank + 1) / team);
  }
}

// body(i) for i in [0, n), in contiguous blocks over the team (a static schedule), or on the
// calling thread alone for a short loop or a single thread (see in_team).
template <class Body>
void parallel_for(std::int64_t n, Body&& body) {
  if (n < kMinParallelLoop || omp_get_max_threads() <= 1) {
    for (std::int64_t i = 0; i < n; ++i) body(i);
    return;
  }
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) body(i);
}

}  // namespace sandpile
