#include "sim/physics/contact_history.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>

#include "sim/physics/parallel.hpp"

namespace sandpile {
namespace {

std::uint64_t key(std::uint32_t high, std::uint32_t low) {
  return (std::uint64_t(high) << 32) | std::uint64_t(low);
}

// The contact's key, and whether its stored orientation is the reverse of (particle, other).
std::pair<std::uint64_t, bool> key_of(const ContactList& contacts, const ParticleArrays& particles,
                                      std::size_t c, bool pairs) {
  const std::uint32_t a = particles.id[contacts.particle[c]];
  if (!pairs) return {key(a, contacts.other[c]), false};
  const std::uint32_t b = particles.id[contacts.other[c]];
  return {key(std::min(a, b), std::max(a, b)), b < a};
}

}  // namespace

SavedHistory SavedHistory::of_pairs(const ContactList& contacts, const ParticleArrays& particles) {
  return of(contacts, particles, true);
}
SavedHistory SavedHistory::of_walls(const ContactList& contacts, const ParticleArrays& particles) {
  return of(contacts, particles, false);
}
void SavedHistory::restore_pairs(ContactList& contacts, const ParticleArrays& particles) const {
  restore(contacts, particles, true);
}
void SavedHistory::restore_walls(ContactList& contacts, const ParticleArrays& particles) const {
  restore(contacts, particles, false);
}

SavedHistory SavedHistory::of(const ContactList& contacts, const ParticleArrays& particles, bool pairs) {
  SavedHistory saved;
  const bool tangential = !contacts.tangential_displacement.empty(), rolling = !contacts.rolling_spring.empty();
  const bool twisting = !contacts.rolling_twist.empty();
  if (!tangential && !rolling) return saved;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const Vec3 d = tangential ? contacts.tangential_displacement[c] : Vec3::Zero();
    const Vec3 m = rolling ? contacts.rolling_spring[c] : Vec3::Zero();
    const double t = twisting ? contacts.rolling_twist[c] : 0.0;
    if (d.isZero(0.0) && m.isZero(0.0) && t == 0.0) continue;
    const auto [k, reversed] = key_of(contacts, particles, c, pairs);
    saved.entries_.push_back({k, reversed ? Vec3(-d) : d, reversed ? Vec3(-m) : m, t});
  }
  std::sort(saved.entries_.begin(), saved.entries_.end(),
            [](const Entry& x, const Entry& y) { return x.key < y.key; });
  if (!saved.entries_.empty()) {
    const std::size_t highs = std::size_t(saved.entries_.back().key >> 32) + 1;
    saved.first_of_high_.assign(highs + 1, 0);
    for (const Entry& e : saved.entries_) ++saved.first_of_high_[(e.key >> 32) + 1];
    for (std::size_t h = 0; h < highs; ++h) saved.first_of_high_[h + 1] += saved.first_of_high_[h];
  }
  return saved;
}

void SavedHistory::restore(ContactList& contacts, const ParticleArrays& particles, bool pairs) const {
  const bool tangential = !contacts.tangential_displacement.empty(), rolling = !contacts.rolling_spring.empty();
  if (entries_.empty() || (!tangential && !rolling)) return;
  const std::int64_t n = std::int64_t(contacts.size());
#pragma omp parallel for schedule(static) if (n >= kMinParallelLoop)
  for (std::int64_t c = 0; c < n; ++c) {
    const auto [k, reversed] = key_of(contacts, particles, std::size_t(c), pairs);
    if (const Entry* e = find(k)) {
      if (tangential) contacts.tangential_displacement[c] = reversed ? Vec3(-e->tangential) : e->tangential;
      if (rolling) contacts.rolling_spring[c] = reversed ? Vec3(-e->rolling) : e->rolling;
      if (!contacts.rolling_twist.empty()) contacts.rolling_twist[c] = e->twist;
    }
  }
}

const SavedHistory::Entry* SavedHistory::find(std::uint64_t k) const {
  const std::uint64_t high = k >> 32;
  if (high + 1 >= first_of_high_.size()) return nullptr;
  for (std::uint32_t e = first_of_high_[high]; e < first_of_high_[high + 1]; ++e) {
    if (entries_[e].key == k) return &entries_[e];
  }
  return nullptr;
}

}  // namespace sandpile
