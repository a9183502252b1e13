// Bad starting geometry and extreme-but-finite values: a clear error naming the file, the key or
// the spheres, never an overflow, a NaN or a silent explosion; and the gentle separation option.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "scene_fixtures.hpp"
#include "sim/run_driver.hpp"
#include "sim/scene/initial_geometry.hpp"
#include "sim/scene/scene_error.hpp"
#include "sim/scene/scene_limits.hpp"
#include "sim/scene/scene_parser.hpp"
#include "stability_checks.hpp"
#include "temp_files.hpp"

using namespace sandpile;
using namespace sandpile::testing;

namespace {

// A scene with two listed spheres; `extra` replaces or adds tables (later keys are what TOML sees).
std::string scene_text(const std::string& run, const std::string& gravity, const std::string& particles,
                       const std::string& extra = "") {
  return "[run]\n" + run +
         "\n[material]\ndensity = 2500.0\nyoungs_modulus = 2.16e6\npoisson_ratio = 0.3\n"
         "[contact.particle_particle]\nsliding_friction = 0.4\nrolling_friction = 5e-5\ndamping = 0.4\n"
         "[contact.particle_wall]\nsliding_friction = 0.6\nrolling_friction = 1e-4\ndamping = 0.4\n"
         "[gravity]\nacceleration = " + gravity + "\n" + particles + extra +
         "\n[output]\ninterval = 0.01\n";
}

std::string two_spheres(double separation, const std::string& velocity = "[0, 0, 0]", double diameter = 0.01) {
  std::ostringstream s;
  s.precision(17);
  s << "[[particles.list]]\nposition = [0, 0, 0.1]\ndiameter = " << diameter << "\nvelocity = " << velocity
    << "\n[[particles.list]]\nposition = [" << separation << ", 0, 0.1]\ndiameter = " << diameter << "\n";
  return s.str();
}

// The message of the SceneError that `work` throws (empty if none).
template <class Work>
std::string error_of(Work work) {
  try {
    work();
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

std::string run_error(const std::string& text) {
  const Scene scene = parse_scene(text, "bad.toml");
  const auto dir = temp_path("bad-input-run");
  std::filesystem::create_directories(dir);
  std::ostringstream log;
  return error_of([&] { run_scene(scene, RunOptions{dir, 1, 0.0}, log); });
}

const std::string kRun = "end_time = 0.01";
const std::string kDown = "[0, 0, -9.81]";

}  // namespace

TEST(ExtremeValues, HugeGravityIsRefusedNamingTheKey) {
  const std::string e = error_of([] { parse_scene(scene_text(kRun, "[0, 0, -1e300]", two_spheres(0.02)), "bad.toml"); });
  EXPECT_NE(e.find("bad.toml"), std::string::npos) << e;
  EXPECT_NE(e.find("[gravity] acceleration"), std::string::npos) << e;
  EXPECT_NE(e.find("1e+300"), std::string::npos) << e;
}

TEST(ExtremeValues, TinyTimeStepIsRefusedNotOverflowed) {
  const std::string e = run_error(scene_text(kRun + "\ntime_step = 1e-300", kDown, two_spheres(0.02)));
  EXPECT_NE(e.find("[run] end_time"), std::string::npos) << e;
  EXPECT_NE(e.find("time_step = 1e-300"), std::string::npos) << e;
  EXPECT_NE(e.find("steps"), std::string::npos) << e;
}

TEST(ExtremeValues, HugeEndTimeIsRefused) {
  const std::string e = run_error(scene_text("end_time = 1e17", kDown, two_spheres(0.02)));
  EXPECT_NE(e.find("[run] end_time = 1e+17"), std::string::npos) << e;
}

TEST(ExtremeValues, HugeSpeedAndTinyDiameterAreRefusedNamingTheSphere) {
  std::string e = error_of([] { parse_scene(scene_text(kRun, kDown, two_spheres(0.02, "[1e30, 0, 0]")), "bad.toml"); });
  EXPECT_NE(e.find("[particles.list.0] velocity"), std::string::npos) << e;
  e = error_of([] { parse_scene(scene_text(kRun, kDown, two_spheres(0.02, "[0, 0, 0]", 1e-200)), "bad.toml"); });
  EXPECT_NE(e.find("[particles.list.0] diameter"), std::string::npos) << e;
  e = error_of([] {
    parse_scene(scene_text(kRun, kDown, "[[particles.list]]\nposition = [1e9, 0, 0]\ndiameter = 0.01\n"), "bad.toml");
  });
  EXPECT_NE(e.find("[particles.list.0] position"), std::string::npos) << "far outside: " << e;
}

TEST(BadGeometry, OverlappingSpheresAreRefusedWithIdsAndOverlap) {
  // 90% overlapped: centres 0.1 d apart, d_n = 0.9 d = 1.8 R.
  const std::string e = run_error(scene_text(kRun, kDown, two_spheres(0.001)));
  EXPECT_NE(e.find("sphere 0 ([particles.list.0]) and sphere 1 ([particles.list.1])"), std::string::npos) << e;
  EXPECT_NE(e.find("overlap 0.009 m (1.8 x the smaller radius)"), std::string::npos) << e;
}

TEST(BadGeometry, SphereBehindAWallIsRefused) {
  const std::string wall = "[[walls]]\ntype = \"plane\"\nname = \"floor\"\npoint = [0, 0, 0]\nnormal = [0, 0, 1]\n";
  const std::string behind = "[[particles.list]]\nposition = [0, 0, -0.5]\ndiameter = 0.01\n";
  std::string e = run_error(scene_text(kRun, kDown, behind, wall));
  EXPECT_NE(e.find("sphere 0 ([particles.list.0]) has its centre behind wall 'floor': overlap 0.505 m"), std::string::npos) << e;
  // Asking for a separation does not move a sphere half a metre.
  e = run_error(scene_text(kRun, kDown, behind, wall + "[start]\noverlaps = \"separate\"\n"));
  EXPECT_NE(e.find("more than its radius"), std::string::npos) << e;
}

TEST(BadGeometry, ManySpheresInOneCellAreRefusedAndCounted) {
  std::string listed;
  for (int k = 0; k < 10; ++k) listed += "[[particles.list]]\nposition = [0, 0, 0.1]\ndiameter = 0.01\n";
  const std::string e = run_error(scene_text(kRun, kDown, listed));
  EXPECT_NE(e.find("45 starting overlaps"), std::string::npos) << e;  // every pair of the ten
  EXPECT_NE(e.find("and 40 more"), std::string::npos) << e;
}

TEST(BadGeometry, SeparationIsGentleAndBounded) {
  // Three spheres 30% overlapped in a row, one also 30% into the floor: separated, they start with
  // overlaps of at most kSeparatedOverlap R and their velocities (zero), so the run can add at most
  // the elastic energy of those overlaps.
  Scene scene = bare_scene();
  scene.particle_particle = scene.particle_wall = ContactCoefficients{0.4, 5e-5, 0.0};
  scene.walls.push_back(Wall::plane("floor", Vec3::Zero(), Vec3::UnitZ()));
  scene.start.separate_overlaps = true;
  const double r = 0.005, d = 0.01;
  std::vector<ParticleSpec> spheres = {sphere(Vec3(0, 0, 0.7 * r)), sphere(Vec3(0.7 * d, 0, r)), sphere(Vec3(1.4 * d, 0, r))};
  scene.particles = spheres;
  const GeometryReport report = check_initial_geometry(scene, spheres);
  EXPECT_EQ(report.moved, 3u);
  EXPECT_LE(report.largest_move, r);
  EXPECT_LE(report.largest_overlap, kSeparatedOverlap * r);
  const double e_star = scene.material.effective_modulus();
  // Energy bound: every contact (two pairs, one wall) at the largest overlap left, with R* = R.
  const double stored_bound = 3.0 * (8.0 / 15.0) * e_star * std::sqrt(r) * std::pow(kSeparatedOverlap * r, 2.5);
  const double m = sphere_mass(scene, d);
  const double speed_bound = std::sqrt(2.0 * stored_bound / m);
  Simulation sim(scene, spheres, 1e-5);
  StepChecks checks(sim, 1e-9, stored_bound);
  ASSERT_TRUE(run_checked(sim, 2000, checks));
  for (const Vec3& v : sim.particles().velocity) EXPECT_LE(v.norm(), speed_bound);
  EXPECT_LT(speed_bound, 1e-3) << "gentle: well under a millimetre per second";
}

TEST(ExtremeValues, UnknownTangentialModelIsRefusedNamingTheKey) {
  std::string text = scene_text(kRun, kDown, two_spheres(0.02));
  text.replace(text.find("[contact.particle_particle]"), 0, "[contact]\ntangential_model = \"hooke\"\n");
  const std::string e = error_of([&] { parse_scene(text, "bad.toml"); });
  EXPECT_NE(e.find("[contact] tangential_model"), std::string::npos) << e;
  text.replace(text.find("\"hooke\""), 7, "\"linear\"");
  EXPECT_TRUE(parse_scene(text, "ok.toml").particle_wall.linear_tangential);
}
