#pragma once
// The starting positions checked before the first step: spheres that overlap each other or a wall
// (or sit behind one) beyond a tolerated resting overlap are refused with their ids and overlap,
// or, where the scene asks for it ([start] overlaps = "separate"), pushed apart gently.
#include <cstddef>
#include <vector>

#include "sim/scene/scene.hpp"

namespace sandpile {

struct GeometryReport {
  std::size_t moved = 0;            // spheres the separation moved
  double largest_move = 0.0;        // m
  double largest_overlap = 0.0;     // m, what is left (at most kSeparatedOverlap of a radius)
};

// After a separation no overlap is above this fraction of the smaller radius.
constexpr double kSeparatedOverlap = 1e-4;

// Throws SceneError listing the offending spheres (ids, scene table, partner, overlap as a length
// and as a fraction of the smaller radius) when an overlap is beyond scene.start.tolerated_overlap.
// With scene.start.separate_overlaps the spheres are moved instead: positions only (velocities are
// kept, so no energy is added), each by at most its radius; more than that is still refused.
GeometryReport check_initial_geometry(const Scene& scene, std::vector<ParticleSpec>& particles);

}  // namespace sandpile
