// Scene overrides (--set): values replaced where they stand, missing keys added, typos refused
// with the closest known key, bad values refused by the scene parser's own checks.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sim/scene/scene_error.hpp"
#include "sim/scene/scene_overrides.hpp"
#include "sim/scene/scene_parser.hpp"

using namespace sandpile;

namespace {

const std::filesystem::path kBase = std::filesystem::path(SANDPILE_SOURCE_DIR) / "data/scenes/zhou2001_base.toml";

std::string base_text() {
  std::ifstream in(kBase);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string error_of(const std::vector<SceneOverride>& overrides) {
  try {
    load_scene_with_overrides(kBase, overrides);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SceneOverrides, ReplaceValuesKeepingEverythingElse) {
  const Scene plain = load_scene(kBase);
  const Scene s = load_scene_with_overrides(
      kBase, {{"contact.particle_wall.rolling_friction", "2e-4"}, {"container.thickness", "8"}, {"run.seed", "7"},
              {"particles.count", "4000"}, {"gravity.acceleration", "[0, 0, -1.62]"}});
  EXPECT_EQ(s.particle_wall.rolling_friction, 2e-4);
  EXPECT_EQ(s.particle_particle.rolling_friction, plain.particle_particle.rolling_friction);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.fill->count, 4000u);
  EXPECT_EQ(s.gravity.z(), -1.62);
  // The rear wall moved from y = 4 d to y = 8 d: the box is twice as thick.
  double rear = 0.0;
  for (const Wall& w : s.walls) rear = std::max(rear, w.point.y());
  double plain_rear = 0.0;
  for (const Wall& w : plain.walls) plain_rear = std::max(plain_rear, w.point.y());
  EXPECT_NEAR(rear, 2.0 * plain_rear, 1e-12);
  // The stored text is the effective scene: it reads back to the same values and says how it came about.
  const Scene again = parse_scene(s.source_text, "again.toml");
  EXPECT_EQ(again.particle_wall.rolling_friction, 2e-4);
  EXPECT_EQ(again.fill->count, 4000u);
  EXPECT_NE(s.source_text.find("--set container.thickness=8"), std::string::npos);
}

TEST(SceneOverrides, LineNumbersOfTheFileAreKept) {
  const std::string text = base_text();
  const std::string out = apply_overrides(text, "base.toml", {{"material.density", "500"}});
  const auto lines = [](const std::string& t) { return std::count(t.begin(), t.end(), '\n'); };
  // Only the closing comment (a blank line and one line) is added.
  EXPECT_EQ(lines(out), lines(text) + 2);
  EXPECT_NE(out.find("density = 500           # kg/m^3"), std::string::npos) << out;
}

TEST(SceneOverrides, MissingKeysAndTablesAreAdded) {
  const Scene s = load_scene_with_overrides(
      kBase, {{"container.fill_clearance", "1.5"}, {"run.neighbor_skin", "0.5"}, {"sink.below_height", "0.05"}});
  EXPECT_NEAR(s.neighbor_skin, 0.5 * 0.010, 1e-15);
  EXPECT_EQ(*s.sink_below_height, 0.05);
}

// The base scene has no [contact] header, only [contact.particle_particle] and [contact.particle_wall]:
// a key of [contact] itself must land in [contact], not in the sub-table toml++ places it at.
TEST(SceneOverrides, KeysOfATableMadeOnlyBySubTablesLandInThatTable) {
  ASSERT_EQ(base_text().find("[contact]"), std::string::npos) << "the case needs a scene without [contact]";
  const Scene s = load_scene_with_overrides(kBase, {{"contact.tangential_model", "linear"}});
  EXPECT_TRUE(s.particle_particle.linear_tangential);
  EXPECT_TRUE(s.particle_wall.linear_tangential);
  const Scene plain = load_scene_with_overrides(kBase, {{"contact.tangential_model", "mindlin"}});
  EXPECT_FALSE(plain.particle_particle.linear_tangential);
  const Scene epsd = load_scene_with_overrides(kBase, {{"contact.rolling_model", "epsd"}, {"contact.rolling_damping", "0.2"}});
  EXPECT_TRUE(epsd.particle_particle.epsd_rolling && epsd.particle_wall.epsd_rolling);
  EXPECT_EQ(epsd.particle_wall.rolling_damping_ratio, 0.2);
  const Scene constant = load_scene_with_overrides(kBase, {{"contact.rolling_model", "constant"}});
  EXPECT_FALSE(constant.particle_particle.epsd_rolling || constant.particle_wall.epsd_rolling);
}

TEST(SceneOverrides, BareWordsAreStrings) {
  const Scene s = load_scene_with_overrides(kBase, {{"run.time_step", "auto"}});
  EXPECT_FALSE(s.time_step.has_value());
}

TEST(SceneOverrides, TyposAreRefusedWithTheClosestKey) {
  const std::string e = error_of({{"contact.particle_wall.rolling_fricton", "2e-4"}});
  EXPECT_NE(e.find("no scene has this key"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean contact.particle_wall.rolling_friction"), std::string::npos) << e;
  // The table left out: the same last name elsewhere is offered.
  const std::string t = error_of({{"container.seed", "2"}});
  EXPECT_NE(t.find("run.seed"), std::string::npos) << t;
}

TEST(SceneOverrides, ImpossibleValuesAreRefusedByTheParserAtTheFilesLine) {
  const std::string e = error_of({{"contact.particle_particle.sliding_friction", "-0.1"}});
  // Line 17 of the base scene holds the particle-particle sliding friction.
  const std::string text = base_text();
  std::size_t line = 1;
  for (std::size_t i = 0; i < text.find("sliding_friction = 0.4"); ++i) line += text[i] == '\n';
  EXPECT_NE(e.find("zhou2001_base.toml:" + std::to_string(line) + ": [contact.particle_particle] sliding_friction"),
            std::string::npos) << e;
  EXPECT_NE(error_of({{"particles.count", "\"many\""}}).find("count"), std::string::npos);
  EXPECT_NE(error_of({{"run.end_time", "[1, 2"}}).find("not a TOML value"), std::string::npos);
  EXPECT_NE(error_of({{"walls.0.remove_at", "1"}}).find("[walls]"), std::string::npos);
}

TEST(SceneOverrides, AssignmentSyntax) {
  const SceneOverride o = parse_override("container.thickness = 8");
  EXPECT_EQ(o.key, "container.thickness");
  EXPECT_EQ(o.value, "8");
  EXPECT_THROW(parse_override("container.thickness"), SceneError);
  EXPECT_THROW(parse_override("=3"), SceneError);
}

TEST(SceneOverrides, EveryKnownKeyIsDocumented) {
  std::ifstream in(std::filesystem::path(SANDPILE_SOURCE_DIR) / "docs/SCENE.md");
  std::stringstream s;
  s << in.rdbuf();
  for (const std::string& key : known_scene_keys()) {
    const std::string name = key.substr(key.rfind('.') + 1);
    EXPECT_NE(s.str().find("`" + name), std::string::npos) << key;
  }
}
