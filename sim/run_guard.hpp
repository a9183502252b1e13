#pragma once
// The run guard: after a step, a scan of the particle and contact arrays that stops the run at once
// on NaN or Inf, an overlap beyond a fraction of the smaller radius, or a speed beyond a bound,
// naming the step, the particles and the contact. Frames already on disk are all good ones: the
// driver checks a state before it writes it.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "sim/scene/scene.hpp"

namespace sandpile {

class Simulation;

// Thrown by RunGuard::enforce; the message is the whole report.
struct RunGuardError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class RunGuard {
 public:
  // Speeds are bounded by scene.guard.max_speed, or else by kImpactSpeedFactor times the impact
  // speed the time step was chosen for (and at least kMinSpeedBound).
  RunGuard(const Scene& scene, double impact_speed);

  static constexpr double kImpactSpeedFactor = 5.0;
  static constexpr double kMinSpeedBound = 1.0;  // m/s, for scenes where nothing is expected to move

  bool due(std::uint64_t step) const { return step % check_every_ == 0; }
  // What is wrong with the state, worded for the user; empty when it is sound. After a step that
  // summed its contacts rather than stored them (Simulation::contact_results_current()), only the
  // deepest overlap of the step is known: within the bound for the smallest sphere, no contact
  // can be deeper than its own bound allows; beyond it, the guard asks for the next step's
  // contacts (wants_contacts()) and looks at each of them there. With spheres of one size the
  // step it saw was over the bound, so it stops the run then even if the contact has eased.
  std::optional<std::string> inspect(const Simulation& simulation) const;
  // Whether the next step must keep its contacts' results and be inspected.
  bool wants_contacts() const { return closer_look_.has_value(); }
  // Throws RunGuardError with inspect()'s report.
  void enforce(const Simulation& simulation) const;
  std::string describe() const;  // the bounds, for the run's header

  double max_overlap_fraction() const { return max_overlap_fraction_; }
  // The deepest overlap the checks have seen (m) and as a fraction of the smallest radius; beyond
  // kLargeOverlap the Hertz law's small-strain assumption is stretched, and the run says so.
  double deepest_overlap() const { return deepest_overlap_; }
  double deepest_overlap_fraction() const { return smallest_radius_ > 0.0 ? deepest_overlap_ / smallest_radius_ : 0.0; }
  static constexpr double kLargeOverlap = 0.1;
  std::string overlap_report() const;
  double max_speed() const { return max_speed_; }

 private:
  double max_overlap_fraction_, max_speed_;
  mutable double deepest_overlap_ = 0.0, smallest_radius_ = 0.0;  // statistics of the checks, not state
  std::uint64_t check_every_;
  // A summed step whose deepest overlap was beyond the bound of the smallest sphere.
  struct Suspect {
    std::uint64_t step;
    double time, overlap, radius;  // the deepest overlap (m), against the radius of the spheres
    bool one_size;                 // every sphere has that radius: the overlap was over the bound
  };
  mutable std::optional<Suspect> closer_look_;
};

}  // namespace sandpile
