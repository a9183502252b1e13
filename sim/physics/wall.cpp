#include "sim/physics/wall.hpp"

#include <algorithm>
#include <cmath>

namespace sandpile {

Wall Wall::plane(std::string name, const Vec3& point, const Vec3& normal) {
  Wall w;
  w.name = std::move(name);
  w.shape = WallShape::plane;
  w.point = w.rest_point = point;
  w.normal = normal.normalized();
  return w;
}

Wall Wall::rectangle(std::string name, const Vec3& corner, const Vec3& edge_a, const Vec3& edge_b) {
  Wall w;
  w.name = std::move(name);
  w.shape = WallShape::rectangle;
  w.point = w.rest_point = corner;
  w.edge_a = edge_a;
  w.edge_b = edge_b;
  w.normal = edge_a.cross(edge_b).normalized();
  w.length_a = edge_a.norm();
  w.length_b = edge_b.norm();
  w.axis_a = edge_a / w.length_a;
  w.axis_b = edge_b / w.length_b;
  return w;
}

namespace {

// A disc or a cylinder: round about `axis` through `centre`.
Wall round_wall(std::string name, WallShape shape, const Vec3& centre, const Vec3& axis, double radius) {
  Wall w;
  w.name = std::move(name);
  w.shape = shape;
  w.point = w.rest_point = centre;
  w.normal = axis.normalized();
  w.radius = radius;
  return w;
}

}  // namespace

Wall Wall::disc(std::string name, const Vec3& centre, const Vec3& normal, double radius) {
  return round_wall(std::move(name), WallShape::disc, centre, normal, radius);
}

Wall Wall::cylinder(std::string name, const Vec3& base_centre, const Vec3& axis, double radius,
                    double length, CylinderSide side) {
  Wall w = round_wall(std::move(name), WallShape::cylinder, base_centre, axis, radius);
  w.length = length;
  w.side = side;
  return w;
}

namespace {

// A unit vector perpendicular to the unit `axis`: the radial direction of a centre on the axis,
// where every direction is as close.
Vec3 any_perpendicular(const Vec3& axis) {
  const Vec3 helper = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return axis.cross(helper).normalized();
}

// The touch of a point of the wall (a rim or an edge), unsigned.
WallTouch touch_at(const Vec3& centre, const Vec3& point, const Vec3& fallback_normal) {
  const Vec3 to_wall = point - centre;
  const double distance = to_wall.norm();
  return WallTouch{distance, distance > 0.0 ? Vec3(to_wall / distance) : fallback_normal, point};
}

std::optional<WallTouch> closest_on_disc(const Wall& wall, const Vec3& centre, bool respect_edge_cover) {
  const Vec3 offset = centre - wall.point;
  const double height = offset.dot(wall.normal);
  const Vec3 in_plane = offset - height * wall.normal;
  const double from_axis = in_plane.norm();
  if (from_axis <= wall.radius) {
    // One-sided: signed, so a centre behind the face is pushed back to the normal's side.
    if (wall.one_sided) return WallTouch{height, -wall.normal, wall.point + in_plane};
    // Two-sided, as a plate is; a centre on it is pushed out along -normal.
    return WallTouch{std::abs(height), height > 0.0 ? Vec3(-wall.normal) : Vec3(wall.normal),
                     wall.point + in_plane};
  }
  if (wall.face_only && respect_edge_cover) return std::nullopt;  // the closed cylinder's rim
  return touch_at(centre, wall.point + (wall.radius / from_axis) * in_plane, -wall.normal);
}

std::optional<WallTouch> closest_on_cylinder(const Wall& wall, const Vec3& centre, bool respect_edge_cover) {
  const Vec3 offset = centre - wall.point;
  const double along = offset.dot(wall.normal);
  const Vec3 radial = offset - along * wall.normal;
  const double from_axis = radial.norm();
  const Vec3 outward = from_axis > 0.0 ? Vec3(radial / from_axis) : any_perpendicular(wall.normal);
  if (along < 0.0 || along > wall.length) {
    // Beyond a closed end and within the radius, the end's disc face is the closest part.
    const bool closed = along < 0.0 ? wall.closed_base : wall.closed_top;
    if (closed && respect_edge_cover && from_axis <= wall.radius) return std::nullopt;
    // Beyond an end: the rim circle is the closest part, as a plate's edge is.
    const double end = along < 0.0 ? 0.0 : wall.length;
    return touch_at(centre, wall.point + end * wall.normal + wall.radius * outward, outward);
  }
  const Vec3 foot = wall.point + along * wall.normal + wall.radius * outward;
  switch (wall.side) {
    case CylinderSide::inner: return WallTouch{wall.radius - from_axis, outward, foot};
    case CylinderSide::outer: return WallTouch{from_axis - wall.radius, -outward, foot};
    case CylinderSide::both: break;
  }
  return WallTouch{std::abs(wall.radius - from_axis), from_axis <= wall.radius ? outward : Vec3(-outward), foot};
}

}  // namespace

std::optional<WallTouch> closest_point(const Wall& wall, const Vec3& centre,
                                       bool respect_edge_cover) {
  if (wall.shape == WallShape::cylinder) return closest_on_cylinder(wall, centre, respect_edge_cover);
  if (wall.shape == WallShape::disc) return closest_on_disc(wall, centre, respect_edge_cover);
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
    // A moving plate leaves its neighbour: only still plates cover each other's edges.
    if (walls[i].shape != WallShape::rectangle || walls[i].motion.moves()) continue;
    const double tolerance =
        1e-9 * std::max(walls[i].edge_a.norm(), walls[i].edge_b.norm());
    const auto edges_i = edges_of(walls[i]);
    for (std::size_t j = 0; j < walls.size(); ++j) {
      if (j == i || walls[j].shape != WallShape::rectangle || walls[j].motion.moves()) continue;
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

std::vector<Wall> cylinder_end_discs(const Wall& cylinder) {
  std::vector<Wall> ends;
  const auto add = [&](const std::string& end, const Vec3& centre, double inward) {
    // inward: +1 where the cylinder's axis points into it from this end (its base), -1 at its top.
    const double facing = cylinder.side == CylinderSide::outer ? -inward : inward;
    Wall disc = Wall::disc(cylinder.name + " " + end, centre, facing * cylinder.normal, cylinder.radius);
    disc.face_only = true;
    disc.one_sided = cylinder.side != CylinderSide::both;
    disc.removed_at = cylinder.removed_at;
    disc.motion = cylinder.motion;
    disc.motion.spin = facing * cylinder.motion.spin;  // the same turn about the cylinder's axis
    ends.push_back(disc);
  };
  if (cylinder.closed_base) add("bottom", cylinder.rest_point, 1.0);
  if (cylinder.closed_top) add("top", cylinder.rest_point + cylinder.length * cylinder.normal, -1.0);
  return ends;
}

void place_walls(std::vector<Wall>& walls, double time) {
  for (Wall& w : walls) {
    if (!w.motion.moves()) continue;
    const double fraction = w.motion.speed_fraction(time);
    w.point = w.rest_point + w.motion.travel(time) * w.motion.velocity;
    w.velocity_now = fraction * w.motion.velocity;
    w.spin_now = fraction * w.motion.spin;
  }
}

std::vector<Wall> walls_at(std::vector<Wall> walls, double time) {
  place_walls(walls, time);
  return walls;
}

}  // namespace sandpile
