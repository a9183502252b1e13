// A sphere on a plane: sliding turns into rolling at 5/7 of the initial speed; with rolling
// friction a rolling sphere decelerates at (5/7) mu_r g / R and stops without reversing its spin.
#include <gtest/gtest.h>

#include <cmath>

#include "scene_fixtures.hpp"
#include "sim/simulation.hpp"

using namespace sandpile;
using namespace sandpile::testing;

namespace {

constexpr double kDiameter = 0.01, kRadius = 0.005, kGravity = 9.81;

Scene floor_scene(double sliding, double rolling) {
  Scene s = bare_scene();
  s.gravity = Vec3(0, 0, -kGravity);
  s.particle_wall = ContactCoefficients{sliding, rolling, 0.4};
  s.walls.push_back(Wall::plane("floor", Vec3::Zero(), Vec3::UnitZ()));
  return s;
}

// The sphere starts at its static Hertz overlap under its own weight, so it does not bounce.
double resting_height(const Scene& s) {
  const double m = sphere_mass(s, kDiameter);
  const double overlap = hertz_static_overlap(m * kGravity, s.material.effective_modulus(), kRadius);
  return kRadius - overlap;
}

}  // namespace

TEST(Rolling, SlidingSphereEndsRollingAtFiveSeventhsOfItsSpeed) {
  const Scene scene = floor_scene(0.4, 0.0);
  const double v0 = 0.5;
  Simulation sim(scene, {sphere(Vec3(0, 0, resting_height(scene)), kDiameter, Vec3(v0, 0, 0))}, 2e-5);
  // Sliding lasts 2 v0 / (7 mu g) = 0.036 s; run well past it.
  run_until(sim, 10000, [](const Simulation&) { return false; });
  const auto& p = sim.particles();
  EXPECT_NEAR(p.velocity[0].x(), 5.0 / 7.0 * v0, 0.005 * v0);
  // Rolling without slipping: v = w R, with w about +y for motion along +x... w_y = v / R.
  EXPECT_NEAR(p.angular_velocity[0].y() * kRadius, p.velocity[0].x(), 0.005 * v0);
}

TEST(Rolling, RollingFrictionDeceleratesAtFiveSeventhsMuRGOverRAndStopsWithoutReversal) {
  const double rolling = 5e-5;  // the paper's mu_r, a length
  const Scene scene = floor_scene(0.4, rolling);
  const double v0 = 0.05;
  // Pure rolling from the start: w_y = v / R.
  Simulation sim(scene, {sphere(Vec3(0, 0, resting_height(scene)), kDiameter, Vec3(v0, 0, 0), Vec3(0, v0 / kRadius, 0))}, 2e-5);
  const double expected = 5.0 / 7.0 * rolling * kGravity / kRadius;  // 0.0687 m/s^2
  // Sample the speed over the middle of the roll and fit the slope.
  std::vector<double> times, speeds;
  bool reversed = false;
  const double stop_time = v0 / expected;
  for (int k = 0; sim.time() < 1.5 * stop_time; ++k) {
    sim.advance();
    const auto& p = sim.particles();
    reversed = reversed || p.angular_velocity[0].y() < 0.0;
    if (sim.time() > 0.2 * stop_time && sim.time() < 0.8 * stop_time && k % 50 == 0) {
      times.push_back(sim.time());
      speeds.push_back(p.velocity[0].x());
    }
  }
  double tm = 0, vm = 0;
  for (std::size_t k = 0; k < times.size(); ++k) { tm += times[k]; vm += speeds[k]; }
  tm /= double(times.size());
  vm /= double(times.size());
  double stt = 0, stv = 0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    stt += (times[k] - tm) * (times[k] - tm);
    stv += (times[k] - tm) * (speeds[k] - vm);
  }
  EXPECT_NEAR(-stv / stt, expected, 0.02 * expected);
  EXPECT_FALSE(reversed) << "the spin changed sign: rolling friction must stop it, not reverse it";
  // At rest: no creeping and no chattering spin.
  EXPECT_LT(std::abs(sim.particles().velocity[0].x()), 1e-4 * v0 + 1e-6);
  EXPECT_LT(sim.particles().angular_velocity[0].norm() * kRadius, 1e-4 * v0 + 1e-6);
}

// Rolling friction acts on both bodies of a particle-particle contact: each sphere's spin falls by
// dt mu_r F_cn / I per step, F_cn from the overlap measured here. Three spheres in a row, so the
// middle one is the first body of one contact and the second of the other, and carries two torques.
TEST(Rolling, ParticleParticleRollingFrictionSlowsEveryBodyOfEveryContact) {
  const double rolling = 5e-5, dt = 1e-6, overlap = 1e-4;
  Scene scene = bare_scene();
  scene.particle_particle = ContactCoefficients{0.0, rolling, 0.0};  // no sliding friction: spin changes only by rolling
  const std::vector<ParticleSpec> row{
      sphere(Vec3(0, 0, 0), kDiameter, Vec3::Zero(), Vec3(0, 0, 40.0)),
      sphere(Vec3(kDiameter - overlap, 0, 0), kDiameter, Vec3::Zero(), Vec3(0, 30.0, 0)),
      sphere(Vec3(2 * (kDiameter - overlap), 0, 0), kDiameter, Vec3::Zero(), Vec3(20.0, 0, 0))};
  Simulation sim(scene, row, dt);
  const double mass = sphere_mass(scene, kDiameter), inertia = 0.4 * mass * kRadius * kRadius;
  const double effective = scene.material.youngs_modulus / (2.0 * (1.0 - std::pow(scene.material.poisson_ratio, 2)));
  auto torque_between = [&](std::size_t a, std::size_t b) {  // mu_r F_cn of the pair at the current positions
    const auto& x = sim.particles().position;
    const double d = kDiameter - (x[row_of(sim, std::uint32_t(b))] - x[row_of(sim, std::uint32_t(a))]).norm();
    return d > 0 ? rolling * 4.0 / 3.0 * effective * std::sqrt(0.5 * kRadius) * std::pow(d, 1.5) : 0.0;
  };
  auto torque_on = [&](std::size_t id) {
    double t = 0.0;
    if (id > 0) t += torque_between(id - 1, id);
    if (id < 2) t += torque_between(id, id + 1);
    return t;
  };
  std::vector<double> spin(3);
  for (std::size_t id = 0; id < 3; ++id) spin[id] = sim.particles().angular_velocity[row_of(sim, id)].norm();
  for (int step = 0; step < 20; ++step) {
    std::vector<double> before(3);
    for (std::size_t id = 0; id < 3; ++id) before[id] = torque_on(id);
    sim.advance();
    for (std::size_t id = 0; id < 3; ++id) {
      // Velocity Verlet: half a step with the torque before the drift, half with the one after.
      const double expected = spin[id] - 0.5 * dt * (before[id] + torque_on(id)) / inertia;
      const double got = sim.particles().angular_velocity[row_of(sim, id)].norm();
      ASSERT_NEAR(got, expected, 1e-9 * spin[id]) << "sphere " << id << " at step " << step;
      spin[id] = got;
    }
  }
  // The middle sphere has two contacts: it lost about twice as much spin as an end sphere.
  EXPECT_NEAR((30.0 - spin[1]) / (40.0 - spin[0]), 2.0, 0.01);
}
