// The same scene, seed and thread count give bit-identical states; because every particle sums
// its own contacts in a fixed order, so do different thread counts, and so does a step on one
// thread that adds each contact into the sums as it goes instead of storing it for the gather.
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cstring>

#include "sim/scene/random_fill.hpp"
#include "sim/scene/scene_parser.hpp"
#include "sim/simulation.hpp"

using namespace sandpile;

namespace {

// Which steps keep their contacts' results (Simulation::advance).
enum class Keep { every_step, none, every_seventh };

bool keeps(Keep keep, int step) {
  return keep == Keep::every_step || (keep == Keep::every_seventh && step % 7 == 0);
}

Scene base_scene() {
  return load_scene(std::filesystem::path(SANDPILE_SOURCE_DIR) / "data/scenes/zhou2001_base.toml");
}

// Positions and spins ordered by id: rows are an implementation detail.
std::vector<double> state_of(const Simulation& sim) {
  std::vector<double> out(6 * sim.initial_count(), 0.0);
  const ParticleArrays& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      out[6 * p.id[i] + k] = p.position[i][k];
      out[6 * p.id[i] + 3 + k] = p.angular_velocity[i][k];
    }
  }
  return out;
}

// The 2000-sphere reference container (large enough for every loop to run in parallel); by
// 0.23 s the lower part of the fill has landed on the plate and is colliding.
// `whole_team`: every step on all the threads, none left to the team-size trials on one.
std::vector<double> state_after(int threads, int steps, Keep keep = Keep::every_step,
                                const Scene& scene = base_scene(), bool whole_team = false) {
  omp_set_num_threads(threads);
  Simulation sim(scene, initial_particles(scene), 4e-5);
  if (whole_team) sim.run_whole_team_always();
  for (int k = 0; k < steps; ++k) sim.advance(keeps(keep, k));
  return state_of(sim);
}

