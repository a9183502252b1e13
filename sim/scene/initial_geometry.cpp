#include "sim/scene/initial_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <unordered_map>

#include "sim/scene/scene_error.hpp"
#include "sim/scene/hashed_cells.hpp"

namespace sandpile {
namespace {

struct Overlap {
  std::size_t sphere;
  std::size_t other;  // sphere index, or wall index when wall is true
  bool wall;
  double depth;       // m
  double fraction;    // of the smaller radius
  bool behind;        // the centre is behind a plane wall
};

// Spheres in cells of the largest diameter: only neighbouring cells can overlap.
class SphereGrid {
 public:
  SphereGrid(const std::vector<ParticleSpec>& spheres, double cell) : cell_(cell) {
    for (std::size_t k = 0; k < spheres.size(); ++k) cells_[key(cell_of(spheres[k].position))].push_back(k);
  }
  template <class Visit>
  void neighbours(const Vec3& x, Visit visit) const {
    const auto c = cell_of(x);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto it = cells_.find(key({c[0] + dx, c[1] + dy, c[2] + dz}));
          if (it != cells_.end()) for (std::size_t k : it->second) visit(k);
        }
  }

 private:
  std::array<std::int64_t, 3> cell_of(const Vec3& x) const { return hashed_cells::cell_of(x, cell_); }
  static std::uint64_t key(const std::array<std::int64_t, 3>& c) { return hashed_cells::key(c); }
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

// Every overlap deeper than `threshold` (a fraction of the smaller radius), pairs once each.
std::vector<Overlap> find_overlaps(const Scene& scene, const std::vector<ParticleSpec>& spheres,
                                   double threshold) {
  std::vector<Overlap> found;
  double largest = 0.0;
  for (const ParticleSpec& p : spheres) largest = std::max(largest, p.diameter);
  const SphereGrid grid(spheres, largest);
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const double ri = 0.5 * spheres[i].diameter;
    grid.neighbours(spheres[i].position, [&](std::size_t j) {
      if (j <= i) return;
      const double rj = 0.5 * spheres[j].diameter;
      const double depth = ri + rj - (spheres[j].position - spheres[i].position).norm();
      const double fraction = depth / std::min(ri, rj);
      if (fraction > threshold) found.push_back({i, j, false, depth, fraction, false});
    });
    for (std::size_t w = 0; w < scene.walls.size(); ++w) {
      if (!is_active(scene.walls[w], 0.0)) continue;
      const auto touch = closest_point(scene.walls[w], spheres[i].position, false);
      const double depth = ri - touch->distance;
      if (depth / ri > threshold) found.push_back({i, w, true, depth, depth / ri, touch->distance < 0.0});
    }
  }
  return found;
}

// "sphere 3 ([particles.list.3])": listed spheres come first and keep their table's index.
std::string name_of(const Scene& scene, std::size_t k) {
  std::ostringstream s;
  s << "sphere " << k;
  if (k < scene.particles.size()) s << " ([particles.list." << k << "])";
  else s << " (random fill)";
  return s.str();
}

[[noreturn]] void refuse(const Scene& scene, const std::vector<Overlap>& overlaps, const std::string& why) {
  std::ostringstream s;
  s.precision(4);
  s << scene.source_path << ": " << overlaps.size() << " starting overlap" << (overlaps.size() > 1 ? "s" : "")
    << " beyond the tolerated " << scene.start.tolerated_overlap
    << " of the smaller radius ([start] tolerated_overlap):";
  const std::size_t shown = std::min<std::size_t>(overlaps.size(), 5);
  for (std::size_t k = 0; k < shown; ++k) {
    const Overlap& o = overlaps[k];
    s << "\n  " << name_of(scene, o.sphere);
    if (o.wall) s << (o.behind ? " has its centre behind wall '" : " overlaps wall '") << scene.walls[o.other].name << "'";
    else s << " and " << name_of(scene, o.other);
    s << ": overlap " << o.depth << " m (" << o.fraction << " x the smaller radius)";
  }
  if (overlaps.size() > shown) s << "\n  ... and " << overlaps.size() - shown << " more";
  s << "\n" << why;
  throw SceneError(s.str());
}

// Moves spheres apart along each overlap's normal (each of a pair by half the overlap, a sphere off
// a wall by the whole), sweep after sweep, until no overlap is above kSeparatedOverlap.
GeometryReport separate(const Scene& scene, std::vector<ParticleSpec>& spheres) {
  const std::vector<ParticleSpec> start = spheres;
  GeometryReport report;
  constexpr int kSweeps = 1000;
  for (int sweep = 0; sweep < kSweeps; ++sweep) {
    const std::vector<Overlap> overlaps = find_overlaps(scene, spheres, kSeparatedOverlap);
    if (overlaps.empty()) break;
    for (const Overlap& o : overlaps) {
      ParticleSpec& a = spheres[o.sphere];
      // A little past contact, so the sweep converges instead of creeping towards it.
      const double target = 0.5 * kSeparatedOverlap * 0.5 * a.diameter;
      if (o.wall) {
        const auto touch = closest_point(scene.walls[o.other], a.position, false);
        const double depth = 0.5 * a.diameter - touch->distance;
        if (depth > target) a.position -= (depth - target) * touch->normal;
        continue;
      }
      ParticleSpec& b = spheres[o.other];
      Vec3 delta = b.position - a.position;
      const double distance = delta.norm();
      // Coincident centres have no normal: part them along x.
      const Vec3 normal = distance > 0.0 ? Vec3(delta / distance) : Vec3::UnitX();
      const double depth = 0.5 * (a.diameter + b.diameter) - distance;
      if (depth <= target) continue;
      a.position -= 0.5 * (depth - target) * normal;
      b.position += 0.5 * (depth - target) * normal;
    }
  }
  const std::vector<Overlap> left = find_overlaps(scene, spheres, kSeparatedOverlap);
  if (!left.empty()) {
    refuse(scene, left, "[start] overlaps = \"separate\" could not part them within 1000 sweeps");
  }
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    const double move = (spheres[k].position - start[k].position).norm();
    if (move > 0.5 * spheres[k].diameter) {
      std::ostringstream s;
      s.precision(4);
      s << scene.source_path << ": [start] overlaps = \"separate\" would move " << name_of(scene, k)
        << " by " << move << " m, more than its radius " << 0.5 * spheres[k].diameter
        << " m (the bound of a gentle separation): place it where it belongs";
      throw SceneError(s.str());
    }
    if (move > 0.0) ++report.moved;
    report.largest_move = std::max(report.largest_move, move);
  }
  return report;
}

}  // namespace

GeometryReport check_initial_geometry(const Scene& scene, std::vector<ParticleSpec>& particles) {
  const std::vector<Overlap> overlaps = find_overlaps(scene, particles, scene.start.tolerated_overlap);
  if (overlaps.empty()) return {};
  if (!scene.start.separate_overlaps) {
    refuse(scene, overlaps,
           "move them apart, or set [start] overlaps = \"separate\" to push them apart before the run "
           "(positions only, each sphere by at most its radius)");
  }
  GeometryReport report = separate(scene, particles);
  for (const Overlap& o : find_overlaps(scene, particles, 0.0)) {
    report.largest_overlap = std::max(report.largest_overlap, o.depth);
  }
  return report;
}

}  // namespace sandpile
