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

// The kick's two divisions for each row, half_step / m_i and half_step / I_i. A row's mass and
// the step stay fixed between rebuilds (which move the rows), so they are found once a rebuild
// rather than twice a step; the same quotients, so the same kicks to the bit.
struct KickScales {
  double half_step = 0.0;
  std::vector<double> per_mass, per_inertia;
  void compute(const ParticleArrays& particles, double half_step);
};

// The half-step kick of one particle from its force, torque and rolling resistance.
inline void kick_one(ParticleArrays& p, std::int64_t i, const KickScales& scales, bool rolling_friction) {
  p.velocity[i] += scales.per_mass[i] * p.force[i];
  p.angular_velocity[i] += scales.per_inertia[i] * p.torque[i];
  if (rolling_friction) {
    rolling_friction::reduce_spin(p.angular_velocity[i],
                                  scales.half_step * p.rolling_resistance[i] / p.inertia[i]);
  }
}

void kick(ParticleArrays& particles, const KickScales& scales, bool rolling_friction);

// kick, then drift (x += dt v), in one pass over the particles; returns whether some particle
// has moved farther than sqrt(squared_limit) from `reference` (the Verlet list's rebuild test,
// done in the same pass). The same operations as kick() and a drift in turn, so the same
// results to the bit. Called by every thread of an enclosing team (or by one thread outside a
// team), each on its share of the particles; each thread gets the answer for all of them.
// `any_moved` is shared by the team and starts false.
bool kick_drift_and_test_in_team(ParticleArrays& particles, RowShare share, const KickScales& scales, double time_step,
                                 bool rolling_friction, const std::vector<Vec3>& reference, double squared_limit,
                                 bool& any_moved);

}  // namespace sandpile
