// The cell-list pair search (sim/physics/neighbor_search.hpp) against a brute-force search over
// all pairs: every pair closer than r_i + r_j + skin once, with particle < other, in row order
// and sorted within a row, on grids that are thin in some direction, coarsened by a stray
// sphere, or a single cell, and on one thread or two.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "sim/physics/neighbor_search.hpp"

namespace sandpile {
namespace {

using PairList = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

ParticleArrays random_spheres(int n, const Vec3& box, double r_min, double r_max, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ParticleArrays p;
  for (int k = 0; k < n; ++k) {
    const Vec3 x(u(rng) * box.x(), u(rng) * box.y(), u(rng) * box.z());
    p.add(std::uint32_t(k), x, Vec3::Zero(), Vec3::Zero(), r_min + (r_max - r_min) * u(rng), 2500.0);
  }
  return p;
}

PairList brute_force(const ParticleArrays& p, double skin) {
  PairList out;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    for (std::uint32_t j = i + 1; j < p.size(); ++j) {
      const double reach = p.radius[i] + p.radius[j] + skin;
      if ((p.position[j] - p.position[i]).squaredNorm() < reach * reach) out.emplace_back(i, j);
    }
  }
  return out;
}

// The search of rows already sorted into `cells`, on `threads` threads, as (particle, other).
PairList search_sorted(const ParticleArrays& p, const CellIndex& cells, double skin, int threads) {
  ContactList pairs;
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  find_pair_candidates(p, cells, skin, pairs);
  omp_set_num_threads(saved);
  PairList out;
  for (std::size_t c = 0; c < pairs.size(); ++c) out.emplace_back(pairs.particle[c], pairs.other[c]);
  return out;
}

// Sorts the rows by cell and searches, as a rebuild does.
PairList cell_search(ParticleArrays& p, double skin, int threads) {
  double largest = 0.0;
  for (double r : p.radius) largest = std::max(largest, r);
  const CellIndex cells = sort_by_cell(p, 2.0 * largest + skin, std::vector<bool>(p.size(), true));
  return search_sorted(p, cells, skin, threads);
}

void expect_same_as_brute_force(ParticleArrays p, double skin) {
  for (int threads : {1, 2}) {
    ParticleArrays sorted = p;
    const PairList found = cell_search(sorted, skin, threads);
    EXPECT_TRUE(std::is_sorted(found.begin(), found.end())) << threads << " thread(s)";
    EXPECT_EQ(found, brute_force(sorted, skin)) << threads << " thread(s)";
  }
}

TEST(PairSearch, FindsEveryNearPairOnceInADenseBox) {
  const ParticleArrays p = random_spheres(1500, Vec3(0.2, 0.2, 0.2), 0.004, 0.006, 1);
  ASSERT_GT(brute_force(p, 0.003).size(), 1000u);  // a test with pairs to find
  expect_same_as_brute_force(p, 0.003);
}

TEST(PairSearch, ThinSlotAndFlatLayer) {
  // One or two cells across in y (the discharge slot is three), one cell high in z.
  expect_same_as_brute_force(random_spheres(800, Vec3(0.3, 0.012, 0.15), 0.004, 0.005, 2), 0.003);
  expect_same_as_brute_force(random_spheres(800, Vec3(0.3, 0.02, 0.15), 0.004, 0.005, 3), 0.003);
  expect_same_as_brute_force(random_spheres(600, Vec3(0.4, 0.4, 0.008), 0.004, 0.005, 4), 0.003);
  // One cell across in x with several in y and z (the runs are then single cells), two in x and
  // z, and one in x with a slot's few in y.
  expect_same_as_brute_force(random_spheres(700, Vec3(0.012, 0.3, 0.15), 0.004, 0.005, 8), 0.003);
  expect_same_as_brute_force(random_spheres(300, Vec3(0.02, 0.05, 0.02), 0.004, 0.005, 9), 0.003);
  expect_same_as_brute_force(random_spheres(300, Vec3(0.012, 0.05, 0.05), 0.004, 0.005, 10), 0.003);
}

TEST(PairSearch, AStraySphereCoarsensTheGridWithoutLosingPairs) {
  ParticleArrays p = random_spheres(700, Vec3(0.1, 0.1, 0.1), 0.004, 0.005, 5);
  p.add(700, Vec3(40.0, -30.0, 25.0), Vec3::Zero(), Vec3::Zero(), 0.005, 2500.0);  // far away
  expect_same_as_brute_force(p, 0.003);
}

TEST(PairSearch, OneCellAndTwoSpheres) {
  expect_same_as_brute_force(random_spheres(30, Vec3(0.01, 0.01, 0.01), 0.004, 0.005, 6), 0.003);
  ParticleArrays two = random_spheres(2, Vec3(0.0, 0.0, 0.0), 0.005, 0.005, 7);
  two.position[1] = Vec3(0.0129, 0.0, 0.0);  // 0.0129 < 2 r + skin = 0.013: a candidate
  expect_same_as_brute_force(two, 0.003);
  two.position[1] = Vec3(0.0131, 0.0, 0.0);  // just beyond: none
  expect_same_as_brute_force(two, 0.003);
}

// The search walks the cells of the index, not the spheres' positions: the rows a rebuild drops
// (sunk spheres, here those below a height and every fifth of the rest) leave cells empty, and
// a thread's block of rows may begin in the middle of a cell (teams of up to seven threads).
TEST(PairSearch, RowsDroppedByTheSortAndBlocksStartingInsideACellLoseNoPair) {
  ParticleArrays p = random_spheres(2000, Vec3(0.25, 0.04, 0.12), 0.004, 0.005, 11);
  std::vector<bool> keep(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) keep[i] = p.position[i].z() > 0.03 && i % 5 != 0;
  const double skin = 0.003;
  const CellIndex cells = sort_by_cell(p, 2.0 * 0.005 + skin, keep);
  ASSERT_LT(p.size(), 1400u);  // the rows were dropped
  const PairList expected = brute_force(p, skin);
  ASSERT_GT(expected.size(), 1000u);
  for (int threads : {1, 2, 3, 4, 5, 7}) {
    EXPECT_EQ(search_sorted(p, cells, skin, threads), expected) << threads << " thread(s)";
  }
}

TEST(PairSearch, AnIndexOfOtherRowsIsRefused) {
  ParticleArrays p = random_spheres(300, Vec3(0.1, 0.1, 0.1), 0.004, 0.005, 12);
  const CellIndex cells = sort_by_cell(p, 0.013, std::vector<bool>(p.size(), true));
  p.add(300, Vec3(0.05, 0.05, 0.05), Vec3::Zero(), Vec3::Zero(), 0.005, 2500.0);  // a row the index lacks
  ContactList pairs;
  EXPECT_THROW(find_pair_candidates(p, cells, 0.003, pairs), std::invalid_argument);
}

// The row arrays start on a cache line (row_vector.hpp) as the rows are added, after the sort
// reorders them, and in the lists the search and prepare() fill: two threads' blocks of rows,
// split at multiples of kRowsPerLine, then write no line in common.
TEST(PairSearch, TheRowArraysStartOnACacheLine) {
  const auto on_a_line = [](const auto& array) {
    return reinterpret_cast<std::uintptr_t>(array.data()) % kCacheLine == 0;
  };
  ParticleArrays p = random_spheres(300, Vec3(0.05, 0.05, 0.05), 0.004, 0.005, 11);
  const auto all_on_lines = [&](const ParticleArrays& q) {
    return on_a_line(q.id) && on_a_line(q.position) && on_a_line(q.velocity) && on_a_line(q.angular_velocity) &&
           on_a_line(q.force) && on_a_line(q.torque) && on_a_line(q.rolling_resistance) && on_a_line(q.radius) &&
           on_a_line(q.mass) && on_a_line(q.inertia);
  };
  EXPECT_TRUE(all_on_lines(p));
  std::vector<bool> keep(p.size(), true);
  keep[7] = false;
  const CellIndex cells = sort_by_cell(p, 0.013, keep);
  EXPECT_TRUE(all_on_lines(p));
  ContactList pairs;
  find_pair_candidates(p, cells, 0.003, pairs);
  ContactEffects effects;
  effects.tangential = true;
  pairs.prepare(effects);
  ASSERT_GT(pairs.size(), 0u);
  EXPECT_TRUE(on_a_line(pairs.particle) && on_a_line(pairs.other) && on_a_line(pairs.tangential_displacement) &&
              on_a_line(pairs.normal_force) && on_a_line(pairs.tangential_force) &&
              on_a_line(pairs.tangential_moment) && on_a_line(pairs.overlap) && on_a_line(pairs.rolling_resistance));
}

TEST(CellGrid, CoordinatesOfACellUndoItsIndex) {
  const ParticleArrays p = random_spheres(400, Vec3(0.3, 0.05, 0.12), 0.004, 0.005, 13);
  const CellGrid grid(p.position, 0.013);
  ASSERT_GT(grid.count(), 50);
  for (std::int64_t cell = 0; cell < grid.count(); ++cell) EXPECT_EQ(grid.index(grid.coordinates_of(cell)), cell);
}

// A thread team takes the sorted rows in contiguous blocks, so the rows must run along the
// longest axis of the bed: then two blocks meet across its smallest cross-section. Whichever
// axis is longest, the first half of the rows lies (to within a cell) before the second along it.
TEST(PairSearch, RowsRunAlongTheLongestAxisSoBlocksOfRowsCutItsShortestSection) {
  const std::vector<Vec3> boxes{{0.4, 0.04, 0.12}, {0.04, 0.4, 0.12}, {0.12, 0.04, 0.4}, {0.3, 0.3, 0.3}};
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    ParticleArrays p = random_spheres(1500, boxes[b], 0.004, 0.005, 20 + unsigned(b));
    const double cell = 2.0 * 0.005 + 0.003;
    const CellIndex cells = sort_by_cell(p, cell, std::vector<bool>(p.size(), true));
    int longest = 2;  // a cube: z, as before the axes were ordered
    for (int k : {1, 0}) {
      if (boxes[b][k] > boxes[b][longest]) longest = k;
    }
    EXPECT_EQ(cells.grid.slow_axis, longest) << "box " << b;
    const std::size_t half = p.size() / 2;
    double first_half_end = -1.0, second_half_start = 1.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double along = p.position[i][longest];
      if (i < half) first_half_end = std::max(first_half_end, along);
      else second_half_start = std::min(second_half_start, along);
    }
    EXPECT_LT(first_half_end, second_half_start + cells.grid.cell_size) << "box " << b;
  }
}

