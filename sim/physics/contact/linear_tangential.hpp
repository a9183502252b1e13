#pragma once
// A linear tangential spring with the Mindlin-Deresiewicz law's initial stiffness, the scene's
// alternative to mindlin_tangential.hpp ([contact] tangential_model = "linear"):
//   F_ct = k_t d_t with k_t = 1.5 mu_s F_cn / d_tmax = 2 mu_s E* a / ratio (a = sqrt(R* d_n)),
//   F_dt = c_t sqrt(4 m* k_t) |V_t| (Mindlin's damping at x = 0, where 6 mu_s F_cn / d_tmax = 4 k_t),
// the total capped at mu_s F_cn; while sliding, d_t is held at mu_s F_cn / k_t. Forces are on i.
#include <cmath>

#include "sim/physics/contact/contact_parameters.hpp"
#include "sim/physics/contact/mindlin_tangential.hpp"
#include "sim/physics/vector.hpp"

namespace sandpile::linear_tangential {

// k_t in N/m from the Hertz contact radius; finite (zero) as d_n -> 0, unlike F_cn / d_tmax written out.
inline double stiffness(const ContactParameters& p, double contact_radius) {
  return 2.0 * p.sliding_friction * p.effective_modulus * contact_radius / p.sliding_onset_ratio;
}

// Energy in the spring: (1/2) k_t |d_t|^2.
inline double stored_energy(double spring_stiffness, double displacement_length) {
  return 0.5 * spring_stiffness * displacement_length * displacement_length;
}

// Advances d_t by one step and returns the tangential force on i (same state as Mindlin's).
template <bool kDamping>
inline Vec3 tangential_force(const ContactParameters& p, const mindlin::ContactState& c, double time_step,
                             Vec3& displacement) {
  mindlin::rotate_into_tangent_plane(displacement, c.normal);
  displacement += c.tangential_velocity * time_step;
  const double k = stiffness(p, c.contact_radius);
  const double coulomb_limit = p.sliding_friction * c.normal_elastic_force;
  // Sliding: the spring cannot hold more than the Coulomb limit, so neither can d_t.
  const double length = displacement.norm();
  if (k <= 0.0) {
    displacement.setZero();
  } else if (k * length > coulomb_limit) {
    displacement *= coulomb_limit / (k * length);
  }
  Vec3 force = k * displacement;
  if constexpr (kDamping) {
    force += p.damping * std::sqrt(4.0 * c.reduced_mass * k) * c.tangential_velocity;
  }
  const double magnitude = force.norm();
  if (magnitude > coulomb_limit) force *= coulomb_limit / magnitude;
  return force;
}

}  // namespace sandpile::linear_tangential
