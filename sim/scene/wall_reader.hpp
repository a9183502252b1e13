#pragma once
// Reads one [[walls]] entry of a scene file (keys in docs/SCENE.md). Only the scene readers
// include it: it needs toml++ through TableReader.
#include <cstddef>

#include "sim/scene/scene.hpp"
#include "sim/scene/toml_table_reader.hpp"

namespace sandpile {

void read_wall(TableReader t, std::size_t index, Scene& scene);

}  // namespace sandpile
