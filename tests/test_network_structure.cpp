// Coordination, rattlers and fabric on hand-built packings whose answers are counted here: a
// simple cubic block, a vertical chain, an FCC block, and a contact graph where removing one
// rattler makes the next.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/network/contact_list.hpp"
#include "analysis/network/coordination.hpp"
#include "analysis/network/fabric.hpp"
#include "tests/network_packings.hpp"

using namespace sandpile;
using namespace sandpile::testing;

namespace {

constexpr double kD = 0.01;  // m

double unit_force(std::size_t, std::size_t) { return 1.0; }

// A box of half-width `half` around x.
NetworkRegion box_around(const Vec3& x, double half) {
  return NetworkRegion::box({x.x() - half, x.x() + half, x.y() - half, x.y() + half, x.z() - half, x.z() + half});
}

}  // namespace

TEST(NetworkStructure, SimpleCubicBlockCountedByHand) {
  const int nx = 4, ny = 5, nz = 6;
  Frame f = simple_cubic_block(nx, ny, nz, kD);
  touching_contacts(f, unit_force);
  const NetworkContactList list = build_contact_list(f, NetworkRegion::all());

  // Neighbours along x: (nx - 1) per row of nx, ny nz rows; likewise along y and z.
  const double along_x = (nx - 1) * ny * nz, along_y = nx * (ny - 1) * nz, along_z = nx * ny * (nz - 1);
  const double contacts = along_x + along_y + along_z;
  const double n = nx * ny * nz;
  const Coordination z = coordination(list);
  EXPECT_EQ(z.particles, std::size_t(n));
  EXPECT_EQ(z.pair_contacts, std::size_t(contacts));
  EXPECT_EQ(z.crossing_contacts, 0u);
  EXPECT_DOUBLE_EQ(z.coordination_number, 2.0 * contacts / n);
  EXPECT_EQ(z.wall_contacts, 0u);

  const Fabric phi = fabric(list);
  EXPECT_NEAR(phi.tensor(0, 0), along_x / contacts, 1e-14);
  EXPECT_NEAR(phi.tensor(1, 1), along_y / contacts, 1e-14);
  EXPECT_NEAR(phi.tensor(2, 2), along_z / contacts, 1e-14);
  EXPECT_NEAR(phi.tensor(0, 1), 0.0, 1e-14);
  EXPECT_NEAR(phi.tensor(0, 2), 0.0, 1e-14);
  EXPECT_NEAR(phi.tensor(1, 2), 0.0, 1e-14);
  // z has the most contacts (100 against 96 and 90), x the fewest.
  EXPECT_NEAR(phi.anisotropy, 2.5 * (along_z - along_x) / contacts, 1e-13);
  EXPECT_NEAR(phi.principal_direction.z(), 1.0, 1e-12);
}

TEST(NetworkStructure, CubeOfEqualSidesHasIsotropicFabricAndZOfSixTimesNMinusOneOverN) {
  const int n = 4;
  Frame f = simple_cubic_block(n, n, n, kD);
  touching_contacts(f, unit_force);
  const NetworkContactList list = build_contact_list(f, NetworkRegion::all());
  // 3 n^2 (n - 1) contacts among n^3 spheres.
  EXPECT_DOUBLE_EQ(coordination(list).coordination_number, 6.0 * (n - 1) / n);
  const Fabric phi = fabric(list);
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) EXPECT_NEAR(phi.tensor(a, b), a == b ? 1.0 / 3.0 : 0.0, 1e-14);
  }
  EXPECT_NEAR(phi.anisotropy, 0.0, 1e-13);
}

TEST(NetworkStructure, InteriorSphereOfCubicBlockHasSixContactsAllCrossingItsBox) {
  Frame f = simple_cubic_block(5, 5, 5, kD);
  touching_contacts(f, unit_force);
  const NetworkContactList list = build_contact_list(f, box_around(2.0 * kD * Vec3(1, 1, 1), 0.1 * kD));
  const Coordination z = coordination(list);
  EXPECT_EQ(z.particles, 1u);
  EXPECT_EQ(z.pair_contacts, 6u);
  EXPECT_EQ(z.crossing_contacts, 6u);
  EXPECT_DOUBLE_EQ(z.coordination_number, 6.0);
  const Fabric phi = fabric(list);
  EXPECT_NEAR(phi.tensor(0, 0), 1.0 / 3.0, 1e-14);
  EXPECT_NEAR(phi.tensor(2, 2), 1.0 / 3.0, 1e-14);
}

