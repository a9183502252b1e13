#include "analysis/surface_profile.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace sandpile {

bool on_plate(const PlateGeometry& plate, const Vec3& x) {
  return x.z() > plate.top && x.x() >= plate.x_min && x.x() <= plate.x_max;
}

std::size_t profile_bin_count(double extent, double bin_width, const std::string& across) {
  const double count = std::floor(extent / bin_width + 1e-9);
  if (!(count <= 1e7)) {
    std::ostringstream why;
    why << "profile bin width " << bin_width << " m gives " << count << " bins " << across
        << "; expected at most 1e7 (the bin is given in diameters: about 1)";
    throw std::invalid_argument(why.str());
  }
  return std::size_t(count);
}

SurfaceProfile surface_profile(const Frame& frame, const PlateGeometry& plate, double bin_width) {
  if (!(bin_width > 0.0)) throw std::invalid_argument("profile bin width must be positive");
  SurfaceProfile profile;
  profile.bin_width = bin_width;
  const double half = 0.5 * (plate.x_max - plate.x_min);
  // Bins start at each edge; a partial last bin next to the centre is dropped. A bin width far
  // below any sphere asks for more bins than memory holds: say so, not run out.
  const std::size_t bins = profile_bin_count(half, bin_width, "on half the plate");
  std::vector<double> left(bins, -1.0), right(bins, -1.0);
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const Vec3& x = frame.position[i];
    if (!on_plate(plate, x)) continue;
    ++profile.heap_particles;
    const double top = x.z() + frame.radius[i] - plate.top;
    profile.heap_height = std::max(profile.heap_height, top);
    const bool is_left = x.x() < plate.centre();
    const double distance = is_left ? x.x() - plate.x_min : plate.x_max - x.x();
    const std::size_t bin = std::size_t(distance / bin_width);
    if (bin >= bins) continue;
    auto& side = is_left ? left : right;
    side[bin] = std::max(side[bin], top);
  }
  for (std::size_t b = 0; b < bins; ++b) {
    const double distance = (double(b) + 0.5) * bin_width;
    if (left[b] >= 0.0) profile.left.push_back({distance, plate.x_min + distance, left[b]});
    if (right[b] >= 0.0) profile.right.push_back({distance, plate.x_max - distance, right[b]});
  }
  return profile;
}

}  // namespace sandpile
