// Arch shares on a constructed network in static equilibrium: a sphere on the plate leaning on
// the front wall, carrying a second sphere. The shares follow from statics worked out here.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/wall_arches.hpp"

using namespace sandpile;

namespace {

// The plate of both cases: 0.3 m wide at height 0.2 m, between the front (y = 0) and rear (y = 0.04) walls.
PlateGeometry plate_between_front_and_rear() {
  PlateGeometry plate;
  plate.x_min = -0.15;
  plate.x_max = 0.15;
  plate.top = 0.2;
  plate.y_min = 0.0;
  plate.y_max = 0.04;
  return plate;
}

}  // namespace

TEST(WallArches, SharesMatchStaticsOfAColumnLeaningOnTheFrontWall) {
  const double density = 2500, g = 9.81, r = 0.005;
  const double weight = density * 4.0 / 3.0 * std::numbers::pi * r * r * r * g;
  // Walls: 0 plate, 1 front (y = 0), 2 side (x = -0.15).
  std::vector<Wall> walls{Wall::rectangle("plate", Vec3(-0.15, 0, 0.2), Vec3(0.3, 0, 0), Vec3(0, 0.04, 0)),
                          Wall::plane("front", Vec3::Zero(), Vec3::UnitY()),
                          Wall::plane("side", Vec3(-0.15, 0, 0), Vec3::UnitX())};
  const auto roles = wall_roles(walls);
  ASSERT_EQ(roles[0], WallRole::plate);
  ASSERT_EQ(roles[1], WallRole::front_rear);
  ASSERT_EQ(roles[2], WallRole::side);

  const PlateGeometry plate = plate_between_front_and_rear();
  Frame f;
  auto add = [&](std::int64_t id, const Vec3& x) {
    f.id.push_back(id);
    f.position.push_back(x);
    f.velocity.push_back(Vec3::Zero());
    f.angular_velocity.push_back(Vec3::Zero());
    f.radius.push_back(r);
  };
  add(0, Vec3(0, r, 0.2 + r));          // A: on the plate, touching the front wall
  add(1, Vec3(0, r + 0.002, 0.2 + 3 * r));  // B: on A, pushed towards the wall
  // Statics of B: A pushes it up by its weight and towards +y by 0.2 W (so B presses A towards the wall).
  // Stored forces are those on id_a = A: the reaction, (0, -0.2 W, -W).
  f.contacts.push_back({0, 1, false, Vec3(0, -0.2 * weight, -weight), Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 0, 1e-6, Vec3(0, r + 0.001, 0.2 + 2 * r)});
  // Statics of A: the front wall holds it with normal 0.2 W (+y) and friction 0.3 of the column's
  // weight upwards; the plate carries the rest, 2 W - 0.6 W = 1.4 W.
  f.contacts.push_back({0, 1, true, Vec3(0, 0.2 * weight, 0), Vec3(0, 0, 0.6 * weight), Vec3::Zero(), Vec3::Zero(), 0, 1e-6, Vec3(0, 0, 0.2 + r)});
  f.contacts.push_back({0, 0, true, Vec3(0, 0, 1.4 * weight), Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 0, 1e-6, Vec3(0, r, 0.2)});

  const ArchAnalysis a = analyse_arches(f, plate, roles, density, Vec3(0, 0, -g), 4);
  EXPECT_EQ(a.heap_particles, 2u);
  EXPECT_NEAR(a.heap_weight, 2 * weight, 1e-12);
  EXPECT_NEAR(a.plate_share, 0.7, 1e-12);
  EXPECT_NEAR(a.front_rear_share, 0.3, 1e-12);
  EXPECT_NEAR(a.side_share, 0.0, 1e-12);
  EXPECT_NEAR(a.other_share, 0.0, 1e-12);  // the column is in equilibrium: nothing unaccounted
  // Normal forces: pair sqrt(1.04) W, front 0.2 W, plate 1.4 W; mean 0.873 W: pair and plate are strong.
  EXPECT_EQ(a.strong_contacts, 2u);
  EXPECT_EQ(a.clusters, 1u);
  EXPECT_EQ(a.clusters_on_front_rear, 0u) << "the wall contact is weaker than the mean";
  EXPECT_NEAR(a.strong_force_share, (std::sqrt(1.04) + 1.4) / (std::sqrt(1.04) + 1.4 + 0.2), 1e-12);
  ASSERT_EQ(a.mean_normal_force_by_thickness.size(), 4u);
  EXPECT_NEAR(a.mean_normal_force_by_thickness[0], std::sqrt(1.04) * weight, 1e-12);  // the pair at y = 6 mm
}

// Strong chains on a constructed network, where the body that touches the front wall is the
// second body of its pair contact and weak wall contacts sit on the other cluster. Normal forces
// (N): pairs 10-11: 5, 12-11: 5, 13-14: 4, 10-13: 1; walls 14-front: 6, 11-front: 0.5,
// 12-plate: 0.5. The mean is 22/7, so the strong contacts are 5, 5, 4 and 6 (sum 20), giving the
// clusters {10, 11, 12} (force 10, no strong front contact) and {13, 14} (force 4 + 6, on the front).
TEST(WallArches, StrongChainsClusterThroughEitherBodyAndOnlyStrongWallContactsCount) {
  const double r = 0.005;
  std::vector<Wall> walls{Wall::rectangle("plate", Vec3(-0.15, 0, 0.2), Vec3(0.3, 0, 0), Vec3(0, 0.04, 0)),
                          Wall::plane("front", Vec3::Zero(), Vec3::UnitY())};
  const PlateGeometry plate = plate_between_front_and_rear();
  Frame f;
  auto add = [&](std::int64_t id, double x, double z) {
    f.id.push_back(id);
    f.position.push_back(Vec3(x, r, z));
    f.velocity.push_back(Vec3::Zero());
    f.angular_velocity.push_back(Vec3::Zero());
    f.radius.push_back(r);
  };
  for (std::int64_t id = 10; id <= 14; ++id) add(id, 0.01 * double(id - 10), 0.2 + r);
  add(15, 0.3, 0.1);  // below and beside the plate: not a heap sphere, its contact is ignored
  auto pair = [&](std::int64_t a, std::int64_t b, double normal) {
    f.contacts.push_back({a, b, false, Vec3(normal, 0, 0), Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 0, 1e-6,
                          Vec3(0, r, 0.2 + r)});
  };
  auto wall = [&](std::int64_t a, std::int64_t w, double normal) {
    f.contacts.push_back({a, w, true, Vec3(0, normal, 0), Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 0, 1e-6,
                          Vec3(0, 0, 0.2 + r)});
  };
  pair(10, 11, 5.0);
  pair(12, 11, 5.0);
  pair(13, 14, 4.0);
  pair(10, 13, 1.0);
  pair(15, 10, 50.0);
  wall(14, 1, 6.0);
  wall(11, 1, 0.5);
  wall(12, 0, 0.5);

  const ArchAnalysis a = analyse_arches(f, plate, wall_roles(walls), 2500, Vec3(0, 0, -9.81), 4);
  EXPECT_EQ(a.heap_particles, 5u);
  EXPECT_EQ(a.strong_contacts, 4u);
  EXPECT_NEAR(a.strong_force_share, 20.0 / 22.0, 1e-12);
  EXPECT_EQ(a.clusters, 2u);
  EXPECT_EQ(a.clusters_on_front_rear, 1u);
  EXPECT_NEAR(a.front_rear_cluster_force_share, 10.0 / 20.0, 1e-12);
}
