#pragma once
// Which steps of a run do what: frames, observables, the rest test, checkpoints, and from these
// the steps after which something reads the contacts' forces. A step that nobody reads them after
// can leave them unwritten (Simulation::advance), so the run loop and the benchmarks that stand
// for it ask here. Two readers only the run loop can foresee are its own to add: a rest test
// that may end the run (its final frame follows), and a step the guard asks to look at closely.
#include <cstdint>

#include "sim/scene/scene.hpp"

namespace sandpile {

// Steps in `seconds` of simulated time, at least one.
std::uint64_t steps_for(double seconds, double time_step);

struct RunCadence {
  // Every how many steps each happens; checkpoint_every 0 means never.
  std::uint64_t frame_every, observe_every, rest_every, checkpoint_every;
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
  // `step`: a frame, the observables, a checkpoint, and the last step, whose final frame and
  // observables follow. The guard reads the deepest overlap the step's kernels noted instead
  // (RunGuard::inspect), and the rest test reads speeds.
  bool reads_contacts_after(std::uint64_t step) const {
    const auto every = [&](std::uint64_t n) { return n > 0 && step % n == 0; };
    return every(frame_every) || every(observe_every) || every(checkpoint_every) || step >= last_step;
  }
};

}  // namespace sandpile
