#pragma once
// A wall's prescribed motion: a translation at a velocity and a spin about the wall's own axis
// (the cylinder's axis, the disc's or plane's normal through its point), switched on at `start`,
// ramped linearly to full speed over `ramp` seconds, and ramped down to rest over the same time
// ending at `stop`. A pure function of time, so a checkpoint needs nothing of it, and analysis
// places the walls of any frame from the scene alone.
#include <algorithm>
#include <limits>

#include "sim/physics/vector.hpp"

namespace sandpile {

struct WallMotion {
  Vec3 velocity = Vec3::Zero();  // m/s at full speed
  double spin = 0.0;             // rad/s at full speed, right-handed about the wall's axis
  double start = 0.0;            // s
  double ramp = 0.0;             // s, from rest to full speed (and back before stop)
  double stop = std::numeric_limits<double>::infinity();  // s, at rest again from then on

  bool moves() const { return !velocity.isZero(0.0) || spin != 0.0; }
  bool translates() const { return !velocity.isZero(0.0); }

  // The fraction of full speed at `time`, in [0, 1].
  double speed_fraction(double time) const {
    if (time <= start || time >= stop) return 0.0;
    double up = 1.0, down = 1.0;
    if (ramp > 0.0) {
      up = std::min(1.0, (time - start) / ramp);
      down = std::min(1.0, (stop - time) / ramp);
    }
    return std::min(up, down);
  }
  // The time integral of speed_fraction from 0 to `time` (s): the distance travelled, in units of
  // the full speed. Closed form, so the wall's position has no drift from summed steps.
  double travel(double time) const {
    if (time <= start) return 0.0;
    if (ramp <= 0.0) return std::min(time, stop) - start;
    // A run shorter than two ramps turns at its middle, at the fraction `peak` of full speed.
    const double rise = std::min(ramp, 0.5 * (stop - start));
    const double peak = rise / ramp;
    const double falls_from = stop - rise;
    const double t = std::min(time, stop);
    if (t <= start + rise) return (t - start) * (t - start) / (2.0 * ramp);
    const double risen = rise * rise / (2.0 * ramp);
    if (t <= falls_from) return risen + (t - start - rise);  // the plateau, at full speed
    const double u = t - falls_from;
    return risen + (falls_from - start - rise) + peak * u - u * u / (2.0 * ramp);
  }
};

}  // namespace sandpile