bool bit_identical(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST(Determinism, SameSeedSameThreadsIsBitIdentical) {
  EXPECT_TRUE(bit_identical(state_after(2, 5000), state_after(2, 5000)));
}

TEST(Determinism, OneAndTwoThreadsAreBitIdentical) {
  const auto one = state_after(1, 5000), two = state_after(2, 5000);
  EXPECT_TRUE(bit_identical(one, two));
}

// The one-thread path that adds each contact straight into the force sums (no results kept)
// against the store and gather (every step kept), on one thread and on two, and with the two
// mixed: a kept step after unkept ones must find the lists' stale entries harmless.
TEST(Determinism, SummingContactsAsTheyGoIsBitIdenticalToTheGather) {
  const auto gathered = state_after(1, 3000, Keep::every_step);
  EXPECT_TRUE(bit_identical(gathered, state_after(1, 3000, Keep::none)));
  EXPECT_TRUE(bit_identical(gathered, state_after(1, 3000, Keep::every_seventh)));
  EXPECT_TRUE(bit_identical(gathered, state_after(2, 3000, Keep::none)));
}

// Every step on the whole team: two threads and more, where each block's first rows are summed
// partly by the block below (blocks of 500-1000 rows), and a team so large that its blocks
// (about 80 rows) are shorter than the rows a pair reaches ahead, so a block's first rows are
// reached from two blocks below and are gathered whole instead. Every seventh step keeps its
// results, so the lists hold results the summed steps must not add again.
TEST(Determinism, SummingContactsAsTheyGoOnWholeTeamsIsBitIdenticalToTheGather) {
  const auto gathered = state_after(1, 3000, Keep::every_step);
  for (int threads : {2, 3, 4, 24}) {
    EXPECT_TRUE(bit_identical(gathered, state_after(threads, 3000, Keep::every_seventh, base_scene(), true)))
        << threads << " threads";
  }
}

// The same for the linear tangential spring (contacts one at a time, not batched) and for
// frictionless spheres (no tangential history to keep).
TEST(Determinism, SummingContactsAsTheyGoMatchesTheGatherForEveryLaw) {
  Scene linear = base_scene();
  linear.particle_particle.linear_tangential = linear.particle_wall.linear_tangential = true;
  EXPECT_TRUE(bit_identical(state_after(1, 2000, Keep::every_step, linear), state_after(1, 2000, Keep::none, linear)));
  Scene frictionless = base_scene();
  frictionless.particle_particle.sliding_friction = frictionless.particle_wall.sliding_friction = 0.0;
  EXPECT_TRUE(bit_identical(state_after(1, 2000, Keep::every_step, frictionless),
                            state_after(1, 2000, Keep::none, frictionless)));
}

// A kept step after unkept ones leaves every contact's results as if every step had kept them:
// what a frame or the observables read then is the step's own.
TEST(Determinism, AKeptStepAfterUnkeptOnesHasEveryContactsOwnResults) {
  omp_set_num_threads(1);
  const Scene scene = base_scene();
  Simulation every(scene, initial_particles(scene), 4e-5), mixed(scene, initial_particles(scene), 4e-5);
  for (int k = 0; k < 2999; ++k) {
    every.advance(true);
    mixed.advance(k % 50 == 0);
  }
  every.advance(true);
  mixed.advance(true);
  for (const auto& [a, b] : {std::pair(&every.pair_contacts(), &mixed.pair_contacts()),
                             std::pair(&every.wall_contacts(), &mixed.wall_contacts())}) {
    ASSERT_EQ(a->size(), b->size());
    std::size_t touching = 0;
    for (std::size_t c = 0; c < a->size(); ++c) {
      touching += a->overlap[c] > 0.0;
      EXPECT_EQ(a->overlap[c], b->overlap[c]) << c;
      EXPECT_EQ(a->normal_force[c], b->normal_force[c]) << c;
      EXPECT_EQ(a->tangential_force[c], b->tangential_force[c]) << c;
      EXPECT_EQ(a->tangential_moment[c], b->tangential_moment[c]) << c;
      EXPECT_EQ(a->rolling_resistance[c], b->rolling_resistance[c]) << c;
      EXPECT_EQ(a->tangential_displacement[c], b->tangential_displacement[c]) << c;
    }
    EXPECT_GT(touching, 100u);  // the fill has landed: there is something to compare
  }
}

// One step that adds each contact into the sums as it goes gives every row the force, torque and
// rolling resistance that the same step's store and gather give, row by row and to the bit, on
// one thread and on whole teams (whose blocks' first rows are summed in two parts, the part from
// the block below read from that thread's rows after the barrier). A wrong lane or row is named
// here, where the whole-run tests above only see a later state differ. The deepest overlap the
// threads noted is the deepest stored.
TEST(Determinism, ASummedStepGivesEveryRowTheGathersSums) {
  const Scene scene = base_scene();
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    Simulation settled(scene, initial_particles(scene), 4e-5);
    settled.run_whole_team_always();
    for (int k = 0; k < 3000; ++k) settled.advance(true);
    // Two copies of the same state, one step ahead at a time: one stores and gathers, the other sums.
    Simulation gathered = settled, summed = settled;
    std::size_t steps_compared = 0;
    for (int k = 0; k < 40 && steps_compared < 10; ++k) {
      gathered.advance(true);
      summed.advance(false);
      const ParticleArrays &a = gathered.particles(), &b = summed.particles();
      ASSERT_EQ(a.size(), b.size());
      if (summed.contact_results_current()) continue;  // this step stored and gathered after all
      ++steps_compared;
      std::size_t pressed = 0;
      for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a.id[i], b.id[i]);
        EXPECT_EQ(a.force[i], b.force[i]) << threads << " threads, row " << i;
        EXPECT_EQ(a.torque[i], b.torque[i]) << threads << " threads, row " << i;
        EXPECT_EQ(a.rolling_resistance[i], b.rolling_resistance[i]) << threads << " threads, row " << i;
        pressed += a.rolling_resistance[i] > 0.0;
      }
      EXPECT_GT(pressed, a.size() / 4);  // the fill has landed: most rows have contacts to sum
      // The deepest overlap the summing threads noted (the guard's look at a summed step) is the
      // deepest of the overlaps the same step stored.
      double deepest_stored = 0.0;
      for (const ContactList* list : {&gathered.pair_contacts(), &gathered.wall_contacts()}) {
        for (double overlap : list->overlap) deepest_stored = std::max(deepest_stored, overlap);
      }
      EXPECT_EQ(summed.deepest_summed_overlap(), deepest_stored) << threads << " threads";
    }
    EXPECT_EQ(steps_compared, 10u) << threads << " threads";
  }
}

// A team's blocks of rows start at multiples of 8 rows (row_vector.hpp), so a team with more
// threads than 8-row groups has empty blocks, and blocks whose reached rows begin below their
// start. 130 spheres (just enough for a team) on teams of up to 24 give the bits of one thread.
TEST(Determinism, TeamsWithEmptyBlocksGiveTheBitsOfOneThread) {
  Scene scene = base_scene();
  ASSERT_TRUE(scene.fill);
  scene.fill->count = 130;
  omp_set_num_threads(1);
  Simulation settled(scene, initial_particles(scene), 4e-5);
  // Landed on the plate by now; the last step keeps its contacts, for the count below.
  for (int k = 0; k < 7000; ++k) settled.advance(k == 6999);
  std::size_t touching = 0;
  for (double overlap : settled.pair_contacts().overlap) touching += overlap > 0.0;
  for (double overlap : settled.wall_contacts().overlap) touching += overlap > 0.0;
  ASSERT_GT(touching, 20u);
  const auto after = [&](int threads) {
    omp_set_num_threads(threads);
    Simulation sim = settled;
    sim.run_whole_team_always();
    for (int k = 0; k < 150; ++k) sim.advance(k % 7 == 0);
    return state_of(sim);
  };
  const auto one = after(1);
  for (int threads : {2, 5, 17, 24}) EXPECT_TRUE(bit_identical(one, after(threads))) << threads << " threads";
  omp_set_num_threads(1);
}
