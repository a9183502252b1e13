#include "analysis/fields/field_grid.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace sandpile {

FieldGrid FieldGrid::covering(const Vec3& lo, const Vec3& hi, double spacing, std::size_t max_points) {
  if (!(std::isfinite(spacing) && spacing > 0.0)) throw std::invalid_argument("the grid spacing must be a positive number of metres");
  FieldGrid grid;
  grid.origin = lo;
  grid.spacing = spacing;
  double total = 1.0;
  for (int a = 0; a < 3; ++a) {
    if (!(std::isfinite(lo[a]) && std::isfinite(hi[a]) && hi[a] >= lo[a])) {
      throw std::invalid_argument("the grid's bounds must be finite, each upper one at or above the lower");
    }
    const double along = std::ceil((hi[a] - lo[a]) / spacing - 1e-9) + 1.0;
    total *= along;
    if (total > double(max_points)) {
      std::ostringstream message;
      message << "a grid spacing of " << spacing << " m gives more than " << max_points
              << " points over the box: give a coarser spacing";
      throw std::invalid_argument(message.str());
    }
    grid.points[a] = int(along);
  }
  return grid;
}

}  // namespace sandpile
