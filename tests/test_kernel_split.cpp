// The split of the contact kernels' rows that ForceComputation keeps between steps
// (force_computation.hpp, KernelSplit): a split kept for lists of other sizes (other rows, pairs
// or wall contacts) is never looked up for these: their blocks are searched for anew, and still
// tile their rows. (Lists of the same sizes, as a state put back from a checkpoint can have, may
// reuse it: still a tiling, so still the same bits.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "sim/physics/contact/contact_parameters.hpp"
#include "sim/physics/force_computation.hpp"
#include "sim/physics/neighbor_search.hpp"
#include "sim/physics/wall.hpp"
#include "sim/scene/scene_parser.hpp"

namespace sandpile {
namespace {

// n spheres of 5 mm at random in a box of 10 x 1 x h cm, sorted by cell and their lists built as
// a rebuild builds them, against `walls` (none: no wall contacts).
struct Bed {
  ParticleArrays particles;
  ContactList pairs, wall_contacts;
};

Bed random_bed(int n, double height, unsigned seed, const std::vector<Wall>& walls = {}) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Bed bed;
  for (int k = 0; k < n; ++k) {
    const Vec3 x(0.1 * u(rng), 0.01 * u(rng), height * u(rng));
    bed.particles.add(std::uint32_t(k), x, Vec3::Zero(), Vec3::Zero(), 0.005, 2500.0);
  }
  const double skin = 0.003;
  const CellIndex cells = sort_by_cell(bed.particles, 0.01 + skin, std::vector<bool>(std::size_t(n), true));
  find_pair_candidates(bed.particles, cells, skin, bed.pairs);
  count_touching(bed.particles, bed.pairs);
  bed.pairs.index_by_particle(bed.particles.size());
  bed.pairs.index_by_other(bed.particles.size());
  find_wall_candidates(bed.particles, walls, 0.0, skin, bed.wall_contacts);
  bed.wall_contacts.index_by_particle(bed.particles.size());
  return bed;
}

ForceComputation forces_of_the_base_scene() {
  const Scene scene = load_scene(std::filesystem::path(SANDPILE_SOURCE_DIR) / "data/scenes/zhou2001_base.toml");
  Effects effects;
  effects.particle_particle = ContactEffects::from(scene.particle_particle);
  effects.particle_wall = ContactEffects::from(scene.particle_wall);
  effects.gravity = true;
  return ForceComputation(effects, ContactParameters::from(scene.material, scene.particle_particle),
                          ContactParameters::from(scene.material, scene.particle_wall), scene.gravity);
}

std::vector<std::int64_t> starts(const ForceComputation& forces, int team, const Bed& bed) {
  std::vector<std::int64_t> out;
  for (int t = 0; t <= team; ++t) {
    out.push_back(forces.kernel_share_start(t, team, bed.particles, bed.pairs, bed.wall_contacts));
  }
  return out;
}

TEST(KernelSplit, ASplitKeptForOtherListsIsSearchedForAnew) {
  ForceComputation forces = forces_of_the_base_scene();
  const Bed large = random_bed(1200, 0.12, 1), small = random_bed(300, 0.03, 2);
  for (int team : {2, 3}) {
    forces.begin_step(team, large.particles, large.pairs, large.wall_contacts);  // kept for `large`
    const std::vector<std::int64_t> kept_large = starts(forces, team, large);
    // Not re-split for `small`: looked up, the kept starts would lie past its 300 rows.
    const std::vector<std::int64_t> before = starts(forces, team, small);
    forces.begin_step(team, small.particles, small.pairs, small.wall_contacts);  // now kept for `small`
    const std::vector<std::int64_t> after = starts(forces, team, small);
    EXPECT_EQ(before, after) << "team " << team;
    // Every split tiles its rows in order, in blocks that start on a cache line of the rows.
    for (const auto& [split, rows] :
         {std::pair{kept_large, large.particles.size()}, std::pair{after, small.particles.size()}}) {
      EXPECT_EQ(split.front(), 0);
      EXPECT_EQ(split.back(), std::int64_t(rows));
      EXPECT_TRUE(std::is_sorted(split.begin(), split.end()));
      for (int t = 1; t < team; ++t) EXPECT_EQ(split[t] % kRowsPerLine, 0);
    }
  }
}

TEST(KernelSplit, ASplitKeptWithoutWallContactsIsNotUsedWithThem) {
  // The same spheres and pairs, once without walls and once over ten coincident floors that the
  // bottom rows touch (the rows run up the tall axis, so those come first): each wall candidate
  // weighs three distant pair candidates, so those rows take more of the work and block 1 starts
  // lower. (Ten, so that the shift outgrows the blocks' rounding to whole cache lines.)
  ForceComputation forces = forces_of_the_base_scene();
  const Bed bare = random_bed(1200, 0.12, 4);
  const std::vector<Wall> floors(10, Wall::plane("floor", Vec3::Zero(), Vec3::UnitZ()));
  const Bed floored = random_bed(1200, 0.12, 4, floors);
  ASSERT_EQ(bare.pairs.size(), floored.pairs.size());
  ASSERT_GT(floored.wall_contacts.size(), 0u);
  forces.begin_step(2, bare.particles, bare.pairs, bare.wall_contacts);
  const std::vector<std::int64_t> kept_bare = starts(forces, 2, bare);
  const std::vector<std::int64_t> looked_up = starts(forces, 2, floored);
  forces.begin_step(2, floored.particles, floored.pairs, floored.wall_contacts);
  EXPECT_EQ(looked_up, starts(forces, 2, floored));
  EXPECT_LT(looked_up[1], kept_bare[1]);
}

TEST(KernelSplit, TheKeptSplitIsTheOneTheSearchFinds) {
  // The same lists, split once kept and once searched for (a team of another size keeps none
  // for this one): the same starts, so keeping them changes no block.
  ForceComputation forces = forces_of_the_base_scene();
  const Bed bed = random_bed(1200, 0.12, 3);
  forces.begin_step(3, bed.particles, bed.pairs, bed.wall_contacts);
  const std::vector<std::int64_t> searched = starts(forces, 2, bed);
  forces.begin_step(2, bed.particles, bed.pairs, bed.wall_contacts);
  EXPECT_EQ(starts(forces, 2, bed), searched);
}

}  // namespace
}  // namespace sandpile
