#include "sim/physics/contact_list.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>

#include "sim/physics/parallel.hpp"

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
  // Sized here, zeroed by the team in blocks (as the kernels will share the list out), so each
  // core's cache starts with the contacts it will evaluate.
  tangential_displacement.resize(effects.tangential ? n : 0);
  rolling_spring.resize(effects.epsd_rolling ? n : 0);
  rolling_torque.resize(effects.epsd_rolling ? n : 0);
  rolling_twist.resize(effects.rolling_torsion ? n : 0);
  normal_force.resize(n);
  tangential_force.resize(n);
  tangential_moment.resize(n);
  overlap.resize(n);
  rolling_resistance.resize(n);
  const std::int64_t rows = std::int64_t(n);
  const bool tangential = effects.tangential, rolling = effects.epsd_rolling, twisting = effects.rolling_torsion;
  parallel_for(rows, [&](std::int64_t c) {
    if (tangential) tangential_displacement[c].setZero();
    if (rolling) rolling_spring[c].setZero(), rolling_torque[c].setZero();
    if (twisting) rolling_twist[c] = 0.0;
    normal_force[c].setZero();
    tangential_force[c].setZero();
    tangential_moment[c].setZero();
    overlap[c] = 0.0;
    rolling_resistance[c] = 0.0;
  });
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
  reached_before.assign(particle_count + 1, 0);
  for (std::uint32_t c = 0; c < other.size(); ++c) {
    // Each row's candidates are contiguous, so row particle[c]'s reach counts from the next row.
    std::uint32_t& after = reached_before[particle[c] + 1];
    after = std::max(after, other[c] + 1);
  }
  for (std::size_t r = 0; r < particle_count; ++r) {
    reached_before[r + 1] = std::max(reached_before[r + 1], reached_before[r]);
  }
}

}  // namespace sandpile
