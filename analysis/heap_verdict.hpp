#pragma once
// Whether there is a heap to give an angle for. A run whose spheres all rolled off leaves a layer
// on the plate, and a line fitted to a layer's bumps gives a small angle of either sign with a
// large error: reporting it as an angle of repose (the study once printed -2.5 +- 4.4 degrees at
// mu_r,pp = 0) is wrong. Such an outcome is "no heap", with the reason, and a calibration can
// treat it as censored.
#include <string>

#include "analysis/repose_angle.hpp"

namespace sandpile {

// A heap must stand this many diameters above the plate at its highest; less is a layer or two.
constexpr double kMinimumHeapHeightDiameters = 2.0;
// And its fitted angle must rise this many standard errors above zero.
constexpr double kSignificantSlopeErrors = 2.0;

struct HeapVerdict {
  bool formed = false;
  std::string reason;  // why not, when not formed
};

// `result` is the angle fitted to `profile` (any criterion); `diameter` the d of the heap.
HeapVerdict heap_verdict(const SurfaceProfile& profile, const AngleResult& result, double diameter);

}  // namespace sandpile
