// The rotating drum: the container builds a drum and its end discs turning at the asked rpm, and
// the free surface's angle comes back from a bed built with a known tilt, its sign set by the way
// the drum turns.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "analysis/drum_surface.hpp"
#include "sim/scene/scene_error.hpp"
#include "sim/scene/scene_parser.hpp"

using namespace sandpile;

namespace {

constexpr double kD = 0.01;

// Columns of spheres across a drum of radius R (along x, at y = 0), their tops on the line
// z = level - tan(tilt) x, the spheres inside the drum only.
Frame tilted_bed(double radius, double level, double tilt_degrees) {
  Frame f;
  const double slope = std::tan(tilt_degrees * std::numbers::pi / 180.0);
  for (double x = -radius + 0.5 * kD; x < radius; x += kD) {
    const double top = level - slope * x;
    for (double z = top - 0.5 * kD; z > -radius; z -= kD) {
      if (std::hypot(x, z) > radius - 0.5 * kD) continue;
      f.id.push_back(std::int64_t(f.id.size()));
      f.position.push_back(Vec3(x, 0.02, z));
      f.radius.push_back(0.5 * kD);
    }
  }
  return f;
}

}  // namespace

TEST(DrumSurface, TiltedBedGivesItsTiltSignedByTheSpin) {
  const double radius = 15 * kD;
  const Frame bed = tilted_bed(radius, -0.02, 35.0);
  const DrumSurface s = drum_surface(bed, DrumAxis{radius, 1.0}, kD);
  ASSERT_TRUE(s.ok) << s.problem;
  EXPECT_NEAR(s.angle_degrees, 35.0, 0.5);
  // The fit keeps the middle half of the chord the surface spans.
  const double chord = s.surface.back().x - s.surface.front().x;
  for (const ProfilePoint& p : s.fitted) {
    EXPECT_GE(p.x, s.surface.front().x + 0.25 * chord - 1e-12);
    EXPECT_LE(p.x, s.surface.back().x - 0.25 * chord + 1e-12);
  }
  // Turning the other way, the same bed's surface falls where the material would ride up.
  EXPECT_NEAR(drum_surface(bed, DrumAxis{radius, -1.0}, kD).angle_degrees, -35.0, 0.5);
  EXPECT_THROW(drum_surface(bed, DrumAxis{radius, 1.0}, 0.0), std::invalid_argument);
  EXPECT_FALSE(drum_surface(Frame{}, DrumAxis{radius, 1.0}, kD).ok);
}

TEST(DrumSurface, ContainerBuildsADrumTurningAtItsRpm) {
  std::ifstream in(std::string(SANDPILE_SOURCE_DIR) + "/data/scenes/rotating_drum.toml");
  std::stringstream text;
  text << in.rdbuf();
  const Scene s = parse_scene(text.str(), "rotating_drum.toml");
  ASSERT_EQ(s.walls.size(), 3u);  // the drum and its two ends
  const Wall& drum = s.walls[0];
  EXPECT_EQ(drum.shape, WallShape::cylinder);
  EXPECT_EQ(drum.side, CylinderSide::inner);
  EXPECT_TRUE(drum.closed_base && drum.closed_top);
  EXPECT_DOUBLE_EQ(drum.radius, 15 * kD);
  EXPECT_NEAR(drum.motion.spin, 10.0 * 2.0 * std::numbers::pi / 60.0, 1e-12);
  for (int k : {1, 2}) {
    const Wall& end = s.walls[k];
    EXPECT_EQ(end.shape, WallShape::disc);
    EXPECT_TRUE(end.one_sided && end.face_only);
    // Each end faces into the drum and turns with it: the same spin vector about +y.
    EXPECT_TRUE((end.motion.spin * end.normal).isApprox(drum.motion.spin * Vec3::UnitY()));
    EXPECT_GT((Vec3(0, 0.5 * drum.length, 0) - end.point).dot(end.normal), 0.0);
  }
  // The drum never rests: an at-rest stop is refused, naming the table.
  const std::string with_stop = text.str() + "\n[stop]\nat_rest_speed = 0.01\n";
  try {
    parse_scene(with_stop, "drum_stop.toml");
    ADD_FAILURE() << "a drum with [stop] was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("stop: no [stop] with a rotating_drum"), std::string::npos) << e.what();
  }
  ASSERT_TRUE(s.drum);
  EXPECT_DOUBLE_EQ(s.drum->steady_from, 1.5);
  ASSERT_TRUE(s.fill && s.fill->within_cylinder);
  EXPECT_TRUE(s.fill->within_cylinder->axis.isApprox(Vec3::UnitY()));
}
