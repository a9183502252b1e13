#pragma once
// The normal-force network of a frame: every contact as a stick from one centre to the other
// (or to the wall contact point), with its forces, optionally cut to a slab as in the paper's
// front view (Fig. 14) and side views of slabs of given depth (Fig. 15). Plain data, so the viz
// writers and the CLI take it as it is.
#include <optional>
#include <vector>

#include "analysis/frame.hpp"

namespace sandpile {

struct ForceStick {
  std::int64_t a = -1, b = -1;  // ids; b is the wall index when to_wall
  bool to_wall = false;
  Vec3 from = Vec3::Zero(), to = Vec3::Zero();
  double normal_force = 0.0;      // |F_n| (N)
  double tangential_force = 0.0;  // |F_t| (N)
  double rolling_resistance = 0.0;  // mu_r F_cn (N m)
};

// A slab |position[axis] - centre| <= depth / 2; a stick belongs to it when its midpoint does.
struct Slab {
  int axis = 0;  // 0 = x (side view), 1 = y (front view of a thickness slice), 2 = z
  double centre = 0.0, depth = 0.0;
  bool contains(const Vec3& x) const { return std::abs(x[axis] - centre) <= 0.5 * depth; }
};

struct ForceNetwork {
  std::vector<ForceStick> sticks;
  double mean_normal_force = 0.0;
  double max_normal_force = 0.0;
};

// Sticks of the frame's contacts (those touching the plate region only, when `plate` is given).
ForceNetwork force_network(const Frame& frame, const std::optional<PlateGeometry>& plate,
                           const std::optional<Slab>& slab);

}  // namespace sandpile
