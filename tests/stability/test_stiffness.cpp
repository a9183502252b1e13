// Stiffness extremes: stiff spheres (E = 1e8 Pa, automatic dt) in a 10 m/s impact, head-on and on
// a plate's edge, and soft spheres (E = 1e5 Pa) under a tall column.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scene_fixtures.hpp"
#include "sim/physics/time_step.hpp"
#include "sim/run_guard.hpp"
#include "stability_checks.hpp"

using namespace sandpile;
using namespace sandpile::testing;

namespace {

constexpr double kDiameter = 0.01, kRadius = 0.005;

Scene stiff_scene() {
  Scene s = bare_scene();
  s.material.youngs_modulus = 1e8;
  return s;
}

}  // namespace

TEST(Stiffness, StiffHeadOnImpactAtTenMetresPerSecond) {
  Scene scene = stiff_scene();
  const std::vector<ParticleSpec> spheres = {sphere(Vec3(-0.006, 0, 0), kDiameter, Vec3(5, 0, 0)),
                                             sphere(Vec3(0.006, 0, 0), kDiameter, Vec3(-5, 0, 0))};
  const TimeStepChoice dt = choose_time_step(scene, spheres);
  Simulation sim(scene, spheres, dt.time_step);
  const double m = sphere_mass(scene, kDiameter), e_star = scene.material.effective_modulus();
  const double theory = hertz_max_overlap(0.5 * m, e_star, 0.5 * kRadius, 10.0);
  StepChecks checks(sim, verlet_energy_error(0.5 * m, e_star, 0.5 * kRadius, theory, dt.time_step),
                    0.5 * 2 * m * 25.0);
  double deepest = 0.0;
  for (int k = 0; k < 4000 && sim.particles().velocity[row_of(sim, 0)].x() > -4.0; ++k) {
    sim.advance();
    ASSERT_TRUE(checks.after_step(sim)) << checks.failure;
    for (double o : sim.pair_contacts().overlap) deepest = std::max(deepest, o);
  }
  // Verlet at 0.1 of the contact time resolves the peak to well under a percent.
  EXPECT_NEAR(deepest, theory, 0.01 * theory);
  ASSERT_TRUE(run_checked(sim, 50, checks));
  // Undamped and frictionless: they part with the speed they met at (restitution 1).
  EXPECT_NEAR(sim.particles().velocity[row_of(sim, 0)].x(), -5.0, 0.01);
  EXPECT_NEAR(sim.particles().velocity[row_of(sim, 1)].x(), 5.0, 0.01);
}

TEST(Stiffness, StiffImpactOnAPlateEdgeKeepsEnergyAndAngularMomentumAboutTheEdge) {
  // A frictionless edge pushes along the line from the edge to the centre: a central force about
  // the edge, so the speed and the angular momentum about the edge are both kept.
  Scene scene = stiff_scene();
  scene.walls.push_back(Wall::rectangle("plate", Vec3(0, -0.05, 0), Vec3(0.1, 0, 0), Vec3(0, 0.1, 0)));
  const double offset = -0.6 * kRadius;  // the centre passes 0.6 R outside the edge at x = 0
  const std::vector<ParticleSpec> spheres = {sphere(Vec3(offset, 0, 0.8 * kRadius + 0.002), kDiameter, Vec3(0, 0, -10))};
  const TimeStepChoice dt = choose_time_step(scene, spheres);
  Simulation sim(scene, spheres, dt.time_step);
  auto angular_momentum = [&] {  // per unit mass, about the edge point (0, y, 0), in the x-z plane
    const Vec3& x = sim.particles().position[0];
    const Vec3& v = sim.particles().velocity[0];
    return x.x() * v.z() - x.z() * v.x();
  };
  const double initial = angular_momentum();
  const double m = sphere_mass(scene, kDiameter), e_star = scene.material.effective_modulus();
  StepChecks checks(sim, verlet_energy_error(m, e_star, kRadius, hertz_max_overlap(m, e_star, kRadius, 10.0), dt.time_step),
                    0.5 * m * 100.0);
  bool touched = false;
  for (int k = 0; k < 20000; ++k) {
    sim.advance();
    ASSERT_TRUE(checks.after_step(sim)) << checks.failure;
    const bool touching = !sim.wall_contacts().overlap.empty() && sim.wall_contacts().overlap[0] > 0.0;
    touched = touched || touching;
    if (touched && !touching && sim.particles().position[0].z() > 0.0 &&
        closest_point(sim.walls()[0], sim.particles().position[0])->distance > 1.01 * kRadius) break;
  }
  ASSERT_TRUE(touched);
  const Vec3 v = sim.particles().velocity[0];
  EXPECT_NEAR(v.norm(), 10.0, 0.01);
  EXPECT_NEAR(angular_momentum(), initial, 1e-3 * std::abs(initial));
  EXPECT_DOUBLE_EQ(v.y(), 0.0);
  EXPECT_LT(v.x(), 0.0) << "deflected away from the plate";
}

