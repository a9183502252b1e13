// Scene files: the reference scene loads as specified; bad input is refused with a message that
// names the file, the line, the key and what was expected.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "sim/physics/contact/restitution.hpp"
#include "sim/scene/random_fill.hpp"
#include "sim/run_driver.hpp"
#include "sim/scene/scene_error.hpp"
#include "sim/scene/scene_parser.hpp"

using namespace sandpile;

namespace {

const char* kValid = R"([run]
end_time = 2.0
seed = 3

[material]
density = 2500.0
youngs_modulus = 2.16e6
poisson_ratio = 0.3

[contact.particle_particle]
sliding_friction = 0.4
rolling_friction = 5.0e-5
damping = 0.4

[contact.particle_wall]
sliding_friction = 0.6
rolling_friction = 1.0e-4
damping = 0.4

[gravity]
acceleration = [0.0, 0.0, -9.81]

[[particles.list]]
position = [0.0, 0.0, 0.1]
velocity = [0.0, 0.0, -1.0]
diameter = 0.01

[[walls]]
type = "plane"
point = [0, 0, 0]
normal = [0, 0, 1]

[output]
interval = 0.5
)";

// The valid scene with one line replaced (matched by its start).
std::string with(const std::string& line_start, const std::string& replacement) {
  std::string text = kValid;
  const auto at = text.find(line_start);
  EXPECT_NE(at, std::string::npos) << line_start;
  const auto end = text.find('\n', at);
  return text.replace(at, end - at, replacement);
}

