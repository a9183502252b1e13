// libFuzzer target: any bytes as a scene file. A SceneError is the expected answer to bad input;
// any other exception, a crash or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/scene/scene_error.hpp"
#include "sim/scene/scene_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const sandpile::Scene scene = sandpile::parse_scene(std::string(reinterpret_cast<const char*>(data), size), "fuzz.toml");
    (void)scene.largest_diameter();
  } catch (const sandpile::SceneError&) {
  }
  return 0;
}
