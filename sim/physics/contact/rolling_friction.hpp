#pragma once
// Rolling friction of Zhou et al. (1999), docs/MODEL.md: a torque M = mu_r F_cn against the
// particle's own spin. The torque is summed per particle as a magnitude (every contact's share points along
// -w/|w|) and applied by reduce_spin(), which may stop a spin within a step but never reverses it.
#include <cmath>

#include "sim/physics/vector.hpp"

namespace sandpile::rolling_friction {

// M = mu_r F_cn in N m; mu_r is a length.
inline double resistance(double rolling_friction_length, double normal_elastic_force) {
  return rolling_friction_length * normal_elastic_force;
}

// Lowers |w| by spin_decrement = (time * M / I) without passing through zero. At |w| -> 0 the
// direction w/|w| is never used: the spin is simply set to zero, so no NaN can appear.
// Written without branches (both outcomes are formed and one is kept) so that a loop over
// particles vectorises; a decrement of zero or less leaves w exactly as it was, and a NaN
// decrement makes w NaN, as the branching form did.
inline void reduce_spin(Vec3& angular_velocity, double spin_decrement) {
  // |w| and the update written out by component: Eigen's norm() and Zero() keep a loop over
  // particles from being vectorised across rows; the sums are the ones norm() forms.
  const Vec3& w = angular_velocity;
  const double spin = std::sqrt((w.x() * w.x() + w.y() * w.y()) + w.z() * w.z());
  const bool acts = !(spin_decrement <= 0.0);
  const bool stops = acts && spin <= spin_decrement;
  const double kept = acts ? 1.0 - spin_decrement / spin : 1.0;  // spin = 0 gives inf or NaN, then unused
  for (int k = 0; k < 3; ++k) angular_velocity[k] = stops ? 0.0 : kept * angular_velocity[k];
}

}  // namespace sandpile::rolling_friction