TEST(NetworkStructure, VerticalChainIsFullyAnisotropic) {
  const int n = 7;
  Frame f;
  for (int k = 0; k < n; ++k) add_sphere(f, Vec3(0.1, 0.2, kD * k), 0.5 * kD);
  touching_contacts(f, unit_force);
  FrameContact floor;  // the bottom sphere on a wall: counted apart, not in Z or the fabric
  floor.a = f.id[0];
  floor.b = 0;
  floor.with_wall = true;
  floor.normal_force = Vec3(0, 0, n);
  floor.point = f.position[0] - Vec3(0, 0, 0.5 * kD);
  f.contacts.push_back(floor);
  const NetworkContactList list = build_contact_list(f, NetworkRegion::all());
  const Coordination z = coordination(list);
  EXPECT_EQ(z.pair_contacts, std::size_t(n - 1));
  EXPECT_DOUBLE_EQ(z.coordination_number, 2.0 * (n - 1) / n);
  EXPECT_EQ(z.wall_contacts, 1u);
  EXPECT_DOUBLE_EQ(z.wall_contacts_per_particle, 1.0 / n);
  const Fabric phi = fabric(list);
  EXPECT_NEAR(phi.tensor(2, 2), 1.0, 1e-14);
  EXPECT_NEAR(phi.tensor(0, 0), 0.0, 1e-14);
  EXPECT_NEAR(phi.anisotropy, 2.5, 1e-13);  // phi_1 - phi_3 = 1
  EXPECT_NEAR(phi.principal_direction.z(), 1.0, 1e-12);
}

TEST(NetworkStructure, FccInteriorHasTwelveContactsAndIsotropicFabric) {
  const double a = 0.02;  // cell side; nearest neighbours a / sqrt(2) apart
  Frame f = fcc_block(4, a);
  touching_contacts(f, unit_force);
  // One interior site: its 12 neighbours along <110>; 12 (1/2) in each diagonal entry over 12.
  const NetworkContactList one = build_contact_list(f, box_around(a * Vec3(1.5, 1.5, 2.0), 0.05 * a));
  ASSERT_EQ(coordination(one).particles, 1u);
  EXPECT_DOUBLE_EQ(coordination(one).coordination_number, 12.0);
  const Fabric phi = fabric(one);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(phi.tensor(r, c), r == c ? 1.0 / 3.0 : 0.0, 1e-14);
  }
  EXPECT_NEAR(phi.anisotropy, 0.0, 1e-13);

  // Every site at least a / 2 from the block's faces (0 and 3.5 a) has all 12 neighbours.
  const NetworkRegion interior = NetworkRegion::box({0.49 * a, 3.01 * a, 0.49 * a, 3.01 * a, 0.49 * a, 3.01 * a});
  const Coordination z = coordination(build_contact_list(f, interior));
  EXPECT_GT(z.particles, 50u);
  EXPECT_GT(z.crossing_contacts, 0u);
  EXPECT_DOUBLE_EQ(z.coordination_number, 12.0);
}

TEST(NetworkStructure, RattlersAreRemovedUntilNoneIsLeft) {
  // Rows 0-4: a core in which every pair touches (4 contacts each, plus the others below).
  // 5: the core's 0, 1 and sphere 6: three, a rattler at once.
  // 6: the core's 0, 1 and spheres 5, 7: four, three once 5 is gone.
  // 7: the core's 0-2 and sphere 6: four, three once 6 is gone.
  // 8: the core's 0-2 and a wall: four with the wall, not a rattler.
  // 9: the core's 0-3, but the contact with 3 carries no force: three force-bearing, a rattler.
  Frame f;
  for (int k = 0; k < 10; ++k) add_sphere(f, Vec3(0.01 * k, 0.003 * k * k, 0.0), 0.004);
  for (std::size_t a = 0; a < 5; ++a)
    for (std::size_t b = a + 1; b < 5; ++b) f.contacts.push_back(pair_contact(f, a, b, 1.0));
  for (const std::size_t core : {0, 1}) {
    f.contacts.push_back(pair_contact(f, 5, core, 1.0));
    f.contacts.push_back(pair_contact(f, 6, core, 1.0));
  }
  for (const std::size_t extra : {7, 8, 9})
    for (const std::size_t core : {0, 1, 2}) f.contacts.push_back(pair_contact(f, extra, core, 1.0));
  f.contacts.push_back(pair_contact(f, 6, 5, 1.0));
  f.contacts.push_back(pair_contact(f, 7, 6, 1.0));
  f.contacts.push_back(pair_contact(f, 9, 3, 0.0));
  FrameContact wall;
  wall.a = f.id[8];
  wall.with_wall = true;
  wall.b = 0;
  wall.normal_force = Vec3(0, 0, 1.0);
  wall.point = f.position[8] - Vec3(0, 0, 0.004);
  f.contacts.push_back(wall);

  const NetworkContactList list = build_contact_list(f, NetworkRegion::all());
  // Pair contacts: 10 in the core, 2 each from 5 and 6 to it, 5-6, 6-7, 3 each from 7 and 8, 4 from 9.
  EXPECT_DOUBLE_EQ(coordination(list).coordination_number, 2.0 * (10 + 2 + 2 + 1 + 1 + 3 + 3 + 4) / 10.0);
  const MechanicalCoordination m = mechanical_coordination(list);
  EXPECT_EQ(m.rattlers, 4u);
  EXPECT_DOUBLE_EQ(m.rattler_fraction, 0.4);
  for (std::size_t k = 0; k < 10; ++k) {
    const bool expected = k == 5 || k == 6 || k == 7 || k == 9;
    EXPECT_EQ(bool(m.rattler[k]), expected) << "row " << k;
  }
  // Left: the core (10 contacts) and 8 (3 with the core): 2 * 13 ends over 6 spheres.
  EXPECT_DOUBLE_EQ(m.mechanical_coordination_number, 2.0 * 13 / 6.0);
}

