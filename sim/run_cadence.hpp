#pragma once
// Which steps of a run do what: frames, observables, the guard, the rest test, checkpoints, and
// from these the steps after which something reads the contacts' forces. A step that nobody
// reads them after can leave them unwritten (Simulation::advance), so the run loop and the
// benchmarks that stand for it ask here.
#include <cstdint>

#include "sim/scene/scene.hpp"

namespace sandpile {

// Steps in `seconds` of simulated time, at least one.
std::uint64_t steps_for(double seconds, double time_step);

struct RunCadence {
  // Every how many steps each happens; checkpoint_every 0 means never.
  std::uint64_t frame_every, observe_every, rest_every, guard_every, checkpoint_every;
  std::uint64_t last_step;

  // The rest test's interval, in simulated seconds.
  static constexpr double kRestCheckSeconds = 1e-3;

  RunCadence(const Scene& scene, double time_step, double checkpoint_seconds);
  // A run of the scene with no last step and no checkpoints: what the benchmarks, which time
  // the middle of a run, step as.
  static RunCadence endless(const Scene& scene, double time_step) {
    RunCadence c(scene, time_step, 0.0);
    c.last_step = UINT64_MAX;
    return c;
  }

  // Whether anything reads the contact list's forces, overlaps or rolling resistances after
  // `step`: a frame, the observables, the guard, a checkpoint; the rest test and the last step
  // too, because either can end the run, whose final frame and observables then follow.
  bool reads_contacts_after(std::uint64_t step) const {
    const auto every = [&](std::uint64_t n) { return n > 0 && step % n == 0; };
    return every(frame_every) || every(observe_every) || every(rest_every) || every(guard_every) ||
           every(checkpoint_every) || step >= last_step;
  }
};

}  // namespace sandpile
