// The lifted-cylinder scene: the container builds a tube on a floor (or a disc base with a sink),
// fills the tube's inside only, lifts it as asked and takes it away, and holds the at-rest stop
// until then. A small fill run through the lift keeps every sphere inside the tube until the tube
// rises, and none passes through the floor.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "sim/physics/time_step.hpp"
#include "sim/scene/lifted_cylinder.hpp"
#include "sim/scene/random_fill.hpp"
#include "sim/scene/scene_parser.hpp"
#include "sim/simulation.hpp"

using namespace sandpile;

namespace {

std::string scene_text(const std::string& container_extra = "", int count = 300) {
  std::ifstream in(std::string(SANDPILE_SOURCE_DIR) + "/data/scenes/lifted_cylinder.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  s.replace(s.find("count = 2000"), 12, "count = " + std::to_string(count));
  s.replace(s.find("kind = \"lifted_cylinder\""), 24, "kind = \"lifted_cylinder\"\n" + container_extra);
  return s;
}

const Wall* wall_named(const Scene& s, const std::string& name) {
  for (const Wall& w : s.walls) {
    if (w.name == name) return &w;
  }
  return nullptr;
}

}  // namespace

TEST(LiftedCylinder, ContainerBuildsTheTubeItsLiftAndTheHeapBase) {
  const Scene s = parse_scene(scene_text(), "lifted.toml");
  const double d = 0.01;
  const Wall* tube = wall_named(s, "tube");
  ASSERT_NE(tube, nullptr);
  EXPECT_EQ(tube->shape, WallShape::cylinder);
  EXPECT_EQ(tube->side, CylinderSide::both);
  EXPECT_DOUBLE_EQ(tube->radius, 6 * d);
  EXPECT_DOUBLE_EQ(tube->length, 36 * d);
  EXPECT_TRUE(tube->motion.velocity.isApprox(Vec3(0, 0, 0.05)));
  EXPECT_DOUBLE_EQ(tube->motion.start, 1.0);
  // 20 d at 0.05 m/s is 4 s, plus one ramp of 0.02 s for the two half-speed ramps.
  EXPECT_NEAR(tube->motion.stop, 1.0 + 4.0 + 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(tube->removed_at, tube->motion.stop);
  EXPECT_NEAR(tube->motion.travel(tube->motion.stop) * 0.05, 20 * d, 1e-12);
  ASSERT_NE(wall_named(s, "floor"), nullptr);
  ASSERT_TRUE(s.heap_base);
  EXPECT_TRUE(std::isinf(s.heap_base->radius));
  EXPECT_GE(s.rest_check_from, tube->removed_at);  // the settled fill does not end the run
  ASSERT_TRUE(s.fill && s.fill->within_cylinder);
  EXPECT_DOUBLE_EQ(s.fill->within_cylinder->radius, 6 * d - 0.5 * d);

  const Scene based = parse_scene(scene_text("base_diameter = 30"), "based.toml");
  const Wall* base = wall_named(based, "base");
  ASSERT_NE(base, nullptr);
  EXPECT_EQ(base->shape, WallShape::disc);
  EXPECT_DOUBLE_EQ(base->radius, 15 * d);
  EXPECT_DOUBLE_EQ(based.heap_base->radius, 15 * d);
  ASSERT_TRUE(based.sink_below_height);
  EXPECT_LT(*based.sink_below_height, 0.0);
  EXPECT_EQ(wall_named(based, "floor"), nullptr);
}

TEST(LiftedCylinder, FillStaysInsideTheTubeUntilItRisesAndNothingPassesTheFloor) {
  const Scene scene = parse_scene(scene_text("", 300), "lifted.toml");
  const auto particles = initial_particles(scene);
  ASSERT_EQ(particles.size(), 300u);
  const double tube_radius = 0.06;
  for (const ParticleSpec& p : particles) {
    EXPECT_LE(std::hypot(p.position.x(), p.position.y()) + 0.5 * p.diameter, tube_radius * (1 + 1e-12));
  }
  Simulation sim(scene, particles, choose_time_step(scene, particles).time_step);
  double farthest_before_lift = 0.0, lowest = 1.0;
  while (sim.time() < 1.5) {
    sim.advance(false);
    const ParticleArrays& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      lowest = std::min(lowest, p.position[i].z() - p.radius[i]);
      if (sim.time() < 1.0) {
        farthest_before_lift = std::max(farthest_before_lift, std::hypot(p.position[i].x(), p.position[i].y()) + p.radius[i]);
      }
    }
  }
  // Inside the tube and above the floor, but for the overlap of an impact: Hertz theory's deepest
  // overlap (15 m v^2 / (16 E* sqrt(R)))^(2/5) at the speed of a fall from the tube's top.
  const double m = scene.material.density * std::numbers::pi * 1e-6 / 6.0, v = std::sqrt(2.0 * 9.81 * 0.36);
  const double impact = std::pow(15.0 * m * v * v / (16.0 * scene.material.effective_modulus() * std::sqrt(0.005)), 0.4);
  EXPECT_LT(farthest_before_lift, tube_radius + impact);
  EXPECT_GT(lowest, -impact);
  // Once lifted 0.025 m (half a second at 0.05 m/s), spheres have come out under the rim.
  const ParticleArrays& p = sim.particles();
  std::size_t outside = 0;
  for (std::size_t i = 0; i < p.size(); ++i) outside += std::hypot(p.position[i].x(), p.position[i].y()) > tube_radius;
  EXPECT_GT(outside, 0u);
}
