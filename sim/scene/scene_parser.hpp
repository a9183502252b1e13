#pragma once
// Reads a scene file (TOML, keys documented in docs/SCENE.md) into a validated Scene.
// Every problem is a SceneError naming the file, line, table and key and what was expected.
#include <filesystem>
#include <string>

#include "sim/scene/scene.hpp"

namespace sandpile {

Scene load_scene(const std::filesystem::path& path);
// Parses scene text; `source_name` is what error messages call the file.
Scene parse_scene(const std::string& text, const std::string& source_name);

}  // namespace sandpile