// reached_before[r] (ContactList::index_by_other): the end of the rows that pairs of rows before
// r reach, which a team member whose block starts at r must gather rather than sum. Checked
// against the pairs themselves at every r of a dense box.
TEST(PairSearch, ReachedBeforeIsTheEndOfTheRowsThatEarlierRowsPairWith) {
  ParticleArrays p = random_spheres(600, Vec3(0.1, 0.04, 0.06), 0.004, 0.006, 7);
  double largest = 0.0;
  for (double r : p.radius) largest = std::max(largest, r);
  const double skin = 0.003;
  const CellIndex cells = sort_by_cell(p, 2.0 * largest + skin, std::vector<bool>(p.size(), true));
  ContactList pairs;
  find_pair_candidates(p, cells, skin, pairs);
  pairs.index_by_particle(p.size());
  pairs.index_by_other(p.size());
  ASSERT_EQ(pairs.reached_before.size(), p.size() + 1);
  ASSERT_GT(pairs.size(), 1000u);
  for (std::uint32_t r = 0; r <= p.size(); ++r) {
    std::uint32_t expected = 0;
    for (std::size_t c = 0; c < pairs.size(); ++c) {
      if (pairs.particle[c] < r) expected = std::max(expected, pairs.other[c] + 1);
    }
    EXPECT_EQ(pairs.reached_before[r], expected) << "row " << r;
  }
}

