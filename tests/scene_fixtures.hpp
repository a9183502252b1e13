#pragma once
// Scenes built in code for the physics tests: the base material of the paper, every effect
// off unless a test turns it on, no walls, no gravity.
#include <cmath>
#include <numbers>
#include <type_traits>

#include "sim/physics/contact/contact_parameters.hpp"
#include "sim/scene/scene.hpp"
#include "sim/simulation.hpp"

namespace sandpile::testing {

// The paper's base material (2500 kg/m^3, E = 2.16e6 Pa, nu = 0.3) with the given coefficients,
// each effect on only where its switch is: the batched laws' tests compare with these.
inline ContactParameters base_contact_parameters(bool damping, bool tangential, bool rolling) {
  Material material;
  material.density = 2500.0;
  material.youngs_modulus = 2.16e6;
  material.poisson_ratio = 0.3;
  return ContactParameters::from(material, ContactCoefficients{tangential ? 0.4 : 0.0, rolling ? 5e-5 : 0.0,
                                                               damping ? 0.4 : 0.0});
}

// Calls check(damping, tangential, rolling) for all 8 combinations of the three effects, each as
// a std::bool_constant so the check can pass it on as a template argument.
template <class Check>
void for_every_effect_combination(Check&& check) {
  const auto with = [&](auto damping) {
    const auto and_tangential = [&](auto tangential) {
      check(damping, tangential, std::false_type{});
      check(damping, tangential, std::true_type{});
    };
    and_tangential(std::false_type{});
    and_tangential(std::true_type{});
  };
  with(std::false_type{});
  with(std::true_type{});
}

inline Scene bare_scene() {
  Scene s;
  s.source_path = "test scene";
  s.end_time = 1.0;
  s.material = Material{2500.0, 2.16e6, 0.3};
  s.neighbor_skin = 0.003;
  s.output_interval = 1.0;
  s.observables_interval = 0.1;
  return s;
}

inline ParticleSpec sphere(const Vec3& x, double diameter = 0.01, const Vec3& v = Vec3::Zero(),
                           const Vec3& w = Vec3::Zero()) {
  return ParticleSpec{x, v, w, diameter};
}

inline double sphere_mass(const Scene& s, double diameter) {
  return s.material.density * std::numbers::pi * diameter * diameter * diameter / 6.0;
}

// Hertz theory: the overlap at which (4/3) E* sqrt(R*) d^(3/2) carries `load` (N).
inline double hertz_static_overlap(double load, double effective_modulus, double reduced_radius) {
  return std::pow(load / (4.0 / 3.0 * effective_modulus * std::sqrt(reduced_radius)), 2.0 / 3.0);
}

// Advances until `done(sim)` or `max_steps`; returns the steps taken.
template <class Done>
std::uint64_t run_until(Simulation& sim, std::uint64_t max_steps, Done done) {
  std::uint64_t k = 0;
  while (k < max_steps && !done(sim)) {
    sim.advance();
    ++k;
  }
  return k;
}

// Row of the particle with this id (rows move at rebuilds).
inline std::size_t row_of(const Simulation& sim, std::uint32_t id) {
  const auto& ids = sim.particles().id;
  for (std::size_t r = 0; r < ids.size(); ++r) {
    if (ids[r] == id) return r;
  }
  return ids.size();
}

}  // namespace sandpile::testing
