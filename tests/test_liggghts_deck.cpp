// The LIGGGHTS deck of a scene (analysis/liggghts_deck.hpp): its damping map against the closed
// form it inverts, and the CI scene's deck against the scene's own geometry. That LIGGGHTS runs
// such a deck is tests/liggghts_check.cmake (where LIGGGHTS is installed).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "analysis/lammps_data_file.hpp"
#include "analysis/liggghts_deck.hpp"
#include "sim/scene/random_fill.hpp"
#include "sim/scene/scene_parser.hpp"
#include "temp_files.hpp"

using namespace sandpile;
using sandpile::testing::temp_path;

namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST(LiggghtsDeck, RestitutionGivesBackTheDampingThroughLiggghtsBeta) {
  // LIGGGHTS's beta(e) = ln e / sqrt(ln^2 e + pi^2); its hertz damping is ours at c = sqrt(10/9) |beta|.
  for (double c : {0.05, 0.2, 0.4, 0.8, 1.0}) {
    const double e = liggghts_restitution_for(c);
    const double beta = std::log(e) / std::sqrt(std::log(e) * std::log(e) + std::numbers::pi * std::numbers::pi);
    EXPECT_NEAR(std::sqrt(10.0 / 9.0) * std::abs(beta), c, 1e-12) << "c = " << c;
    EXPECT_GT(e, 0.0);
    EXPECT_LT(e, 1.0);
  }
  EXPECT_EQ(liggghts_restitution_for(0.0), 1.0);
  EXPECT_THROW(liggghts_restitution_for(1.06), std::runtime_error);  // above sqrt(10/9) = 1.0541
  EXPECT_THROW(liggghts_restitution_for(-0.1), std::runtime_error);
}

TEST(LiggghtsDeck, CiSceneBecomesADeckWithItsWallsPlatesSinkAndDumps) {
  const Scene scene = load_scene(std::filesystem::path(SANDPILE_SOURCE_DIR) / "data/scenes/zhou2001_ci.toml");
  const auto dir = temp_path("liggghts_deck");
  std::filesystem::create_directories(dir);
  const LiggghtsDeck deck = write_liggghts_deck(scene, dir);
  const std::string in = read_text(deck.input);
  // The CI box: 24 d wide (d = 1 cm), 2 d thick, a 16 d plate 12 d up, gates open at 0.6 s, sink 6 d up.
  EXPECT_TRUE(contains(in, "primitive type 2 zplane 0 limitForce on  # floor")) << in;
  EXPECT_TRUE(contains(in, "primitive type 2 xplane -0.12 limitForce on  # left side")) << in;
  EXPECT_TRUE(contains(in, "primitive type 2 xplane 0.12 limitForce on  # right side")) << in;
  EXPECT_TRUE(contains(in, "primitive type 2 yplane 0.02 limitForce on  # rear")) << in;
  // mu_r / R*: 5e-5 m over 0.25 cm for a pair, 1e-4 m over 0.5 cm against a wall.
  EXPECT_TRUE(contains(in, "coefficientRollingFriction peratomtypepair 2 0.02 0.02 0.02 0.02")) << in;
  EXPECT_TRUE(contains(in, "coefficientFriction peratomtypepair 2 0.4 0.6 0.6 0.6")) << in;
  EXPECT_TRUE(contains(in, "massflow/mesh mesh sink_mesh vec_side 0 0 -1 count once delete_atoms yes")) << in;
  EXPECT_TRUE(contains(in, "dump particles all custom")) << in;
  // Two phases: the closed plate (plate and gates, 24 d) up to 0.6 s, then the 16 d plate alone.
  const double dt = std::stod(in.substr(in.find("timestep ") + 9));
  EXPECT_TRUE(contains(in, "run " + std::to_string(std::llround(0.6 / dt)) + " upto\nunfix plates_0\nunfix plate_0_0\n")) << in;
  EXPECT_TRUE(contains(in, "meshes plate_1_0 limitForce on\nrun ")) << in;
  ASSERT_EQ(deck.meshes.size(), 3u);  // the sink and one plate per phase
  const std::string closed = read_text(dir / "plate_0_0.stl"), open = read_text(dir / "plate_1_0.stl");
  EXPECT_TRUE(contains(closed, "vertex -0.12 0 0.12")) << closed;
  EXPECT_TRUE(contains(closed, "vertex 0.12 0.02 0.12")) << closed;
  EXPECT_TRUE(contains(open, "vertex -0.080000000000000002 0 0.12")) << open;
  EXPECT_TRUE(contains(open, "facet normal 0 0 1")) << open;
  EXPECT_TRUE(contains(read_text(dir / "sink.stl"), " 0.059999999999999998\n")) << read_text(dir / "sink.stl");
  // The data file: the random fill `sandpile run` starts from, ids from 1, and a second atom type for the walls.
  EXPECT_TRUE(contains(read_text(deck.data), "\n2 atom types\n"));
  const Frame data = read_lammps_data(deck.data);
  const auto particles = initial_particles(scene);
  ASSERT_EQ(data.size(), particles.size());
  EXPECT_EQ(data.id.front(), 1);
  EXPECT_EQ(data.position[17], particles[17].position);
  std::filesystem::remove_all(dir);
}

TEST(LiggghtsDeck, RefusesTheEpsdRollingModelItCannotWrite) {
  Scene scene = load_scene(std::filesystem::path(SANDPILE_SOURCE_DIR) / "data/scenes/zhou2001_ci.toml");
  scene.particle_particle.epsd_rolling = true;
  const auto dir = temp_path("liggghts_epsd");
  std::filesystem::create_directories(dir);
  try {
    write_liggghts_deck(scene, dir);
    ADD_FAILURE() << "an EPSD scene was written";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), "rolling_model = \"epsd\"")) << e.what();
  }
  std::filesystem::remove_all(dir);
}
