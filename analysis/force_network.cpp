#include "analysis/force_network.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "analysis/surface_profile.hpp"

namespace sandpile {

ForceNetwork force_network(const Frame& frame, const std::optional<PlateGeometry>& plate,
                           const std::optional<Slab>& slab) {
  std::unordered_map<std::int64_t, std::size_t> row;
  for (std::size_t i = 0; i < frame.size(); ++i) row.emplace(frame.id[i], i);
  ForceNetwork network;
  for (const FrameContact& c : frame.contacts) {
    const auto a = row.find(c.a);
    if (a == row.end()) continue;
    ForceStick s;
    s.a = c.a;
    s.b = c.b;
    s.to_wall = c.with_wall;
    s.from = frame.position[a->second];
    if (c.with_wall) {
      s.to = c.point;
    } else {
      const auto b = row.find(c.b);
      if (b == row.end()) continue;
      s.to = frame.position[b->second];
    }
    if (plate && !on_plate(*plate, s.from) && (c.with_wall || !on_plate(*plate, s.to))) continue;
    if (slab && !slab->contains(0.5 * (s.from + s.to))) continue;
    s.normal_force = c.normal_force.norm();
    s.tangential_force = c.tangential_force.norm();
    s.rolling_resistance = c.rolling_resistance;
    network.mean_normal_force += s.normal_force;
    network.max_normal_force = std::max(network.max_normal_force, s.normal_force);
    network.sticks.push_back(s);
  }
  if (!network.sticks.empty()) network.mean_normal_force /= double(network.sticks.size());
  return network;
}

}  // namespace sandpile
