#pragma once
// The plate (and front/rear walls) of a scene with a container, as the analysis needs them.
#include <optional>

#include "analysis/frame.hpp"
#include "sim/scene/scene.hpp"

namespace sandpile {

std::optional<PlateGeometry> plate_of_scene(const Scene& scene);

}  // namespace sandpile
