#pragma once
// The heap's surface on each side of the plate: in bins of fixed width, the height above the
// plate of the highest sphere top. Positions are measured from each side's plate edge towards
// the centre, so both sides rise with distance.
#include <string>
#include <vector>

#include "analysis/frame.hpp"

namespace sandpile {

struct ProfilePoint {
  double distance_from_edge;  // m, bin centre
  double x;                   // m, bin centre
  double height;              // m above the plate top
};

struct SurfaceProfile {
  std::vector<ProfilePoint> left, right;  // each ordered from its edge towards the centre
  double bin_width = 0.0;
  double heap_height = 0.0;         // highest sphere top above the plate
  std::size_t heap_particles = 0;   // centres above the plate top, within its x extent
};

bool on_plate(const PlateGeometry& plate, const Vec3& x);
// The whole bins of bin_width in `extent` (m); a count no memory holds (a bin width far below any
// sphere) is refused with std::invalid_argument, saying where the bins run (`across`: "on half the
// plate").
std::size_t profile_bin_count(double extent, double bin_width, const std::string& across);
// Throws std::invalid_argument for a bin width that is not positive.
SurfaceProfile surface_profile(const Frame& frame, const PlateGeometry& plate, double bin_width);

}  // namespace sandpile
