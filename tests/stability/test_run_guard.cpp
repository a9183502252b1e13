// The run guard: NaN, a deep overlap or a speed beyond the bound stops the run at once with the
// step, the particle ids and the contact; run.h5 keeps only good frames; small spheres at the
// paper's time-step range run clean under it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "analysis/formats/run_file_reader.hpp"
#include "scene_fixtures.hpp"
#include "sim/physics/time_step.hpp"
#include "sim/run_driver.hpp"
#include "sim/run_guard.hpp"
#include "stability_checks.hpp"
#include "temp_files.hpp"

using namespace sandpile;
using namespace sandpile::testing;

namespace {

constexpr double kDiameter = 0.01, kRadius = 0.005, kG = 9.81;

Scene falling_scene() {
  Scene s = bare_scene();
  s.gravity = Vec3(0, 0, -kG);
  s.particle_particle = s.particle_wall = ContactCoefficients{0.4, 5e-5, 0.4};
  s.walls.push_back(Wall::plane("floor", Vec3::Zero(), Vec3::UnitZ()));
  return s;
}

}  // namespace

TEST(RunGuard, NaNIsCaughtWithStepAndId) {
  const Scene scene = falling_scene();
  Simulation sim(scene, {sphere(Vec3(0, 0, 0.1)), sphere(Vec3(0.05, 0, 0.1))}, 1e-5);
  const RunGuard guard(scene, 1.0);
  sim.advance();
  EXPECT_FALSE(guard.inspect(sim));
  sim.mutable_particles().velocity[row_of(sim, 1)].x() = std::numeric_limits<double>::quiet_NaN();
  sim.advance();
  const auto report = guard.inspect(sim);
  ASSERT_TRUE(report);
  EXPECT_NE(report->find("step 2"), std::string::npos) << *report;
  EXPECT_NE(report->find("particle id 1 has a non-finite state"), std::string::npos) << *report;
}

TEST(RunGuard, DeepOverlapIsCaughtNamingTheContact) {
  const Scene scene = falling_scene();
  Simulation sim(scene, {sphere(Vec3(0, 0, 0.1)), sphere(Vec3(0.012, 0, 0.1)), sphere(Vec3(0.05, 0, 0.004))}, 1e-6);
  const RunGuard guard(scene, 1.0);
  sim.advance();
  const auto wall_report = guard.inspect(sim);  // sphere 2 sits 0.2 R into the floor: below the bound 0.3
  EXPECT_FALSE(wall_report) << *wall_report;
  sim.mutable_particles().position[row_of(sim, 1)].x() = 0.006;  // 0.8 R into sphere 0
  sim.request_rebuild();
  sim.advance();
  const auto report = guard.inspect(sim);
  ASSERT_TRUE(report);
  EXPECT_NE(report->find("the contact of particle id 0 with particle id 1 overlaps by"), std::string::npos) << *report;
  EXPECT_NE(report->find("[guard] max_overlap"), std::string::npos) << *report;
}

// A step that sums its contacts as it goes stores no overlaps: the guard reads the deepest one the
// kernels noted, and asks for the next step's contacts to name the one beyond the bound.
TEST(RunGuard, AfterASummedStepADeepOverlapIsNamedFromTheNextStep) {
  const Scene scene = falling_scene();
  Simulation sim(scene, {sphere(Vec3(0, 0, 0.1)), sphere(Vec3(0.012, 0, 0.1)), sphere(Vec3(0.05, 0, 0.004))}, 1e-6);
  const RunGuard guard(scene, 1.0);
  sim.advance(false);
  ASSERT_FALSE(sim.contact_results_current());
  EXPECT_NEAR(sim.deepest_summed_overlap(), 0.2 * kRadius, 1e-7);  // sphere 2 in the floor
  EXPECT_FALSE(guard.inspect(sim));
  EXPECT_FALSE(guard.wants_contacts());  // 0.2 R is within the bound 0.3
  sim.mutable_particles().position[row_of(sim, 1)].x() = 0.006;  // 0.8 R into sphere 0
  sim.request_rebuild();
  sim.advance(false);
  EXPECT_FALSE(guard.inspect(sim));  // nothing to name yet
  ASSERT_TRUE(guard.wants_contacts());
  sim.advance(true);
  ASSERT_TRUE(sim.contact_results_current());
  const auto report = guard.inspect(sim);
  ASSERT_TRUE(report);
  EXPECT_NE(report->find("step 3"), std::string::npos) << *report;
  EXPECT_NE(report->find("the contact of particle id 0 with particle id 1 overlaps by"), std::string::npos) << *report;
  EXPECT_FALSE(guard.wants_contacts());
}

