// Which steps of a run read the contacts' results (sim/run_cadence.hpp): every kind of reader
// keeps its own steps, and a step that none of them reads is left free to skip the store. The
// rest test and the guard read none: the guard reads the deepest overlap the kernels noted, and
// the run loop itself keeps a rest test's step only when it may end the run, and a step the guard
// asks to look at closely (tests/contact_forces_check.py checks the frames of whole runs).
#include <gtest/gtest.h>

#include "sim/run_cadence.hpp"

using namespace sandpile;

namespace {

// dt = 9e-5 s: frames every 0.5 s (5556 steps), observables every 0.03 s (333), the rest test
// every 1e-3 s (11), the guard every 7 steps, checkpoints every 0.37 s (4111), the end at 1.2 s
// (step 13334). No two of these share a step below, so each step is kept for one reason alone.
Scene scene_for_cadence() {
  Scene scene;
  scene.end_time = 1.2;
  scene.output_interval = 0.5;
  scene.observables_interval = 0.03;
  scene.guard.check_every = 7;
  return scene;
}

}  // namespace

TEST(RunCadence, EveryReaderOfTheContactsKeepsItsOwnSteps) {
  const double dt = 9e-5;
  const RunCadence c(scene_for_cadence(), dt, 0.37);
  EXPECT_EQ(c.frame_every, 5556u);
  EXPECT_EQ(c.observe_every, 333u);
  EXPECT_EQ(c.rest_every, 11u);
  EXPECT_EQ(c.checkpoint_every, 4111u);
  EXPECT_EQ(c.last_step, 13334u);
  // A frame, the observables, a checkpoint, the last step: each alone.
  for (std::uint64_t step : {5556u, 333u, 4111u, 13334u}) {
    EXPECT_TRUE(c.reads_contacts_after(step)) << step;
  }
  // Their neighbours, which none of them reads, and the steps of the guard (7) and of the rest
  // test (11) alone.
  for (std::uint64_t step : {1u, 2u, 334u, 5557u, 4112u, 13333u, 7u, 11u, 77u}) {
    EXPECT_FALSE(c.reads_contacts_after(step)) << step;
  }
}

TEST(RunCadence, NoCheckpointsAndAnEndlessRunAddNoKeptSteps) {
  const double dt = 9e-5;
  const RunCadence none(scene_for_cadence(), dt, 0.0);
  EXPECT_EQ(none.checkpoint_every, 0u);
  EXPECT_FALSE(none.reads_contacts_after(4111u));
  const RunCadence endless = RunCadence::endless(scene_for_cadence(), dt);
  EXPECT_FALSE(endless.reads_contacts_after(13334u));
  EXPECT_TRUE(endless.reads_contacts_after(13320u));  // the observables' (333 x 40) go on
  EXPECT_FALSE(endless.reads_contacts_after((1u << 30) | 1u));
}
