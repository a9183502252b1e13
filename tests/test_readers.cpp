// Readers into Frame: LIGGGHTS/LAMMPS dump custom files in any column order, many frames per
// file, every malformed case refused with file, line and problem; and our run.h5 read back.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "temp_files.hpp"
#include <fstream>
#include <sstream>

#include "analysis/formats/dump_reader.hpp"
#include "analysis/formats/run_file_reader.hpp"
#include "scene_fixtures.hpp"
#include "sim/run_driver.hpp"

using namespace sandpile;
using sandpile::testing::write_file;

namespace {

// Two frames of three spheres as LIGGGHTS writes them with
// `dump d all custom 1000 post/dump*.liggghts id type x y z vx vy vz fx fy fz omegax omegay omegaz radius`
// but with the columns shuffled, which dump custom allows.
const char* kLiggghts = R"(ITEM: TIMESTEP
1000
ITEM: NUMBER OF ATOMS
3
ITEM: BOX BOUNDS ff ff ff
-0.2 0.2
0 0.04
0 0.6
ITEM: ATOMS radius id type x y z vx vy vz omegax omegay omegaz
0.005 1 1 0.01 0.02 0.25 0 0 -1 0 0 0
0.005 2 1 -0.01 0.02 0.25 0 0 -1 0 3 0
0.004 3 1 0.0 0.03 0.30 0.5 0 0 0 0 0
ITEM: TIMESTEP
2000
ITEM: NUMBER OF ATOMS
3
ITEM: BOX BOUNDS ff ff ff
-0.2 0.2
0 0.04
0 0.6
ITEM: ATOMS radius id type x y z vx vy vz omegax omegay omegaz
0.005 1 1 0.01 0.02 0.21 0 0 0 0 0 0
0.005 2 1 -0.01 0.02 0.21 0 0 0 0 0 0
0.004 3 1 0.0 0.03 0.22 0 0 0 0 0 1.5
)";

std::string error_of(const std::string& text) {
  const auto path = write_file("bad.dump", text);
  try {
    read_dump_frames(path);
  } catch (const std::runtime_error& e) {
    std::filesystem::remove(path);
    return e.what();
  }
  std::filesystem::remove(path);
  return "";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  return text.replace(text.find(from), from.size(), to);
}

}  // namespace

TEST(DumpReader, ReadsEveryFrameWithColumnsInAnyOrder) {
  const auto path = write_file("ok.dump", kLiggghts);
  const auto frames = read_dump_frames(path);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].step, 1000);
  EXPECT_EQ(frames[1].step, 2000);
  ASSERT_EQ(frames[0].size(), 3u);
  EXPECT_EQ(frames[0].id[2], 3);
  EXPECT_DOUBLE_EQ(frames[0].radius[2], 0.004);
  EXPECT_DOUBLE_EQ(frames[0].position[1].x(), -0.01);
  EXPECT_DOUBLE_EQ(frames[0].velocity[2].x(), 0.5);
  EXPECT_DOUBLE_EQ(frames[0].angular_velocity[1].y(), 3.0);
  EXPECT_DOUBLE_EQ(frames[1].angular_velocity[2].z(), 1.5);
  std::filesystem::remove(path);
}

TEST(DumpReader, LammpsDumpWithoutVelocitiesStillReads) {
  const std::string lammps = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\n"
                             "ITEM: ATOMS id x y z radius\n7 0.5 0.5 0.5 0.01\n";
  const auto path = write_file("lammps.dump", lammps);
  const auto frames = read_dump_frames(path);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].id[0], 7);
  EXPECT_EQ(frames[0].velocity[0], Vec3::Zero());
  std::filesystem::remove(path);
}

TEST(DumpReader, TruncatedFrameNamesTheLine) {
  std::string text = kLiggghts;
  text.resize(text.rfind("0.005 2 1 -0.01 0.02 0.21"));  // the second frame loses two atoms
  EXPECT_NE(error_of(text).find("bad.dump:23: the file ends where atom 2 of 3 was expected"), std::string::npos) << error_of(text);
}

