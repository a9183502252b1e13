#pragma once
// Each wall as flat polygons for drawing: a rectangle as itself, a plane as a square patch around
// the scene's centre, a disc as a regular polygon, a cylinder as a ring of quads. Free of VTK, so
// the VTK file writer and the renderer share it.
#include <vector>

#include "sim/physics/vector.hpp"
#include "sim/physics/wall.hpp"

namespace sandpile {

struct WallPolygon {
  std::size_t wall;            // index into the walls given
  std::vector<Vec3> corners;   // in order round the polygon
};

// The walls present at `time`, where their motion has them then. Discs and cylinders are cut into
// `segments` around their axis.
std::vector<WallPolygon> wall_polygons(const std::vector<Wall>& walls, double time, const Vec3& centre,
                                       double plane_size, int segments = 48);

}  // namespace sandpile