// The error message for a scene text, or "" when it parsed.
std::string error_of(const std::string& text) {
  try {
    parse_scene(text, "bad.toml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SceneParser, ValidSceneParsesIntoSIValues) {
  const Scene s = parse_scene(kValid, "good.toml");
  EXPECT_DOUBLE_EQ(s.end_time, 2.0);
  EXPECT_FALSE(s.time_step.has_value());
  EXPECT_EQ(s.seed, 3u);
  EXPECT_DOUBLE_EQ(s.particle_wall.rolling_friction, 1e-4);
  ASSERT_EQ(s.particles.size(), 1u);
  EXPECT_DOUBLE_EQ(s.particles[0].velocity.z(), -1.0);
  ASSERT_EQ(s.walls.size(), 1u);
  EXPECT_DOUBLE_EQ(s.neighbor_skin, 0.3 * 0.01);
  EXPECT_DOUBLE_EQ(s.observables_interval, 0.05);
}

TEST(SceneParser, ReferenceSceneBuildsThePaperContainer) {
  const Scene s = load_scene(std::filesystem::path(SANDPILE_SOURCE_DIR) / "data/scenes/zhou2001_base.toml");
  ASSERT_TRUE(s.fill.has_value());
  EXPECT_EQ(s.fill->count, 2000u);
  EXPECT_EQ(s.walls.size(), 8u);  // floor, 2 sides, front, rear, plate, 2 gates
  ASSERT_TRUE(s.heap_region.has_value());
  EXPECT_DOUBLE_EQ(s.heap_region->plate_top, 0.20);
  EXPECT_DOUBLE_EQ(s.heap_region->x_max, 0.15);
  // The fill: sphere centres in the full width above the plate, one radius from every wall.
  EXPECT_DOUBLE_EQ(s.fill->region_min.x(), -0.195);
  EXPECT_DOUBLE_EQ(s.fill->region_max.y(), 0.035);
  EXPECT_DOUBLE_EQ(s.fill->region_min.z(), 0.205);
  const auto particles = initial_particles(s);
  ASSERT_EQ(particles.size(), 2000u);
  for (std::size_t i = 0; i < particles.size(); ++i)
    for (std::size_t j = i + 1; j < particles.size(); ++j)
      ASSERT_GE((particles[i].position - particles[j].position).norm(), 0.01) << i << " overlaps " << j;
}

struct BadCase {
  std::string name, line_start, replacement, expected;  // expected: a regex the message matches
};

class BadScene : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScene, IsRefusedWithFileLineKeyAndExpectation) {
  const BadCase& c = GetParam();
  const std::string message = error_of(with(c.line_start, c.replacement));
  ASSERT_FALSE(message.empty()) << "accepted: " << c.replacement;
  EXPECT_TRUE(std::regex_search(message, std::regex(c.expected))) << message;
}

INSTANTIATE_TEST_SUITE_P(
    Errors, BadScene,
    ::testing::Values(
        BadCase{"UnknownKey", "seed = 3", "seed = 3\nsede = 4", R"(bad\.toml:4: \[run\] sede: unknown key)"},
        BadCase{"WrongType", "end_time", "end_time = \"long\"", R"(bad\.toml:2: \[run\] end_time: expected|a positive number)"},
        BadCase{"Missing", "end_time", "", R"(bad\.toml:\d+: \[run\] end_time: missing)"},
        BadCase{"NegativeModulus", "youngs_modulus", "youngs_modulus = -2.0e6", R"(:7: \[material\] youngs_modulus: a positive number \(Pa\), got -2)"},
        BadCase{"ZeroDensity", "density", "density = 0.0", R"(\[material\] density: a positive number)"},
        BadCase{"NegativeDiameter", "diameter = 0.01", "diameter = -0.01", R"(\[particles\.list\.0\] diameter: a positive number)"},
        BadCase{"PoissonTooLarge", "poisson_ratio", "poisson_ratio = 1.2", R"(\[material\] poisson_ratio: a number in \(-1, 1\), got 1\.2)"},
        BadCase{"NegativeFriction", "sliding_friction = 0.4", "sliding_friction = -0.4", R"(\[contact\.particle_particle\] sliding_friction: a number >= 0)"},
        BadCase{"ShortVector", "acceleration", "acceleration = [0.0, -9.81]", R"(\[gravity\] acceleration: an array of three numbers)"},
        BadCase{"BadWallType", "type = \"plane\"", "type = \"sphere\"", R"(\[walls\.0\] type: \"plane\", \"rectangle\", \"disc\" or \"cylinder\")"},
        BadCase{"BadTimeStep", "seed = 3", "time_step = \"fast\"", R"(\[run\] time_step: \"auto\" or a positive number)"},
        BadCase{"InvalidToml", "seed = 3", "seed = = 3", R"(bad\.toml:3: not valid TOML)"},
        BadCase{"MissingTable", "[output]", "[outputs]", R"(\[outputs\]|\[top level\])"}),
    [](const auto& info) { return info.param.name; });

TEST(SceneParser, PoissonRatioAtOrAboveHalfIsAcceptedWithAWarning) {
  const Scene s = parse_scene(with("poisson_ratio", "poisson_ratio = 0.7"), "paper.toml");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("poisson_ratio"), std::string::npos);
}

TEST(SceneParser, MoreParticlesThanFitAreRefusedBeforeTrying) {
  std::ifstream in(std::filesystem::path(SANDPILE_SOURCE_DIR) / "data/scenes/zhou2001_base.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("count = 2000"), 12, "count = 9000");
  const Scene s = parse_scene(text, "crowded.toml");
  try {
    initial_particles(s);
    FAIL() << "9000 spheres cannot be placed without overlap in the base fill region";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("crowded.toml: [particles] count = 9000"), std::string::npos) << e.what();
  }
}

TEST(SceneParser, MissingOrUnwritableOutputDirectoryIsRefused) {
  EXPECT_THROW(require_writable_directory("/nonexistent/sandpile/out"), std::runtime_error);
  // /proc is a directory no one can create files in, root included.
  EXPECT_THROW(require_writable_directory("/proc"), std::runtime_error);
  EXPECT_NO_THROW(require_writable_directory(std::filesystem::temp_directory_path()));
}

