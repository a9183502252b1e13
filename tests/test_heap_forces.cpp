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
