#pragma once
// Thread teams for the step's loops, and the smallest loop worth one.
//
// A team is either the ResidentTeam a Simulation installs for its steps (its threads stay awake
// between them, and its barriers make no system call: sim/physics/resident_team.hpp) or, where
// none is installed, an OpenMP parallel region. A body learns its place from team_rank() and
// team_size() and meets the others at team_barrier(), which work in both.
#include <omp.h>

#include <cstdint>

#include "sim/physics/resident_team.hpp"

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

namespace team_detail {

// The calling thread's place in the team whose body it runs (null outside every in_team body).
struct Member {
  int rank, size;
  ResidentTeam* resident;  // null: an OpenMP team, or a team of one
};
inline thread_local const Member* member = nullptr;
// The team in_team() uses on this thread, when one is installed (InstalledTeam).
inline thread_local ResidentTeam* installed = nullptr;

class AsMember {
 public:
  explicit AsMember(const Member& m) : saved_(member) { member = &m; }
  ~AsMember() { member = saved_; }
  AsMember(const AsMember&) = delete;
  AsMember& operator=(const AsMember&) = delete;

 private:
  const Member* saved_;
};

}  // namespace team_detail

// While it lives, in_team() on this thread runs a team of team->size() threads on `team` (null:
// on OpenMP regions, as without one).
class InstalledTeam {
 public:
  explicit InstalledTeam(ResidentTeam* team) : saved_(team_detail::installed) { team_detail::installed = team; }
  ~InstalledTeam() { team_detail::installed = saved_; }
  InstalledTeam(const InstalledTeam&) = delete;
  InstalledTeam& operator=(const InstalledTeam&) = delete;

 private:
  ResidentTeam* saved_;
};

// The calling thread's number in its team and the team's size: those of the in_team() body it
// runs, else of the OpenMP region it is in (0 of 1 outside every region).
inline int team_rank() {
  const team_detail::Member* m = team_detail::member;
  return m ? m->rank : omp_get_thread_num();
}
inline int team_size() {
  const team_detail::Member* m = team_detail::member;
  return m ? m->size : omp_get_num_threads();
}
// Waits for the rest of the calling thread's team (nothing to wait for in a team of one).
inline void team_barrier() {
  const team_detail::Member* m = team_detail::member;
  if (m && m->size == 1) return;
  if (m && m->resident) {
    m->resident->barrier();
    return;
  }
#pragma omp barrier
}

// Runs body() on a team of `threads`: on the installed ResidentTeam when it has that many,
// else on an OpenMP region. One thread, or a call from inside a team's body, runs body() on the
// calling thread alone as a team of one, with no region: libgomp runs `omp parallel
// num_threads(1)` as a team, and each of its barriers and its end then cost a futex call (about
// 1 µs each here: bench_team_cost), and a nested body's barriers must not bind to the caller's
// team, whose other threads never come.
template <class Body>
void in_team(int threads, Body&& body) {
  using team_detail::AsMember;
  using team_detail::Member;
  if (threads <= 1 || team_detail::member) {
    const Member alone{0, 1, nullptr};
    const AsMember as(alone);
    body();
    return;
  }
  if (ResidentTeam* team = team_detail::installed; team && team->size() == threads) {
    auto each = [&](int rank) {
      const Member m{rank, threads, team};
      const AsMember as(m);
      body();
    };
    team->run(each);
    return;
  }
#pragma omp parallel num_threads(threads)
  {
    const Member m{omp_get_thread_num(), omp_get_num_threads(), nullptr};
    const AsMember as(m);
    body();
  }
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
  in_team(omp_get_max_threads(), [&] {
    const std::int64_t team = team_size(), rank = team_rank();
    body(n * rank / team, n * (rank + 1) / team);
  });
}

// body(i) for i in [0, n), in contiguous blocks over the team (a static schedule), or on the
// calling thread alone for a short loop or a single thread (see in_team).
template <class Body>
void parallel_for(std::int64_t n, Body&& body) {
  parallel_blocks(n, [&](std::int64_t begin, std::int64_t end) {
    for (std::int64_t i = begin; i < end; ++i) body(i);
  });
}

}  // namespace sandpile
