// The time step: Rayleigh time and Hertz contact duration from their formulas, "auto" as a
// fraction of the smaller, and an explicit step that cannot be stable refused.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scene_fixtures.hpp"
#include "sim/scene/scene_error.hpp"
#include "sim/physics/time_step.hpp"

using namespace sandpile;
using namespace sandpile::testing;

TEST(TimeStep, RayleighTimeOfTheBaseMaterial) {
  // R = 5 mm, rho = 2500, E = 2.16e6, nu = 0.3: G = E / 2.6 = 830769 Pa.
  const double G = 2.16e6 / 2.6;
  const double expected = std::numbers::pi * 0.005 * std::sqrt(2500.0 / G) / (0.1631 * 0.3 + 0.8766);
  EXPECT_NEAR(rayleigh_time(0.005, Material{2500.0, 2.16e6, 0.3}), expected, 1e-15);
  EXPECT_NEAR(expected, 9.31e-4, 0.01e-4);  // the number worked by hand
}

TEST(TimeStep, HertzDurationScalesWithSpeedToTheMinusOneFifth) {
  const double t1 = hertz_contact_duration(6.5e-4, 0.0025, 1.187e6, 1.0);
  const double t32 = hertz_contact_duration(6.5e-4, 0.0025, 1.187e6, 32.0);
  EXPECT_NEAR(t1 / t32, 2.0, 1e-12);
}

TEST(TimeStep, AutoTakesTheFractionOfTheSmallerBound) {
  Scene s = bare_scene();
  s.gravity = Vec3(0, 0, -9.81);
  s.time_step_fraction = 0.1;
  const std::vector<ParticleSpec> particles{sphere(Vec3(0, 0, 0.5)), sphere(Vec3(0, 0, 0.0))};
  const TimeStepChoice c = choose_time_step(s, particles);
  // Free fall over the 0.5 m between the spheres, doubled for two spheres meeting head-on.
  EXPECT_NEAR(c.impact_speed, 2.0 * std::sqrt(2 * 9.81 * 0.5), 1e-12);
  EXPECT_NEAR(c.time_step, 0.1 * std::min(c.rayleigh_time, c.contact_duration), 1e-18);
  EXPECT_NE(c.explanation.find("Rayleigh"), std::string::npos);
}

TEST(TimeStep, UnstableExplicitStepIsRefused) {
  Scene s = bare_scene();
  s.source_path = "fast.toml";
  s.time_step = 5e-4;  // above T_R / pi = 3e-4 s for 10 mm spheres of the base material
  try {
    choose_time_step(s, {sphere(Vec3::Zero())});
    FAIL() << "accepted a step above the stability limit";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("fast.toml: [run] time_step = 0.0005 s cannot be stable"), std::string::npos) << e.what();
  }
  s.time_step = 5e-5;  // the paper's largest
  EXPECT_DOUBLE_EQ(choose_time_step(s, {sphere(Vec3::Zero())}).time_step, 5e-5);
}
