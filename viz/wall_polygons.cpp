#include "viz/wall_polygons.hpp"

#include <cmath>
#include <numbers>

namespace sandpile {
namespace {

// Two unit vectors completing the unit `axis` to a right-handed frame.
void frame_around(const Vec3& axis, Vec3& u, Vec3& v) {
  const Vec3 helper = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  u = axis.cross(helper).normalized();
  v = axis.cross(u);
}

std::vector<Vec3> circle(const Vec3& centre, const Vec3& axis, double radius, int segments) {
  Vec3 u, v;
  frame_around(axis, u, v);
  std::vector<Vec3> points;
  for (int k = 0; k < segments; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / segments;
    points.push_back(centre + radius * (std::cos(angle) * u + std::sin(angle) * v));
  }
  return points;
}

}  // namespace

std::vector<WallPolygon> wall_polygons(const std::vector<Wall>& scene_walls, double time, const Vec3& centre,
                                       double plane_size, int segments) {
  const std::vector<Wall> walls = walls_at(scene_walls, time);
  std::vector<WallPolygon> out;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const Wall& wall = walls[w];
    if (!is_active(wall, time)) continue;  // a removed gate is absent after its time
    switch (wall.shape) {
      case WallShape::rectangle: {
        const Vec3 c = wall.point, a = wall.edge_a, b = wall.edge_b;
        out.push_back({w, {c, c + a, c + a + b, c + b}});
        break;
      }
      case WallShape::plane: {
        Vec3 u, v;
        frame_around(wall.normal, u, v);
        const Vec3 foot = centre - (centre - wall.point).dot(wall.normal) * wall.normal;
        const Vec3 a = plane_size * u, b = plane_size * v, c = foot - 0.5 * (a + b);
        out.push_back({w, {c, c + a, c + a + b, c + b}});
        break;
      }
      case WallShape::disc: out.push_back({w, circle(wall.point, wall.normal, wall.radius, segments)}); break;
      case WallShape::cylinder: {
        const std::vector<Vec3> base = circle(wall.point, wall.normal, wall.radius, segments);
        const Vec3 along = wall.length * wall.normal;
        for (int k = 0; k < segments; ++k) {
          const Vec3& p = base[k];
          const Vec3& q = base[(k + 1) % segments];
          out.push_back({w, {p, q, q + along, p + along}});
        }
        break;
      }
    }
  }
  return out;
}

}  // namespace sandpile
