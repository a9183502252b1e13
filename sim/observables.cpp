#include "sim/observables.hpp"

#include <algorithm>
#include <cmath>

#include "sim/physics/contact/epsd_rolling.hpp"
#include "sim/physics/contact/hertz_normal.hpp"
#include "sim/physics/contact/linear_tangential.hpp"
#include "sim/physics/contact/mindlin_tangential.hpp"
#include "sim/simulation.hpp"

namespace sandpile {

namespace {

// Hertz normal springs plus the tangential (and EPSD rolling) springs of the touching contacts.
double stored_energy(const ContactList& contacts, const ParticleArrays& p,
                     const ContactParameters& params, bool pairs, bool linear_tangential) {
  double energy = 0.0;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const double overlap = contacts.overlap[c];
    if (overlap <= 0.0) continue;
    const double ri = p.radius[contacts.particle[c]];
    const double reduced_radius = pairs ? ri * p.radius[contacts.other[c]] / (ri + p.radius[contacts.other[c]]) : ri;
    energy += hertz::stored_energy(params.effective_modulus, reduced_radius, overlap);
    if (!contacts.rolling_spring.empty()) {
      const double secant = hertz::normal_force(params.effective_modulus, reduced_radius, overlap) / overlap;
      energy += epsd_rolling::stored_energy(
          epsd_rolling::stiffness({params.rolling_friction_length, params.rolling_damping_ratio}, secant),
          std::hypot(contacts.rolling_spring[c].norm(), contacts.rolling_twist.empty() ? 0.0 : contacts.rolling_twist[c]));
    }
    if (contacts.tangential_displacement.empty()) continue;
    if (linear_tangential) {
      energy += linear_tangential::stored_energy(
          linear_tangential::stiffness(params, std::sqrt(reduced_radius * overlap)),
          contacts.tangential_displacement[c].norm());
      continue;
    }
    const double max_displacement = params.sliding_onset_ratio * overlap;
    const double x = std::min(1.0, contacts.tangential_displacement[c].norm() / max_displacement);
    const double normal = hertz::normal_force(params.effective_modulus, reduced_radius, overlap);
    energy += mindlin::stored_energy(params.sliding_friction * normal, max_displacement, x);
  }
  return energy;
}

}  // namespace

double max_watched_speed(const Simulation& sim) {
  const auto& region = sim.scene().heap_region;
  const ParticleArrays& p = sim.particles();
  double fastest = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!region || p.position[i].z() > region->plate_top) {
      // A sphere spinning in place is not at rest: its surface moves at |w| R.
      const double spin = p.angular_velocity[i].squaredNorm() * p.radius[i] * p.radius[i];
      fastest = std::max({fastest, p.velocity[i].squaredNorm(), spin});
    }
  }
  return std::sqrt(fastest);
}

Observables observe(const Simulation& sim) {
  Observables o;
  const ParticleArrays& p = sim.particles();
  const auto& region = sim.scene().heap_region;
  o.particle_count = p.size();
  double speed_sum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double speed = p.velocity[i].norm();
    o.translational_energy += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
    o.rotational_energy += 0.5 * p.inertia[i] * p.angular_velocity[i].squaredNorm();
    o.potential_energy -= p.mass[i] * sim.scene().gravity.dot(p.position[i]);
    speed_sum += speed;
    if (!region || region->contains(p.position[i])) ++o.particles_above_plate;
  }
  o.max_watched_speed = max_watched_speed(sim);
  if (!p.size()) return o;
  o.mean_speed = speed_sum / double(p.size());

  const Effects& e = sim.effects();
  o.elastic_energy =
      stored_energy(sim.pair_contacts(), p, sim.particle_particle(), true, e.particle_particle.linear_tangential) +
      stored_energy(sim.wall_contacts(), p, sim.particle_wall(), false, e.particle_wall.linear_tangential);
  return o;
}

}  // namespace sandpile
