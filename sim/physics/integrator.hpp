#pragma once
// Velocity Verlet for translation and rotation, as LAMMPS/LIGGGHTS nve/sphere:
//   kick (half step), drift (full step), forces, kick (half step).
// Rolling friction enters each kick as a decrement of |w| that cannot pass zero.
#include <cstdint>
#include <vector>

#include "sim/physics/particles.hpp"
#include "sim/physics/work_share.hpp"

namespace sandpile {

// The kick's two divisions for each row, half_step / m_i and half_step / I_i. A row's mass and
// the step stay fixed between rebuilds (which move the rows), so they are found once a rebuild
// rather than twice a step; the same quotients, so the same kicks to the bit.
struct KickScales {
  double half_step = 0.0;
  RowVector<double> per_mass, per_inertia;
  void compute(const ParticleArrays& particles, double half_step);
};

// The half-step kick of rows [rows.begin, rows.end) from their forces, torques and rolling
// resistance, in a loop the compiler vectorises; each row's operations are those of a kick
// one row at a time, so the bits are the same.
void kick_rows(ParticleArrays& p, RowShare rows, const KickScales& scales, bool rolling_friction);

void kick(ParticleArrays& particles, const KickScales& scales, bool rolling_friction);

// kick, then drift (x += dt v), in one pass over the particles; returns whether some particle
// has moved farther than sqrt(squared_limit) from `reference` (the Verlet list's rebuild test,
// done in the same pass). The same operations as kick() and a drift in turn, so the same
// results to the bit. Called by every thread of an enclosing team (or by one thread outside a
// team), each on its share of the particles; each thread gets the answer for all of them.
// `any_moved` is shared by the team and starts false.
bool kick_drift_and_test_in_team(ParticleArrays& particles, RowShare share, const KickScales& scales, double time_step,
                                 bool rolling_friction, const RowVector<Vec3>& reference, double squared_limit,
                                 bool& any_moved);

}  // namespace sandpile
