// Frictions switched off one at a time, and rest under rolling friction: no sliding friction lets
// a pile slide apart; no rolling friction lets spheres roll on for ever; rolling friction stops a
// spin at the time theory gives, to exactly zero, without a sign flip.
#include <gtest/gtest.h>

#include <cmath>

#include "scene_fixtures.hpp"
#include "sim/physics/time_step.hpp"
#include "stability_checks.hpp"

using namespace sandpile;
using namespace sandpile::testing;

namespace {

constexpr double kDiameter = 0.01, kRadius = 0.005, kG = 9.81;

Scene plate_scene(const ContactCoefficients& pp, const ContactCoefficients& pw) {
  Scene s = bare_scene();
  s.gravity = Vec3(0, 0, -kG);
  s.particle_particle = pp;
  s.particle_wall = pw;
  // A finite plate 10 d square, its top at z = 0: spheres can leave over its edges.
  s.walls.push_back(Wall::rectangle("plate", Vec3(-0.05, -0.05, 0), Vec3(0.1, 0, 0), Vec3(0, 0.1, 0)));
  return s;
}

// A square pyramid: 3 x 3 touching spheres, 2 x 2 in their hollows, 1 on top (14 spheres).
std::vector<ParticleSpec> pyramid() {
  std::vector<ParticleSpec> out;
  const double layer_height = std::sqrt(2.0) * kRadius;  // between layers of a square packing
  for (int layer = 0; layer < 3; ++layer) {
    const int n = 3 - layer;
    const double start = -(n - 1) * kRadius;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        out.push_back(sphere(Vec3(start + i * kDiameter, start + j * kDiameter, kRadius + layer * layer_height)));
      }
  }
  // The apex a little off the axis: an exactly symmetric pile keeps even an unstable balance
  // (the apex on the middle sphere below it), which no real pile does.
  out.back().position.x() += 0.02 * kRadius;
  out.back().position.z() += 0.001 * kRadius;
  return out;
}

// Spheres whose centre is higher than one radius above the plate (plus their resting overlap) rest
// on other spheres: a heap has some, a single layer none.
int spheres_on_spheres(const Simulation& sim) {
  int count = 0;
  for (const Vec3& x : sim.particles().position) count += x.z() > 1.5 * kRadius;
  return count;
}

}  // namespace

TEST(Frictions, WithoutSlidingFrictionAPileSlidesApart) {
  const ContactCoefficients smooth{0.0, 5e-5, 0.4}, smooth_wall{0.0, 1e-4, 0.4};
  const Scene scene = plate_scene(smooth, smooth_wall);
  const std::vector<ParticleSpec> spheres = pyramid();
  ASSERT_GT(spheres_on_spheres(Simulation(scene, spheres, 1e-5)), 0);
  const TimeStepChoice dt = choose_time_step(scene, spheres);
  Simulation sim(scene, spheres, dt.time_step);
  const double m = sphere_mass(scene, kDiameter);
  StepChecks checks(sim, 1e-9, 14 * m * kG * kDiameter);
  ASSERT_TRUE(run_checked(sim, std::uint64_t(1.0 / dt.time_step), checks));
  EXPECT_EQ(spheres_on_spheres(sim), 0) << "no heap without sliding friction";
}

TEST(Frictions, WithoutRollingFrictionNoPileStandsAndSpheresRollOn) {
  const Scene scene = plate_scene(ContactCoefficients{0.4, 0.0, 0.4}, ContactCoefficients{0.6, 0.0, 0.4});
  const std::vector<ParticleSpec> spheres = pyramid();
  const TimeStepChoice dt = choose_time_step(scene, spheres);
  Simulation sim(scene, spheres, dt.time_step);
  const double m = sphere_mass(scene, kDiameter);
  StepChecks checks(sim, 1e-9, 14 * m * kG * kDiameter);
  ASSERT_TRUE(run_checked(sim, std::uint64_t(0.5 / dt.time_step), checks));
  EXPECT_EQ(spheres_on_spheres(sim), 0) << "no stable heap on a flat plate without rolling friction";
  // Nothing stops a sphere rolling alone on the plate: its speed stays what it is.
  std::vector<double> speed_before;
  for (const Vec3& v : sim.particles().velocity) speed_before.push_back(v.norm());
  ASSERT_TRUE(run_checked(sim, std::uint64_t(0.05 / dt.time_step), checks));
  int rolling_on = 0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i) {
    const double before = speed_before[i], after = sim.particles().velocity[i].norm();
    rolling_on += before > 0.01 && std::abs(after - before) < 1e-3 * before && sim.particles().position[i].z() > 0.0;
  }
  EXPECT_GT(rolling_on, 0) << "some sphere should still be rolling at constant speed";
}

