#include "sim/scene/wall_reader.hpp"

#include <cmath>
#include <string>

namespace sandpile {

void read_wall(TableReader t, std::size_t index, Scene& scene) {
  const std::string type = t.string("type", "\"plane\" or \"rectangle\"");
  const std::string name = t.has("name") ? t.string("name", "a string") : "wall " + std::to_string(index);
  Wall wall;
  if (type == "plane") {
    wall = Wall::plane(name, t.vector("point", "m"), t.unit_vector("normal"));
  } else if (type == "rectangle") {
    const Vec3 corner = t.vector("corner", "m");
    const Vec3 a = t.vector("edge_a", "m"), b = t.vector("edge_b", "m");
    if (a.cross(b).norm() <= 1e-12 * a.norm() * b.norm() || a.norm() == 0.0 || b.norm() == 0.0) {
      t.fail("edge_b", "an edge not parallel to edge_a, both non-zero");
    }
    if (std::abs(a.normalized().dot(b.normalized())) > 1e-9) {
      t.fail("edge_b", "an edge perpendicular to edge_a (the plate is a rectangle)");
    }
    wall = Wall::rectangle(name, corner, a, b);
  } else {
    t.fail("type", "\"plane\" or \"rectangle\"");
  }
  if (t.has("remove_at")) wall.removed_at = t.non_negative("remove_at", "s");
  t.finish();
  scene.walls.push_back(wall);
}

}  // namespace sandpile
