#pragma once
// The batched contact law (contact_batch.hpp) for spheres touching walls. The wall search
// (closest_point) stays per contact; add() takes its result and forms the kinematics with the
// same expressions as the one-contact path: the wall is infinitely heavy and large, so R* = R_i,
// m* = m_i and V = v_w - v_i - w_i x (R_i n), v_w the wall's surface velocity at the contact
// (zero for a still wall).
#include <cstdint>

#include "sim/physics/contact_batch.hpp"
#include "sim/physics/particles.hpp"

namespace sandpile {

struct WallBatch : ContactBatch {
  // A touching contact: `normal` from the sphere centre towards the wall, `overlap` > 0.
  void add(std::uint32_t c, std::uint32_t i, const ParticleArrays& p, const Vec3& normal, double overlap,
           const Vec3* history, const Vec3& wall_velocity = Vec3::Zero()) {
    const int k = count++;
    contact[k] = c;
    body_i[k] = i;
    const Vec3 relative_velocity =
        wall_velocity - p.velocity[i] - p.angular_velocity[i].cross(p.radius[i] * normal);
    nx[k] = normal.x(), ny[k] = normal.y(), nz[k] = normal.z(), dn[k] = overlap;
    relx[k] = relative_velocity.x(), rely[k] = relative_velocity.y(), relz[k] = relative_velocity.z();
    rstar[k] = p.radius[i], mstar[k] = p.mass[i];
    if (history) tx[k] = history->x(), ty[k] = history->y(), tz[k] = history->z();
  }

  template <bool kDamping, bool kTangential, bool kRolling>
  void evaluate(const ContactParameters& p, double time_step) {
    const int n = padded(count);
    for (int k = count; k < n; ++k) copy_kinematics(count - 1, k);
    evaluate_law<kDamping, kTangential, kRolling>(p, time_step, n);
  }
};

}  // namespace sandpile
