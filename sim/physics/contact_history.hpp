#pragma once
// Carries tangential history across neighbour-list rebuilds. Rows change at a rebuild (the
// particles are re-sorted), so contacts are matched by particle id: the pair (id_a, id_b) with
// d_t stored oriented from the lower id to the higher one, and (id, wall index) for walls.
#include <cstdint>
#include <utility>
#include <vector>

#include "sim/physics/contact_list.hpp"
#include "sim/physics/particles.hpp"

namespace sandpile {

class SavedHistory {
 public:
  // Takes the non-zero histories of `contacts`; rows refer to `particles` as they are now.
  static SavedHistory of_pairs(const ContactList& contacts, const ParticleArrays& particles);
  static SavedHistory of_walls(const ContactList& contacts, const ParticleArrays& particles);
  // Writes them into freshly built lists (after prepare(true)); unmatched contacts start at zero.
  void restore_pairs(ContactList& contacts, const ParticleArrays& particles) const;
  void restore_walls(ContactList& contacts, const ParticleArrays& particles) const;
  std::size_t size() const { return entries_.size(); }

 private:
  const Vec3* find(std::uint64_t key) const;
  void sort();
  std::vector<std::pair<std::uint64_t, Vec3>> entries_;
};

}  // namespace sandpile
