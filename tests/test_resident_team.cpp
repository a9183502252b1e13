// The team a Simulation keeps awake between its steps (sim/physics/resident_team.hpp) and the
// in_team() that runs on it (sim/physics/parallel.hpp): every member runs each job once, a
// barrier lets no member past before all have written, a member asleep is woken by the next job,
// and bodies nested in a member's job run alone.
#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <chrono>
#include <set>
#include <thread>
#include <vector>

#include "sim/physics/parallel.hpp"
#include "sim/physics/resident_team.hpp"

namespace sandpile {
namespace {

TEST(ResidentTeam, EveryMemberRunsEachJobOnceWithItsOwnRank) {
  for (int size : {1, 2, 3, 5}) {
    ResidentTeam team(size);
    for (int job = 0; job < 200; ++job) {
      std::vector<std::atomic<int>> runs(static_cast<std::size_t>(size));
      auto body = [&](int rank) { runs[std::size_t(rank)].fetch_add(1); };
      team.run(body);
      for (int r = 0; r < size; ++r) ASSERT_EQ(runs[std::size_t(r)].load(), 1) << "size " << size << ", job " << job;
    }
  }
}

TEST(ResidentTeam, TheCallerIsRankZero) {
  ResidentTeam team(3);
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<std::thread::id> ids(3);
  auto body = [&](int rank) { ids[std::size_t(rank)] = std::this_thread::get_id(); };
  team.run(body);
  EXPECT_EQ(ids[0], caller);
  EXPECT_EQ(std::set<std::thread::id>(ids.begin(), ids.end()).size(), 3u);
}

TEST(ResidentTeam, NoMemberPassesABarrierBeforeAllHaveWrittenTheirSlot) {
  // Each round, every member writes its slot, meets the others, reads every slot, and meets them
  // again before the next round overwrites them: a barrier that let one through early would show
  // a slot of the round before.
  // Three members on this two-core machine: a member may be descheduled mid-round.
  constexpr int kSize = 3, kRounds = 5000;
  ResidentTeam team(kSize);
  std::vector<std::atomic<int>> slot(kSize);
  std::atomic<int> stale{0};
  auto body = [&](int rank) {
    for (int round = 1; round <= kRounds; ++round) {
      slot[std::size_t(rank)].store(round, std::memory_order_relaxed);
      team.barrier();
      for (int r = 0; r < kSize; ++r) {
        if (slot[std::size_t(r)].load(std::memory_order_relaxed) != round) stale.fetch_add(1);
      }
      team.barrier();
    }
  };
  team.run(body);
  EXPECT_EQ(stale.load(), 0);
}

TEST(ResidentTeam, AMemberAsleepIsWokenByTheNextJob) {
  ResidentTeam team(2);
  std::atomic<int> runs{0};
  auto body = [&](int) { runs.fetch_add(1); };
  for (int job = 0; job < 3; ++job) {
    // Longer than the spin: the worker has gone to sleep when the job comes.
    std::this_thread::sleep_for(3 * ResidentTeam::kSpinBeforeSleep);
    team.run(body);
  }
  EXPECT_EQ(runs.load(), 6);
}

TEST(ResidentTeamSlot, ACopyStartsATeamOfItsOwn) {
  ResidentTeamSlot a;
  ResidentTeam* first = a.get(2);
  EXPECT_EQ(a.get(2), first);  // kept between uses
  ResidentTeamSlot b = a;
  EXPECT_NE(b.get(2), first);
  EXPECT_EQ(a.get(3)->size(), 3);  // another size: another team
}

TEST(InTeam, RunsOnTheInstalledTeamWithItsRanksAndBarrier) {
  ResidentTeam team(2);
  const InstalledTeam installed(&team);
  std::vector<int> rank_of_slot(2, -1), size_seen(2, 0), level(2, -1);
  std::vector<int> written(2, 0), read_after_barrier(2, 0);
  in_team(2, [&] {
    const int r = team_rank();
    rank_of_slot[std::size_t(r)] = r;
    size_seen[std::size_t(r)] = team_size();
    level[std::size_t(r)] = omp_get_level();  // not an OpenMP region
    written[std::size_t(r)] = 10 + r;
    team_barrier();
    read_after_barrier[std::size_t(r)] = written[std::size_t(1 - r)];
  });
  EXPECT_EQ(rank_of_slot, (std::vector<int>{0, 1}));
  EXPECT_EQ(size_seen, (std::vector<int>{2, 2}));
  EXPECT_EQ(level, (std::vector<int>{0, 0}));
  EXPECT_EQ(read_after_barrier, (std::vector<int>{11, 10}));
}

TEST(InTeam, ATeamOfAnotherSizeThanTheInstalledOneRunsOnOpenMP) {
  ResidentTeam team(2);
  const InstalledTeam installed(&team);
  std::atomic<int> in_region{0}, members{0};
  in_team(3, [&] {
    members.fetch_add(1);
    if (omp_in_parallel()) in_region.fetch_add(1);
    EXPECT_EQ(team_size(), 3);
    team_barrier();
  });
  EXPECT_EQ(members.load(), 3);
  EXPECT_EQ(in_region.load(), 3);
}

TEST(InTeam, ABodyNestedInAMembersJobRunsAlone) {
  ResidentTeam team(2);
  const InstalledTeam installed(&team);
  std::vector<int> inner_size(2, 0), inner_runs(2, 0);
  in_team(2, [&] {
    const int outer = team_rank();
    in_team(2, [&] {
      inner_size[std::size_t(outer)] = team_size();
      ++inner_runs[std::size_t(outer)];
      team_barrier();  // a team of one: waits for nobody
    });
  });
  EXPECT_EQ(inner_size, (std::vector<int>{1, 1}));
  EXPECT_EQ(inner_runs, (std::vector<int>{1, 1}));
}

TEST(ParallelFor, CoversEveryIndexOnceOnTheInstalledTeam) {
  ResidentTeam team(2);
  const InstalledTeam installed(&team);
  const int saved = omp_get_max_threads();
  omp_set_num_threads(2);
  constexpr std::int64_t n = 1001;
  std::vector<std::atomic<int>> hits(n);
  std::vector<std::atomic<int>> by_rank(2);
  parallel_for(n, [&](std::int64_t i) {
    hits[std::size_t(i)].fetch_add(1);
    by_rank[std::size_t(team_rank())].fetch_add(1);
  });
  omp_set_num_threads(saved);
  for (std::int64_t i = 0; i < n; ++i) ASSERT_EQ(hits[std::size_t(i)].load(), 1) << i;
  EXPECT_EQ(by_rank[0].load(), 500);  // contiguous blocks n * rank / team
  EXPECT_EQ(by_rank[1].load(), 501);
}

}  // namespace
}  // namespace sandpile