// The wall search against every (sphere, active wall) pair through closest_point: planes, a
// flat plate, a tilted one and one standing on edge, spheres beside their edges and corners, a
// removed wall, and spheres placed a hair inside and outside the reach along a plate's normal.
TEST(WallSearch, FindsEverySphereWithinReachOfEveryActiveWall) {
  std::vector<Wall> walls{Wall::plane("floor", Vec3::Zero(), Vec3::UnitZ()),
                          Wall::plane("side", Vec3(0.2, 0.0, 0.0), -Vec3::UnitX()),
                          Wall::rectangle("plate", Vec3(0.05, 0.0, 0.1), Vec3(0.1, 0.0, 0.0), Vec3(0.0, 0.05, 0.0)),
                          Wall::rectangle("tilted", Vec3(0.02, 0.01, 0.05), Vec3(0.08, 0.0, 0.03), Vec3(0.0, 0.04, 0.0)),
                          Wall::rectangle("upright", Vec3(0.1, 0.0, 0.0), Vec3(0.0, 0.05, 0.0), Vec3(0.0, 0.0, 0.08)),
                          Wall::rectangle("gone", Vec3(0.0, 0.0, 0.12), Vec3(0.2, 0.0, 0.0), Vec3(0.0, 0.05, 0.0))};
  walls.back().removed_at = 0.5;
  const double skin = 0.003, time = 1.0;
  ParticleArrays p = random_spheres(3000, Vec3(0.2, 0.05, 0.2), 0.004, 0.006, 30);
  const Vec3 normal = walls[2].normal;
  for (const double hair : {-1e-12, 1e-12}) {  // r + skin from the plate, inside and out
    for (const Vec3& on_plate : {Vec3(0.1, 0.02, 0.1), Vec3(0.149, 0.049, 0.1)}) {
      p.add(std::uint32_t(p.size()), on_plate + (0.005 + skin) * (1.0 + hair) * normal, Vec3::Zero(), Vec3::Zero(),
            0.005, 2500.0);
    }
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> expected;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    for (std::uint32_t w = 0; w < walls.size(); ++w) {
      const auto touch = closest_point(walls[w], p.position[i], false);
      if (is_active(walls[w], time) && touch && touch->distance < p.radius[i] + skin) expected.emplace_back(i, w);
    }
  }
  ASSERT_GT(expected.size(), 500u);  // a test with candidates at every wall
  for (int threads : {1, 2}) {
    ContactList found;
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
    find_wall_candidates(p, walls, time, skin, found);
    omp_set_num_threads(saved);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> got;
    for (std::size_t c = 0; c < found.size(); ++c) got.emplace_back(found.particle[c], found.other[c]);
    EXPECT_EQ(got, expected) << threads << " thread(s)";
  }
}

// Every row of every thread's block a candidate of one wall (a plane above them all: a half-space
// holds whatever lies behind it), on teams of 1 to 7 threads: the rows at the ends of the blocks
// are searched like the others.
TEST(WallSearch, TheRowsAtEachBlocksEndsAreSearchedOnAnyTeam) {
  const std::vector<Wall> walls{Wall::plane("floor", Vec3::Zero(), Vec3::UnitZ()),
                                Wall::plane("above all", Vec3(0.0, 0.0, 1.0), Vec3::UnitZ())};
  const ParticleArrays p = random_spheres(997, Vec3(0.2, 0.05, 0.2), 0.004, 0.006, 31);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> expected;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    if (p.position[i].z() < p.radius[i] + 0.003) expected.emplace_back(i, 0);
    expected.emplace_back(i, 1);
  }
  for (int threads : {1, 2, 3, 5, 7}) {
    ContactList found;
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
    find_wall_candidates(p, walls, 0.0, 0.003, found);
    omp_set_num_threads(saved);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> got;
    for (std::size_t c = 0; c < found.size(); ++c) got.emplace_back(found.particle[c], found.other[c]);
    EXPECT_EQ(got, expected) << threads << " thread(s)";
  }
}

}  // namespace
}  // namespace sandpile