TEST(RunGuard, SpheresOfOneSizeStopAtTheSummedStepEvenIfTheContactEasesBeforeTheNext) {
  const Scene scene = falling_scene();
  Simulation sim(scene, {sphere(Vec3(0, 0, 0.1)), sphere(Vec3(0.006, 0, 0.1))}, 1e-6);  // 0.8 R deep
  const RunGuard guard(scene, 1.0);
  sim.advance(false);
  EXPECT_FALSE(guard.inspect(sim));
  ASSERT_TRUE(guard.wants_contacts());
  sim.mutable_particles().position[row_of(sim, 1)].x() = 0.0099;  // eased to 0.02 R by hand
  sim.advance(true);
  const auto report = guard.inspect(sim);
  ASSERT_TRUE(report);
  EXPECT_NE(report->find("at step 1 "), std::string::npos) << *report;
  // 0.8 R = 4 mm, less the little the two spheres moved apart in the step.
  EXPECT_TRUE(report->find("a contact overlapped by 0.004 m") != std::string::npos ||
              report->find("a contact overlapped by 0.00399") != std::string::npos)
      << *report;
  EXPECT_NE(report->find("none was that deep any more"), std::string::npos) << *report;
}

TEST(RunGuard, ALargeSpheresDeepButAllowedOverlapPassesTheCloserLook) {
  // Spheres of radius R and 4R: 0.8 R into each other is 0.8 of the smaller radius (stopped), but
  // two large spheres 0.8 R deep are 0.2 of theirs: above the small spheres' bound, which is all
  // the summed step can compare with, and within their own, which the closer look finds.
  const Scene scene = falling_scene();
  const ParticleSpec big_a = sphere(Vec3(0, 0, 0.2), 4 * kDiameter);
  const ParticleSpec big_b = sphere(Vec3(0.04 - 0.004, 0, 0.2), 4 * kDiameter);
  Simulation sim(scene, {big_a, big_b, sphere(Vec3(0.2, 0, 0.1))}, 1e-6);
  const RunGuard guard(scene, 1.0);
  sim.advance(false);
  EXPECT_FALSE(guard.inspect(sim));
  ASSERT_TRUE(guard.wants_contacts());
  sim.advance(true);
  const auto report = guard.inspect(sim);
  EXPECT_FALSE(report) << *report;
  EXPECT_FALSE(guard.wants_contacts());
}

TEST(RunGuard, SpeedBeyondTheBoundStopsTheRunAndKeepsTheGoodFrames) {
  // A sphere falling from 5 cm passes 0.3 m/s at t = 0.3 / g = 0.031 s; the run must stop there,
  // with an error, and run.h5 must hold only frames from before.
  Scene scene = falling_scene();
  scene.particles = {sphere(Vec3(0, 0, 0.05))};
  scene.end_time = 0.2;
  scene.output_interval = 0.01;
  scene.observables_interval = 0.001;
  scene.guard.max_speed = 0.3;
  scene.guard.check_every = 1;  // so the stop step is exactly the first step past the bound
  const auto dir = temp_path("guard-run");
  std::filesystem::create_directories(dir);
  std::ostringstream log;
  std::string message;
  try {
    run_scene(scene, RunOptions{dir, 1, 0.0}, log);
  } catch (const RunGuardError& e) {
    message = e.what();
  }
  ASSERT_FALSE(message.empty()) << "the run went on past the speed bound";
  EXPECT_NE(message.find("particle id 0 moves faster than the bound of 0.3 m/s"), std::string::npos) << message;
  const TimeStepChoice dt = choose_time_step(scene, scene.particles);
  const double expected_step = std::ceil(0.3 / kG / dt.time_step);
  EXPECT_NE(message.find("at step " + std::to_string(std::uint64_t(expected_step))), std::string::npos)
      << message << " (expected step " << expected_step << ")";
  const std::size_t frames = count_run_frames(dir / "run.h5");
  EXPECT_EQ(frames, 4u);  // t = 0, 0.01, 0.02, 0.03
  for (std::size_t f = 0; f < frames; ++f) {
    const Frame frame = read_run_frame(dir / "run.h5", long(f), false);
    EXPECT_LE(frame.velocity[0].norm(), 0.3);
  }
  std::filesystem::remove_all(dir);
}

