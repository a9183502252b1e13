// Contact onset and release: exactly touching spheres, grazing contacts, a contact that opens and
// closes within one step, and d_n shrinking while d_t sits at d_t,max.
#include <gtest/gtest.h>

#include <cmath>

#include "scene_fixtures.hpp"
#include "sim/physics/contact/contact_law.hpp"
#include "stability_checks.hpp"

using namespace sandpile;
using namespace sandpile::testing;

namespace {

constexpr double kDiameter = 0.01, kRadius = 0.005;
const ContactCoefficients kEverything{0.4, 5e-5, 0.4};

Scene all_effects_scene() {
  Scene s = bare_scene();
  s.particle_particle = s.particle_wall = kEverything;
  return s;
}

}  // namespace

TEST(ContactOnset, ExactlyTouchingSpheresFeelNothingAndStayPut) {
  Scene scene = all_effects_scene();
  scene.walls.push_back(Wall::plane("floor", Vec3(0, 0, -kRadius), Vec3::UnitZ()));
  // Centres one diameter apart (d_n = 0 exactly in binary), the first also touching the floor.
  const std::vector<ParticleSpec> spheres = {sphere(Vec3(0, 0, 0), kDiameter, Vec3::Zero(), Vec3(0, 0, 3.0)),
                                             sphere(Vec3(0.01, 0, 0))};
  Simulation sim(scene, spheres, 1e-5);
  StepChecks checks(sim, 1e-12, 1e-6);
  ASSERT_TRUE(run_checked(sim, 100, checks));
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(sim.particles().force[i].norm(), 0.0);
    EXPECT_EQ(sim.particles().velocity[i].norm(), 0.0);
  }
  EXPECT_EQ(sim.particles().position[row_of(sim, 1)], Vec3(0.01, 0, 0));
}

TEST(ContactOnset, GrazingPassTakesNoEnergyBeyondItsLosses) {
  // Overlaps of 1e-12 m and less: the tangential terms divide by d_t,max ~ d_n there.
  const Scene scene = all_effects_scene();
  for (double gap : {-1e-12, -1e-15, 0.0, 1e-15}) {
    const double offset = kDiameter + gap;  // the centres' distance at closest approach
    const std::vector<ParticleSpec> spheres = {sphere(Vec3(-0.011, 0, 0), kDiameter, Vec3(1, 0, 0), Vec3(0, 0, 50)),
                                               sphere(Vec3(0, offset, 0))};
    Simulation sim(scene, spheres, 1e-5);
    StepChecks checks(sim, 1e-12, 0.5 * sphere_mass(scene, kDiameter));
    ASSERT_TRUE(run_checked(sim, 2200, checks)) << "gap " << gap;
    EXPECT_LE(sim.particles().velocity[row_of(sim, 0)].norm(), 1.0) << "gap " << gap;
    EXPECT_GT(sim.particles().velocity[row_of(sim, 0)].x(), 0.999) << "gap " << gap;
  }
}

TEST(ContactOnset, ContactOpenAndClosedWithinOneStepForgetsItsHistory) {
  // Sphere 0 sweeps past sphere 1 so fast that the two overlap at one sampled step only: the
  // contact closes and opens within a step, and its d_t must be forgotten at once.
  const Scene scene = all_effects_scene();
  const double dt = 1e-5, speed = 40.0;
  const double lateral = kDiameter - 1e-6;            // overlap 1e-6 m at the closest point
  const double window = 2.0 * std::sqrt(kDiameter * kDiameter - lateral * lateral);  // x-range of overlap
  ASSERT_LT(window, speed * dt) << "the overlap must last less than one step";
  // Sphere 0 reaches x = 0 (closest approach) exactly at step 100.
  const std::vector<ParticleSpec> spheres = {sphere(Vec3(-100 * speed * dt, 0, 0), kDiameter, Vec3(speed, 0, 0), Vec3(0, 0, 100)),
                                             sphere(Vec3(0, lateral, 0))};
  Simulation sim(scene, spheres, dt);
  StepChecks checks(sim, 1e-12, 0.5 * sphere_mass(scene, kDiameter) * speed * speed);
  int touching_steps = 0;
  for (int k = 0; k < 200; ++k) {
    sim.advance();
    ASSERT_TRUE(checks.after_step(sim)) << checks.failure;
    const ContactList& pairs = sim.pair_contacts();
    for (std::size_t c = 0; c < pairs.size(); ++c) {
      if (pairs.overlap[c] > 0.0) ++touching_steps;
      else EXPECT_EQ(pairs.tangential_displacement[c].norm(), 0.0) << "an open contact kept its d_t";
    }
  }
  EXPECT_EQ(touching_steps, 1);
}

TEST(ContactOnset, ShrinkingOverlapWhileSlidingKeepsTheCoulombLimitAndEndsAtZero) {
  // A sliding contact (d_t at d_t,max) whose overlap falls linearly to zero: at every step
  // |F_t| <= mu_s F_cn, d_t <= d_t,max, everything finite; at d_n -> 0 every force -> 0.
  const ContactParameters p = ContactParameters::from(Material{2500.0, 2.16e6, 0.3}, kEverything);
  const double dt = 1e-6, start = 1e-4;
  Vec3 displacement(p.sliding_onset_ratio * start, 0.0, 0.0);  // at d_t,max: sliding
  const int steps = 2000;
  for (int k = 0; k <= steps; ++k) {
    const double overlap = start * (1.0 - double(k) / steps) + 1e-300;  // reaches the smallest overlap
    const ContactKinematics kin{Vec3::UnitZ(), overlap, Vec3(0.05, 0.0, 0.01), 0.0025, 6.5e-4};
    const ContactForces f = ContactLaw<true, true, true>::evaluate(p, kin, dt, &displacement);
    ASSERT_TRUE(f.tangential_force.allFinite() && f.normal_force.allFinite() && displacement.allFinite()) << k;
    const double coulomb = p.sliding_friction * f.normal_elastic;
    ASSERT_LE(f.tangential_force.norm(), coulomb * (1.0 + 1e-12)) << k;
    ASSERT_LE(displacement.norm(), p.sliding_onset_ratio * overlap * (1.0 + 1e-12)) << k;
    ASSERT_NEAR(displacement.norm(), p.sliding_onset_ratio * overlap, 1e-12 * start) << "sliding: d_t at d_t,max";
  }
  const ContactKinematics last{Vec3::UnitZ(), 1e-300, Vec3(0.05, 0.0, 0.01), 0.0025, 6.5e-4};
  const ContactForces f = ContactLaw<true, true, true>::evaluate(p, last, dt, &displacement);
  EXPECT_LT(f.tangential_force.norm(), 1e-200);
  EXPECT_LT(f.rolling_resistance, 1e-200);
}