// A sphere rolling on the plate with rolling friction mu_r,pw decelerates at a = 5 mu_r g / (7 R):
// from m dv/dt = -F, I dw/dt = R F - mu_r m g and v = w R. It stops at t = v0 / a, its spin then
// exactly zero and staying so, never reversed. With mu_r,pw = 0 it rolls on unchanged.
class RollingOnPlate : public ::testing::TestWithParam<double> {};

TEST_P(RollingOnPlate, StopsWhereTheoryStopsItOrRollsOn) {
  const double mu_r = GetParam(), v0 = 0.1;
  Scene scene = plate_scene(ContactCoefficients{0.4, 5e-5, 0.4}, ContactCoefficients{0.6, mu_r, 0.4});
  scene.walls[0] = Wall::rectangle("plate", Vec3(-1, -0.05, 0), Vec3(2, 0, 0), Vec3(0, 0.1, 0));
  const double overlap = std::pow(3.0 * sphere_mass(scene, kDiameter) * kG /
                                      (4.0 * scene.material.effective_modulus() * std::sqrt(kRadius)), 2.0 / 3.0);
  const std::vector<ParticleSpec> spheres = {
      sphere(Vec3(0, 0, kRadius - overlap), kDiameter, Vec3(v0, 0, 0), Vec3(0, v0 / kRadius, 0))};
  const TimeStepChoice dt = choose_time_step(scene, spheres);
  Simulation sim(scene, spheres, dt.time_step);
  const double m = sphere_mass(scene, kDiameter);
  StepChecks checks(sim, 1e-9, 0.7 * m * v0 * v0);
  const double stop_time = mu_r > 0.0 ? 7.0 * kRadius * v0 / (5.0 * mu_r * kG) : 1e9;
  const double run_time = mu_r > 0.0 ? 1.5 * stop_time : 0.5;
  double spin_stopped_at = -1.0;
  bool reversed = false, restarted = false;
  for (std::uint64_t k = 0; k < std::uint64_t(run_time / dt.time_step); ++k) {
    sim.advance();
    ASSERT_TRUE(checks.after_step(sim)) << checks.failure;
    const double spin = sim.particles().angular_velocity[0].y();
    reversed = reversed || spin < 0.0;
    if (spin == 0.0 && spin_stopped_at < 0.0) spin_stopped_at = sim.time();
    restarted = restarted || (spin_stopped_at >= 0.0 && spin != 0.0);
  }
  const Vec3 w = sim.particles().angular_velocity[0];
  EXPECT_FALSE(reversed) << "rolling friction reversed the spin";
  if (mu_r > 0.0) {
    EXPECT_NEAR(spin_stopped_at, stop_time, 0.03 * stop_time);
    EXPECT_FALSE(restarted) << "the spin came back after it stopped";
    EXPECT_EQ(w.norm(), 0.0);
    EXPECT_LT(sim.particles().velocity[0].norm(), 1e-4 * v0);
    EXPECT_NEAR(sim.particles().position[0].x(), v0 * v0 * 7.0 * kRadius / (10.0 * mu_r * kG),
                0.03 * v0 * stop_time);
  } else {
    EXPECT_NEAR(sim.particles().velocity[0].x(), v0, 1e-3 * v0);
    EXPECT_NEAR(w.y() * kRadius, v0, 1e-3 * v0);
  }
}

INSTANTIATE_TEST_SUITE_P(WallRollingFriction, RollingOnPlate, ::testing::Values(0.0, 1e-4, 2e-4));

