#include "sim/physics/rolling_springs.hpp"

#include <cmath>
#include <cstdint>

#include "sim/physics/contact/epsd_rolling.hpp"
#include "sim/physics/contact/hertz_normal.hpp"
#include "sim/physics/parallel.hpp"

namespace sandpile {
namespace {

epsd_rolling::Parameters rolling_parameters(const ContactParameters& params) {
  return {params.rolling_friction_length, params.rolling_damping_ratio};
}

void open_contact(ContactList& contacts, std::int64_t c) {
  contacts.rolling_spring[c].setZero();
  if (!contacts.rolling_twist.empty()) contacts.rolling_twist[c] = 0.0;
  contacts.rolling_torque[c].setZero();
  contacts.rolling_resistance[c] = 0.0;
}

void store(ContactList& contacts, std::int64_t c, const Vec3& torque) {
  contacts.rolling_torque[c] = torque;
  contacts.rolling_resistance[c] = torque.norm();
}

// The twisting spring of contact c, or none: the lists keep one only for "epsd_torsion" (prepare()).
double* twist_of(ContactList& contacts, std::int64_t c) {
  return contacts.rolling_twist.empty() ? nullptr : &contacts.rolling_twist[c];
}

}  // namespace

void advance_pair_rolling_springs(const ContactParameters& params, const ParticleArrays& p, ContactList& pairs,
                                  double time_step) {
  const epsd_rolling::Parameters rolling = rolling_parameters(params);
  const std::int64_t n = std::int64_t(pairs.size());
  parallel_for(n, [&](std::int64_t c) {
    const double overlap = pairs.overlap[c];
    if (!(overlap > 0.0)) {
      open_contact(pairs, c);
      return;
    }
    const std::uint32_t i = pairs.particle[c], j = pairs.other[c];
    const double ri = p.radius[i], rj = p.radius[j];
    const double reduced_radius = ri * rj / (ri + rj);
    const double normal_elastic = hertz::normal_force(params.effective_modulus, reduced_radius, overlap);
    // k_n = F_cn / d_n, the secant Hertz stiffness (4/3) E* a that Ai et al.'s k_r scales with.
    const epsd_rolling::ContactState state{
        (p.position[j] - p.position[i]).normalized(), p.angular_velocity[i] - p.angular_velocity[j], normal_elastic,
        normal_elastic / overlap,
        epsd_rolling::rolling_inertia(p.inertia[i], p.mass[i], ri, p.inertia[j], p.mass[j], rj)};
    store(pairs, c, epsd_rolling::torque(rolling, state, time_step, pairs.rolling_spring[c], twist_of(pairs, c)));
  });
}

void advance_wall_rolling_springs(const ContactParameters& params, const ParticleArrays& p, ContactList& contacts,
                                  const std::vector<Wall>& walls, double time_step) {
  const epsd_rolling::Parameters rolling = rolling_parameters(params);
  const std::int64_t n = std::int64_t(contacts.size());
  parallel_for(n, [&](std::int64_t c) {
    const double overlap = contacts.overlap[c];
    const std::uint32_t i = contacts.particle[c];
    // The wall kernel found this touch a moment ago; the normal is found again rather than stored
    // for every scene (wall contacts are few).
    const Wall& wall = walls[contacts.other[c]];
    const auto touch = overlap > 0.0 ? closest_point(wall, p.position[i]) : std::nullopt;
    if (!touch) {
      open_contact(contacts, c);
      return;
    }
    const double r = p.radius[i];
    const double normal_elastic = hertz::normal_force(params.effective_modulus, r, overlap);
    // Rolling is relative to the wall: a sphere carried round by a spinning drum does not roll.
    const Vec3 relative_spin = p.angular_velocity[i] - wall.spin_now * wall.normal;
    const epsd_rolling::ContactState state{touch->normal, relative_spin, normal_elastic, normal_elastic / overlap,
                                           epsd_rolling::rolling_inertia(p.inertia[i], p.mass[i], r)};
    store(contacts, c,
          epsd_rolling::torque(rolling, state, time_step, contacts.rolling_spring[c], twist_of(contacts, c)));
  });
}

void add_rolling_spring_torques(ParticleArrays& p, const ContactList& pairs, const ContactList& wall_contacts) {
  const bool pair_springs = !pairs.rolling_torque.empty(), wall_springs = !wall_contacts.rolling_torque.empty();
  if (!pair_springs && !wall_springs) return;
  const std::int64_t n = std::int64_t(p.size());
  parallel_for(n, [&](std::int64_t i) {
    Vec3 torque = Vec3::Zero();
    if (pair_springs) {
      for (std::uint32_t c = pairs.by_particle[i]; c < pairs.by_particle[i + 1]; ++c) torque += pairs.rolling_torque[c];
      for (std::uint32_t e = pairs.by_other[i]; e < pairs.by_other[i + 1]; ++e) {
        torque -= pairs.rolling_torque[pairs.by_other_entries[e]];
      }
    }
    if (wall_springs) {
      for (std::uint32_t c = wall_contacts.by_particle[i]; c < wall_contacts.by_particle[i + 1]; ++c) {
        torque += wall_contacts.rolling_torque[c];
      }
    }
    p.torque[i] += torque;
  });
}

}  // namespace sandpile
