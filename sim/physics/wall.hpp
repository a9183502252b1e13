#pragma once
// Walls: infinite planes (half-spaces: a sphere behind the plane is still pushed back out, so
// nothing leaks through) and finite rectangles (plates) whose faces, edges and corners are all
// contact points. Any wall can be removed at a given time (the outlet gates). docs/MODEL.md.
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "sim/physics/vector.hpp"

namespace sandpile {

enum class WallShape { plane, rectangle };

struct Wall {
  std::string name;
  WallShape shape = WallShape::plane;
  Vec3 point = Vec3::Zero();   // plane: a point on it; rectangle: one corner
  Vec3 normal = Vec3::UnitZ(); // unit. Plane: towards the particles' side. Rectangle: edge_a x edge_b
  Vec3 edge_a = Vec3::Zero();  // rectangle: the two edges leaving the corner
  Vec3 edge_b = Vec3::Zero();
  double removed_at = std::numeric_limits<double>::infinity();
  // Derived from edge_a and edge_b once, so the contact loop does not take square roots of them.
  Vec3 axis_a = Vec3::Zero(), axis_b = Vec3::Zero();
  double length_a = 0.0, length_b = 0.0;

  // A rectangle edge that meets a coplanar rectangle (plate and closed gate) is not a real edge
  // while that neighbour exists: the neighbour's face carries the contact. Indexed
  // {a = 0, a = |edge_a|, b = 0, b = |edge_b|}; kept current by update_edge_cover().
  std::array<int, 4> coplanar_neighbour{-1, -1, -1, -1};
  std::array<bool, 4> edge_covered{false, false, false, false};

  static Wall plane(std::string name, const Vec3& point, const Vec3& normal);
  static Wall rectangle(std::string name, const Vec3& corner, const Vec3& edge_a, const Vec3& edge_b);
};

struct WallTouch {
  double distance;  // from the sphere centre to the closest wall point
  Vec3 normal;      // unit, from the sphere centre towards the wall
  Vec3 point;       // the closest wall point
};

// The closest point of the wall to a sphere centre, or nothing where the contact belongs to a
// coplanar neighbour (unless respect_edge_cover is false). For a plane, distance is signed
// (negative behind it).
std::optional<WallTouch> closest_point(const Wall& wall, const Vec3& centre,
                                       bool respect_edge_cover = true);

// Finds the coplanar rectangles that share an edge (done once per scene).
void link_coplanar_rectangles(std::vector<Wall>& walls);
// Marks an edge covered while its neighbour has not been removed at `time`.
void update_edge_cover(std::vector<Wall>& walls, double time);
inline bool is_active(const Wall& wall, double time) { return time < wall.removed_at; }

}  // namespace sandpile
