#include "sim/scene/random_fill.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <numbers>
#include <random>
#include <sstream>

#include "sim/scene/scene_error.hpp"
#include "sim/scene/occupancy_grid.hpp"
#include "sim/scene/size_distribution.hpp"
#include "sim/scene/unit_uniform.hpp"

namespace sandpile {
namespace {

// Random sequential addition stalls near a solid fraction of 0.38; past this the fill is refused
// at once instead of after millions of failed tries.
constexpr double kMaxFillFraction = 0.30;
constexpr std::uint64_t kTriesPerSphere = 20000;

// The fill's diameters in the order drawn, which is the order of their ids: one uniform number
// each from the scene's engine, before any position is drawn. A one-size fill draws none, so its
// positions are those it always had.
std::vector<double> fill_diameters(const RandomFill& fill, std::mt19937_64& engine) {
  if (!fill.size_distribution) return std::vector<double>(fill.count, fill.diameter);
  const NumberSizeLaw law(*fill.size_distribution);
  std::vector<double> diameters(fill.count);
  for (double& d : diameters) d = law.quantile(unit_uniform(engine));
  return diameters;
}

double sphere_volume(double d) { return std::numbers::pi * d * d * d / 6.0; }

}  // namespace

std::vector<ParticleSpec> initial_particles(const Scene& scene) {
  if (scene.particles_from) {
    throw SceneError(scene.source_path + ": [particles] from = \"" + scene.particles_from->path +
                     "\" has not been read (load_imported_particles() reads it)");
  }
  std::vector<ParticleSpec> out = scene.particles;
  if (!scene.fill || scene.fill->count == 0) return out;
  const RandomFill& fill = *scene.fill;
  const Vec3 extent = fill.region_max - fill.region_min;
  std::ostringstream where;
  where << scene.source_path << ": [particles] count = " << fill.count;
  if (fill.size_distribution) {
    const SizeRange range = truncation(*fill.size_distribution);
    where << " spheres of the size_distribution (d50 = " << fill.diameter << " m, " << range.min << " to "
          << range.max << " m): ";
  } else {
    where << " spheres of diameter " << fill.diameter << " m: ";
  }
  if ((extent.array() < 0.0).any()) {
    where << "the fill region is smaller than one sphere";
    throw SceneError(where.str());
  }
  std::mt19937_64 engine(scene.seed);
  const std::vector<double> diameters = fill_diameters(fill, engine);
  // The centres' region plus one radius of the scene's d around it is the volume the spheres
  // occupy; what they fill of it is the sum of the drawn spheres' volumes.
  double volume = (extent.array() + fill.diameter).prod();
  if (fill.within_cylinder) {
    // The box bounds the tube: the volume is the tube's, pi (R + d/2)^2 times its length.
    const double around = fill.within_cylinder->radius + 0.5 * fill.diameter;
    volume = std::numbers::pi * around * around * (std::abs(extent.dot(fill.within_cylinder->axis)) + fill.diameter);
  }
  double filled = 0.0, largest = 0.0;
  for (double d : diameters) filled += sphere_volume(d), largest = std::max(largest, d);
  const double fraction = filled / volume;
  if (fraction > kMaxFillFraction) {
    where << "they would fill " << fraction << " of the fill region, but random placement without "
          << "overlap is limited to " << kMaxFillFraction << " (at most "
          << std::size_t(kMaxFillFraction * volume / (filled / double(fill.count)))
          << " spheres of their mean volume); lower the count or enlarge the container";
    throw SceneError(where.str());
  }

  // Cells of the largest diameter present: two spheres can then touch only across neighbouring cells.
  for (const ParticleSpec& p : scene.particles) largest = std::max(largest, p.diameter);
  OccupancyGrid grid(largest);
  for (const ParticleSpec& p : scene.particles) grid.add(p.position, 0.5 * p.diameter);
  // Largest first: random sequential addition packs the small spheres into the gaps the large
  // ones leave, where the large ones would find no room among the small. Equal sizes keep their
  // drawn order, so a one-size fill is placed as it always was.
  std::vector<std::size_t> order(diameters.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return diameters[a] > diameters[b]; });
  std::vector<Vec3> centres(diameters.size());
  for (std::size_t placed = 0; placed < order.size(); ++placed) {
    const std::size_t k = order[placed];
    const double r = 0.5 * diameters[k];
    // The same clearance from every side as a sphere of the scene's d.
    const double narrower = r - 0.5 * fill.diameter;
    const Vec3 lo = fill.region_min.array() + narrower;
    const Vec3 span = extent.array() - 2.0 * narrower;
    if ((span.array() < 0.0).any()) {
      where << "a sphere of diameter " << diameters[k] << " m does not fit in the fill region";
      throw SceneError(where.str());
    }
    bool done = false;
    for (std::uint64_t tries = 0; tries < kTriesPerSphere && !done; ++tries) {
      const Vec3 x(lo.x() + unit_uniform(engine) * span.x(), lo.y() + unit_uniform(engine) * span.y(),
                   lo.z() + unit_uniform(engine) * span.z());
      if (fill.within_cylinder && !fill.within_cylinder->holds(x, narrower)) continue;
      if (grid.overlaps(x, r)) continue;
      grid.add(x, r);
      centres[k] = x;
      done = true;
    }
    if (!done) {
      where << "only " << placed << " could be placed without overlap" << (fill.size_distribution ? " (largest first)" : "")
            << "; lower the count or enlarge the container";
      throw SceneError(where.str());
    }
  }
  for (std::size_t k = 0; k < diameters.size(); ++k) {
    out.push_back(ParticleSpec{centres[k], Vec3::Zero(), Vec3::Zero(), diameters[k]});
  }
  return out;
}

}  // namespace sandpile
