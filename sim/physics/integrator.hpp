#pragma once
// Velocity Verlet for translation and rotation, as LAMMPS/LIGGGHTS nve/sphere:
//   kick (half step), drift (full step), forces, kick (half step).
// Rolling friction enters each kick as a decrement of |w| that cannot pass zero.
#include <cstdint>
#include <vector>

#include "sim/physics/contact/rolling_friction.hpp"
#include "sim/physics/particles.hpp"
#include "sim/physics/work_share.hpp"

namespace sandpile {

// The half-step kick of one particle from its force, torque and rolling resistance.
inline void kick_one(ParticleArrays& p, std::int64_t i, double half_step, bool rolling_friction) {
  p.velocity[i] += (half_step / p.mass[i]) * p.force[i];
  p.angular_velocity[i] += (half_step / p.inertia[i]) * p.torque[i];
  if (rolling_friction) {
    rolling_friction::reduce_spin(p.angular_velocity[i], half_step * p.rolling_resistance[i] / p.inertia[i]);
  }
}

void kick(ParticleArrays& particles, double half_step, bool rolling_friction);

// kick, then drift (x += dt v), in one pass over the particles; returns whether some particle
// has moved farther than sqrt(squared_limit) from `reference` (the Verlet list's rebuild test,
// done in the same pass). The same operations as kick() and a drift in turn, so the same
// results to the bit. Called by every thread of an enclosing team (or by one thread outside a
// team), each on its share of the particles; each thread gets the answer for all of them.
// `any_moved` is shared by the team and starts false.
bool kick_drift_and_test_in_team(ParticleArrays& particles, RowShare share, double half_step, double time_step,
                                 bool rolling_friction, const std::vector<Vec3>& reference, double squared_limit,
                                 bool& any_moved);

}  // namespace sandpile
