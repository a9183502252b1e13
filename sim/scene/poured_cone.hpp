#pragma once
// The lab's poured-cone test (the fixed-funnel method of ISO 4324 and of the pharmacopoeias'
// fixed-base cone): spheres poured from a funnel's outlet at a height above a circular base build
// a cone on it; what the base cannot hold rolls off its edge. The funnel is its outlet: a stream
// of the outlet's diameter leaves it downwards at a stated speed and rate (sim/scene/insertion.hpp),
// so the pour rate is the scene's choice, not the funnel's. Every size in units of d.
#include <optional>

#include "sim/scene/scene.hpp"

namespace sandpile {

struct PouredCone {
  // Required by the scene (no default).
  double base_diameter = 0.0;    // d, the disc the cone stands on (its top at z = 0)
  double drop_height = 0.0;      // d, from the base up to the outlet
  double outlet_diameter = 0.0;  // d, the stream's diameter as it leaves the outlet
  double outlet_speed = 0.0;     // m/s, downwards
  // Optional.
  double pour_from = 0.0;  // s, when the first sphere leaves the outlet
};

// The outlet's region is this many d long along the axis: each insertion event fills one such
// length of stream, which leaves the region before the next.
constexpr double kOutletRegionLength = 2.0;

// The stream's spec for `count` spheres of the scene's sizes (d the scene's d): the outlet region
// above the base's centre and the velocity; `rate` holds the rate the scene gave.
InsertionSpec poured_cone_stream(const PouredCone& test, double d, std::uint64_t count, const Scene& scene,
                                 const InsertionSpec& rate);

// Adds the base with the sink below it and the heap's base to `scene`, for spheres of diameter d.
void build_poured_cone(const PouredCone& test, double d, Scene& scene);

}  // namespace sandpile
