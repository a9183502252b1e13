#include "sim/scene/random_fill.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <unordered_map>

#include "sim/scene/scene_error.hpp"
#include "sim/scene/hashed_cells.hpp"
#include "sim/scene/unit_uniform.hpp"

namespace sandpile {
namespace {

// Random sequential addition stalls near a solid fraction of 0.38; past this the fill is refused
// at once instead of after millions of failed tries.
constexpr double kMaxFillFraction = 0.30;
constexpr std::uint64_t kTriesPerSphere = 20000;

class OccupancyGrid {
 public:
  explicit OccupancyGrid(double cell) : cell_(cell) {}
  void add(const Vec3& x, double r) {
    centres_.push_back(x);
    radii_.push_back(r);
    cells_[key(cell_of(x))].push_back(centres_.size() - 1);
  }
  bool overlaps(const Vec3& x, double r) const {
    const auto c = cell_of(x);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          auto it = cells_.find(key({c[0] + dx, c[1] + dy, c[2] + dz}));
          if (it == cells_.end()) continue;
          for (std::size_t k : it->second) {
            const double reach = r + radii_[k];
            if ((centres_[k] - x).squaredNorm() < reach * reach) return true;
          }
        }
    return false;
  }

 private:
  std::array<std::int64_t, 3> cell_of(const Vec3& x) const { return hashed_cells::cell_of(x, cell_); }
  static std::uint64_t key(const std::array<std::int64_t, 3>& c) { return hashed_cells::key(c); }
  double cell_;
  std::vector<Vec3> centres_;
  std::vector<double> radii_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

}  // namespace

std::vector<ParticleSpec> initial_particles(const Scene& scene) {
  if (scene.particles_from) {
    throw SceneError(scene.source_path + ": [particles] from = \"" + scene.particles_from->path +
                     "\" has not been read (load_imported_particles() reads it)");
  }
  std::vector<ParticleSpec> out = scene.particles;
  if (!scene.fill || scene.fill->count == 0) return out;
  const RandomFill& fill = *scene.fill;
  const double r = 0.5 * fill.diameter;
  const Vec3 extent = fill.region_max - fill.region_min;
  std::ostringstream where;
  where << scene.source_path << ": [particles] count = " << fill.count << " spheres of diameter "
        << fill.diameter << " m: ";
  if ((extent.array() < 0.0).any()) {
    where << "the fill region is smaller than one sphere";
    throw SceneError(where.str());
  }
  // The centres' region plus one radius around it is the volume the spheres occupy.
  const double volume = (extent.array() + fill.diameter).prod();
  const double sphere_volume = std::numbers::pi * fill.diameter * fill.diameter * fill.diameter / 6.0;
  const double fraction = double(fill.count) * sphere_volume / volume;
  if (fraction > kMaxFillFraction) {
    where << "they would fill " << fraction << " of the fill region, but random placement without "
          << "overlap is limited to " << kMaxFillFraction << " (at most "
          << std::size_t(kMaxFillFraction * volume / sphere_volume)
          << " spheres); lower the count or enlarge the container";
    throw SceneError(where.str());
  }

  OccupancyGrid grid(fill.diameter);
  for (const ParticleSpec& p : scene.particles) grid.add(p.position, 0.5 * p.diameter);
  std::mt19937_64 engine(scene.seed);
  for (std::size_t placed = 0; placed < fill.count; ++placed) {
    bool done = false;
    for (std::uint64_t tries = 0; tries < kTriesPerSphere && !done; ++tries) {
      const Vec3 x(fill.region_min.x() + unit_uniform(engine) * extent.x(),
                   fill.region_min.y() + unit_uniform(engine) * extent.y(),
                   fill.region_min.z() + unit_uniform(engine) * extent.z());
      if (grid.overlaps(x, r)) continue;
      grid.add(x, r);
      out.push_back(ParticleSpec{x, Vec3::Zero(), Vec3::Zero(), fill.diameter});
      done = true;
    }
    if (!done) {
      where << "only " << placed << " could be placed without overlap; lower the count or enlarge "
            << "the container";
      throw SceneError(where.str());
    }
  }
  return out;
}

}  // namespace sandpile
