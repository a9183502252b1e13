#include "analysis/scene_plate.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace sandpile {

std::optional<PlateGeometry> plate_of_scene(const Scene& scene) {
  if (!scene.heap_region) return std::nullopt;
  PlateGeometry plate;
  plate.x_min = scene.heap_region->x_min;
  plate.x_max = scene.heap_region->x_max;
  plate.top = scene.heap_region->plate_top;
  // Front and rear: the innermost planes facing +y and -y.
  plate.y_min = -std::numeric_limits<double>::infinity();
  plate.y_max = std::numeric_limits<double>::infinity();
  for (const Wall& w : scene.walls) {
    if (w.shape != WallShape::plane || std::abs(std::abs(w.normal.y()) - 1.0) > 1e-12) continue;
    if (w.normal.y() > 0) plate.y_min = std::max(plate.y_min, w.point.y());
    else plate.y_max = std::min(plate.y_max, w.point.y());
  }
  return plate;
}

std::optional<HeapAxis> heap_axis_of_scene(const Scene& scene) {
  if (!scene.heap_base) return std::nullopt;
  const HeapBase& b = *scene.heap_base;
  return HeapAxis{b.x, b.y, b.top, b.radius};
}

double SceneDrum::averaged_from() const { return steady_from + 2.0 * std::numbers::pi / std::abs(axis.spin); }

std::optional<SceneDrum> drum_of_scene(const Scene& scene) {
  if (!scene.drum) return std::nullopt;
  return SceneDrum{DrumAxis{scene.drum->radius, scene.drum->spin}, scene.drum->steady_from};
}

}  // namespace sandpile
