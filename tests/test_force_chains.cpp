// Force chains (analysis/network/force_chains.hpp) on packings whose chains follow from statics
// worked out here: columns of a stack on a plate, a strongly and a weakly compressed row, and a
// zigzag whose branches lie inside or outside the criterion angle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "analysis/network/contact_list.hpp"
#include "analysis/network/force_chains.hpp"
#include "tests/network_packings.hpp"

using namespace sandpile;
using namespace sandpile::testing;

namespace {

constexpr double kD = 0.01;

// A row of n touching spheres from `start` along `axis`, squeezed end to end by two walls with
// `force` (N): every contact and both walls carry it.
void add_squeezed_row(Frame& f, const Vec3& start, const Vec3& axis, int n, double force) {
  const std::size_t first = f.size();
  for (int k = 0; k < n; ++k) add_sphere(f, start + k * kD * axis, 0.5 * kD);
  for (int k = 0; k + 1 < n; ++k) f.contacts.push_back(pair_contact(f, first + k, first + k + 1, force));
  f.contacts.push_back(wall_contact(f, first, start - 0.5 * kD * axis, force * axis));
  const std::size_t last = first + std::size_t(n) - 1;
  f.contacts.push_back(wall_contact(f, last, f.position[last] + 0.5 * kD * axis, -force * axis));
}

std::vector<std::int64_t> chain_ids(const NetworkContactList& list, const ForceChain& c) {
  std::vector<std::int64_t> ids;
  for (std::size_t i : c.particles) ids.push_back(list.particles[i].id);
  return ids;
}

}  // namespace

TEST(ForceChains, EachColumnOfAStackCarriesOneChainThroughItsLowerHalf) {
  // Statics: a vertical contact carries the weight above it, the plate each column. A sphere's
  // sigma_zz V = (weight above its centre) d, so sigma_1 falls linearly with the layer k as
  // nz - k - 1/2 (6.5, 5.5, ..., 0.5 for nz = 7) with mean 3.5: layers 0, 1, 2 are highly stressed,
  // and each column's three form one vertical chain.
  const int nx = 3, ny = 2, nz = 7;
  const double weight = 1e-3;
  Frame f = simple_cubic_block(nx, ny, nz, kD);
  touching_contacts(f, [&](std::size_t a, std::size_t b) {
    const int ka = int(a) / (nx * ny), kb = int(b) / (nx * ny);
    return ka == kb ? 0.0 : (nz - 1 - std::min(ka, kb)) * weight;
  });
  for (std::size_t i = 0; i < std::size_t(nx * ny); ++i) {
    f.contacts.push_back(wall_contact(f, i, f.position[i] - Vec3(0, 0, 0.5 * kD), Vec3(0, 0, nz * weight)));
  }
  const NetworkContactList list = build_contact_list(f, NetworkRegion::all());
  const ForceChains found = find_force_chains(list);
  const double volume = std::numbers::pi * kD * kD * kD / 6.0;
  EXPECT_NEAR(found.mean_major_stress, 3.5 * weight * kD / volume, 1e-9 * weight * kD / volume);
  ASSERT_EQ(found.chains.size(), std::size_t(nx * ny));
  for (const ForceChain& c : found.chains) {
    ASSERT_EQ(c.particles.size(), 3u);
    EXPECT_FALSE(c.closed);
    std::vector<double> z;
    for (std::size_t i : c.particles) z.push_back(list.particles[i].position.z());
    std::sort(z.begin(), z.end());
    EXPECT_EQ(z, (std::vector<double>{0.0, kD, 2 * kD}));
    // One column: the same x and y all along.
    for (std::size_t i : c.particles) {
      EXPECT_EQ(list.particles[i].position.x(), list.particles[c.particles[0]].position.x());
      EXPECT_EQ(list.particles[i].position.y(), list.particles[c.particles[0]].position.y());
    }
  }
  EXPECT_EQ(found.particles_in_chains(), std::size_t(3 * nx * ny));
}

