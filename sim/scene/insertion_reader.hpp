#pragma once
// Reads a scene's `[insertion]` table (keys in docs/SCENE.md) into Scene::insertion, with its plan
// drawn and checked. Only the scene readers include it: it needs toml++ through TableReader.
#include "sim/scene/scene.hpp"
#include "sim/scene/toml_table_reader.hpp"

namespace sandpile {

void read_insertion(TableReader t, Scene& scene);

// Reads exactly one of `number_key` (spheres per second) or "mass_rate" (kg/s) into the spec's rate;
// returns the key given, for the checks to blame.
std::string read_stream_rate(TableReader& t, const std::string& number_key, InsertionSpec& spec);

// The keys of `t` a refused stream is blamed on: [insertion]'s own, or the poured_cone container's.
struct StreamKeys {
  std::string region = "region", rate = "rate", count = "count", every = "every";
};

// The plan of `spec` for `scene` (its density and seed), refused through `t` where a batch could
// not be placed: shared by [insertion] and the poured_cone container, which builds its own spec.
Insertion planned_insertion(TableReader& t, const InsertionSpec& spec, const Scene& scene, const StreamKeys& keys);

}  // namespace sandpile
