// The LIGGGHTS deck of a scene (analysis/formats/liggghts_deck.hpp): its damping map against the closed
// form it inverts, and the CI scene's deck against the scene's own geometry. That LIGGGHTS runs
// such a deck is tests/liggghts_check.cmake (where LIGGGHTS is installed).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "analysis/formats/deck_geometry.hpp"
#include "analysis/formats/lammps_data_file.hpp"
#include "analysis/formats/liggghts_deck.hpp"
#include "sim/scene/random_fill.hpp"
#include "sim/scene/scene_parser.hpp"
#include "deck_refusal.hpp"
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

Scene ci_scene() { return load_scene(std::filesystem::path(SANDPILE_SOURCE_DIR) / "data/scenes/zhou2001_ci.toml"); }

// The message write_liggghts_deck refuses `scene` with; the directory must stay empty.
std::string refusal(const Scene& scene, const std::string& name) {
  return sandpile::testing::deck_refusal(write_liggghts_deck, scene, name);
}

}  // namespace

TEST(LiggghtsDeck, RestitutionGivesBackTheDampingThroughLiggghtsBeta) {
  // LIGGGHTS's beta(e) = ln e / sqrt(ln^2 e + pi^2); its hertz damping is ours at c = sqrt(10/9) |beta|.
  for (double c : {0.05, 0.2, 0.4, 0.7}) {
    const double e = liggghts_restitution_for(c);
    const double beta = std::log(e) / std::sqrt(std::log(e) * std::log(e) + std::numbers::pi * std::numbers::pi);
    EXPECT_NEAR(std::sqrt(10.0 / 9.0) * std::abs(beta), c, 1e-12) << "c = " << c;
    EXPECT_GT(e, 0.0);
    EXPECT_LT(e, 1.0);
  }
  EXPECT_EQ(liggghts_restitution_for(0.0), 1.0);
  // LIGGGHTS 3.8 takes coefficientRestitution > 0.05 only: the c of e = 0.05 is the largest.
  const double log_e = std::log(0.05);
  const double largest = std::sqrt(10.0 / 9.0) * std::abs(log_e) / std::sqrt(log_e * log_e + std::numbers::pi * std::numbers::pi);
  EXPECT_GT(liggghts_restitution_for(0.999 * largest), 0.05);
  EXPECT_THROW(liggghts_restitution_for(1.001 * largest), std::runtime_error);
  EXPECT_THROW(liggghts_restitution_for(-0.1), std::runtime_error);
}

