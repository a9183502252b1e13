#pragma once
// Walls: infinite planes (half-spaces: a sphere behind the plane is still pushed back out, so
// nothing leaks through), finite rectangles (plates) and discs whose faces, edges and rims are all
// contact points, and finite cylinders (the lab's lifted cylinder, the drum). Any wall can be
// removed at a given time (the outlet gates) and moved by prescription (wall_motion.hpp).
// docs/MODEL.md.
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "sim/physics/vector.hpp"
#include "sim/physics/wall_motion.hpp"

namespace sandpile {

enum class WallShape { plane, rectangle, cylinder, disc };
// As scene files and snapshots spell them.
inline const char* wall_shape_name(WallShape shape) {
  switch (shape) {
    case WallShape::plane: return "plane";
    case WallShape::rectangle: return "rectangle";
    case WallShape::cylinder: return "cylinder";
    case WallShape::disc: return "disc";
  }
  return "?";
}

// Which side of a cylinder keeps spheres. inner and outer are leak-proof along the length, as a
// plane is: a sphere that got through is pushed back. both is a thin shell touched from either
// side, as a lab's lifted tube is by the spheres that spread out under its rim.
enum class CylinderSide { inner, outer, both };

struct Wall {
  std::string name;
  WallShape shape = WallShape::plane;
  // plane: a point on it; rectangle: one corner; disc: its centre; cylinder: the centre of the
  // circle that starts its length. Moves with the wall (rest_point is where it starts).
  Vec3 point = Vec3::Zero();
  // unit. Plane: towards the particles' side. Rectangle: edge_a x edge_b. Disc: its normal.
  // Cylinder: its axis, pointing along its length from `point`.
  Vec3 normal = Vec3::UnitZ();
  Vec3 edge_a = Vec3::Zero();  // rectangle: the two edges leaving the corner
  Vec3 edge_b = Vec3::Zero();
  double radius = 0.0;         // disc and cylinder
  double length = 0.0;         // cylinder
  CylinderSide side = CylinderSide::both;
  // A cylinder whose end is closed by a disc (the scene's bottom/top keys, cylinder_end_discs()):
  // beyond that end and within the radius the disc's face carries the contact; the rim stays the
  // cylinder's, and the disc is face_only, so every point near the closed end is one contact.
  bool closed_base = false, closed_top = false;
  // Discs: face_only leaves the rim to the cylinder it closes; one_sided keeps spheres on the
  // normal's side, leak-proof as a plane (the distance is signed), as a drum's ends must.
  bool face_only = false, one_sided = false;
  double removed_at = std::numeric_limits<double>::infinity();
  // Derived from edge_a and edge_b once, so the contact loop does not take square roots of them.
  Vec3 axis_a = Vec3::Zero(), axis_b = Vec3::Zero();
  double length_a = 0.0, length_b = 0.0;

  // Prescribed motion, and its state at the time the walls were last placed (place_walls).
  WallMotion motion;
  Vec3 rest_point = Vec3::Zero();
  Vec3 velocity_now = Vec3::Zero();  // of translation
  double spin_now = 0.0;             // rad/s about `normal` through `point`

  // A rectangle edge that meets a coplanar rectangle (plate and closed gate) is not a real edge
  // while that neighbour exists: the neighbour's face carries the contact. Indexed
  // {a = 0, a = |edge_a|, b = 0, b = |edge_b|}; kept current by update_edge_cover().
  std::array<int, 4> coplanar_neighbour{-1, -1, -1, -1};
  std::array<bool, 4> edge_covered{false, false, false, false};

  static Wall plane(std::string name, const Vec3& point, const Vec3& normal);
  static Wall rectangle(std::string name, const Vec3& corner, const Vec3& edge_a, const Vec3& edge_b);
  static Wall disc(std::string name, const Vec3& centre, const Vec3& normal, double radius);
  static Wall cylinder(std::string name, const Vec3& base_centre, const Vec3& axis, double radius,
                       double length, CylinderSide side);

  bool is_planar() const { return shape != WallShape::cylinder; }
  // The velocity of the wall's material at a point of its surface (zero for a still wall).
  Vec3 surface_velocity(const Vec3& at) const {
    return velocity_now + spin_now * normal.cross(at - point);
  }
};

struct WallTouch {
  double distance;  // from the sphere centre to the closest wall point
  Vec3 normal;      // unit, from the sphere centre towards the wall
  Vec3 point;       // the closest wall point
};

// The closest point of the wall to a sphere centre, or nothing where the contact belongs to a
// coplanar neighbour (unless respect_edge_cover is false). For a plane, and for a one-sided
// cylinder along its length, distance is signed (negative behind it).
std::optional<WallTouch> closest_point(const Wall& wall, const Vec3& centre,
                                       bool respect_edge_cover = true);

// Finds the coplanar rectangles that share an edge (done once per scene).
void link_coplanar_rectangles(std::vector<Wall>& walls);
// Marks an edge covered while its neighbour has not been removed at `time`.
void update_edge_cover(std::vector<Wall>& walls, double time);
inline bool is_active(const Wall& wall, double time) { return time < wall.removed_at; }

// The discs that close a cylinder's closed ends: face_only, moving, spinning and going with it,
// facing the side its `side` keeps (one-sided for inner and outer, two-sided for both).
std::vector<Wall> cylinder_end_discs(const Wall& cylinder);

// Puts every moving wall where its motion has it at `time`, with its velocity then. Still walls
// are left as they are.
void place_walls(std::vector<Wall>& walls, double time);
// A copy of the scene's walls placed at `time` (analysis and figures of a frame).
std::vector<Wall> walls_at(std::vector<Wall> walls, double time);

}  // namespace sandpile
