// The choice between the whole thread team and one thread (sim/physics/team_size_tuner.hpp):
// the faster by measured step time wins a trial, a small or noisy gain does not, and the choice
// is tried again as the scene changes.
#include <gtest/gtest.h>

#include <cstdint>

#include "sim/physics/team_size_tuner.hpp"

namespace sandpile {
namespace {

// Runs `steps` steps whose time is `whole` seconds on the whole team (of 2) and `one` on one
// thread; returns how many of them ran on the whole team.
std::uint64_t run(TeamSizeTuner& tuner, std::uint64_t steps, double whole, double one) {
  std::uint64_t on_whole = 0;
  for (std::uint64_t k = 0; k < steps; ++k) {
    const int team = tuner.team(2);
    EXPECT_TRUE(team == 1 || team == 2);
    on_whole += team == 2;
    tuner.record(team == 2 ? whole : one);
  }
  return on_whole;
}

TEST(TeamSizeTuner, KeepsTheWholeTeamWhereItIsFaster) {
  TeamSizeTuner tuner;
  const std::uint64_t steps = 10 * TeamSizeTuner::kPeriod;
  const std::uint64_t on_whole = run(tuner, steps, 1.0e-5, 1.8e-5);
  EXPECT_TRUE(tuner.whole_team());
  // One thread only in the trials, and there only kEarlyLook steps each, one thread being clearly
  // slower: three trials fit (at the start, then after waits of 2 and 4 periods).
  EXPECT_EQ(tuner.steps_on_one_thread(), steps - on_whole);
  EXPECT_GE(steps - on_whole, 2 * TeamSizeTuner::kEarlyLook);
  EXPECT_LE(steps - on_whole, 4 * TeamSizeTuner::kEarlyLook);
}

TEST(TeamSizeTuner, ACloseCallGetsTheWholeTrial) {
  // One thread 10% slower, under kClearlySlower: each trial times kTrial steps of it, and the team stays.
  static_assert(1.1 < TeamSizeTuner::kClearlySlower);
  TeamSizeTuner tuner;
  const std::uint64_t steps = 10 * TeamSizeTuner::kPeriod;
  const std::uint64_t on_whole = run(tuner, steps, 1.0e-5, 1.1e-5);
  EXPECT_TRUE(tuner.whole_team());
  EXPECT_EQ((steps - on_whole) % TeamSizeTuner::kTrial, 0u);
  EXPECT_GE(steps - on_whole, 2 * TeamSizeTuner::kTrial);
}

TEST(TeamSizeTuner, TakesOneThreadWhereThatIsFaster) {
  TeamSizeTuner tuner;
  const std::uint64_t steps = 10 * TeamSizeTuner::kPeriod;
  const std::uint64_t on_whole = run(tuner, steps, 5.0e-5, 4.5e-5);  // one thread 10% faster
  EXPECT_FALSE(tuner.whole_team());
  // The first trial already decided it: after it, the team runs only in later trials.
  EXPECT_LE(on_whole, 12 * TeamSizeTuner::kTrial);
}

TEST(TeamSizeTuner, AGainBelowTheMarginKeepsTheChoice) {
  TeamSizeTuner tuner;
  const double whole = 5.0e-5, one = whole * (1.0 - 0.5 * TeamSizeTuner::kMargin);
  run(tuner, 10 * TeamSizeTuner::kPeriod, whole, one);
  EXPECT_TRUE(tuner.whole_team());
}

TEST(TeamSizeTuner, FollowsTheSceneBackToTheWholeTeam) {
  // A heap that drains to a few hundred spheres goes to one thread; a scene that grows again
  // (or a core that recovers) brings the team back at a later trial.
  TeamSizeTuner tuner;
  run(tuner, 4 * TeamSizeTuner::kPeriod, 5.0e-5, 3.5e-5);  // the team then clearly slower (x1.43)
  ASSERT_FALSE(tuner.whole_team());
  run(tuner, TeamSizeTuner::kLongestPeriod + 2 * TeamSizeTuner::kTrial, 2.0e-5, 4.0e-5);  // within the longest wait
  EXPECT_TRUE(tuner.whole_team());
}

TEST(TeamSizeTuner, RebuildStepsCountByTheirShare) {
  // The whole team is faster at plain steps but far slower at rebuilds, one step in ten (as
  // spheres fall through the box): over the run one thread is faster, 1.58e-5 s a step against
  // 2.9e-5 s. Rebuilds come every 10th step but not at the same place in each half of a trial.
  TeamSizeTuner tuner;
  std::uint64_t step = 0;
  for (std::uint64_t k = 0; k < 4 * TeamSizeTuner::kPeriod; ++k, ++step) {
    const int team = tuner.team(2);
    const bool rebuilt = (step * 7) % 10 == 3;
    tuner.record(team == 2 ? (rebuilt ? 2.0e-4 : 1.0e-5) : (rebuilt ? 5.0e-5 : 1.2e-5), rebuilt);
  }
  EXPECT_FALSE(tuner.whole_team());
}

TEST(TeamSizeTuner, ABurstOfSlowStepsDoesNotDecideATrial) {
  // The team is x1.8 faster, but the host takes a core away for 150 of the first half's 512
  // steps, each then 100 times as long: the half's mean (3.0e-4 s) is far above one thread's
  // 1.8e-5 s, its median is not. The team stays, and one thread runs only until it is seen to be
  // clearly slower.
  TeamSizeTuner tuner;
  for (std::uint64_t k = 0; k < TeamSizeTuner::kPeriod; ++k) {
    const int team = tuner.team(2);
    const bool burst = k >= 100 && k < 250;
    tuner.record(team == 2 ? (burst ? 1.0e-3 : 1.0e-5) : 1.8e-5);
  }
  EXPECT_TRUE(tuner.whole_team());
  EXPECT_LE(tuner.steps_on_one_thread(), TeamSizeTuner::kEarlyLook + 8);
}

TEST(TeamSizeTuner, ASwitchIsCheckedSoon) {
  // The core is away for the whole first half (every team step 100 times as long), so the trial
  // rightly picks one thread; then the core is back. The next trial comes kConfirmPeriod steps
  // later, not kPeriod, and takes the team back: one thread ran that period and two halves.
  TeamSizeTuner tuner;
  std::uint64_t k = 0;
  for (; k < TeamSizeTuner::kTrial; ++k) tuner.record(tuner.team(2) == 2 ? 1.0e-3 : 1.8e-5);
  for (; k < 2 * TeamSizeTuner::kTrial; ++k) tuner.record(tuner.team(2) == 2 ? 1.0e-5 : 1.8e-5);
  ASSERT_FALSE(tuner.whole_team());
  for (; k < TeamSizeTuner::kPeriod && !tuner.whole_team(); ++k) {
    tuner.record(tuner.team(2) == 2 ? 1.0e-5 : 1.8e-5);
  }
  EXPECT_TRUE(tuner.whole_team());
  EXPECT_EQ(k, 4 * TeamSizeTuner::kTrial + TeamSizeTuner::kConfirmPeriod);
  EXPECT_EQ(tuner.steps_on_one_thread(), 2 * TeamSizeTuner::kTrial + TeamSizeTuner::kConfirmPeriod);
}

TEST(TeamSizeTuner, ATeamOfOneIsAlwaysOneThread) {
  TeamSizeTuner tuner;
  for (int k = 0; k < 1000; ++k) {
    EXPECT_EQ(tuner.team(1), 1);
    tuner.record(1e-5);
  }
  EXPECT_EQ(tuner.steps_on_one_thread(), 0u);  // nothing more was allowed
}

}  // namespace
}  // namespace sandpile
