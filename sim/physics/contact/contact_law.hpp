#pragma once
// The whole contact law, composed in a fixed order (normal, damping, tangential, rolling) from
// the one-law headers beside it. The effects are template switches chosen once per scene
// (see effects.hpp), so a scene without damping or friction never evaluates those terms.
// The law, its signs and units: docs/MODEL.md.
#include <algorithm>
#include <cmath>

#include "sim/physics/contact/contact_parameters.hpp"
#include "sim/physics/contact/hertz_normal.hpp"
#include "sim/physics/contact/linear_tangential.hpp"
#include "sim/physics/contact/mindlin_tangential.hpp"
#include "sim/physics/contact/normal_damping.hpp"
#include "sim/physics/contact/rolling_friction.hpp"
#include "sim/physics/vector.hpp"

namespace sandpile {

struct ContactKinematics {
  Vec3 normal;             // unit, from i towards j (or towards the wall)
  double overlap;          // d_n > 0
  Vec3 relative_velocity;  // V of j relative to i at the contact point
  double reduced_radius;   // R*
  double reduced_mass;     // m*
};

struct ContactForces {
  Vec3 normal_force = Vec3::Zero();      // on i, elastic plus damping, never attractive
  Vec3 tangential_force = Vec3::Zero();  // on i
  double normal_elastic = 0.0;           // F_cn, what friction and rolling scale with
  double rolling_resistance = 0.0;       // mu_r F_cn (N m), against the spin of each body
};

// kLinearTangential picks linear_tangential.hpp instead of Mindlin-Deresiewicz for the tangential term.
template <bool kDamping, bool kTangential, bool kRolling, bool kLinearTangential = false>
struct ContactLaw {
  static ContactForces evaluate(const ContactParameters& p, const ContactKinematics& k,
                                double time_step, Vec3* tangential_displacement) {
    ContactForces out;
    // The Hertz contact radius a = sqrt(R* d_n): every term below scales with it.
    const double contact_radius = std::sqrt(k.reduced_radius * k.overlap);
    out.normal_elastic = hertz::normal_force_at(p.effective_modulus, contact_radius, k.overlap);

    const double normal_speed = k.relative_velocity.dot(k.normal);  // < 0 while approaching
    double normal_total = out.normal_elastic;                       // repulsive magnitude on i
    if constexpr (kDamping) {
      normal_total -=
          normal_damping::coefficient(p.damping, k.reduced_mass, p.effective_modulus, contact_radius) * normal_speed;
    }
    normal_total = std::max(normal_total, 0.0);  // damping must not make the contact sticky
    out.normal_force = -normal_total * k.normal;

    if constexpr (kTangential) {
      const mindlin::ContactState state{k.overlap, out.normal_elastic, k.reduced_mass, contact_radius, k.normal,
                                        k.relative_velocity - normal_speed * k.normal};
      if constexpr (kLinearTangential) {
        out.tangential_force =
            linear_tangential::tangential_force<kDamping>(p, state, time_step, *tangential_displacement);
      } else {
        out.tangential_force =
            mindlin::tangential_force<kDamping>(p, state, time_step, *tangential_displacement);
      }
    }
    if constexpr (kRolling) {
      out.rolling_resistance =
          rolling_friction::resistance(p.rolling_friction_length, out.normal_elastic);
    }
    return out;
  }
};

}  // namespace sandpile