TEST(NetworkStructure, ContactListKeepsTheRegionAndItsCrossingPartners) {
  Frame f = simple_cubic_block(3, 1, 1, kD);
  touching_contacts(f, unit_force);
  // The first two spheres only: the contact 0-1 inside, 1-2 crossing, sphere 2 an outside partner.
  const NetworkContactList list = build_contact_list(f, NetworkRegion::box({-0.5 * kD, 1.2 * kD, -kD, kD, -kD, kD}));
  EXPECT_EQ(list.region_particles, 2u);
  EXPECT_EQ(list.particles.size(), 3u);
  EXPECT_FALSE(list.particles[2].in_region);
  EXPECT_EQ(list.pairs.size(), 2u);
  EXPECT_EQ(crossing_pairs(list), 1u);
  EXPECT_DOUBLE_EQ(coordination(list).coordination_number, (2.0 + 1.0) / 2.0);
}

TEST(NetworkStructure, BoxRegionRefusesReversedOrInfiniteBounds) {
  EXPECT_THROW(NetworkRegion::box({0, 1, 1, 0, 0, 1}), std::invalid_argument);
  EXPECT_THROW(NetworkRegion::box({0, 1, 0, 1, 0, INFINITY}), std::invalid_argument);
  EXPECT_THROW(NetworkRegion::box({NAN, 1, 0, 1, 0, 1}), std::invalid_argument);
  EXPECT_DOUBLE_EQ(*NetworkRegion::box({0, 1, 0, 2, 0, 3}).volume(), 6.0);
}

TEST(NetworkStructure, WallContactWithoutItsPointIsRefused) {
  // A contact dump without point columns leaves the point at the origin, far from the sphere.
  Frame f;
  add_sphere(f, Vec3(0.1, 0.02, 0.2), 0.005);
  FrameContact wall;
  wall.a = f.id[0];
  wall.with_wall = true;
  wall.normal_force = Vec3(0, 0, 0.01);
  f.contacts.push_back(wall);
  EXPECT_THROW(build_contact_list(f, NetworkRegion::all()), std::invalid_argument);
  f.contacts[0].point = f.position[0] - Vec3(0, 0, 0.0049);
  EXPECT_EQ(build_contact_list(f, NetworkRegion::all()).walls.size(), 1u);
}

// Ids are looked up in a table where they are compact and in a map where not: both give the same
// list. The same block with ids 1..N, with ids scattered over 1e12 (the map), with negative ids,
// and with a contact naming an id no sphere has (dropped).
TEST(NetworkStructure, SparseNegativeAndUnknownIdsGiveTheSameList) {
  Frame dense = simple_cubic_block(4, 3, 2, kD);
  touching_contacts(dense, unit_force);
  const NetworkRegion region = NetworkRegion::box({-0.5 * kD, 2.2 * kD, -kD, 3 * kD, -kD, 2 * kD});
  const NetworkContactList reference = build_contact_list(dense, region);
  ASSERT_GT(reference.pairs.size(), 10u);
  ASSERT_LT(reference.region_particles, dense.size());  // some partners lie outside
  for (const auto& relabel : {std::function<std::int64_t(std::int64_t)>([](std::int64_t id) { return id * 1000000000007LL; }),
                              std::function<std::int64_t(std::int64_t)>([](std::int64_t id) { return -5 - id; })}) {
    Frame f = dense;
    for (std::int64_t& id : f.id) id = relabel(id);
    for (FrameContact& c : f.contacts) c.a = relabel(c.a), c.b = relabel(c.b);
    FrameContact stray = f.contacts.front();
    stray.b = relabel(999);  // no such sphere
    f.contacts.push_back(stray);
    const NetworkContactList list = build_contact_list(f, region);
    ASSERT_EQ(list.particles.size(), reference.particles.size());
    EXPECT_EQ(list.region_particles, reference.region_particles);
    ASSERT_EQ(list.pairs.size(), reference.pairs.size());
    for (std::size_t k = 0; k < list.pairs.size(); ++k) {
      EXPECT_EQ(list.pairs[k].i, reference.pairs[k].i);
      EXPECT_EQ(list.pairs[k].j, reference.pairs[k].j);
      EXPECT_EQ(list.particles[list.pairs[k].j].id, relabel(reference.particles[reference.pairs[k].j].id));
    }
  }
}
