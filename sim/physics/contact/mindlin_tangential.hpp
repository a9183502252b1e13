#pragma once
// Mindlin-Deresiewicz tangential force with contact history (docs/MODEL.md):
//   F_ct = mu_s F_cn [1 - (1 - x)^(3/2)] along d_t,   x = min(|d_t|, d_tmax) / d_tmax,
//   F_dt = c_t sqrt(6 m* mu_s F_cn sqrt(1 - x) / d_tmax) |V_t| against the tangential motion,
// with the total capped at the Coulomb limit mu_s F_cn. All forces are those on particle i;
// V_t and d_t are the motion of j relative to i, so on i the forces point along +d_t and +V_t.
#include <cmath>

#include "sim/physics/contact/contact_parameters.hpp"
#include "sim/physics/vector.hpp"

namespace sandpile::mindlin {

// 1 - (1 - x)^(3/2) = 1 - s^3 with s = sqrt(1 - x), written as x (1 + s + s^2) / (1 + s) since
// 1 - s = x / (1 + s): no cancellation for small x (it tends to 1.5 x), exact 1 at x = 1, and one
// square root that the tangential damping reuses.
inline double loading_fraction(double x, double root_of_remaining) {
  const double s = root_of_remaining;
  return x * (1.0 + s + s * s) / (1.0 + s);
}
inline double loading_fraction(double x) { return loading_fraction(x, std::sqrt(1.0 - x)); }

// Keeps the stored displacement in the current tangent plane with its length unchanged, so a
// rotating contact carries its spring along instead of losing part of it.
inline void rotate_into_tangent_plane(Vec3& displacement, const Vec3& normal) {
  const double length_before = displacement.norm();
  if (length_before == 0.0) return;
  displacement -= displacement.dot(normal) * normal;
  const double length_after = displacement.norm();
  // A displacement (nearly) along the new normal has no tangential direction left to keep.
  if (length_after <= 1e-12 * length_before) {
    displacement.setZero();
  } else {
    displacement *= length_before / length_after;
  }
}

// Energy stored in the tangential spring at fraction x of the sliding displacement: the integral
// of F_ct over d_t at fixed F_cn, mu_s F_cn d_tmax [x - (1 - (1 - x)^(5/2)) / (5/2)].
inline double stored_energy(double coulomb_limit, double max_displacement, double x) {
  return coulomb_limit * max_displacement * (x + std::expm1(2.5 * std::log1p(-x)) / 2.5);
}

struct ContactState {
  double overlap;                 // d_n > 0
  double normal_elastic_force;    // F_cn > 0
  double reduced_mass;            // m*
  double contact_radius;          // a = sqrt(R* d_n)
  Vec3 normal;                    // unit, from i towards j
  Vec3 tangential_velocity;       // V_t of j relative to i at the contact point
};

// Advances the history d_t by one step and returns the tangential force on i.
template <bool kDamping>
inline Vec3 tangential_force(const ContactParameters& p, const ContactState& c, double time_step,
                             Vec3& displacement) {
  rotate_into_tangent_plane(displacement, c.normal);
  displacement += c.tangential_velocity * time_step;

  // d_tmax shrinks with d_n: rescaling d_t keeps x in [0, 1], so a shrinking contact slides
  // at once and sqrt(1 - x) below never sees a negative argument.
  const double max_displacement = p.sliding_onset_ratio * c.overlap;
  double length = displacement.norm();
  if (max_displacement <= 0.0) {
    displacement.setZero();
    length = 0.0;
  } else if (length > max_displacement) {
    displacement *= max_displacement / length;
    length = max_displacement;
  }
  const double x = max_displacement > 0.0 ? length / max_displacement : 0.0;
  const double root_of_remaining = std::sqrt(1.0 - x);  // sqrt(1 - x), in [0, 1]
  const double coulomb_limit = p.sliding_friction * c.normal_elastic_force;

  Vec3 force = Vec3::Zero();
  if (length > 0.0) {
    force = (coulomb_limit * loading_fraction(x, root_of_remaining) / length) * displacement;
  }

  if constexpr (kDamping) {
    // F_cn / d_tmax written out as (4/3) E* a / ratio: finite as d_n -> 0.
    const double force_per_displacement =
        (4.0 / 3.0) * p.effective_modulus * c.contact_radius / p.sliding_onset_ratio;
    const double beta = p.damping * std::sqrt(6.0 * c.reduced_mass * p.sliding_friction *
                                              force_per_displacement * root_of_remaining);
    force += beta * c.tangential_velocity;
  }

  const double magnitude = force.norm();
  if (magnitude > coulomb_limit) force *= coulomb_limit / magnitude;
  return force;
}

}  // namespace sandpile::mindlin
