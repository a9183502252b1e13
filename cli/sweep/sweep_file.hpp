#pragma once
// A sweep file (data/sweeps/*.toml, docs/STUDY.md): a base scene, one variable or the product of
// two (each a scene key with its values and the keys that follow it), the seeds, and a --quick
// profile. Expanded into points; every point's scene is read before anything runs.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/scene/scene_overrides.hpp"

namespace sandpile {

struct SweepFollower {
  std::string key;
  double factor = 1.0;  // the follower's value is factor x the variable's value
};

struct SweepVariable {
  std::string name;  // a column of the results table
  std::string key;
  std::vector<double> values;
  // A variable whose values are words (a model name such as "linear"): `words` holds them, and
  // `values` their positions 0, 1, ... A word variable has no followers.
  std::vector<std::string> words;
  std::vector<SweepFollower> followers;

  // The scene override's text for one of `values`.
  std::string text(double value) const;
};

struct SweepPoint {
  std::size_t index = 0;
  std::vector<double> values;  // one per variable
  std::uint64_t seed = 1;
  bool base = false;           // every varied key at the base scene's value
  std::vector<SceneOverride> overrides;  // fixed ones, the variables and followers, run.seed
  std::string signature() const;         // the overrides as text: a finished point must match it
};

struct Sweep {
  std::filesystem::path file;
  std::string name, description;
  std::filesystem::path scene;
  bool quick = false;
  int seeds = 3, base_seeds = 5;
  std::vector<SceneOverride> fixed;
  std::vector<SweepVariable> variables;
  std::vector<SweepPoint> points;
};

// Reads and expands a sweep file (the [quick] profile with quick = true). Throws SceneError
// naming the file, line and key for a malformed file.
Sweep load_sweep(const std::filesystem::path& file, bool quick);
// Reads every point's scene (unknown keys, impossible values); throws SceneError naming the point.
void validate_sweep(const Sweep& sweep);
// Text for a number in a scene override: integers without a decimal point (counts), else shortest.
std::string override_value(double v);

}  // namespace sandpile