TEST(ForceChains, TheStronglySqueezedRowIsAChainAndTheWeakOneIsNot) {
  Frame f;
  add_squeezed_row(f, Vec3::Zero(), Vec3::UnitX(), 5, 10.0);
  add_squeezed_row(f, Vec3(0, 3 * kD, 0), Vec3::UnitX(), 5, 1.0);
  const NetworkContactList list = build_contact_list(f, NetworkRegion::all());
  const ForceChains found = find_force_chains(list);
  // Every sphere of a row has sigma_xx = 2 F R / V; the mean over both rows is 5.5 R F / V.
  const double unit = 0.5 * kD / (std::numbers::pi * kD * kD * kD / 6.0);
  EXPECT_NEAR(found.mean_major_stress, 11.0 * unit, 1e-9 * unit);
  ASSERT_EQ(found.chains.size(), 1u);
  const std::vector<std::int64_t> ids = chain_ids(list, found.chains[0]);
  ASSERT_EQ(ids.size(), 5u);
  // From one end to the other, in order along the row.
  EXPECT_TRUE(ids == (std::vector<std::int64_t>{1, 2, 3, 4, 5}) || ids == (std::vector<std::int64_t>{5, 4, 3, 2, 1}));
  // With a minimum length of 6 the row is too short.
  EXPECT_TRUE(find_force_chains(list, {45.0, 6}).chains.empty());

  // The same frame with the row's middle sphere first: the chain is still walked from an end.
  Frame middle_first = f;
  std::swap(middle_first.id[0], middle_first.id[2]);
  std::swap(middle_first.position[0], middle_first.position[2]);
  const NetworkContactList reordered = build_contact_list(middle_first, NetworkRegion::all());
  const ForceChains again = find_force_chains(reordered);
  ASSERT_EQ(again.chains.size(), 1u);
  const std::vector<std::int64_t> walked = chain_ids(reordered, again.chains[0]);
  EXPECT_TRUE(walked == (std::vector<std::int64_t>{1, 2, 3, 4, 5}) || walked == (std::vector<std::int64_t>{5, 4, 3, 2, 1}));
}

TEST(ForceChains, AZigzagIsAChainOnlyWhenItsBranchesLieWithinTheCriterionAngle) {
  // Six spheres touching along branches at +-20 degrees from x, squeezed by P along each branch
  // and held sideways by walls (2 P sin 20 on each inner sphere), beside a straight row squeezed
  // ten times more weakly, which keeps the mean low. An inner sphere's stress is
  // 2 P R (cos^2 b, sin^2 b + sin b) on (xx, yy) / V: major along x, its branches 20 degrees off it.
  // Within 45 degrees the zigzag is one chain of 6; within 15 the inner spheres refuse every link.
  const double beta = 20.0 * std::numbers::pi / 180.0, force = 2.0, r = 0.5 * kD;
  Frame f;
  for (int k = 0; k < 6; ++k) add_sphere(f, Vec3(k * kD * std::cos(beta), (k % 2) * kD * std::sin(beta), 0.0), r);
  for (std::size_t k = 0; k + 1 < 6; ++k) f.contacts.push_back(pair_contact(f, k, k + 1, force));
  const Vec3 first = (f.position[1] - f.position[0]).normalized(), last = (f.position[5] - f.position[4]).normalized();
  f.contacts.push_back(wall_contact(f, 0, f.position[0] - r * first, force * first));
  f.contacts.push_back(wall_contact(f, 5, f.position[5] + r * last, -force * last));
  for (std::size_t k = 1; k < 5; ++k) {
    // The neighbours push k towards the side it is not on; the wall on that side pushes it back.
    const double side = k % 2 ? 1.0 : -1.0;  // sphere k lies above (+) or below (-) its neighbours
    f.contacts.push_back(wall_contact(f, k, f.position[k] + r * side * Vec3::UnitY(),
                                      -2.0 * force * std::sin(beta) * side * Vec3::UnitY()));
  }
  add_squeezed_row(f, Vec3(0, 5 * kD, 0), Vec3::UnitX(), 6, 0.1 * force);
  const NetworkContactList list = build_contact_list(f, NetworkRegion::all());

  const ForceChains wide = find_force_chains(list, {45.0, 3});
  const double unit = force * r / (std::numbers::pi * kD * kD * kD / 6.0);
  EXPECT_NEAR(wide.major_stress[2], 2.0 * std::cos(beta) * std::cos(beta) * unit, 1e-9 * unit);
  EXPECT_NEAR(std::abs(wide.major_direction[2].x()), 1.0, 1e-12);
  ASSERT_EQ(wide.chains.size(), 1u);
  EXPECT_EQ(chain_ids(list, wide.chains[0]).size(), 6u);
  for (std::int64_t id : chain_ids(list, wide.chains[0])) EXPECT_LE(id, 6);

  EXPECT_TRUE(find_force_chains(list, {15.0, 2}).chains.empty());
}

TEST(ForceChains, RefusesAnglesAndLengthsThatDefineNoChain) {
  const NetworkContactList list;
  EXPECT_THROW(find_force_chains(list, {0.0, 3}), std::invalid_argument);
  EXPECT_THROW(find_force_chains(list, {91.0, 3}), std::invalid_argument);
  EXPECT_THROW(find_force_chains(list, {45.0, 1}), std::invalid_argument);
}
