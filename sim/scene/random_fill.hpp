#pragma once
// Random sequential placement of non-overlapping spheres, reproducible from the scene's seed.
#include <cstdint>
#include <vector>

#include "sim/scene/scene.hpp"

namespace sandpile {

// The scene's listed particles followed by its random fill: with a size distribution every
// diameter is drawn first and the spheres are placed largest first, their ids in the drawn order.
// Throws SceneError when the fill does not fit (the message says how many were placed and what
// the region holds).
std::vector<ParticleSpec> initial_particles(const Scene& scene);

}  // namespace sandpile
