#pragma once
// Where `sandpile run` (and sandpile.run in Python) writes: the directory given, or out/<scene
// name> without one; shared so both refuse the same mistakes with the same words.
#include <filesystem>
#include <string>

namespace sandpile::cli {

// `out`, or out/<scene file name without extension> when it is empty.
std::filesystem::path output_directory_of(const std::string& scene, const std::string& out);

// Makes the directory ready: out/<scene name> is ours to create; a named directory may lack only
// its last level (a missing parent is a mistake worth telling); a file there is refused.
// Returns the directory. Put a MadeDirectory (cli/made_directory.hpp) on it first.
std::filesystem::path prepare_output_directory(const std::string& scene, const std::string& out);

}  // namespace sandpile::cli
