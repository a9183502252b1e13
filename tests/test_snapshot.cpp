// run.h5 is H5MD-shaped, holds what the simulation held, and a run killed mid-way leaves every
// flushed frame readable.
#include <gtest/gtest.h>

#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scene_fixtures.hpp"
#include "sim/observables.hpp"
#include "sim/run_driver.hpp"
#include "sim/scene/scene_parser.hpp"
#include "sim/io/snapshot_writer.hpp"

using namespace sandpile;
using namespace sandpile::testing;

namespace {

std::filesystem::path fresh_directory(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("sandpile-test-" + name + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::vector<hsize_t> dims_of(hid_t file, const char* path) {
  const hid_t set = H5Dopen2(file, path, H5P_DEFAULT);
  if (set < 0) return {};
  const hid_t space = H5Dget_space(set);
  std::vector<hsize_t> dims(H5Sget_simple_extent_ndims(space));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Sclose(space);
  H5Dclose(set);
  return dims;
}

template <class T>
std::vector<T> read_all(hid_t file, const char* path, hid_t type) {
  const hid_t set = H5Dopen2(file, path, H5P_DEFAULT);
  const hid_t space = H5Dget_space(set);
  std::vector<T> out(H5Sget_simple_extent_npoints(space));
  H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Sclose(space);
  H5Dclose(set);
  return out;
}

Scene two_sphere_scene() {
  Scene s = bare_scene();
  s.gravity = Vec3(0, 0, -9.81);
  s.particle_particle = ContactCoefficients{0.4, 5e-5, 0.4};
  s.particle_wall = ContactCoefficients{0.6, 1e-4, 0.4};
  s.walls.push_back(Wall::plane("floor", Vec3::Zero(), Vec3::UnitZ()));
  // Stacked exactly on the vertical: balanced, and damped to rest well before the end.
  s.particles = {sphere(Vec3(0, 0, 0.0049)), sphere(Vec3(0, 0, 0.0148))};
  s.end_time = 0.25;
  s.output_interval = 0.05;
  s.observables_interval = 0.01;
  return s;
}

}  // namespace

TEST(Snapshot, RunWritesH5mdParticlesContactsAndSummary) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const auto dir = fresh_directory("run");
  const Scene scene = two_sphere_scene();
  std::ostringstream log;
  const RunSummary summary = run_scene(scene, RunOptions{dir, 1, 0.0}, log);
  EXPECT_NE(log.str().find("effects: hertz, normal-damping, tangential-history"), std::string::npos) << log.str();

  const hid_t file = H5Fopen((dir / "run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  EXPECT_GT(H5Aexists_by_name(file, "h5md", "version", H5P_DEFAULT), 0);
  // 0, 0.05, ..., 0.25: six frames of two particles.
  EXPECT_EQ(summary.frames, 6u);
  EXPECT_EQ(dims_of(file, "particles/all/position/value"), (std::vector<hsize_t>{6, 2, 3}));
  EXPECT_EQ(dims_of(file, "particles/all/position/time"), (std::vector<hsize_t>{6}));
  EXPECT_EQ(dims_of(file, "particles/all/radius/value"), (std::vector<hsize_t>{6, 2}));
  const auto time = read_all<double>(file, "particles/all/position/time", H5T_NATIVE_DOUBLE);
  EXPECT_NEAR(time.back(), 0.25, summary.time_step);  // the end, to within a step
  const auto radius = read_all<double>(file, "particles/all/radius/value", H5T_NATIVE_DOUBLE);
  EXPECT_DOUBLE_EQ(radius[0], 0.005);

  // The upper sphere rests on the lower one, which rests on the floor: in the last frame one
  // pair contact and one wall contact carry (together) the weight of both.
  const auto pair_count = read_all<std::int64_t>(file, "contacts/particle_particle/count", H5T_NATIVE_INT64);
  const auto wall_count = read_all<std::int64_t>(file, "contacts/particle_wall/count", H5T_NATIVE_INT64);
  ASSERT_EQ(pair_count.size(), 6u);
  EXPECT_EQ(pair_count.back(), 1);
  EXPECT_EQ(wall_count.back(), 1);
  const auto wall_first = read_all<std::int64_t>(file, "contacts/particle_wall/first", H5T_NATIVE_INT64);
  const auto wall_force = read_all<double>(file, "contacts/particle_wall/normal_force", H5T_NATIVE_DOUBLE);
  const double weight = 2.0 * sphere_mass(scene, 0.01) * 9.81;
  EXPECT_NEAR(wall_force[3 * wall_first.back() + 2], weight, 0.01 * weight);

  // Provenance: the scene text.
  EXPECT_GT(H5Aexists_by_name(file, "parameters", "scene_path", H5P_DEFAULT), 0);
  EXPECT_EQ(dims_of(file, "observables/kinetic_energy/value").size(), 1u);
  H5Fclose(file);

  std::ifstream json(dir / "summary.json");
  std::string text((std::istreambuf_iterator<char>(json)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"particle_steps_per_second\""), std::string::npos);
  EXPECT_NE(text.find("\"at_rest\": false"), std::string::npos);
  // The time spent writing is part of the run's wall time, and this run wrote frames in its loop.
  EXPECT_GT(summary.output_seconds, 0.0);
  EXPECT_LE(summary.output_seconds, summary.wall_seconds);
  EXPECT_NE(text.find("\"output_seconds\""), std::string::npos);
  // The timeline: one entry at each multiple of the output interval the loop reached (0.05 ..
  // 0.25, the end; none at t = 0), in order, and its wall clock within the run's.
  ASSERT_EQ(summary.timeline.size(), 5u) << text;
  for (std::size_t k = 0; k < summary.timeline.size(); ++k) {
    EXPECT_NEAR(summary.timeline[k].time, 0.05 * double(k + 1), summary.time_step);
    EXPECT_EQ(summary.timeline[k].step, std::uint64_t(std::llround(summary.timeline[k].time / summary.time_step)));
    EXPECT_EQ(summary.timeline[k].particles, 2u);
    if (k > 0) EXPECT_GE(summary.timeline[k].wall_seconds, summary.timeline[k - 1].wall_seconds);
    // The lists are built before the first step and never unbuilt: the count starts at one at
    // least and does not fall.
    EXPECT_GE(summary.timeline[k].rebuilds, k > 0 ? summary.timeline[k - 1].rebuilds : 1u);
  }
  EXPECT_LE(summary.timeline.back().wall_seconds, summary.wall_seconds);
  EXPECT_LE(summary.timeline.back().rebuilds, summary.rebuilds);
  EXPECT_NE(text.find("\"neighbor_rebuilds\": "), std::string::npos);
  EXPECT_NE(text.find("\"timeline\": ["), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Snapshot, KilledRunLeavesItsFlushedFramesReadable) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const auto dir = fresh_directory("killed");
  const auto path = dir / "run.h5";
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The child writes three frames and dies without closing anything, as a killed run would.
    const Scene scene = two_sphere_scene();
    Simulation sim(scene, scene.particles, 1e-5);
    auto* writer = new SnapshotWriter(path, sim, "test", true);
    for (int frame = 0; frame < 3; ++frame) {
      for (int k = 0; k < 100; ++k) sim.advance();
      writer->write_frame(sim);
    }
    _exit(0);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, H5P_DEFAULT);
  ASSERT_GE(file, 0) << "the file of a killed run could not be opened";
  EXPECT_EQ(dims_of(file, "particles/all/position/value"), (std::vector<hsize_t>{3, 2, 3}));
  const auto x = read_all<double>(file, "particles/all/position/value", H5T_NATIVE_DOUBLE);
  for (double v : x) EXPECT_TRUE(std::isfinite(v));
  H5Fclose(file);
  std::filesystem::remove_all(dir);
}
