#include "sim/scene/wall_reader.hpp"

#include <cmath>
#include <string>

namespace sandpile {
namespace {

constexpr const char* kWallTypes = "\"plane\", \"rectangle\", \"disc\" or \"cylinder\"";

Wall read_rectangle(TableReader& t, const std::string& name) {
  const Vec3 corner = t.vector("corner", "m");
  const Vec3 a = t.vector("edge_a", "m"), b = t.vector("edge_b", "m");
  if (a.cross(b).norm() <= 1e-12 * a.norm() * b.norm() || a.norm() == 0.0 || b.norm() == 0.0) {
    t.fail("edge_b", "an edge not parallel to edge_a, both non-zero");
  }
  if (std::abs(a.normalized().dot(b.normalized())) > 1e-9) {
    t.fail("edge_b", "an edge perpendicular to edge_a (the plate is a rectangle)");
  }
  return Wall::rectangle(name, corner, a, b);
}

CylinderSide read_side(TableReader& t) {
  const std::string expected =
      "\"inner\" (keeps spheres inside, leak-proof), \"outer\" (keeps them outside) or \"both\" (a thin "
      "shell touched from either side, as a lifted tube)";
  const std::string side = t.string("side", expected);
  if (side == "inner") return CylinderSide::inner;
  if (side == "outer") return CylinderSide::outer;
  if (side != "both") t.fail("side", expected);
  return CylinderSide::both;
}

// velocity, spin, moves_from, ramp, moves_until: the prescribed motion (wall_motion.hpp).
WallMotion read_motion(TableReader& t, const Wall& wall) {
  WallMotion m;
  m.velocity = t.vector_or("velocity", "m/s", Vec3::Zero());
  if (t.has("spin")) {
    m.spin = t.number("spin", "an angular velocity in rad/s about the wall's own axis");
    // A rectangle turned about its normal would sweep its corners through the spheres (its surface
    // does not stay in place, and the neighbour lists assume it does); a plane's surface speed
    // would grow without bound away from its point.
    if ((wall.shape == WallShape::rectangle || wall.shape == WallShape::plane) && m.spin != 0.0) {
      t.fail("spin", "no spin on a plane or rectangle (discs and cylinders spin, about their own axis)");
    }
  }
  const bool moves = m.moves();
  const auto motion_key = [&](const char* key) {
    if (t.has(key) && !moves) t.fail(key, "a motion's timing, with a velocity or spin that is not zero");
  };
  motion_key("moves_from");
  motion_key("ramp");
  motion_key("moves_until");
  if (t.has("moves_from")) m.start = t.non_negative("moves_from", "s");
  if (t.has("ramp")) m.ramp = t.non_negative("ramp", "s from rest to full speed");
  if (t.has("moves_until")) {
    m.stop = t.positive("moves_until", "s");
    if (!(m.stop > m.start)) t.fail("moves_until", "a time after moves_from (" + std::to_string(m.start) + " s)");
  }
  return m;
}

}  // namespace

void read_wall(TableReader t, std::size_t index, Scene& scene) {
  const std::string type = t.string("type", kWallTypes);
  const std::string name = t.has("name") ? t.string("name", "a string") : "wall " + std::to_string(index);
  Wall wall;
  if (type == "plane") {
    wall = Wall::plane(name, t.vector("point", "m"), t.unit_vector("normal"));
  } else if (type == "rectangle") {
    wall = read_rectangle(t, name);
  } else if (type == "disc") {
    const Vec3 centre = t.vector("centre", "m");
    const Vec3 normal = t.unit_vector("normal");
    wall = Wall::disc(name, centre, normal, t.positive("radius", "m"));
  } else if (type == "cylinder") {
    const Vec3 base = t.vector("base_centre", "m, the centre of the circle its length starts from");
    const Vec3 axis = t.unit_vector("axis");
    const double radius = t.positive("radius", "m");
    const double length = t.positive("length", "m, along axis from base_centre");
    wall = Wall::cylinder(name, base, axis, radius, length, read_side(t));
    wall.closed_base = t.boolean("bottom", false);
    wall.closed_top = t.boolean("top", false);
  } else {
    t.fail("type", kWallTypes);
  }
  if (t.has("remove_at")) wall.removed_at = t.non_negative("remove_at", "s");
  wall.motion = read_motion(t, wall);
  t.finish();
  scene.walls.push_back(wall);
  // A cylinder's closed ends: discs that move and go with it.
  for (const Wall& end : cylinder_end_discs(wall)) scene.walls.push_back(end);
}

}  // namespace sandpile
