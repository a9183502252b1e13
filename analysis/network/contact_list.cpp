#include "analysis/network/contact_list.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace sandpile {

namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

// Particle id -> frame row. Ids are nearly always compact (ours 0..N-1, LIGGGHTS/LAMMPS 1..N):
// then a table indexed by id - min, one load a lookup where a hash map takes several cache misses
// (at 1e6 spheres the map made building the list grow faster than N); else the map. The first
// row of a repeated id wins, as in the map.
class RowOfId {
 public:
  explicit RowOfId(const std::vector<std::int64_t>& ids) {
    if (ids.empty()) return;
    const auto [low, high] = std::minmax_element(ids.begin(), ids.end());
    const std::uint64_t span = std::uint64_t(*high) - std::uint64_t(*low) + 1;
    if (span <= 4 * std::uint64_t(ids.size()) + 64) {
      first_ = *low;
      table_.assign(std::size_t(span), kNone);
      for (std::size_t r = 0; r < ids.size(); ++r) {
        std::size_t& slot = table_[std::size_t(ids[r] - first_)];
        if (slot == kNone) slot = r;
      }
    } else {
      for (std::size_t r = 0; r < ids.size(); ++r) map_.emplace(ids[r], r);
    }
  }
  std::size_t operator()(std::int64_t id) const {
    if (!table_.empty()) {
      const std::uint64_t k = std::uint64_t(id) - std::uint64_t(first_);  // ids below first_ wrap past the end
      return k < table_.size() ? table_[std::size_t(k)] : kNone;
    }
    const auto found = map_.find(id);
    return found == map_.end() ? kNone : found->second;
  }

 private:
  std::int64_t first_ = 0;
  std::vector<std::size_t> table_;
  std::unordered_map<std::int64_t, std::size_t> map_;
};

}  // namespace

NetworkContactList build_contact_list(const Frame& frame, const NetworkRegion& region) {
  NetworkContactList list;
  list.source = frame.source;
  list.step = frame.step;
  list.time = frame.time;
  const RowOfId row_of(frame.id);
  // Each frame row's index in the list (kNone: not in it yet); the region's particles first, so
  // index < region_particles says "inside". A repeated id is its first row, as row_of says.
  std::vector<std::size_t> index(frame.size(), kNone);
  list.particles.reserve(frame.size());
  list.pairs.reserve(frame.contacts.size());
  for (std::size_t r = 0; r < frame.size(); ++r) {
    if (!region.contains(frame.position[r]) || row_of(frame.id[r]) != r) continue;
    index[r] = list.particles.size();
    list.particles.push_back({frame.id[r], frame.position[r], frame.radius[r], true});
  }
  list.region_particles = list.particles.size();
  auto index_of = [&](std::int64_t id) -> std::optional<std::size_t> {
    const std::size_t row = row_of(id);
    if (row == kNone) return std::nullopt;
    if (index[row] == kNone) {
      index[row] = list.particles.size();
      list.particles.push_back({id, frame.position[row], frame.radius[row], false});
    }
    return index[row];
  };
  auto inside = [&](std::int64_t id) {
    const std::size_t row = row_of(id);
    return row != kNone && index[row] < list.region_particles;
  };

  for (const FrameContact& c : frame.contacts) {
    if (c.with_wall) {
      if (!inside(c.a)) continue;
      const std::size_t i = index[row_of(c.a)];
      const Vec3 branch = c.point - list.particles[i].position;
      // A contact dump without point columns leaves the point at the origin: refuse what cannot
      // be on the sphere rather than take its branch as a lever arm.
      if (!(branch.norm() > 0.0 && branch.norm() <= 2.0 * list.particles[i].radius)) {
        throw std::invalid_argument(
            (frame.source.empty() ? std::string("frame") : frame.source) + ": the wall contact of particle " +
            std::to_string(c.a) + " has its contact point " + std::to_string(branch.norm()) +
            " m from the centre (radius " + std::to_string(list.particles[i].radius) +
            " m); wall contact dumps need the point (columns cpx cpy cpz, or x2 y2 z2)");
      }
      list.walls.push_back({i, c.b, branch, c.normal_force, c.tangential_force});
      continue;
    }
    if (!inside(c.a) && !inside(c.b)) continue;
    const auto i = index_of(c.a), j = index_of(c.b);
    if (!i || !j) continue;
    const NetworkParticle& pi = list.particles[*i];
    const NetworkParticle& pj = list.particles[*j];
    PairContact p;
    p.i = *i;
    p.j = *j;
    p.branch = pj.position - pi.position;
    const double length = p.branch.norm();
    if (!(length > 0.0)) {
      throw std::invalid_argument((frame.source.empty() ? std::string("frame") : frame.source) + ": particles " +
                                  std::to_string(c.a) + " and " + std::to_string(c.b) +
                                  " are in contact with coincident centres (no contact normal)");
    }
    const double overlap = pi.radius + pj.radius - length;
    p.branch_i = (pi.radius - 0.5 * overlap) / length * p.branch;
    p.normal_force = c.normal_force;
    p.tangential_force = c.tangential_force;
    p.rolling_torque = c.rolling_torque_a;
    p.rolling_torque_j = c.rolling_torque_b;
    list.pairs.push_back(p);
  }
  return list;
}

std::size_t crossing_pairs(const NetworkContactList& list) {
  std::size_t n = 0;
  for (const PairContact& p : list.pairs) {
    n += (p.i < list.region_particles) != (p.j < list.region_particles);
  }
  return n;
}

}  // namespace sandpile
