#pragma once
// Whole-system numbers sampled during a run: energies, counts and speeds.
#include <cstddef>

namespace sandpile {

class Simulation;

struct Observables {
  double translational_energy = 0.0;  // J
  double rotational_energy = 0.0;     // J
  double potential_energy = 0.0;      // J, gravity, relative to the origin
  double elastic_energy = 0.0;        // J, in Hertz normal and Mindlin tangential springs
  std::size_t particle_count = 0;
  std::size_t particles_above_plate = 0;  // inside the heap region (all, without a plate)
  double mean_speed = 0.0;                // m/s over all particles
  // The largest speed among the particles the rest criterion watches: those above the plate's
  // top (over the plate or an outlet), or all particles in a scene without a plate. A particle's
  // speed here is the larger of |v| and its spin's surface speed |w| R, so spin counts too.
  double max_watched_speed = 0.0;

  double kinetic_energy() const { return translational_energy + rotational_energy; }
  double mechanical_energy() const {
    return kinetic_energy() + potential_energy + elastic_energy;
  }
};

Observables observe(const Simulation& simulation);
// Just Observables::max_watched_speed, cheap enough to check every millisecond.
double max_watched_speed(const Simulation& simulation);

}  // namespace sandpile
