#pragma once
// Scene overrides (`--set table.key=value`, sweep points): applied to the scene file's text
// before it is read, so the scene parser checks the new values like any others, error lines
// still point into the file, and the text stored in run.h5 is the effective scene.
#include <filesystem>
#include <string>
#include <vector>

#include "sim/scene/scene.hpp"

namespace sandpile {

struct SceneOverride {
  std::string key;    // dotted path, e.g. "contact.particle_wall.rolling_friction", "walls.2.remove_at"
  std::string value;  // TOML value text ("2e-4", "[0, 0, -9.81]", "true"); a bare word becomes a string
};

// Parses "key.path=value"; throws SceneError saying what was expected.
SceneOverride parse_override(const std::string& assignment);

// Every key a scene file may hold, as dotted paths ("walls.*.type" for arrays of tables).
const std::vector<std::string>& known_scene_keys();

// Returns `text` with each override applied: an existing value is replaced where it stands, a
// missing key is added to its table, and a closing comment lists the overrides. Throws
// SceneError for a key no scene has (with the closest known keys), an index past an array's
// end, or a value that is not TOML. `source_name` names the file in messages.
std::string apply_overrides(const std::string& text, const std::string& source_name,
                            const std::vector<SceneOverride>& overrides);

// load_scene with overrides; the Scene's source_text is the effective scene.
Scene load_scene_with_overrides(const std::filesystem::path& path, const std::vector<SceneOverride>& overrides);

}  // namespace sandpile