TEST(SceneParser, RestitutionReplacesDampingWithTheCOfOurLaw) {
  const Scene s = parse_scene(with("damping = 0.4", "restitution = 0.5"), "e.toml");
  ASSERT_TRUE(s.particle_particle.restitution.has_value());
  EXPECT_DOUBLE_EQ(*s.particle_particle.restitution, 0.5);
  EXPECT_DOUBLE_EQ(s.particle_particle.damping, restitution::damping_for(0.5));
  EXPECT_FALSE(s.particle_wall.restitution.has_value());
  EXPECT_DOUBLE_EQ(s.particle_wall.damping, 0.4);
  // e = 1 is an elastic contact: no damping term at all.
  EXPECT_EQ(parse_scene(with("damping = 0.4", "restitution = 1.0"), "e.toml").particle_particle.damping, 0.0);
}

TEST(SceneParser, DampingAndRestitutionTogetherOrOutOfRangeAreRefused) {
  EXPECT_TRUE(std::regex_search(error_of(with("damping = 0.4", "damping = 0.4\nrestitution = 0.5")),
                                std::regex(R"(bad\.toml:14: \[contact\.particle_particle\] restitution: either damping or restitution, not both)")));
  EXPECT_TRUE(std::regex_search(error_of(with("damping = 0.4", "restitution = 1.2")),
                                std::regex(R"(bad\.toml:13: \[contact\.particle_particle\] restitution: a restitution coefficient in \[.*, 1\], got 1\.2)")));
  EXPECT_TRUE(std::regex_search(error_of(with("damping = 0.4", "restitution = 0.0")),
                                std::regex(R"(restitution: a restitution coefficient in)")));
  EXPECT_TRUE(std::regex_search(error_of(with("damping = 0.4", "")),
                                std::regex(R"(\[contact\.particle_particle\] damping: missing: .*or give restitution)")));
}

TEST(SceneParser, CylindersDiscsAndWallMotionAreRead) {
  const std::string walls = R"(
[[walls]]
type = "cylinder"
name = "tube"
base_centre = [0, 0, 0.001]
axis = [0, 0, 2]
radius = 0.05
length = 0.1
side = "both"
bottom = true
velocity = [0, 0, 0.01]
moves_from = 0.5
ramp = 0.1
moves_until = 1.5

[[walls]]
type = "disc"
centre = [0, 0, 0.3]
normal = [0, 0, -1]
radius = 0.02
spin = 4.0
)";
  const Scene s = parse_scene(std::string(kValid) + walls, "walls.toml");
  ASSERT_EQ(s.walls.size(), 4u);  // the plane, the tube, its bottom, the disc
  const Wall& tube = s.walls[1];
  EXPECT_EQ(tube.shape, WallShape::cylinder);
  EXPECT_EQ(tube.side, CylinderSide::both);
  EXPECT_TRUE(tube.normal.isApprox(Vec3::UnitZ()));  // the axis, made unit
  EXPECT_DOUBLE_EQ(tube.radius, 0.05);
  EXPECT_DOUBLE_EQ(tube.length, 0.1);
  EXPECT_TRUE(tube.closed_base);
  EXPECT_FALSE(tube.closed_top);
  EXPECT_TRUE(tube.motion.velocity.isApprox(Vec3(0, 0, 0.01)));
  EXPECT_DOUBLE_EQ(tube.motion.start, 0.5);
  EXPECT_DOUBLE_EQ(tube.motion.ramp, 0.1);
  EXPECT_DOUBLE_EQ(tube.motion.stop, 1.5);
  const Wall& bottom = s.walls[2];
  EXPECT_EQ(bottom.name, "tube bottom");
  EXPECT_EQ(bottom.shape, WallShape::disc);
  EXPECT_TRUE(bottom.point.isApprox(Vec3(0, 0, 0.001)));
  EXPECT_DOUBLE_EQ(bottom.radius, 0.05);
  EXPECT_TRUE(bottom.motion.velocity.isApprox(tube.motion.velocity));  // it goes with the tube
  const Wall& disc = s.walls[3];
  EXPECT_EQ(disc.shape, WallShape::disc);
  EXPECT_DOUBLE_EQ(disc.motion.spin, 4.0);
  EXPECT_FALSE(disc.motion.translates());
}
