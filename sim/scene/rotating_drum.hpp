#pragma once
// The rotating drum (the GranuDrum test's geometry): a drum of inner diameter D and length L,
// its axis along y from (0, 0, 0) to (0, L, 0), closed at both ends
// by discs that turn with it. The fill settles in the still drum; the drum then spins up to a set
// speed and the material's free surface takes its dynamic angle. Every size in units of d.
#include "sim/scene/scene.hpp"

namespace sandpile {

struct RotatingDrum {
  // Required by the scene (no default).
  double diameter = 0.0;     // d, inside
  double length = 0.0;       // d, along y
  double rpm = 0.0;          // turns per minute at full speed, right-handed about +y
  // Optional.
  double spin_from = 1.0;    // s, once the fill has settled
  double spin_ramp = 0.5;    // s from rest to full speed
};

// Adds the drum, its end discs, the fill region inside it and the drum's geometry for the analysis
// to `scene`, for spheres of diameter d.
void build_rotating_drum(const RotatingDrum& drum, double diameter, Scene& scene);

}  // namespace sandpile
