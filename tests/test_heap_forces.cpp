// F_t and M of MODEL.md on a hand-built contact set, against the same sums done by hand here.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/heap_forces.hpp"

using namespace sandpile;

TEST(HeapForces, MatchHandCalculation) {
  PlateGeometry plate;
  plate.x_min = -0.15;
  plate.x_max = 0.15;
  plate.top = 0.2;
  Frame f;
  auto add = [&](std::int64_t id, const Vec3& x, const Vec3& v) {
    f.id.push_back(id);
    f.position.push_back(x);
    f.velocity.push_back(v);
    f.angular_velocity.push_back(Vec3::Zero());
    f.radius.push_back(0.005);
  };
  add(1, Vec3(0.0, 0.02, 0.205), Vec3(0.1, 0, 0));  // on the plate
  add(2, Vec3(0.01, 0.02, 0.205), Vec3::Zero());    // on the plate
  add(3, Vec3(0.17, 0.02, 0.1), Vec3::Zero());      // fallen through an outlet: not counted
  // Pair 1-2: tangential force (0, 0, 3e-3) on 1, so (0, 0, -3e-3) on 2; mu_r F_cn = 2e-6 for both,
  // spinning (1) or not (2): M counts the rolling resistance either way.
  f.contacts.push_back({1, 2, false, Vec3(-0.01, 0, 0), Vec3(0, 0, 3e-3), Vec3(0, 2e-6, 0), Vec3::Zero(), 2e-6, 1e-5, Vec3::Zero()});
  // Particle 1 on the plate (wall 5): tangential (4e-3, 0, 0), mu_r F_cn = 1e-6.
  f.contacts.push_back({1, 5, true, Vec3(0, 0, 0.02), Vec3(4e-3, 0, 0), Vec3(1e-6, 0, 0), Vec3::Zero(), 1e-6, 1e-5, Vec3::Zero()});
  // Pair 3-2: 3 is off the plate; only 2's share counts: tangential -(1e-3, 0, 0) on 2, 5e-7.
  f.contacts.push_back({3, 2, false, Vec3::Zero(), Vec3(1e-3, 0, 0), Vec3::Zero(), Vec3(5e-7, 0, 0), 5e-7, 1e-6, Vec3::Zero()});

  const double density = 2500, g = 9.81, r = 0.005;
  const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r, inertia = 0.4 * m * r * r;
  // By hand: |sum_j F_t| is |(4e-3, 0, 3e-3)| = 5e-3 for 1 and |(-1e-3, 0, -3e-3)| = sqrt(1e-5) for 2.
  const double expected_ft = (5e-3 + std::sqrt(1e-5)) / (m * g) / 2.0;
  // Rolling: 2e-6 + 1e-6 on 1, 2e-6 + 5e-7 on 2.
  const double expected_m = (3e-6 + 2.5e-6) / inertia / 2.0;
  const HeapForces h = heap_forces(f, plate, density, g);
  EXPECT_EQ(h.particles, 2u);
  EXPECT_NEAR(h.tangential_force, expected_ft, 1e-12 * expected_ft);
  EXPECT_NEAR(h.rolling_torque, expected_m, 1e-12 * expected_m);
  EXPECT_NEAR(h.rolling_torque_normalised, (3e-6 + 2.5e-6) / (m * g * 0.01) / 2.0, 1e-12);
  EXPECT_NEAR(h.kinetic_energy, 0.5 * m * 0.01, 1e-15);
}

TEST(HeapForces, EmptyPlateGivesZerosNotNaN) {
  PlateGeometry plate;
  plate.x_max = 1.0;
  const HeapForces h = heap_forces(Frame{}, plate, 2500, 9.81);
  EXPECT_EQ(h.particles, 0u);
  EXPECT_EQ(h.tangential_force, 0.0);
  EXPECT_THROW(heap_forces(Frame{}, plate, 0.0, 9.81), std::invalid_argument);
}

// Each sphere is the first body of some contacts and the second of others, with forces that are
// not parallel: a sign error on either side (action or reaction) changes |sum_j F_t| here.
TEST(HeapForces, ReactionSideCountsWithOppositeSignInAsymmetricChains) {
  PlateGeometry plate;
  plate.x_min = -0.15;
  plate.x_max = 0.15;
  plate.top = 0.2;
  Frame f;
  const double r = 0.005;
  for (std::int64_t id : {10, 20, 30}) {
    f.id.push_back(id);
    f.position.push_back(Vec3(0.01 * double(id) / 10.0, 0.02, 0.21));
    f.velocity.push_back(Vec3::Zero());
    f.angular_velocity.push_back(Vec3::Zero());
    f.radius.push_back(r);
  }
  auto pair = [&](std::int64_t a, std::int64_t b, const Vec3& ft, double rolling) {
    f.contacts.push_back({a, b, false, Vec3::Zero(), ft, Vec3::Zero(), Vec3::Zero(), rolling, 1e-6, Vec3::Zero()});
  };
  // 10 is first in (10,20) and second in (30,10); 20 second in (10,20), first in (20,30); 30 the rest.
  // Not orthogonal: for orthogonal forces |a - b| = |a + b| and a flipped sign would go unseen.
  const Vec3 f1(1e-3, 0, 0), f2(1e-3, 2e-3, 0), f3(2e-3, -1e-3, 4e-3);
  pair(10, 20, f1, 1e-6);
  pair(20, 30, f2, 2e-6);
  pair(30, 10, f3, 4e-6);
  // The tangential force on each sphere: + where it is first (a), - where it is second (b).
  const double on10 = (f1 - f3).norm(), on20 = (f2 - f1).norm(), on30 = (f3 - f2).norm();
  ASSERT_GT(std::abs((f1 + f3).norm() - on10), 0.1 * on10) << "the case must tell the signs apart";
  ASSERT_GT(std::abs((f2 + f1).norm() - on20), 0.1 * on20);
  const double density = 2500, g = 9.81;
  const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r, inertia = 0.4 * m * r * r;
  const HeapForces h = heap_forces(f, plate, density, g);
  ASSERT_EQ(h.particles, 3u);
  const double expected_ft = (on10 + on20 + on30) / (m * g) / 3.0;
  EXPECT_NEAR(h.tangential_force, expected_ft, 1e-12 * expected_ft);
  // Rolling: 10 has 1e-6 + 4e-6, 20 has 1e-6 + 2e-6, 30 has 2e-6 + 4e-6.
  const double expected_m = (5e-6 + 3e-6 + 6e-6) / inertia / 3.0;
  EXPECT_NEAR(h.rolling_torque, expected_m, 1e-12 * expected_m);

  // With one sphere off the plate only the other two count, each from its own side.
  f.position[2] = Vec3(0.17, 0.02, 0.1);
  const HeapForces two = heap_forces(f, plate, density, g);
  ASSERT_EQ(two.particles, 2u);
  EXPECT_NEAR(two.tangential_force, (on10 + on20) / (m * g) / 2.0, 1e-12 * expected_ft);
  EXPECT_NEAR(two.rolling_torque, (5e-6 + 3e-6) / inertia / 2.0, 1e-12 * expected_m);
}
