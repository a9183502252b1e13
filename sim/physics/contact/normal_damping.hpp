#pragma once
// Tsuji-type normal damping of docs/MODEL.md: F_dn = c_n sqrt(6 m* E* sqrt(R* d_n)) |V.n|.
// The coefficient grows with d_n^(1/4) like sqrt(k_n m*), which makes the restitution
// coefficient independent of the impact speed.
#include <cmath>

namespace sandpile::normal_damping {

// The factor beta with F_dn = beta |V.n|, acting against the normal relative motion, from the
// Hertz contact radius a = sqrt(R* d_n) (zero for no contact).
inline double coefficient(double damping, double reduced_mass, double effective_modulus, double contact_radius) {
  return damping * std::sqrt(6.0 * reduced_mass * effective_modulus * contact_radius);
}

}  // namespace sandpile::normal_damping
