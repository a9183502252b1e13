#pragma once
// The plate (and front/rear walls) of a scene with a container, or the base of a heap round an
// axis, as the analysis needs them.
#include <optional>

#include "analysis/axisymmetric_heap.hpp"
#include "analysis/drum_surface.hpp"
#include "analysis/frame.hpp"
#include "sim/scene/scene.hpp"

namespace sandpile {

std::optional<PlateGeometry> plate_of_scene(const Scene& scene);
// The axis and base of a heap that stands round a vertical axis (the lifted cylinder), if the
// scene's container makes one.
std::optional<HeapAxis> heap_axis_of_scene(const Scene& scene);
// The rotating drum of a scene whose container is one, and when its spin became steady (s).
struct SceneDrum {
  DrumAxis axis;
  double steady_from = 0.0;
  // Where its dynamic angle is averaged from by default: one revolution after full speed.
  double averaged_from() const;
};
std::optional<SceneDrum> drum_of_scene(const Scene& scene);

}  // namespace sandpile
