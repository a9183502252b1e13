#pragma once
// Hertz elastic normal force between two spheres (or a sphere and a wall, R* = R_i); docs/MODEL.md.
#include <cmath>

namespace sandpile::hertz {

// F_cn = (4/3) E* sqrt(R*) d_n^(3/2), zero for no overlap.
inline double normal_force(double effective_modulus, double reduced_radius, double overlap) {
  if (overlap <= 0.0) return 0.0;
  return (4.0 / 3.0) * effective_modulus * std::sqrt(reduced_radius) * overlap * std::sqrt(overlap);
}

// The same force from the Hertz contact radius a = sqrt(R* d_n), which the contact law computes
// once and shares with the damping and tangential terms.
inline double normal_force_at(double effective_modulus, double contact_radius, double overlap) {
  return (4.0 / 3.0) * effective_modulus * contact_radius * overlap;
}

// dF_cn/dd_n = 2 E* sqrt(R* d_n): the contact's current stiffness.
inline double normal_stiffness(double effective_modulus, double reduced_radius, double overlap) {
  if (overlap <= 0.0) return 0.0;
  return 2.0 * effective_modulus * std::sqrt(reduced_radius * overlap);
}

// Elastic energy stored in the contact: the integral of F_cn, (8/15) E* sqrt(R*) d_n^(5/2).
inline double stored_energy(double effective_modulus, double reduced_radius, double overlap) {
  if (overlap <= 0.0) return 0.0;
  return (8.0 / 15.0) * effective_modulus * std::sqrt(reduced_radius) * overlap * overlap *
         std::sqrt(overlap);
}

}  // namespace sandpile::hertz