// Without sliding friction at the wall, a sphere spinning in place on the plate never moves off,
// and rolling friction alone stops the spin at t = I w0 / (mu_r m g) = 0.4 R^2 w0 / (mu_r g).
TEST(Frictions, SpinOnASmoothPlateStopsAtTheRollingFrictionTime) {
  const double mu_r = 1e-4, w0 = 20.0;
  Scene scene = plate_scene(ContactCoefficients{0.4, 5e-5, 0.4}, ContactCoefficients{0.0, mu_r, 0.4});
  const double overlap = std::pow(3.0 * sphere_mass(scene, kDiameter) * kG /
                                      (4.0 * scene.material.effective_modulus() * std::sqrt(kRadius)), 2.0 / 3.0);
  const std::vector<ParticleSpec> spheres = {sphere(Vec3(0, 0, kRadius - overlap), kDiameter, Vec3::Zero(), Vec3(0, w0, 0))};
  const TimeStepChoice dt = choose_time_step(scene, spheres);
  Simulation sim(scene, spheres, dt.time_step);
  StepChecks checks(sim, 1e-9, 0.2 * sphere_mass(scene, kDiameter) * kRadius * kRadius * w0 * w0);
  const double stop_time = 0.4 * kRadius * kRadius * w0 / (mu_r * kG);
  double stopped_at = -1.0;
  for (std::uint64_t k = 0; k < std::uint64_t(1.3 * stop_time / dt.time_step); ++k) {
    sim.advance();
    ASSERT_TRUE(checks.after_step(sim)) << checks.failure;
    const double spin = sim.particles().angular_velocity[0].y();
    ASSERT_GE(spin, 0.0) << "spin reversed at step " << sim.step();
    if (spin == 0.0 && stopped_at < 0.0) stopped_at = sim.time();
    if (stopped_at >= 0.0) ASSERT_EQ(spin, 0.0) << "spin restarted at step " << sim.step();
  }
  // The static overlap settles within the first steps; its load is m g to a fraction of a percent.
  EXPECT_NEAR(stopped_at, stop_time, 0.01 * stop_time);
  EXPECT_EQ(sim.particles().velocity[0].x(), 0.0);
  EXPECT_EQ(sim.particles().position[0].x(), 0.0);
}

// Three spheres in a slot: two on the floor against the side walls, one resting in their hollow.
// With rolling friction every spin ends at exactly zero and stays there.
TEST(Frictions, PileInASlotComesToRestWithSpinsExactlyZero) {
  Scene scene = bare_scene();
  scene.gravity = Vec3(0, 0, -kG);
  scene.particle_particle = ContactCoefficients{0.4, 5e-5, 0.4};
  scene.particle_wall = ContactCoefficients{0.6, 1e-4, 0.4};
  scene.walls.push_back(Wall::plane("floor", Vec3::Zero(), Vec3::UnitZ()));
  scene.walls.push_back(Wall::plane("left", Vec3(-2 * kRadius, 0, 0), Vec3::UnitX()));
  scene.walls.push_back(Wall::plane("right", Vec3(2 * kRadius, 0, 0), -Vec3::UnitX()));
  const std::vector<ParticleSpec> spheres = {sphere(Vec3(-kRadius, 0, kRadius)), sphere(Vec3(kRadius, 0, kRadius)),
                                             sphere(Vec3(0, 0, kRadius + std::sqrt(3.0) * kRadius + 1e-4))};
  const TimeStepChoice dt = choose_time_step(scene, spheres);
  Simulation sim(scene, spheres, dt.time_step);
  StepChecks checks(sim, 1e-9, 3 * sphere_mass(scene, kDiameter) * kG * kDiameter);
  ASSERT_TRUE(run_checked(sim, std::uint64_t(0.5 / dt.time_step), checks));
  const RowVector<Vec3> spins_before = sim.particles().angular_velocity;
  for (const Vec3& w : spins_before) EXPECT_EQ(w.norm(), 0.0);
  ASSERT_TRUE(run_checked(sim, 2000, checks));
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(sim.particles().angular_velocity[i].norm(), 0.0);
    EXPECT_LT(sim.particles().velocity[i].norm(), 1e-5);
  }
  // The top sphere stays in the hollow.
  EXPECT_GT(sim.particles().position[row_of(sim, 2)].z(), 2.5 * kRadius);
}