TEST(LiggghtsDeck, CiSceneBecomesADeckWithItsWallsPlatesSinkAndDumps) {
  const Scene scene = ci_scene();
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

TEST(LiggghtsDeck, RefusesWhatLiggghtsCannotTakeNamingTheKeyBeforeWritingAnything) {
  Scene epsd = ci_scene();
  epsd.particle_particle.epsd_rolling = epsd.particle_particle.rolling_torsion = true;
  EXPECT_TRUE(contains(refusal(epsd, "liggghts_epsd"), "rolling_model = \"epsd_torsion\"")) << refusal(epsd, "again");

  Scene damped = ci_scene();
  damped.particle_wall.damping = 0.73;  // e_L = 0.049 in LIGGGHTS's map: below its 0.05
  const std::string damping = refusal(damped, "liggghts_damping");
  EXPECT_TRUE(contains(damping, "zhou2001_ci.toml: [contact.particle_wall] damping = 0.73")) << damping;

  Scene poisson = ci_scene();
  poisson.material.poisson_ratio = 0.6;  // sandpile takes it (with a warning), LIGGGHTS does not
  const std::string nu = refusal(poisson, "liggghts_poisson");
  EXPECT_TRUE(contains(nu, "zhou2001_ci.toml: [material] poisson_ratio = 0.6")) << nu;

  Scene tilted = ci_scene();
  tilted.walls.push_back(Wall::plane("tilted", Vec3::Zero(), Vec3(1.0, 0.0, 1.0).normalized()));
  EXPECT_TRUE(contains(refusal(tilted, "liggghts_tilted"), "wall \"tilted\"")) << refusal(tilted, "again");
}

// The lowest and highest x and y of an STL file's vertices.
std::pair<Vec3, Vec3> stl_extent(const std::filesystem::path& file) {
  std::istringstream text(read_text(file));
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (std::string word; text >> word;) {
    if (word != "vertex") continue;
    Vec3 v;
    text >> v.x() >> v.y() >> v.z();
    lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  }
  return {lo, hi};
}

TEST(LiggghtsDeck, TheSinkSpansTheSideWallsOrReachesFarWhereNoneStandsTheWholeRun) {
  // The CI box's side walls stand at x = -0.12, 0.12 and y = 0, 0.02: the sink spans them and a
  // diameter (0.01 m) more.
  const auto dir = temp_path("liggghts_sink");
  std::filesystem::create_directories(dir);
  write_liggghts_deck(ci_scene(), dir);
  const auto [lo, hi] = stl_extent(dir / "sink.stl");
  EXPECT_NEAR(lo.x(), -0.13, 1e-12);
  EXPECT_NEAR(hi.x(), 0.13, 1e-12);
  EXPECT_NEAR(lo.y(), -0.01, 1e-12);
  EXPECT_NEAR(hi.y(), 0.03, 1e-12);
  // With the left side gone halfway through the run, nothing holds the spheres along x: the sink
  // reaches ten boxes (each at least the 0.24 m between the side walls) beyond; y stays as it was.
  Scene open = ci_scene();
  ASSERT_EQ(open.walls[1].name, "left side");
  open.walls[1].removed_at = 0.5 * open.end_time;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  write_liggghts_deck(open, dir);
  const auto [open_lo, open_hi] = stl_extent(dir / "sink.stl");
  EXPECT_LT(open_lo.x(), -0.12 - 10 * 0.24);
  EXPECT_GT(open_hi.x(), 0.12 + 10 * 0.24);
  EXPECT_NEAR(open_lo.y(), -0.01, 1e-12);
  EXPECT_NEAR(open_hi.y(), 0.03, 1e-12);
  std::filesystem::remove_all(dir);
}

TEST(LiggghtsDeck, AWallRemovedAtTheStartIsNeverWritten) {
  Scene scene = ci_scene();
  ASSERT_EQ(scene.walls[1].name, "left side");
  scene.walls[1].removed_at = 0.0;
  const auto dir = temp_path("liggghts_removed_at_start");
  std::filesystem::create_directories(dir);
  const std::string in = read_text(write_liggghts_deck(scene, dir).input);
  EXPECT_FALSE(contains(in, "# left side")) << in;
  EXPECT_FALSE(contains(in, "wall_1")) << in;  // neither written nor unfixed
  EXPECT_TRUE(contains(in, "# right side")) << in;
  std::filesystem::remove_all(dir);
}

TEST(DeckGeometry, CoplanarPlatesFacingOppositeWaysAreOnePlate) {
  // sandpile joins coplanar rectangles whatever their edge order (|n . n'| = 1): so do the decks.
  PlateBox up, down;
  up.level = down.level = 0.2;
  down.sign = -1.0;
  up.lo = Vec3(-0.15, 0.0, 0.0), up.hi = Vec3(0.15, 0.04, 0.0);
  down.lo = Vec3(0.15, 0.0, 0.0), down.hi = Vec3(0.2, 0.04, 0.0);
  const std::vector<PlateBox> one = merged({up, down});
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].lo.x(), -0.15);
  EXPECT_EQ(one[0].hi.x(), 0.2);
  PlateBox apart = down;
  apart.level = 0.3;  // parallel, not coplanar
  EXPECT_EQ(merged({up, apart}).size(), 2u);
}
