// Energy invariants: with damping and friction off a box of bouncing spheres conserves energy
// to the integrator's (second) order; with them on, energy never rises.
#include <gtest/gtest.h>

#include <cmath>

#include "scene_fixtures.hpp"
#include "sim/observables.hpp"
#include "sim/simulation.hpp"

using namespace sandpile;
using namespace sandpile::testing;

namespace {

constexpr double kDiameter = 0.01;

Scene box_scene(const ContactCoefficients& contact) {
  Scene s = bare_scene();
  s.gravity = Vec3(0, 0, -9.81);
  s.particle_particle = contact;
  s.particle_wall = contact;
  const double half = 0.025;
  s.walls.push_back(Wall::plane("floor", Vec3(0, 0, 0), Vec3::UnitZ()));
  s.walls.push_back(Wall::plane("lid", Vec3(0, 0, 0.08), -Vec3::UnitZ()));
  s.walls.push_back(Wall::plane("left", Vec3(-half, 0, 0), Vec3::UnitX()));
  s.walls.push_back(Wall::plane("right", Vec3(half, 0, 0), -Vec3::UnitX()));
  s.walls.push_back(Wall::plane("front", Vec3(0, -half, 0), Vec3::UnitY()));
  s.walls.push_back(Wall::plane("rear", Vec3(0, half, 0), -Vec3::UnitY()));
  return s;
}

// 27 spheres on a jittered lattice with random-looking velocities (a fixed formula, no RNG).
std::vector<ParticleSpec> gas() {
  std::vector<ParticleSpec> out;
  int n = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k, ++n) {
        const Vec3 x(-0.014 + 0.014 * i + 0.001 * std::sin(n), -0.014 + 0.014 * j, 0.01 + 0.02 * k);
        const Vec3 v(0.6 * std::sin(1.3 * n), 0.6 * std::cos(2.1 * n), 0.6 * std::sin(0.7 * n + 1));
        const Vec3 w(20 * std::sin(n), 20 * std::cos(n), 0.0);
        out.push_back(sphere(x, kDiameter, v, w));
      }
  return out;
}

// Largest |E(t) - E(0)| / E(0) over `steps` steps, E the total mechanical energy.
double max_energy_error(const Scene& scene, double time_step, std::uint64_t steps, std::size_t* contacts_seen) {
  Simulation sim(scene, gas(), time_step);
  const double initial = observe(sim).mechanical_energy();
  double worst = 0.0;
  for (std::uint64_t k = 0; k < steps; ++k) {
    sim.advance();
    worst = std::max(worst, std::abs(observe(sim).mechanical_energy() - initial) / initial);
    for (double overlap : sim.pair_contacts().overlap) *contacts_seen += overlap > 0.0;
  }
  return worst;
}

}  // namespace

TEST(Energy, ConservedToSecondOrderWithoutDampingOrFriction) {
  const Scene scene = box_scene(ContactCoefficients{0.0, 0.0, 0.0});
  std::size_t contacts = 0;
  const double dt = 2e-5;
  // The same simulated time (0.2 s = 1e4 steps at dt) at dt and dt/2.
  const double coarse = max_energy_error(scene, dt, 10000, &contacts);
  const double fine = max_energy_error(scene, dt / 2, 20000, &contacts);
  ASSERT_GT(contacts, 100u) << "the spheres hardly collided: nothing was tested";
  EXPECT_LT(coarse, 1e-3);
  // Velocity Verlet is second order: halving dt divides the error by about four.
  EXPECT_GT(coarse / fine, 3.0);
  EXPECT_LT(coarse / fine, 5.5);
}

TEST(Energy, NeverRisesWithDampingAndFriction) {
  const Scene elastic = box_scene(ContactCoefficients{0.0, 0.0, 0.0});
  const Scene lossy = box_scene(ContactCoefficients{0.4, 5e-5, 0.4});
  const double dt = 2e-5;
  // The conservative run's own energy wobble bounds what the integrator may add within a contact.
  std::size_t contacts = 0;
  const double wobble = max_energy_error(elastic, dt, 10000, &contacts);
  Simulation sim(lossy, gas(), dt);
  const double initial = observe(sim).mechanical_energy();
  double previous_low = initial;  // lowest energy so far
  for (int k = 0; k < 20000; ++k) {
    sim.advance();
    const double e = observe(sim).mechanical_energy();
    ASSERT_LE(e, previous_low + wobble * initial) << "energy rose at step " << k;
    previous_low = std::min(previous_low, e);
  }
  EXPECT_LT(observe(sim).kinetic_energy(), 0.5 * initial) << "the dissipative run lost too little";
}
