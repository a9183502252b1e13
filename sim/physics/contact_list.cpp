#include "sim/physics/contact_list.hpp"

#include <utility>

namespace sandpile {

void ContactList::clear() {
  particle.clear();
  other.clear();
  tangential_displacement.clear();
  rolling_spring.clear();
  rolling_twist.clear();
  touching_before.clear();
}

ContactList ContactList::take_history() {
  ContactList old;
  old.particle = std::move(particle);
  old.other = std::move(other);
  old.tangential_displacement = std::move(tangential_displacement);
  old.rolling_spring = std::move(rolling_spring);
  old.rolling_twist = std::move(rolling_twist);
  clear();
  return old;
}

void ContactList::prepare(const ContactEffects& effects) {
  const std::size_t n = size();
  tangential_displacement.assign(effects.tangential ? n : 0, Vec3::Zero());
  rolling_spring.assign(effects.epsd_rolling ? n : 0, Vec3::Zero());
  rolling_torque.assign(effects.epsd_rolling ? n : 0, Vec3::Zero());
  rolling_twist.assign(effects.rolling_torsion ? n : 0, 0.0);
  normal_force.assign(n, Vec3::Zero());
  tangential_force.assign(n, Vec3::Zero());
  tangential_moment.assign(n, Vec3::Zero());
  overlap.assign(n, 0.0);
  rolling_resistance.assign(n, 0.0);
}

void ContactList::index_by_particle(std::size_t particle_count) {
  by_particle.assign(particle_count + 1, 0);
  for (std::uint32_t p : particle) ++by_particle[p + 1];
  for (std::size_t p = 0; p < particle_count; ++p) by_particle[p + 1] += by_particle[p];
}

void ContactList::index_by_other(std::size_t particle_count) {
  by_other.assign(particle_count + 1, 0);
  for (std::uint32_t q : other) ++by_other[q + 1];
  for (std::size_t p = 0; p < particle_count; ++p) by_other[p + 1] += by_other[p];
  by_other_entries.resize(other.size());
  std::vector<std::uint32_t> fill(by_other.begin(), by_other.end() - 1);
  for (std::uint32_t c = 0; c < other.size(); ++c) by_other_entries[fill[other[c]]++] = c;
}

}  // namespace sandpile
