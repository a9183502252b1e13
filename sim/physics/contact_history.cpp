#include "sim/physics/contact_history.hpp"

#include <algorithm>
#include <cstdint>

#include "sim/physics/parallel.hpp"

namespace sandpile {
namespace {

std::uint64_t key(std::uint32_t high, std::uint32_t low) {
  return (std::uint64_t(high) << 32) | std::uint64_t(low);
}

}  // namespace

SavedHistory SavedHistory::of_pairs(const ContactList& contacts, const ParticleArrays& particles) {
  SavedHistory saved;
  for (std::size_t c = 0; c < contacts.tangential_displacement.size(); ++c) {
    const Vec3& d = contacts.tangential_displacement[c];
    if (d.isZero(0.0)) continue;
    const std::uint32_t a = particles.id[contacts.particle[c]];
    const std::uint32_t b = particles.id[contacts.other[c]];
    saved.entries_.emplace_back(key(std::min(a, b), std::max(a, b)), a < b ? d : Vec3(-d));
  }
  saved.sort();
  return saved;
}

SavedHistory SavedHistory::of_walls(const ContactList& contacts, const ParticleArrays& particles) {
  SavedHistory saved;
  for (std::size_t c = 0; c < contacts.tangential_displacement.size(); ++c) {
    const Vec3& d = contacts.tangential_displacement[c];
    if (d.isZero(0.0)) continue;
    saved.entries_.emplace_back(key(particles.id[contacts.particle[c]], contacts.other[c]), d);
  }
  saved.sort();
  return saved;
}

void SavedHistory::restore_pairs(ContactList& contacts, const ParticleArrays& particles) const {
  if (entries_.empty() || contacts.tangential_displacement.empty()) return;
  const std::int64_t n = std::int64_t(contacts.size());
#pragma omp parallel for schedule(static) if (n >= kMinParallelLoop)
  for (std::int64_t c = 0; c < n; ++c) {
    const std::uint32_t a = particles.id[contacts.particle[c]];
    const std::uint32_t b = particles.id[contacts.other[c]];
    if (const Vec3* d = find(key(std::min(a, b), std::max(a, b)))) {
      contacts.tangential_displacement[c] = a < b ? *d : Vec3(-*d);
    }
  }
}

void SavedHistory::restore_walls(ContactList& contacts, const ParticleArrays& particles) const {
  if (entries_.empty() || contacts.tangential_displacement.empty()) return;
  const std::int64_t n = std::int64_t(contacts.size());
#pragma omp parallel for schedule(static) if (n >= kMinParallelLoop)
  for (std::int64_t c = 0; c < n; ++c) {
    if (const Vec3* d = find(key(particles.id[contacts.particle[c]], contacts.other[c]))) {
      contacts.tangential_displacement[c] = *d;
    }
  }
}

const Vec3* SavedHistory::find(std::uint64_t k) const {
  auto it = std::lower_bound(entries_.begin(), entries_.end(), k,
                             [](const auto& e, std::uint64_t value) { return e.first < value; });
  return it != entries_.end() && it->first == k ? &it->second : nullptr;
}

void SavedHistory::sort() {
  std::sort(entries_.begin(), entries_.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
}

}  // namespace sandpile
