#include "sim/run_cadence.hpp"

#include <algorithm>
#include <cmath>

namespace sandpile {

std::uint64_t steps_for(double seconds, double time_step) {
  return std::max<std::uint64_t>(1, std::uint64_t(std::llround(seconds / time_step)));
}

RunCadence::RunCadence(const Scene& scene, double time_step, double checkpoint_seconds)
    : frame_every(steps_for(scene.output_interval, time_step)),
      observe_every(steps_for(scene.observables_interval, time_step)),
      rest_every(steps_for(kRestCheckSeconds, time_step)),
      checkpoint_every(checkpoint_seconds > 0.0 ? steps_for(checkpoint_seconds, time_step) : 0),
      last_step(std::uint64_t(std::ceil(scene.end_time / time_step - 1e-9))) {}

}  // namespace sandpile
