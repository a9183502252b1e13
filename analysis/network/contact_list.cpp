#include "analysis/network/contact_list.hpp"

#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace sandpile {

ContactList build_contact_list(const Frame& frame, const NetworkRegion& region) {
  ContactList list;
  list.source = frame.source;
  list.step = frame.step;
  list.time = frame.time;
  std::unordered_map<std::int64_t, std::size_t> frame_row;
  for (std::size_t r = 0; r < frame.size(); ++r) frame_row.emplace(frame.id[r], r);

  // The region's particles first, so index < region_particles says "inside".
  std::unordered_map<std::int64_t, std::size_t> index;
  for (std::size_t r = 0; r < frame.size(); ++r) {
    if (!region.contains(frame.position[r])) continue;
    index.emplace(frame.id[r], list.particles.size());
    list.particles.push_back({frame.id[r], frame.position[r], frame.radius[r], true});
  }
  list.region_particles = list.particles.size();
  auto index_of = [&](std::int64_t id) -> std::optional<std::size_t> {
    if (const auto found = index.find(id); found != index.end()) return found->second;
    const auto row = frame_row.find(id);
    if (row == frame_row.end()) return std::nullopt;
    index.emplace(id, list.particles.size());
    list.particles.push_back({id, frame.position[row->second], frame.radius[row->second], false});
    return list.particles.size() - 1;
  };
  auto inside = [&](std::int64_t id) {
    const auto found = index.find(id);
    return found != index.end() && found->second < list.region_particles;
  };

  for (const FrameContact& c : frame.contacts) {
    if (c.with_wall) {
      if (!inside(c.a)) continue;
      const std::size_t i = index.at(c.a);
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
    list.pairs.push_back(p);
  }
  return list;
}

std::size_t crossing_pairs(const ContactList& list) {
  std::size_t n = 0;
  for (const PairContact& p : list.pairs) {
    n += (p.i < list.region_particles) != (p.j < list.region_particles);
  }
  return n;
}

}  // namespace sandpile