TEST(RunGuard, DefaultBoundsAreStatedInTheRunHeader) {
  Scene scene = falling_scene();
  scene.particles = {sphere(Vec3(0, 0, 0.05))};
  scene.end_time = 0.001;
  const auto dir = temp_path("guard-header");
  std::filesystem::create_directories(dir);
  std::ostringstream log;
  run_scene(scene, RunOptions{dir, 1, 0.0}, log);
  const TimeStepChoice dt = choose_time_step(scene, scene.particles);
  const RunGuard guard(scene, dt.impact_speed);
  EXPECT_DOUBLE_EQ(guard.max_speed(), RunGuard::kImpactSpeedFactor * dt.impact_speed);
  EXPECT_NE(log.str().find("guard: stops on NaN/Inf, an overlap above 0.3 of the smaller radius"), std::string::npos)
      << log.str();
  std::filesystem::remove_all(dir);
}

class SmallSpheres : public ::testing::TestWithParam<double> {};

// d = 2 mm at the paper's time steps (1e-6 to 5e-5 s; 5e-5 is 0.27 of T_R here, inside the 1/pi
// limit): a small pile between walls settles, the guard silent, the floor contacts at Hertz's
// static overlap for the weight they carry.
TEST_P(SmallSpheres, SettleCleanlyAtThePapersTimeSteps) {
  const double dt = GetParam(), d = 0.002, r = 0.001;
  Scene scene = falling_scene();
  scene.walls.push_back(Wall::plane("left", Vec3(-2 * r, 0, 0), Vec3::UnitX()));
  scene.walls.push_back(Wall::plane("right", Vec3(2 * r, 0, 0), -Vec3::UnitX()));
  const std::vector<ParticleSpec> spheres = {sphere(Vec3(-r, 0, r + 1e-4), d), sphere(Vec3(r, 0, r + 2e-4), d),
                                             sphere(Vec3(0, 0, r + std::sqrt(3.0) * r + 1e-3), d)};
  scene.particles = spheres;
  ASSERT_LE(dt, choose_time_step(scene, spheres).stability_limit);
  Simulation sim(scene, spheres, dt);
  const RunGuard guard(scene, choose_time_step(scene, spheres).impact_speed);
  const double m = sphere_mass(scene, d);
  StepChecks checks(sim, 1e-9, 3 * m * kG * d);
  const std::uint64_t steps = std::uint64_t(0.1 / dt);
  const std::uint64_t check_every = std::uint64_t(std::ceil(1e-5 / dt));  // the energy scan is the slow part
  for (std::uint64_t k = 0; k < steps; ++k) {
    sim.advance();
    if (k % check_every == 0) ASSERT_TRUE(checks.after_step(sim)) << checks.failure;
    if (k % 97 == 0) {
      const auto bad = guard.inspect(sim);
      ASSERT_FALSE(bad) << *bad;
    }
  }
  // By symmetry each floor contact carries half the weight of the three spheres.
  const double load = 1.5 * m * kG;
  const double theory = std::pow(3.0 * load / (4.0 * scene.material.effective_modulus() * std::sqrt(r)), 2.0 / 3.0);
  const ContactList& walls = sim.wall_contacts();
  int floor_contacts = 0;
  for (std::size_t c = 0; c < walls.size(); ++c) {
    if (walls.other[c] != 0 || walls.overlap[c] <= 0.0) continue;
    ++floor_contacts;
    EXPECT_NEAR(walls.overlap[c], theory, 0.02 * theory);
  }
  EXPECT_EQ(floor_contacts, 2);
  for (const Vec3& v : sim.particles().velocity) EXPECT_LT(v.norm(), 1e-5);
}

INSTANTIATE_TEST_SUITE_P(PapersRange, SmallSpheres, ::testing::Values(1e-6, 1e-5, 5e-5));
