// Checkpoints: a state written, read back and imported continues bit for bit (through a
// rebuild and the gates opening); damaged or foreign checkpoints are refused, never used.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "sim/io/checkpoint.hpp"
#include "sim/physics/time_step.hpp"
#include "sim/scene/random_fill.hpp"
#include "sim/scene/scene_parser.hpp"
#include "sim/simulation.hpp"
#include "temp_files.hpp"

using namespace sandpile;
using namespace sandpile::testing;

namespace {

// The CI scene with its gates opening after 60 steps' worth of time, so a continued run crosses
// a wall removal (and the rebuild it forces).
Scene scene_with_early_gates(const std::string& contact_table = "", const std::string& gates_time = "0.01",
                             const std::string& appended = "") {
  std::ifstream in(std::string(SANDPILE_SOURCE_DIR) + "/data/scenes/zhou2001_ci.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string gates = "gates_open_at = 0.6";
  s.replace(s.find(gates), gates.size(), "gates_open_at = " + gates_time);
  if (!contact_table.empty()) s.replace(s.find("[contact.particle_particle]"), 0, contact_table);
  s += appended;
  return parse_scene(s, "zhou2001_ci (early gates)");
}

void expect_identical(const Simulation& a, const Simulation& b) {
  ASSERT_EQ(a.step(), b.step());
  EXPECT_EQ(a.time(), b.time());
  EXPECT_EQ(a.rebuilds(), b.rebuilds());
  const ParticleArrays &p = a.particles(), &q = b.particles();
  EXPECT_EQ(p.id, q.id);
  EXPECT_EQ(p.position, q.position);
  EXPECT_EQ(p.velocity, q.velocity);
  EXPECT_EQ(p.angular_velocity, q.angular_velocity);
  EXPECT_EQ(p.force, q.force);
  EXPECT_EQ(p.torque, q.torque);
  EXPECT_EQ(a.pair_contacts().tangential_displacement, b.pair_contacts().tangential_displacement);
  EXPECT_EQ(a.wall_contacts().tangential_displacement, b.wall_contacts().tangential_displacement);
  EXPECT_EQ(a.pair_contacts().rolling_spring, b.pair_contacts().rolling_spring);
  EXPECT_EQ(a.wall_contacts().rolling_spring, b.wall_contacts().rolling_spring);
}

std::vector<ParticleSpec> specs_of(const SimulationState& s) {
  std::vector<ParticleSpec> out;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    out.push_back(ParticleSpec{s.particles.position[i], Vec3::Zero(), Vec3::Zero(), 2.0 * s.particles.radius[i]});
  }
  return out;
}

// Runs `scene` for `steps_before`, checkpoints, reads back, and checks the continued run against the
// whole one through the gates' opening at `gates_time`.
void check_continuation(const Scene& scene, int steps_before = 150, double gates_time = 0.01) {
  const auto particles = initial_particles(scene);
  const double dt = choose_time_step(scene, particles).time_step;
  Simulation whole(scene, particles, dt);
  for (int k = 0; k < steps_before; ++k) whole.advance();
  ASSERT_LT(whole.time(), gates_time);  // the gates are still closed at the checkpoint

  Checkpoint written{scene.source_text, scene.source_path, whole.export_state(), {}};
  written.loop.rest_since = 0.125;
  written.loop.written = SnapshotCounts{3, 30, 1234, 56};
  const auto file = temp_path("checkpoint.h5");
  write_checkpoint(file, written);
  EXPECT_FALSE(std::filesystem::exists(file.string() + ".partial"));
  const Checkpoint read = read_checkpoint(file);
  EXPECT_EQ(read.scene_toml, scene.source_text);
  EXPECT_EQ(read.loop.rest_since, std::optional<double>(0.125));
  EXPECT_EQ(read.loop.written.pair_rows, 1234u);
  EXPECT_EQ(read.loop.written.wall_rows, 56u);

  // Built from other particles (as a resumed run is): the imported state replaces them all.
  Simulation resumed(scene, specs_of(read.simulation), dt);
  resumed.import_state(read.simulation);
  expect_identical(whole, resumed);
  const std::uint64_t rebuilds_before = whole.rebuilds();
  for (int k = 0; k < 400; ++k) {
    whole.advance();
    resumed.advance();
    ASSERT_EQ(whole.rebuilds(), resumed.rebuilds()) << "the rebuild schedules part at step " << whole.step();
  }
  EXPECT_GT(whole.time(), gates_time);            // past the gates' removal
  EXPECT_GT(whole.rebuilds(), rebuilds_before);   // and at least one rebuild
  expect_identical(whole, resumed);
}

std::size_t loaded_springs(const ContactList& c) {
  return std::size_t(std::count_if(c.rolling_spring.begin(), c.rolling_spring.end(), [](const Vec3& m) { return !m.isZero(0.0); }));
}

}  // namespace

