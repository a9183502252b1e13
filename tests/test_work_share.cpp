// The split of a loop over a thread team (sim/physics/work_share.hpp): the shares tile the rows
// in order, hold equal work to within one row, and follow the measured speeds of the threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <array>
#include <cstdint>
#include <vector>

#include "sim/physics/parallel.hpp"
#include "sim/physics/work_share.hpp"

namespace sandpile {
namespace {

// Each thread's share of n rows of the given per-row work, found inside a team of `team`.
std::vector<RowShare> shares(const std::vector<int>& work, int team, const TeamBalance* balance = nullptr,
                             std::int64_t multiple = 1) {
  std::vector<long> before(work.size() + 1, 0);
  for (std::size_t k = 0; k < work.size(); ++k) before[k + 1] = before[k] + work[k];
  std::vector<RowShare> out(team);
#pragma omp parallel num_threads(team)
  {
    EXPECT_EQ(omp_get_num_threads(), team);
    out[omp_get_thread_num()] =
        share_by_work(std::int64_t(work.size()), [&](std::int64_t k) { return before[k]; }, balance, multiple);
  }
  return out;
}

long work_of(const std::vector<int>& work, RowShare s) {
  long w = 0;
  for (std::int64_t k = s.begin; k < s.end; ++k) w += work[k];
  return w;
}

TEST(WorkShare, SharesTileTheRowsInOrder) {
  const std::vector<int> work(1001, 1);
  for (int team : {1, 2, 3, 7}) {
    const auto s = shares(work, team);
    EXPECT_EQ(s.front().begin, 0);
    EXPECT_EQ(s.back().end, 1001);
    for (int t = 1; t < team; ++t) EXPECT_EQ(s[t].begin, s[t - 1].end);
  }
}

TEST(WorkShare, UnevenRowsAreSplitByTheirWork) {
  // The first 100 rows weigh 9 each, the other 900 rows 1: 900 + 900, so two threads split at row 100.
  std::vector<int> work(1000, 1);
  for (int k = 0; k < 100; ++k) work[k] = 9;
  const auto s = shares(work, 2);
  EXPECT_EQ(s[0].end, 100);
  EXPECT_EQ(work_of(work, s[0]), work_of(work, s[1]));
  // Three threads: 600 each, to within one row's work.
  const auto three = shares(work, 3);
  for (const RowShare& r : three) EXPECT_NEAR(double(work_of(work, r)), 600.0, 9.0);
}

// Particle rows are split at multiples of kRowsPerLine, so that two threads' blocks write no cache
// line in common: every block but the first starts at one, the blocks still tile the rows, and
// each holds its even share of the work to within the rows moved.
TEST(WorkShare, SharesSplitAtAMultipleStartThereAndStillTileTheRows) {
  std::vector<int> work(203);
  for (std::size_t k = 0; k < work.size(); ++k) work[k] = 1 + int(k % 5);
  const long total = work_of(work, RowShare{0, std::int64_t(work.size())});
  for (int team : {2, 3, 7}) {
    const auto s = shares(work, team, nullptr, 8);
    EXPECT_EQ(s.front().begin, 0);
    EXPECT_EQ(s.back().end, std::int64_t(work.size()));
    for (int t = 0; t < team; ++t) {
      if (t > 0) {
        EXPECT_EQ(s[t].begin % 8, 0) << team << " threads, block " << t;
        EXPECT_EQ(s[t].begin, s[t - 1].end);
      }
      EXPECT_NEAR(double(work_of(work, s[t])), double(total) / team, 8 * 5 + 5) << team << " threads, block " << t;
    }
  }
}

TEST(WorkShare, OutsideATeamTheShareIsEveryRow) {
  const RowShare s = share_by_work(57, [](std::int64_t k) { return k; });
  EXPECT_EQ(s.begin, 0);
  EXPECT_EQ(s.end, 57);
}

// One window of steps, each thread reporting busy(t) for every step.
template <class Busy>
void run_window(TeamBalance& b, int team, Busy busy) {
  for (int step = 0; step < TeamBalance::kWindow; ++step) {
    for (int t = 0; t < team; ++t) b.report(t, team, busy(t, step));
    b.update(team);
  }
}

TEST(TeamBalance, StartsEvenAndMovesWorkToTheFasterThread) {
  TeamBalance b;
  b.update(2);  // a new team: even parts
  EXPECT_DOUBLE_EQ(b.start(1, 2), 0.5);
  // Thread 1 takes 3 times as long for the same work: its speed is a third of thread 0's, so
  // the parts that finish together are 3/4 and 1/4; each window moves half the way there.
  const double speed0 = 1.0, speed1 = 1.0 / 3.0;
  double part0 = 0.5;
  for (int window = 0; window < 40; ++window) {
    run_window(b, 2, [&](int t, int) { return t == 0 ? part0 / speed0 : (1.0 - part0) / speed1; });
    const double next = b.start(1, 2);
    EXPECT_NEAR(next, part0 + 0.5 * (0.75 - part0), 1e-12);  // half the way to the fixed point
    part0 = next;
  }
  EXPECT_NEAR(part0, 0.75, 1e-9);
  // The rows follow: with 1000 even rows thread 0 now takes 750.
  const auto s = shares(std::vector<int>(1000, 1), 2, &b);
  EXPECT_NEAR(double(s[0].end), 750.0, 1.0);
}

TEST(TeamBalance, TheSplitMovesOnlyAtTheEndOfAWindow) {
  // changes() counts the moves too: a split found from start() is kept while it stays the same
  // (ForceComputation's KernelSplit).
  TeamBalance b;
  const std::uint64_t before = b.changes();
  b.update(2);
  EXPECT_EQ(b.changes(), before + 1);  // a new team
  for (int step = 0; step + 1 < TeamBalance::kWindow; ++step) {
    b.report(0, 2, 1.0);
    b.report(1, 2, 3.0);  // thread 1 three times slower
    b.update(2);
    EXPECT_DOUBLE_EQ(b.start(1, 2), 0.5);
    EXPECT_EQ(b.changes(), before + 1);
  }
  b.report(0, 2, 1.0);
  b.report(1, 2, 3.0);
  b.update(2);
  EXPECT_NEAR(b.start(1, 2), 0.625, 1e-12);  // half the way from 1/2 to 3/4
  EXPECT_EQ(b.changes(), before + 2);
}

TEST(TeamBalance, OneStepsNoiseDoesNotMoveTheSplit) {
  // Equal cores whose timings swing +-50% from step to step: the window's means are equal, so
  // the parts stay even (a split that followed each step would swing with them).
  TeamBalance b;
  b.update(2);
  for (int window = 0; window < 10; ++window) {
    run_window(b, 2, [](int t, int step) { return t == 0 ? (step % 2 == 0 ? 0.5 : 1.5) : 1.0; });
    EXPECT_DOUBLE_EQ(b.start(1, 2), 0.5);
  }
}

TEST(TeamBalance, AMissingReportKeepsTheSplit) {
  TeamBalance b;
  b.update(2);
  for (int step = 0; step < TeamBalance::kWindow; ++step) {
    b.report(0, 2, 1.0);  // thread 1 never reports
    b.update(2);
  }
  EXPECT_DOUBLE_EQ(b.start(1, 2), 0.5);
  // Reports from a smaller team say nothing of this one's split.
  for (int step = 0; step < TeamBalance::kWindow; ++step) {
    b.report(0, 1, 1.0);
    b.report(0, 2, 1.0);
    b.report(1, 2, 3.0);
    b.update(2);
  }
  EXPECT_NEAR(b.start(1, 2), 0.625, 1e-12);
  // A team of another size starts even again.
  b.update(3);
  EXPECT_DOUBLE_EQ(b.start(1, 3), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(b.start(2, 3), 2.0 / 3.0);
}

TEST(TeamBalance, ANewTeamStartsAWholeWindow) {
  TeamBalance b;
  b.update(2);
  for (int step = 0; step < 10; ++step) {  // part of a window on two threads
    b.report(0, 2, 1.0);
    b.report(1, 2, 1.0);
    b.update(2);
  }
  b.update(3);  // a team of three: even parts, and a window of its own
  for (int step = 0; step + 1 < TeamBalance::kWindow; ++step) {
    for (int t = 0; t < 3; ++t) b.report(t, 3, t == 0 ? 1.0 : 2.0);
    b.update(3);
    EXPECT_DOUBLE_EQ(b.start(1, 3), 1.0 / 3.0);
  }
  for (int t = 0; t < 3; ++t) b.report(t, 3, t == 0 ? 1.0 : 2.0);
  b.update(3);
  EXPECT_GT(b.start(1, 3), 1.0 / 3.0);  // thread 0, twice as fast, takes more
}

TEST(TeamBalance, NoPartFallsBelowATenthOfAnEvenOne) {
  TeamBalance b;
  b.update(2);
  for (int window = 0; window < 100; ++window) {
    run_window(b, 2, [](int t, int) { return t == 0 ? 1e-9 : 1.0; });  // thread 0 all but infinitely fast
  }
  // The floor is 0.05; normalising the parts (whose sum is at most 1.05) can shrink it only to 0.05 / 1.05.
  const double part1 = 1.0 - b.start(1, 2);
  EXPECT_GE(part1, 0.05 / 1.05);
  EXPECT_LE(part1, 0.06);
}

TEST(InTeam, OneThreadRunsTheBodyOnTheCallerWithoutATeam) {
  int level = -1, runs = 0;
  in_team(1, [&] {
    level = omp_get_level();
    ++runs;
  });
  EXPECT_EQ(level, 0);
  EXPECT_EQ(runs, 1);
}

TEST(InTeam, InsideAnotherTeamABodyBarrierBindsToItsOwnTeam) {
  // The two threads of a caller's team run different numbers of one-thread bodies, each with a
  // barrier. Bound to the caller's team, those barriers would wait for each other's thread and
  // this test would hang.
  std::array<int, 2> runs{};
#pragma omp parallel num_threads(2)
  {
    const int me = omp_get_thread_num();
    for (int k = 0; k < 1 + 2 * me; ++k) {
      in_team(1, [&] {
        team_barrier();
        ++runs[me];
      });
    }
  }
  EXPECT_EQ(runs[0], 1);
  EXPECT_EQ(runs[1], 3);
}

}  // namespace
}  // namespace sandpile
