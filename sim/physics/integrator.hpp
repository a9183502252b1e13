#pragma once
// Velocity Verlet for translation and rotation, as LAMMPS/LIGGGHTS nve/sphere:
//   kick (half step), drift (full step), forces, kick (half step).
// Rolling friction enters each kick as a decrement of |w| that cannot pass zero.
#include "sim/physics/particles.hpp"

namespace sandpile {

void kick(ParticleArrays& particles, double half_step, bool rolling_friction);
void drift(ParticleArrays& particles, double time_step);

}  // namespace sandpile
