#pragma once
// The free surface of the material in a rotating drum, seen along the drum's axis: in bins across
// the drum, the highest sphere top; a line fitted to the middle half of the surface's chord (where
// the surface is flat in the rolling regime, away from the material carried up the wall and the
// toe) gives the dynamic angle of repose, counted positive where the surface rises towards the
// side the material rides up (the way the drum's bottom moves). docs/ANALYSIS.md.
#include <vector>

#include "analysis/frame.hpp"
#include "analysis/repose_angle.hpp"
#include "analysis/surface_profile.hpp"

namespace sandpile {

// The drum: axis along +y through x = z = 0, turning right-handed about +y when spin > 0.
struct DrumAxis {
  double radius = 0.0;  // m, inside
  double spin = 0.0;    // rad/s; its sign says which way the surface rises
};

struct DrumSurface {
  std::vector<ProfilePoint> surface;  // every bin with a sphere, by x; distance_from_edge unused
  std::vector<ProfilePoint> fitted;   // the middle half of the chord
  SideFit fit;                        // height against x
  double angle_degrees = 0.0;         // atan of the slope, positive rising against the bottom's motion
  bool ok = false;
  std::string problem;
};

// Throws std::invalid_argument for a bin width that is not positive.
DrumSurface drum_surface(const Frame& frame, const DrumAxis& drum, double bin_width);

// The dynamic angle of a run: the surface of every frame from `from` (s) on, and the mean, sd and
// se of the angles fitted (sd and se need two; frames of one run are correlated, so se is a lower
// bound of the mean's error).
struct DrumFrameAngle {
  double time = 0.0;
  std::int64_t step = 0;
  DrumSurface surface;
};
struct DrumDynamicAngle {
  std::vector<DrumFrameAngle> frames;  // those at or after `from`
  std::size_t fitted = 0;
  double mean_degrees = 0.0, sd_degrees = 0.0, se_degrees = 0.0;
};
DrumDynamicAngle drum_dynamic_angle(const std::vector<Frame>& frames, const DrumAxis& drum, double bin_width,
                                    double from);

}  // namespace sandpile