TEST(Stiffness, SoftColumnSettlesAtHertzOverlapsWithoutBlowUp) {
  // A vertical column of soft spheres on a floor: each contact carries the weight above it, so its
  // static overlap is Hertz's (3 F / (4 E* sqrt(R*)))^(2/3), large at E = 1e5 Pa.
  Scene scene = bare_scene();
  scene.material.youngs_modulus = 1e5;
  scene.gravity = Vec3(0, 0, -9.81);
  scene.particle_particle = scene.particle_wall = ContactCoefficients{0.4, 5e-5, 0.4};
  scene.walls.push_back(Wall::plane("floor", Vec3::Zero(), Vec3::UnitZ()));
  const int count = 16;
  std::vector<ParticleSpec> column;
  for (int k = 0; k < count; ++k) column.push_back(sphere(Vec3(0, 0, kRadius + k * kDiameter)));
  const TimeStepChoice dt = choose_time_step(scene, column);
  Simulation sim(scene, column, dt.time_step);
  const double m = sphere_mass(scene, kDiameter), g = 9.81;
  StepChecks checks(sim, 1e-9, m * g * kDiameter * count);
  ASSERT_TRUE(run_checked(sim, std::uint64_t(10.0 / dt.time_step), checks));

  const double e_star = scene.material.effective_modulus();
  auto static_overlap = [&](double load, double reduced_radius) {
    return std::pow(3.0 * load / (4.0 * e_star * std::sqrt(reduced_radius)), 2.0 / 3.0);
  };
  const double floor_theory = static_overlap(count * m * g, kRadius);
  ASSERT_EQ(sim.wall_contacts().size(), 1u);
  EXPECT_NEAR(sim.wall_contacts().overlap[0], floor_theory, 0.01 * floor_theory);
  EXPECT_GT(floor_theory, 0.2 * kRadius) << "not the large-overlap case this test is about";
  const ParticleArrays& p = sim.particles();
  for (std::size_t c = 0; c < sim.pair_contacts().size(); ++c) {
    const double overlap = sim.pair_contacts().overlap[c];
    if (overlap <= 0.0) continue;
    const double top = std::max(p.position[sim.pair_contacts().particle[c]].z(), p.position[sim.pair_contacts().other[c]].z());
    // The spheres above this contact: those whose centre is at or above its upper sphere.
    int above = 0;
    for (std::size_t i = 0; i < p.size(); ++i) above += p.position[i].z() >= top - 1e-12;
    const double theory = static_overlap(above * m * g, 0.5 * kRadius);
    EXPECT_NEAR(overlap, theory, 0.01 * theory);
  }
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_LT(p.velocity[i].norm(), 1e-4);
}

TEST(Stiffness, SoftColumnsLargeOverlapIsReportedNotFatal) {
  // A shorter soft column (its contacts overlap about 15% of the radius, more while it settles):
  // below the guard's stop bound (0.3), above the warning level (0.1), and reported as such.
  Scene scene = bare_scene();
  scene.material.youngs_modulus = 1e5;
  scene.gravity = Vec3(0, 0, -9.81);
  scene.particle_particle = scene.particle_wall = ContactCoefficients{0.4, 5e-5, 0.4};
  scene.walls.push_back(Wall::plane("floor", Vec3::Zero(), Vec3::UnitZ()));
  const int count = 8;
  const double m = sphere_mass(scene, kDiameter);
  const double floor_overlap = std::pow(3.0 * count * m * 9.81 / (4.0 * scene.material.effective_modulus() * std::sqrt(kRadius)), 2.0 / 3.0);
  std::vector<ParticleSpec> column;
  // Placed at the floor contact's static overlap so the start is near equilibrium.
  for (int k = 0; k < count; ++k) column.push_back(sphere(Vec3(0, 0, kRadius - floor_overlap + k * kDiameter)));
  scene.start.tolerated_overlap = 0.3;
  const TimeStepChoice dt = choose_time_step(scene, column);
  Simulation sim(scene, column, dt.time_step);
  const RunGuard guard(scene, dt.impact_speed);
  for (int k = 0; k < 200; ++k) {
    sim.advance();
    const auto bad = guard.inspect(sim);
    ASSERT_FALSE(bad) << *bad;
  }
  EXPECT_GT(guard.deepest_overlap(), 0.9 * floor_overlap);
  EXPECT_NE(guard.overlap_report().find("warning: above 0.1"), std::string::npos) << guard.overlap_report();
}
