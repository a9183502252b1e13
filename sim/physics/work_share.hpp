#pragma once
// Each thread's share of a loop's rows, contiguous and in order, so that the shares hold about
// equal work rather than equal rows, and the faster core takes more of it. A thread team is only
// as fast as its slowest member: on the settled bed an even split of the pair list left one
// thread idle a quarter of each step, both because the bottom of a bed touches more than its top
// and because one core of a shared machine can run well behind the other for minutes
// (docs/PERFORMANCE.md). Any split gives the same results to the bit: each row's sums take its
// contacts in one fixed order, whichever threads add them (force_computation.hpp).
#include <algorithm>
#include <array>
#include <cstdint>

#include "sim/physics/parallel.hpp"
#include "sim/physics/row_vector.hpp"

namespace sandpile {

struct RowShare {
  std::int64_t begin, end;
};

// How the work of each step is split over a team: thread t takes the part of it from start(t)
// to start(t + 1), fractions of the whole. Parts start equal and follow the measured speed of
// each thread: after a step, each thread reports how long its part kept it busy, and every
// kWindow steps update() moves the parts half the way towards those that would have finished
// together over that window. A split that moved every step, after one step's timing (noisy by
// several percent), handed a few rows a step back and forth between the threads, and each row
// that changes thread passes its state and contacts to the other core's cache.
class TeamBalance {
 public:
  static constexpr int kMaxTeam = 64;  // larger teams are split evenly
  static constexpr int kWindow = 32;   // steps whose busy times one update averages

  double start(int t, int team) const {
    if (team != team_ || team > kMaxTeam) return double(t) / double(team);
    return start_[t];
  }
  // Called by each thread of a team of `team` after its step's work.
  void report(int t, int team, double busy_seconds) {
    if (team == team_ && t < team) {  // a step on fewer threads says nothing of the split
      reported_[t].busy += busy_seconds;
      ++reported_[t].reports;
    }
  }
  // Called by one thread, between steps.
  void update(int team);
  // How many times update() has set new parts (or started a new team): a split computed from
  // start() stays right while this and the team stay the same.
  std::uint64_t changes() const { return changes_; }

 private:
  int team_ = 0;
  std::array<double, kMaxTeam + 1> start_{};
  // Each thread's sums on a cache line of their own: every thread adds to its own each step, and
  // sums that shared a line would pass it between the cores at every report.
  struct alignas(kCacheLine) Reported {
    double busy = 0.0;
    int reports = 0;
  };
  std::array<Reported, kMaxTeam> reported_{};
  int steps_ = 0;
  std::uint64_t changes_ = 0;
};

inline void TeamBalance::update(int team) {
  if (team < 2 || team > kMaxTeam) return;
  if (team != team_) {  // a new team: even parts, nothing measured yet
    team_ = team;
    for (int t = 0; t <= team; ++t) start_[t] = double(t) / double(team);
    reported_.fill(Reported{});
    steps_ = 0;
    ++changes_;
    return;
  }
  if (++steps_ < kWindow) return;
  steps_ = 0;
  // A thread's speed is its part over its mean busy time; the parts that would have finished
  // together are proportional to the speeds. Keep every part above a tenth of an even one. A
  // thread that did not report in the window (a window on fewer threads) keeps the split.
  std::array<double, kMaxTeam> speed{};
  double total = 0.0;
  bool all_reported = true;
  for (int t = 0; t < team; ++t) all_reported = all_reported && reported_[t].reports > 0 && reported_[t].busy > 0.0;
  if (all_reported) {
    for (int t = 0; t < team; ++t) {
      speed[t] = (start_[t + 1] - start_[t]) / (reported_[t].busy / reported_[t].reports);
      total += speed[t];
    }
    const double floor = 0.1 / double(team);
    double sum = 0.0;
    std::array<double, kMaxTeam> part{};
    for (int t = 0; t < team; ++t) {
      const double now = start_[t + 1] - start_[t];
      part[t] = std::max(floor, 0.5 * now + 0.5 * speed[t] / total);
      sum += part[t];
    }
    for (int t = 0; t < team; ++t) start_[t + 1] = start_[t] + part[t] / sum;
    start_[team] = 1.0;
    ++changes_;
  }
  reported_.fill(Reported{});
}

// Where part t of [0, n) starts in a team of `team` (t = 0 .. team; part `team` starts at n),
// where work_before(k) (non-decreasing, k = 0 .. n) is the work of rows [0, k), split by
// `balance` (even parts when null): the first row whose preceding work reaches the part's start,
// rounded down to a multiple of `multiple` (particle rows: kRowsPerLine, so that two threads'
// blocks share no cache line of the row arrays).
template <class WorkBefore>
std::int64_t share_start(int t, int team, std::int64_t n, WorkBefore work_before,
                         const TeamBalance* balance = nullptr, std::int64_t multiple = 1) {
  if (t <= 0) return 0;
  if (t >= team) return n;
  const double target = double(work_before(n)) * (balance ? balance->start(t, team) : double(t) / double(team));
  std::int64_t lo = 0, hi = n;  // a binary search over [0, n]
  while (lo < hi) {
    const std::int64_t mid = lo + (hi - lo) / 2;
    if (double(work_before(mid)) < target) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  return lo / multiple * multiple;
}

// The calling thread's rows of [0, n), split as share_start() says. Outside a parallel region
// the share is all of [0, n).
template <class WorkBefore>
RowShare share_by_work(std::int64_t n, WorkBefore work_before, const TeamBalance* balance = nullptr,
                       std::int64_t multiple = 1) {
  const int team = team_size(), rank = team_rank();
  if (team == 1) return {0, n};
  return {share_start(rank, team, n, work_before, balance, multiple),
          share_start(rank + 1, team, n, work_before, balance, multiple)};
}

}  // namespace sandpile
