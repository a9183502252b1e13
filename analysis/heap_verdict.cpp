#include "analysis/heap_verdict.hpp"

#include <iomanip>
#include <sstream>

namespace sandpile {

HeapVerdict heap_verdict(const SurfaceProfile& profile, const AngleResult& result, double diameter) {
  HeapVerdict v;
  std::ostringstream why;
  why << std::setprecision(3);
  if (profile.heap_particles == 0) {
    v.reason = "no spheres on the plate";
    return v;
  }
  if (!(profile.heap_height >= kMinimumHeapHeightDiameters * diameter)) {
    why << "the " << profile.heap_particles << " spheres on the plate stand " << profile.heap_height / diameter
        << " d high at most, less than " << kMinimumHeapHeightDiameters << " d: a layer, not a heap";
    v.reason = why.str();
    return v;
  }
  if (!result.ok) {
    v.reason = "no slope could be fitted: " + result.problem;
    return v;
  }
  if (!(result.angle_degrees - kSignificantSlopeErrors * result.angle_error_degrees > 0.0)) {
    why << "the surface does not rise: its fitted angle " << result.angle_degrees << " +- "
        << result.angle_error_degrees << " degrees is within " << kSignificantSlopeErrors
        << " standard errors of level";
    v.reason = why.str();
    return v;
  }
  v.formed = true;
  return v;
}

}  // namespace sandpile