TEST(Checkpoint, WrittenReadAndImportedStateContinuesBitIdentically) { check_continuation(scene_with_early_gates()); }

TEST(Checkpoint, EpsdRollingSpringsAreSavedAndContinueBitIdentically) {
  // The first spheres land on the plate after about 330 steps: checkpoint after 400, gates at 0.03 s.
  const Scene scene = scene_with_early_gates("[contact]\nrolling_model = \"epsd\"\n", "0.03");
  ASSERT_TRUE(scene.particle_particle.epsd_rolling);
  check_continuation(scene, 400, 0.03);
  // The springs were carried, not merely empty on both sides.
  const auto particles = initial_particles(scene);
  Simulation sim(scene, particles, choose_time_step(scene, particles).time_step);
  for (int k = 0; k < 400; ++k) sim.advance();
  EXPECT_GT(loaded_springs(sim.pair_contacts()) + loaded_springs(sim.wall_contacts()), 0u);
}

// A wall that moves: where it is follows from the time, and the rebuilds its travel calls for
// from the last rebuild's time, which the checkpoint keeps.
TEST(Checkpoint, AMovingWallContinuesBitIdentically) {
  const std::string piston = R"(
[[walls]]
type = "plane"
name = "piston"
point = [0.0, 0.0, 0.9]
normal = [0.0, 0.0, -1.0]
velocity = [0.0, 0.0, -1.5]
ramp = 0.002
)";
  const Scene scene = scene_with_early_gates("", "0.01", piston);
  ASSERT_TRUE(scene.walls.back().motion.translates());
  check_continuation(scene);
}

TEST(Checkpoint, AStateWithoutTheScenesRollingSpringsIsRefused) {
  const Scene constant = scene_with_early_gates(), epsd = scene_with_early_gates("[contact]\nrolling_model = \"epsd\"\n");
  const auto particles = initial_particles(constant);
  const double dt = choose_time_step(constant, particles).time_step;
  Simulation from(constant, particles, dt), into(epsd, particles, dt);
  EXPECT_THROW(into.import_state(from.export_state()), std::runtime_error);
}

TEST(Checkpoint, ADamagedCheckpointIsRefusedNamingTheFile) {
  const Scene scene = scene_with_early_gates();
  const auto particles = initial_particles(scene);
  Simulation sim(scene, particles, choose_time_step(scene, particles).time_step);
  const auto file = temp_path("damaged-checkpoint.h5");
  write_checkpoint(file, Checkpoint{scene.source_text, scene.source_path, sim.export_state(), {}});
  const auto size = std::filesystem::file_size(file);
  for (double fraction : {0.3, 0.6, 0.9}) {
    const auto copy = temp_path("damaged-copy.h5");
    std::filesystem::copy_file(file, copy, std::filesystem::copy_options::overwrite_existing);
    {
      std::fstream out(copy, std::ios::in | std::ios::out | std::ios::binary);
      out.seekp(std::streamoff(double(size) * fraction));
      for (int k = 0; k < 512; ++k) out.put(char(0x5a ^ k));
    }
    try {
      const Checkpoint k = read_checkpoint(copy);
      // Damage that landed only in unused space must leave the state exactly as written.
      EXPECT_EQ(k.simulation.particles.position, sim.particles().position) << fraction;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(copy.string()), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(read_checkpoint(temp_path("no-such-checkpoint.h5")), std::runtime_error);
}

TEST(Checkpoint, AStateOfAnotherSceneIsRefused) {
  const Scene scene = scene_with_early_gates();
  const auto particles = initial_particles(scene);
  const double dt = choose_time_step(scene, particles).time_step;
  Simulation sim(scene, particles, dt);
  SimulationState state = sim.export_state();
  state.wall_removed.pop_back();
  EXPECT_THROW(sim.import_state(state), std::runtime_error);
  state = sim.export_state();
  state.time_step *= 2.0;
  EXPECT_THROW(sim.import_state(state), std::runtime_error);
  state = sim.export_state();
  state.time = 1.0;  // the gates would be gone by then, but the state says they stand
  EXPECT_THROW(sim.import_state(state), std::runtime_error);
}
