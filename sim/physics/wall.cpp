#include "sim/physics/wall.hpp"

#include <algorithm>
#include <cmath>

namespace sandpile {

Wall Wall::plane(std::string name, const Vec3& point, const Vec3& normal) {
  Wall w;
  w.name = std::move(name);
  w.shape = WallShape::plane;
  w.point = point;
  w.normal = normal.normalized();
  return w;
}

Wall Wall::rectangle(std::string name, const Vec3& corner, const Vec3& edge_a, const Vec3& edge_b) {
  Wall w;
  w.name = std::move(name);
  w.shape = WallShape::rectangle;
  w.point = corner;
  w.edge_a = edge_a;
  w.edge_b = edge_b;
  w.normal = edge_a.cross(edge_b).normalized();
  w.length_a = edge_a.norm();
  w.length_b = edge_b.norm();
  w.axis_a = edge_a / w.length_a;
  w.axis_b = edge_b / w.length_b;
  return w;
}

std::optional<WallTouch> closest_point(const Wall& wall, const Vec3& centre,
                                       bool respect_edge_cover) {
  if (wall.shape == WallShape::plane) {
    const double distance = (centre - wall.point).dot(wall.normal);
    return WallTouch{distance, -wall.normal, centre - distance * wall.normal};
  }
  const Vec3 offset = centre - wall.point;
  const double length_a = wall.length_a, length_b = wall.length_b;
  const Vec3& axis_a = wall.axis_a;
  const Vec3& axis_b = wall.axis_b;
  const double a = offset.dot(axis_a), b = offset.dot(axis_b);
  if (respect_edge_cover && ((a < 0.0 && wall.edge_covered[0]) || (a > length_a && wall.edge_covered[1]) ||
      (b < 0.0 && wall.edge_covered[2]) || (b > length_b && wall.edge_covered[3]))) {
    return std::nullopt;
  }
  const Vec3 point = wall.point + std::clamp(a, 0.0, length_a) * axis_a +
                     std::clamp(b, 0.0, length_b) * axis_b;
  const Vec3 to_wall = point - centre;
  const double distance = to_wall.norm();
  // A centre exactly on the plate has no direction to it: push it out along the plate normal.
  const Vec3 normal = distance > 0.0 ? Vec3(to_wall / distance) : Vec3(-wall.normal);
  return WallTouch{distance, normal, point};
}

namespace {

struct Segment {
  Vec3 start, end;
};

std::array<Segment, 4> edges_of(const Wall& w) {
  const Vec3 p = w.point, a = w.edge_a, b = w.edge_b;
  return {Segment{p, p + b}, Segment{p + a, p + a + b}, Segment{p, p + a}, Segment{p + b, p + a + b}};
}

bool same_segment(const Segment& s, const Segment& t, double tolerance) {
  return ((s.start - t.start).norm() < tolerance && (s.end - t.end).norm() < tolerance) ||
         ((s.start - t.end).norm() < tolerance && (s.end - t.start).norm() < tolerance);
}

bool coplanar(const Wall& u, const Wall& v, double tolerance) {
  return std::abs(std::abs(u.normal.dot(v.normal)) - 1.0) < 1e-9 &&
         std::abs((v.point - u.point).dot(u.normal)) < tolerance;
}

}  // namespace

void link_coplanar_rectangles(std::vector<Wall>& walls) {
  for (std::size_t i = 0; i < walls.size(); ++i) {
    if (walls[i].shape != WallShape::rectangle) continue;
    const double tolerance =
        1e-9 * std::max(walls[i].edge_a.norm(), walls[i].edge_b.norm());
    const auto edges_i = edges_of(walls[i]);
    for (std::size_t j = 0; j < walls.size(); ++j) {
      if (j == i || walls[j].shape != WallShape::rectangle) continue;
      if (!coplanar(walls[i], walls[j], tolerance)) continue;
      for (const Segment& other : edges_of(walls[j])) {
        for (int e = 0; e < 4; ++e) {
          if (same_segment(edges_i[e], other, tolerance)) walls[i].coplanar_neighbour[e] = int(j);
        }
      }
    }
  }
}

void update_edge_cover(std::vector<Wall>& walls, double time) {
  for (Wall& w : walls) {
    for (int e = 0; e < 4; ++e) {
      const int n = w.coplanar_neighbour[e];
      w.edge_covered[e] = n >= 0 && is_active(walls[n], time);
    }
  }
}

}  // namespace sandpile
