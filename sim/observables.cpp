#include "sim/observables.hpp"

#include <algorithm>
#include <cmath>

#include "sim/contact/hertz_normal.hpp"
#include "sim/simulation.hpp"

namespace sandpile {

double max_watched_speed(const Simulation& sim) {
  const auto& region = sim.scene().heap_region;
  const ParticleArrays& p = sim.particles();
  double fastest = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!region || p.position[i].z() > region->plate_top) {
      fastest = std::max(fastest, p.velocity[i].squaredNorm());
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

  const ContactList& pairs = sim.pair_contacts();
  const double pp_modulus = sim.particle_particle().effective_modulus;
  for (std::size_t c = 0; c < pairs.size(); ++c) {
    const double ri = p.radius[pairs.particle[c]], rj = p.radius[pairs.other[c]];
    o.elastic_energy += hertz::stored_energy(pp_modulus, ri * rj / (ri + rj), pairs.overlap[c]);
  }
  const ContactList& walls = sim.wall_contacts();
  const double pw_modulus = sim.particle_wall().effective_modulus;
  for (std::size_t c = 0; c < walls.size(); ++c) {
    o.elastic_energy += hertz::stored_energy(pw_modulus, p.radius[walls.particle[c]], walls.overlap[c]);
  }
  return o;
}

}  // namespace sandpile
