#pragma once
// The small, exact probes of the accuracy study (`sandpile study accuracy`, docs/ACCURACY.md):
// each measures one error of the integration against a reference that does not depend on the
// knob being turned, and what that costs in wall time.
//   - a head-on impact of two spheres against Hertz theory (maximum overlap and contact duration in
//     closed form, restitution exactly 1 with no damping);
//   - the energy drift of an undamped, frictionless pack, whose mechanical energy is conserved.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "sim/scene/scene.hpp"

namespace sandpile {

struct ImpactErrors {
  double time_step = 0.0;             // s
  double steps_per_contact = 0.0;     // Hertz contact duration / dt
  double max_overlap_error = 0.0;     // relative, signed
  double duration_error = 0.0;        // relative, signed
  double restitution_error = 0.0;     // e - 1 (no damping: theory gives e = 1)
  bool separated = false;             // false: the spheres never came apart (an unstable step)
};

// Two spheres of `diameter` and the scene's material, undamped and frictionless, meeting head-on
// at relative speed `speed`, integrated at `time_step`: the worst error (largest magnitude, sign
// kept) over eight phases of the first touch within a step.
ImpactErrors hertz_impact_errors(const Material& material, double diameter, double speed, double time_step);

struct EnergyDrift {
  double time_step = 0.0;
  std::size_t particles = 0;
  std::uint64_t steps = 0;
  double wall_seconds = 0.0;
  // max over the span of |E(t) - E(0)|, over the largest kinetic energy seen in the span: the
  // error as a fraction of the energy that moves.
  double relative_drift = 0.0;
  bool finite = true;
};

// The scene (its fill and container, gates kept closed) made of `material`, with no damping, no
// sliding and no rolling friction, run for `span` simulated seconds at `time_step_fraction` x
// min(T_R, t_c) on `threads` OpenMP threads.
EnergyDrift undamped_pack_drift(const std::filesystem::path& scene_file, double time_step_fraction, double span,
                                int threads, const Material& material);

}  // namespace sandpile
