#pragma once
// Velocity Verlet for translation and rotation, as LAMMPS/LIGGGHTS nve/sphere:
//   kick (half step), drift (full step), forces, kick (half step).
// Rolling friction enters each kick as a decrement of |w| that cannot pass zero.
#include <vector>

#include "sim/physics/particles.hpp"

namespace sandpile {

void kick(ParticleArrays& particles, double half_step, bool rolling_friction);

// kick, then drift (x += dt v), in one pass over the particles (one thread team, one barrier);
// returns whether some particle has moved farther than sqrt(squared_limit) from `reference`
// (the Verlet list's rebuild test, done in the same pass). The same operations as kick() and a
// drift in turn, so the same results to the bit.
bool kick_drift_and_test(ParticleArrays& particles, double half_step, double time_step, bool rolling_friction,
                         const std::vector<Vec3>& reference, double squared_limit);

}  // namespace sandpile
