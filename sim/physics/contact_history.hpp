#pragma once
// Carries contact history across neighbour-list rebuilds: the tangential displacement d_t and,
// under the EPSD rolling model, the rolling spring torque M_k. Rows change at a rebuild (the
// particles are re-sorted), so contacts are matched by particle id: the pair (id_a, id_b) with
// both stored oriented from the lower id to the higher one (each flips sign when i and j swap),
// and (id, wall index) for walls. The EPSD twisting spring M_tw does not flip: the normal and
// the relative spin both change sign with the order, so their product does not.
#include <cstdint>
#include <vector>

#include "sim/physics/contact_list.hpp"
#include "sim/physics/particles.hpp"

namespace sandpile {

class SavedHistory {
 public:
  // Takes the non-zero histories of `contacts`; rows refer to `particles` as they are now.
  static SavedHistory of_pairs(const ContactList& contacts, const ParticleArrays& particles);
  static SavedHistory of_walls(const ContactList& contacts, const ParticleArrays& particles);
  // Writes them into freshly built lists (after prepare()); unmatched contacts start at zero.
  void restore_pairs(ContactList& contacts, const ParticleArrays& particles) const;
  void restore_walls(ContactList& contacts, const ParticleArrays& particles) const;
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    std::uint64_t key;
    Vec3 tangential, rolling;
    double twist;
  };
  static SavedHistory of(const ContactList& contacts, const ParticleArrays& particles, bool pairs);
  void restore(ContactList& contacts, const ParticleArrays& particles, bool pairs) const;
  const Entry* find(std::uint64_t key) const;
  std::vector<Entry> entries_;  // sorted by key
  // The entries whose key's high word (the lower particle id) is h are
  // entries_[first_of_high_[h] .. first_of_high_[h + 1]): a handful, scanned in place of a
  // binary search over all of them (the lookup runs for every candidate at every rebuild).
  std::vector<std::uint32_t> first_of_high_;
};

}  // namespace sandpile
