#include "analysis/network/coordination.hpp"

#include <vector>

namespace sandpile {

Coordination coordination(const NetworkContactList& list) {
  Coordination out;
  out.particles = list.region_particles;
  out.pair_contacts = list.pairs.size();
  out.crossing_contacts = crossing_pairs(list);
  out.wall_contacts = list.walls.size();
  if (out.particles == 0) return out;
  // Each inside contact counts for both its particles, a crossing one for its inside particle.
  const double ends = 2.0 * double(out.pair_contacts - out.crossing_contacts) + double(out.crossing_contacts);
  out.coordination_number = ends / double(out.particles);
  out.wall_contacts_per_particle = double(out.wall_contacts) / double(out.particles);
  return out;
}

MechanicalCoordination mechanical_coordination(const NetworkContactList& list, double force_threshold, int min_contacts) {
  MechanicalCoordination out;
  out.min_contacts = min_contacts;
  out.force_threshold = force_threshold;
  const std::size_t n = list.particles.size();
  out.rattler.assign(n, false);
  auto bearing = [&](const Vec3& normal_force) { return normal_force.norm() > force_threshold; };

  std::vector<int> count(n, 0);
  std::vector<std::vector<std::size_t>> partners(n);
  for (const PairContact& p : list.pairs) {
    if (!bearing(p.normal_force)) continue;
    ++count[p.i];
    ++count[p.j];
    partners[p.i].push_back(p.j);
    partners[p.j].push_back(p.i);
  }
  for (const WallContact& w : list.walls) count[w.i] += bearing(w.normal_force);

  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < list.region_particles; ++i) {
    if (count[i] < min_contacts) pending.push_back(i);
  }
  while (!pending.empty()) {
    const std::size_t i = pending.back();
    pending.pop_back();
    if (out.rattler[i]) continue;
    out.rattler[i] = true;
    ++out.rattlers;
    for (const std::size_t k : partners[i]) {
      if (out.rattler[k]) continue;
      if (--count[k] < min_contacts && k < list.region_particles) pending.push_back(k);
    }
  }

  const std::size_t particles = list.region_particles;
  if (particles == 0) return out;
  out.rattler_fraction = double(out.rattlers) / double(particles);
  double ends = 0.0;  // force-bearing pair contacts of the remaining region particles
  for (const PairContact& p : list.pairs) {
    if (!bearing(p.normal_force) || out.rattler[p.i] || out.rattler[p.j]) continue;
    ends += double(p.i < particles) + double(p.j < particles);
  }
  const std::size_t remaining = particles - out.rattlers;
  if (remaining > 0) out.mechanical_coordination_number = ends / double(remaining);
  return out;
}

int default_rattler_min_contacts(const NetworkContactList& list, const std::optional<double>& sliding_friction) {
  if (sliding_friction) return *sliding_friction > 0.0 ? 2 : 4;
  for (const PairContact& c : list.pairs) {
    if (c.tangential_force.squaredNorm() > 0.0) return 2;
  }
  return 4;
}

}  // namespace sandpile
