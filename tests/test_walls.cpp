// Walls: plate edges and corners push spheres out (never through), planes do not leak at speed,
// a removed gate lets spheres fall, and a sphere resting on the seam between a plate and a
// closed gate feels its weight once, not twice.
#include <gtest/gtest.h>

#include <cmath>

#include "scene_fixtures.hpp"
#include "sim/simulation.hpp"

using namespace sandpile;
using namespace sandpile::testing;

namespace {

constexpr double kDiameter = 0.01, kRadius = 0.005;

// A 0.1 m x 0.1 m plate at z = 0 with corner at the origin, in a scene with gravity.
Scene plate_scene(double damping = 0.4) {
  Scene s = bare_scene();
  s.gravity = Vec3(0, 0, -9.81);
  s.particle_wall = ContactCoefficients{0.6, 1e-4, damping};
  s.walls.push_back(Wall::rectangle("plate", Vec3(0, 0, 0), Vec3(0.1, 0, 0), Vec3(0, 0.1, 0)));
  return s;
}

// Hertz maximum overlap for a sphere hitting a rigid surface at speed v (R* = R, m* = m).
double hertz_max_overlap(const Scene& s, double v) {
  const double m = sphere_mass(s, kDiameter);
  return std::pow(15.0 * m * v * v / (16.0 * s.material.effective_modulus() * std::sqrt(kRadius)), 0.4);
}

double distance_to_plate(const Simulation& sim) {
  return closest_point(sim.walls()[0], sim.particles().position[0])->distance;
}

}  // namespace

TEST(Walls, SphereOnPlateEdgeIsPushedOffNotThrough) {
  const Scene scene = plate_scene();
  // Centre beyond the edge x = 0, touching it from above at 45 degrees.
  const double reach = 0.7 * kRadius;
  Simulation sim(scene, {sphere(Vec3(-reach, 0.05, reach), kDiameter)}, 2e-5);
  double closest = distance_to_plate(sim);
  for (int k = 0; k < 20000; ++k) {
    sim.advance();
    closest = std::min(closest, distance_to_plate(sim));
  }
  const Vec3 x = sim.particles().position[0];
  EXPECT_LT(x.x(), -kRadius) << "the sphere should have been pushed off the edge";
  EXPECT_LT(x.z(), -kRadius) << "and fallen past the plate";
  EXPECT_GT(closest, 0.5 * kRadius) << "it never went deep into the edge";
}

TEST(Walls, SphereDroppedOnPlateCornerBouncesOutward) {
  const Scene scene = plate_scene(0.0);
  const double drop = 0.05, v = std::sqrt(2 * 9.81 * drop);
  // Slightly off the corner (0, 0) towards the outside, so the corner is the contact.
  Simulation sim(scene, {sphere(Vec3(-0.001, -0.001, drop + kRadius), kDiameter)}, 1e-5);
  double closest = distance_to_plate(sim);
  for (int k = 0; k < 30000; ++k) {
    sim.advance();
    closest = std::min(closest, distance_to_plate(sim));
  }
  const Vec3 x = sim.particles().position[0];
  EXPECT_LT(x.x(), -0.001);
  EXPECT_LT(x.y(), -0.001);
  EXPECT_LT(x.z(), 0.0) << "after bouncing off the corner it falls beside the plate";
  // The corner's normal is along the centre line: no more overlap than a head-on Hertz impact.
  EXPECT_GT(closest, kRadius - 1.02 * hertz_max_overlap(scene, v));
}

TEST(Walls, FastSphereDoesNotLeakThroughAPlane) {
  Scene scene = bare_scene();
  scene.particle_wall = ContactCoefficients{0.4, 0.0, 0.0};
  scene.walls.push_back(Wall::plane("floor", Vec3::Zero(), Vec3::UnitZ()));
  const double v = 20.0;  // far faster than anything in the reference scene
  Simulation sim(scene, {sphere(Vec3(0, 0, 0.006), kDiameter, Vec3(1.0, 0, -v))}, 1e-6);
  double lowest = 1.0;
  for (int k = 0; k < 5000; ++k) {
    sim.advance();
    lowest = std::min(lowest, sim.particles().position[0].z());
  }
  EXPECT_GT(lowest, kRadius - 1.02 * hertz_max_overlap(scene, v));
  EXPECT_GT(sim.particles().velocity[0].z(), 0.99 * v) << "undamped: it comes back at its speed";
}

TEST(Walls, RemovedGateLetsTheSphereFall) {
  Scene scene = plate_scene();
  scene.walls[0].removed_at = 0.1;
  const double overlap = std::pow(sphere_mass(scene, kDiameter) * 9.81 /
                                      (4.0 / 3.0 * scene.material.effective_modulus() * std::sqrt(kRadius)), 2.0 / 3.0);
  Simulation sim(scene, {sphere(Vec3(0.05, 0.05, kRadius - overlap), kDiameter)}, 2e-5);
  run_until(sim, 100000, [](const Simulation& s) { return s.time() >= 0.099; });
  EXPECT_NEAR(sim.particles().position[0].z(), kRadius - overlap, 0.1 * overlap) << "it rests while the gate is closed";
  run_until(sim, 100000, [](const Simulation& s) { return s.time() >= 0.2; });
  // Free fall for 0.1 s: 0.049 m.
  EXPECT_NEAR(sim.particles().position[0].z(), kRadius - overlap - 0.5 * 9.81 * 0.1 * 0.1, 1e-3);
  EXPECT_EQ(sim.wall_contacts().size(), 0u) << "a removed wall is not visited";
}

TEST(Walls, SphereOnPlateGateSeamCarriesItsWeightOnce) {
  Scene scene = bare_scene();
  scene.gravity = Vec3(0, 0, -9.81);
  scene.particle_wall = ContactCoefficients{0.6, 1e-4, 0.8};
  scene.walls.push_back(Wall::rectangle("plate", Vec3(-0.1, 0, 0), Vec3(0.1, 0, 0), Vec3(0, 0.05, 0)));
  scene.walls.push_back(Wall::rectangle("gate", Vec3(0, 0, 0), Vec3(0.05, 0, 0), Vec3(0, 0.05, 0)));
  // Static Hertz overlap under the sphere's own weight on one flat surface.
  const double weight = sphere_mass(scene, kDiameter) * 9.81;
  const double overlap = std::pow(weight / (4.0 / 3.0 * scene.material.effective_modulus() * std::sqrt(kRadius)), 2.0 / 3.0);
  // Centre over the gate, so close to the seam x = 0 that the plate's edge would overlap it
  // by most of `overlap` if that edge were treated as real: sqrt(x^2 + (R - overlap)^2) < R.
  const double offset = 0.03 * kRadius;
  ASSERT_LT(std::hypot(offset, kRadius - overlap), kRadius - 0.5 * overlap);
  Simulation sim(scene, {sphere(Vec3(offset, 0.025, kRadius - overlap), kDiameter)}, 2e-5);
  run_until(sim, 50000, [](const Simulation&) { return false; });
  // One surface carries it: its height is that of a sphere resting on a single flat face.
  EXPECT_NEAR(sim.particles().position[0].z(), kRadius - overlap, 0.02 * overlap);
  EXPECT_LT(std::abs(sim.particles().position[0].x() - offset), 1e-3 * kRadius) << "no sideways push from a phantom edge";
  std::size_t touching = 0;
  for (double o : sim.wall_contacts().overlap) touching += o > 0.0;
  EXPECT_EQ(touching, 1u);
}
