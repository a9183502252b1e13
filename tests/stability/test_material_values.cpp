// Material values across the paper's range: Poisson ratio 0.1 to 0.7 (through d_t,max) and damping
// 0.1, 0.8 and none. Each ends in the state theory gives, finite and without energy gain.
#include <gtest/gtest.h>

#include <cmath>

#include "scene_fixtures.hpp"
#include "sim/physics/time_step.hpp"
#include "stability_checks.hpp"

using namespace sandpile;
using namespace sandpile::testing;

namespace {

constexpr double kDiameter = 0.01, kRadius = 0.005, kG = 9.81;

Scene floor_scene(double poisson_ratio, const ContactCoefficients& wall_contact) {
  Scene s = bare_scene();
  s.material.poisson_ratio = poisson_ratio;
  s.gravity = Vec3(0, 0, -kG);
  s.particle_wall = wall_contact;
  s.walls.push_back(Wall::plane("floor", Vec3::Zero(), Vec3::UnitZ()));
  return s;
}

// Hertz's static overlap of a sphere resting on the floor: (3 m g / (4 E* sqrt(R)))^(2/3).
double resting_overlap(const Scene& s) {
  return std::pow(3.0 * sphere_mass(s, kDiameter) * kG / (4.0 * s.material.effective_modulus() * std::sqrt(kRadius)),
                  2.0 / 3.0);
}

}  // namespace

class PoissonRatio : public ::testing::TestWithParam<double> {};

// A sphere thrown sliding without spin on a rough floor rolls without slipping once friction has
// acted. The friction and the normal force act at the contact point and gravity balances the
// normal force, so the angular momentum about the contact point, m R v0, is kept:
// (m R + I / R) v = m R v0 gives v = 5/7 v0 for a solid sphere, whatever mu_s, nu or damping.
TEST_P(PoissonRatio, SlidingSphereEndsRollingAtFiveSeventhsOfItsSpeed) {
  const double nu = GetParam();
  Scene scene = floor_scene(nu, ContactCoefficients{0.4, 0.0, 0.4});
  const double v0 = 0.5, overlap = resting_overlap(scene);
  const std::vector<ParticleSpec> spheres = {sphere(Vec3(0, 0, kRadius - overlap), kDiameter, Vec3(v0, 0, 0))};
  const TimeStepChoice dt = choose_time_step(scene, spheres);
  Simulation sim(scene, spheres, dt.time_step);
  const double m = sphere_mass(scene, kDiameter);
  StepChecks checks(sim, 1e-9, 0.5 * m * v0 * v0);
  ASSERT_TRUE(run_checked(sim, std::uint64_t(0.3 / dt.time_step), checks));
  const ParticleArrays& p = sim.particles();
  EXPECT_NEAR(p.velocity[0].x(), 5.0 / 7.0 * v0, 2e-3 * v0) << "nu = " << nu;
  // Rolling: the contact point is at rest, v = w_y R.
  EXPECT_NEAR(p.angular_velocity[0].y() * kRadius, p.velocity[0].x(), 2e-3 * v0);
  EXPECT_NEAR(p.position[0].z(), kRadius - overlap, 0.02 * overlap);
  // The spring never stored more than the sliding limit d_t,max = mu_s (2 - nu) / (2 (1 - nu)) d_n.
  const double onset = 0.4 * (2.0 - nu) / (2.0 * (1.0 - nu));
  ASSERT_EQ(sim.wall_contacts().size(), 1u);
  EXPECT_LE(sim.wall_contacts().tangential_displacement[0].norm(), onset * sim.wall_contacts().overlap[0] * (1 + 1e-12));
}

INSTANTIATE_TEST_SUITE_P(PaperRange, PoissonRatio, ::testing::Values(0.1, 0.3, 0.49, 0.7));

class Damping : public ::testing::TestWithParam<double> {};

// A sphere dropped on the floor: damped, it comes to rest at Hertz's static overlap, its energy
// never rising; undamped, it bounces back to its starting height every time.
TEST_P(Damping, DroppedSphereRestsAtTheStaticOverlapOrBouncesForever) {
  const double c = GetParam();
  Scene scene = floor_scene(0.3, ContactCoefficients{0.4, 5e-5, c});
  const double height = 0.02;  // centre 2 cm above touching
  const std::vector<ParticleSpec> spheres = {sphere(Vec3(0, 0, kRadius + height))};
  const TimeStepChoice dt = choose_time_step(scene, spheres);
  Simulation sim(scene, spheres, dt.time_step);
  const double m = sphere_mass(scene, kDiameter);
  const double drop_energy = m * kG * height;
  // Undamped, Verlet's energy error (bounded, not growing) is the only change allowed.
  const double e_star = scene.material.effective_modulus();
  const double verlet = verlet_energy_error(
      m, e_star, kRadius, hertz_max_overlap(m, e_star, kRadius, std::sqrt(2.0 * kG * height)), dt.time_step);
  StepChecks checks(sim, c > 0.0 ? 1e-9 : verlet, drop_energy);
  double highest_late = 0.0;
  const std::uint64_t steps = std::uint64_t(2.0 / dt.time_step);
  for (std::uint64_t k = 0; k < steps; ++k) {
    sim.advance();
    ASSERT_TRUE(checks.after_step(sim)) << checks.failure;
    if (k > steps / 2) highest_late = std::max(highest_late, sim.particles().position[0].z());
  }
  if (c > 0.0) {
    const double overlap = resting_overlap(scene);
    EXPECT_NEAR(sim.particles().position[0].z(), kRadius - overlap, 0.01 * overlap);
    EXPECT_LT(sim.particles().velocity[0].norm(), 1e-5);
  } else {
    // Still reaching the drop height in the second second (to Verlet's energy error).
    EXPECT_NEAR(highest_late, kRadius + height, 2.0 * verlet * height);
  }
}

INSTANTIATE_TEST_SUITE_P(PaperRangeAndNone, Damping, ::testing::Values(0.0, 0.1, 0.8));

// The scene's linear tangential spring ([contact] tangential_model = "linear") reaches the same
// end state: angular momentum about the contact point does not depend on the tangential law.
TEST(LinearTangentialModel, SlidingSphereEndsRollingAtFiveSeventhsOfItsSpeed) {
  ContactCoefficients rough{0.4, 0.0, 0.4};
  rough.linear_tangential = true;
  Scene scene = floor_scene(0.3, rough);
  const double v0 = 0.5, overlap = resting_overlap(scene);
  const std::vector<ParticleSpec> spheres = {sphere(Vec3(0, 0, kRadius - overlap), kDiameter, Vec3(v0, 0, 0))};
  const TimeStepChoice dt = choose_time_step(scene, spheres);
  Simulation sim(scene, spheres, dt.time_step);
  ASSERT_NE(sim.effects().describe().find("linear spring"), std::string::npos);
  StepChecks checks(sim, 1e-9, 0.5 * sphere_mass(scene, kDiameter) * v0 * v0);
  ASSERT_TRUE(run_checked(sim, std::uint64_t(0.3 / dt.time_step), checks));
  EXPECT_NEAR(sim.particles().velocity[0].x(), 5.0 / 7.0 * v0, 2e-3 * v0);
  EXPECT_NEAR(sim.particles().angular_velocity[0].y() * kRadius, sim.particles().velocity[0].x(), 2e-3 * v0);
}
