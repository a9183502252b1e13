// Sweep files: points are the product of the variables times the seeds, followers move with
// their variable, the base condition gets its own seed count, and a bad file or value is refused
// before anything runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include "cli/sweep/sweep_file.hpp"
#include "sim/scene/scene_error.hpp"
#include "temp_files.hpp"

using namespace sandpile;

namespace {

std::filesystem::path write_sweep(const std::string& name, const std::string& body) {
  const auto path = sandpile::testing::temp_path("sweep-" + name);  // removed when the test ends
  std::ofstream(path) << "scene = \"" << SANDPILE_SOURCE_DIR << "/data/scenes/zhou2001_base.toml\"\n" << body;
  return path;
}

std::string value_of(const SweepPoint& p, const std::string& key) {
  for (const SceneOverride& o : p.overrides) {
    if (o.key == key) return o.value;
  }
  return "";
}

}  // namespace

TEST(SweepFile, ProductOfTwoVariablesTimesSeedsWithFollowers) {
  const auto path = write_sweep("product.toml", R"(
seeds = 3
base_seeds = 5
[[vary]]
key = "contact.particle_particle.sliding_friction"
values = [0.4, 0.6]
[[vary.follow]]
key = "contact.particle_wall.sliding_friction"
factor = 1.5
[[vary]]
key = "contact.particle_particle.rolling_friction"
values = [2.5e-5, 5e-5]
[[vary.follow]]
key = "contact.particle_wall.rolling_friction"
factor = 2
)");
  const Sweep s = load_sweep(path, false);
  // (0.4, 5e-5) is the base scene's own pair: 5 seeds; the other three pairs 3 each.
  ASSERT_EQ(s.points.size(), 3u * 3u + 5u);
  std::size_t base = 0;
  for (const SweepPoint& p : s.points) base += p.base;
  EXPECT_EQ(base, 5u);
  const SweepPoint& last = s.points.back();
  EXPECT_EQ(value_of(last, "contact.particle_particle.sliding_friction"), "0.6");
  EXPECT_EQ(value_of(last, "contact.particle_wall.sliding_friction"), "0.9");  // 1.5 x 0.6, not 0.8999999999999999
  EXPECT_EQ(value_of(last, "contact.particle_wall.rolling_friction"), "1e-04");
  EXPECT_EQ(value_of(last, "run.seed"), "3");
  validate_sweep(s);  // every point's scene reads
}

TEST(SweepFile, CountsFollowThicknessAsIntegers) {
  const auto path = write_sweep("thickness.toml", R"(
[[vary]]
key = "container.thickness"
values = [4, 8]
[[vary.follow]]
key = "particles.count"
factor = 500
)");
  const Sweep s = load_sweep(path, false);
  EXPECT_EQ(value_of(s.points.back(), "particles.count"), "4000");
  EXPECT_EQ(s.points.size(), 5u + 3u);
  validate_sweep(s);
}

// A model name as the variable: each word becomes the override's text (a TOML string when the
// scene is read), the points keep the words' order, and words take no followers.
TEST(SweepFile, WordValuesBecomeStringOverrides) {
  const auto path = write_sweep("words.toml", R"(
[[vary]]
name = "model"
key = "contact.tangential_model"
values = ["mindlin", "linear"]
)");
  const Sweep s = load_sweep(path, false);
  ASSERT_EQ(s.points.size(), 2u * 3u);  // the base scene names no model, so neither word is its base
  EXPECT_EQ(value_of(s.points.front(), "contact.tangential_model"), "mindlin");
  EXPECT_EQ(value_of(s.points.back(), "contact.tangential_model"), "linear");
  EXPECT_EQ(s.variables[0].text(s.points.back().values[0]), "linear");
  validate_sweep(s);
  const auto followed = write_sweep("words_follow.toml", R"(
[[vary]]
key = "contact.tangential_model"
values = ["mindlin", "linear"]
[[vary.follow]]
key = "run.seed"
factor = 2
)");
  EXPECT_THROW(load_sweep(followed, false), SceneError);
  const auto bad_word = write_sweep("words_bad.toml", R"(
[[vary]]
key = "contact.tangential_model"
values = ["mindlin", "cubic"]
)");
  EXPECT_THROW(validate_sweep(load_sweep(bad_word, false)), SceneError);
}

TEST(SweepFile, TooFewSeedsAndUnknownKeysAreRefusedBeforeRunning) {
  EXPECT_THROW(load_sweep(write_sweep("seeds.toml", "seeds = 2\n"), false), SceneError);
  EXPECT_THROW(load_sweep(write_sweep("extra.toml", "seedz = 3\n"), false), SceneError);
  const Sweep typo = load_sweep(write_sweep("typo.toml", R"(
[[vary]]
key = "contact.particle_particle.rolling_fricton"
values = [1e-5]
)"), false);
  try {
    validate_sweep(typo);
    FAIL() << "a misspelt key was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean contact.particle_particle.rolling_friction"), std::string::npos)
        << e.what();
  }
  const Sweep impossible = load_sweep(write_sweep("negative.toml", R"(
[[vary]]
key = "material.density"
values = [2500, -1]
)"), false);
  EXPECT_THROW(validate_sweep(impossible), SceneError);
  // 20000 spheres of 1 d do not fit in the 40 d x 4 d x 39.5 d fill region (a solid fraction of 1.7).
  const Sweep crowded = load_sweep(write_sweep("crowded.toml", R"(
[[vary]]
key = "particles.count"
values = [20000]
)"), false);
  EXPECT_THROW(validate_sweep(crowded), SceneError);
}

TEST(SweepFile, QuickProfileNeedsAQuickTable) {
  EXPECT_THROW(load_sweep(write_sweep("noquick.toml", ""), true), SceneError);
  const Sweep q = load_sweep(std::filesystem::path(SANDPILE_SOURCE_DIR) / "data/sweeps/fig4_rolling_friction.toml", true);
  EXPECT_EQ(q.points.size(), 2u);  // one mu_s, two mu_r, one seed
  EXPECT_NE(q.scene.string().find("zhou2001_ci.toml"), std::string::npos);
}

TEST(SweepFile, EveryStudySweepFileReads) {
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(SANDPILE_SOURCE_DIR) / "data/sweeps")) {
    for (bool quick : {false, true}) {
      const Sweep s = load_sweep(entry.path(), quick);
      EXPECT_FALSE(s.points.empty()) << entry.path();
      validate_sweep(s);
    }
  }
}