TEST(DumpReader, MissingColumnIsNamed) {
  const std::string message = error_of(replaced(kLiggghts, "ITEM: ATOMS radius id", "ITEM: ATOMS diameter id"));
  EXPECT_NE(message.find("bad.dump:9: the ATOMS header has no column \"radius\""), std::string::npos) << message;
}

TEST(DumpReader, AtomCountMismatchIsNamed) {
  const std::string message = error_of(replaced(kLiggghts, "ITEM: NUMBER OF ATOMS\n3", "ITEM: NUMBER OF ATOMS\n4"));
  EXPECT_NE(message.find("bad.dump:13: NUMBER OF ATOMS says 4 but only 3 atom lines follow"), std::string::npos) << message;
}

TEST(DumpReader, NonNumericFieldIsNamed) {
  const std::string message = error_of(replaced(kLiggghts, "0.004 3 1 0.0 0.03 0.30", "0.004 3 1 0.0 abc 0.30"));
  EXPECT_NE(message.find("bad.dump:12: column y: \"abc\" is not a number"), std::string::npos) << message;
}

TEST(DumpReader, WrongColumnCountAndEmptyFileAreRefused) {
  EXPECT_NE(error_of(replaced(kLiggghts, "0.005 1 1 0.01 0.02 0.25 0 0 -1 0 0 0", "0.005 1 1 0.01")).find("bad.dump:10: expected 12 columns, got 4"),
            std::string::npos);
  EXPECT_NE(error_of("").find("no frames"), std::string::npos);
  EXPECT_NE(error_of("hello\n").find("bad.dump:1: expected \"ITEM: TIMESTEP\""), std::string::npos);
}

TEST(RunFileReader, LastFrameHoldsTheSimulationsFinalState) {
  using namespace sandpile::testing;
  const auto dir = std::filesystem::temp_directory_path() / ("sandpile-reader-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  Scene scene = bare_scene();
  scene.gravity = Vec3(0, 0, -9.81);
  scene.particle_wall = ContactCoefficients{0.6, 1e-4, 0.4};
  scene.walls.push_back(Wall::plane("floor", Vec3::Zero(), Vec3::UnitZ()));
  scene.particles = {sphere(Vec3(0, 0, 0.02)), sphere(Vec3(0.03, 0, 0.01), 0.008, Vec3(0.1, 0, 0))};
  scene.end_time = 0.1;
  scene.output_interval = 0.05;
  std::ostringstream log;
  run_scene(scene, RunOptions{dir, 1, 0.0}, log);
  EXPECT_EQ(count_run_frames(dir / "run.h5"), 3u);
  const Frame last = read_run_frame(dir / "run.h5", -1);
  ASSERT_EQ(last.size(), 2u);
  EXPECT_NEAR(last.time, 0.1, 1e-3);
  EXPECT_DOUBLE_EQ(last.radius[1], 0.004);
  // Both spheres have landed on the floor and touch it: centres just under one radius up.
  EXPECT_LT(last.position[0].z(), 0.005);
  EXPECT_GT(last.position[0].z(), 0.0047);
  EXPECT_LT(last.position[1].z(), 0.004);
  EXPECT_GT(last.position[1].z(), 0.0037);
  std::size_t wall_contacts = 0;
  for (const FrameContact& c : last.contacts) wall_contacts += c.with_wall;
  EXPECT_EQ(wall_contacts, 2u);
  EXPECT_THROW(read_run_frame(dir / "run.h5", 5), std::runtime_error);
  EXPECT_EQ(frame_index_at_time(dir / "run.h5", 0.06), 1);
  EXPECT_FALSE(read_run_scene(dir / "run.h5").has_value()) << "a scene built in code has no text to store";
  std::filesystem::remove_all(dir);
}
