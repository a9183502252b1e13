#pragma once
// Rolling friction of Zhou et al. (1999), docs/MODEL.md: a torque M = mu_r F_cn against the
// particle's own spin. The torque is summed per particle as a magnitude (every contact's share points along
// -w/|w|) and applied by reduce_spin(), which may stop a spin within a step but never reverses it.
#include "sim/physics/vector.hpp"

namespace sandpile::rolling_friction {

// M = mu_r F_cn in N m; mu_r is a length.
inline double resistance(double rolling_friction_length, double normal_elastic_force) {
  return rolling_friction_length * normal_elastic_force;
}

// Lowers |w| by spin_decrement = (time * M / I) without passing through zero. At |w| -> 0 the
// direction w/|w| is never formed: the spin is simply set to zero, so no NaN can appear.
inline void reduce_spin(Vec3& angular_velocity, double spin_decrement) {
  if (spin_decrement <= 0.0) return;
  const double spin = angular_velocity.norm();
  if (spin <= spin_decrement) {
    angular_velocity.setZero();
  } else {
    angular_velocity *= 1.0 - spin_decrement / spin;
  }
}

}  // namespace sandpile::rolling_friction
