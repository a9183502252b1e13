#include "sim/run_guard.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <utility>

#include "sim/simulation.hpp"

namespace sandpile {
namespace {

std::string header(std::uint64_t step, double time) {
  std::ostringstream s;
  s.precision(9);
  s << "run guard stopped the run at step " << step << " (t = " << time << " s): ";
  return s.str();
}
std::string header(const Simulation& sim) { return header(sim.step(), sim.time()); }

// The first particle whose state is not finite or whose speed (translation, or spin at its
// surface) is above the bound. The comparisons are written so that NaN fails them.
std::optional<std::string> check_particles(const Simulation& sim, double max_speed, double& smallest_radius,
                                           double& largest_radius) {
  const ParticleArrays& p = sim.particles();
  const double limit = max_speed * max_speed;
  const std::size_t n = p.size();
  // One branch-free pass: the largest squared speed, and a sum that is finite exactly when every
  // coordinate and speed is (bounded values cannot overflow it). Only a failure looks closer.
  double worst = 0.0, sum = 0.0, smallest = std::numeric_limits<double>::infinity(), largest = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double speed = p.velocity[i].squaredNorm();
    const double spin = p.angular_velocity[i].squaredNorm() * p.radius[i] * p.radius[i];
    worst = std::max(worst, std::max(speed, spin));
    sum += p.position[i].sum() + speed + spin;
    smallest = std::min(smallest, p.radius[i]);
    largest = std::max(largest, p.radius[i]);
  }
  smallest_radius = smallest;
  largest_radius = largest;
  if (worst <= limit && std::isfinite(sum)) return std::nullopt;
  std::size_t bad = n;
  for (std::size_t i = 0; i < n && bad == n; ++i) {
    const double speed = p.velocity[i].squaredNorm();
    const double spin = p.angular_velocity[i].squaredNorm() * p.radius[i] * p.radius[i];
    if (!(speed <= limit && spin <= limit) || !p.position[i].allFinite()) bad = i;
  }
  if (bad == n) return std::nullopt;  // not reached: the pass above saw something
  std::ostringstream s;
  s.precision(6);
  s << header(sim) << "particle id " << p.id[bad];
  const bool finite = p.position[bad].allFinite() && p.velocity[bad].allFinite() &&
                      p.angular_velocity[bad].allFinite();
  if (!finite) s << " has a non-finite state";
  else s << " moves faster than the bound of " << max_speed << " m/s";
  s << ": position (" << p.position[bad].transpose() << ") m, velocity (" << p.velocity[bad].transpose()
    << ") m/s, angular velocity (" << p.angular_velocity[bad].transpose() << ") rad/s, force ("
    << p.force[bad].transpose() << ") N";
  return s.str();
}

// The first touching contact deeper than the fraction of its smaller radius (or with a NaN overlap).
std::optional<std::string> check_contacts(const Simulation& sim, const ContactList& contacts, bool pairs,
                                          double fraction, double smallest_radius, double& deepest) {
  const ParticleArrays& p = sim.particles();
  // Most contacts are far below the bound for the smallest sphere: only those above it gather radii.
  const double quick = fraction * smallest_radius;
  double deepest_here = deepest;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const double overlap = contacts.overlap[c];
    deepest_here = std::max(deepest_here, overlap);
    if (overlap <= quick) continue;
    const std::uint32_t i = contacts.particle[c];
    const double radius = pairs ? std::min(p.radius[i], p.radius[contacts.other[c]]) : p.radius[i];
    if (overlap <= fraction * radius) continue;
    std::ostringstream s;
    s.precision(6);
    s << header(sim) << "the contact of particle id " << p.id[i] << " with ";
    if (pairs) s << "particle id " << p.id[contacts.other[c]];
    else s << "wall '" << sim.walls()[contacts.other[c]].name << "'";
    s << " overlaps by " << overlap << " m = " << overlap / radius << " of the smaller radius (bound: "
      << fraction << ", [guard] max_overlap); normal force (" << contacts.normal_force[c].transpose()
      << ") N, tangential force (" << contacts.tangential_force[c].transpose() << ") N";
    return s.str();
  }
  deepest = deepest_here;
  return std::nullopt;
}

}  // namespace

RunGuard::RunGuard(const Scene& scene, double impact_speed)
    : max_overlap_fraction_(scene.guard.max_overlap),
      max_speed_(scene.guard.max_speed ? *scene.guard.max_speed
                                       : std::max(kImpactSpeedFactor * impact_speed, kMinSpeedBound)),
      check_every_(scene.guard.check_every) {}

std::optional<std::string> RunGuard::inspect(const Simulation& sim) const {
  double smallest = 0.0, largest = 0.0;
  if (auto bad = check_particles(sim, max_speed_, smallest, largest)) return bad;
  smallest_radius_ = smallest;
  if (!sim.contact_results_current()) {
    // The lists hold an earlier step's overlaps; the kernels noted this one's deepest. (A NaN
    // overlap needs a NaN position, which check_particles has stopped above.)
    const double deepest = sim.deepest_summed_overlap();
    deepest_overlap_ = std::max(deepest_overlap_, deepest);
    if (deepest > max_overlap_fraction_ * smallest) {
      closer_look_ = Suspect{sim.step(), sim.time(), deepest, smallest, smallest == largest};
    }
    return std::nullopt;
  }
  const std::optional<Suspect> suspect = std::exchange(closer_look_, std::nullopt);
  if (auto bad = check_contacts(sim, sim.pair_contacts(), true, max_overlap_fraction_, smallest, deepest_overlap_)) {
    return bad;
  }
  if (auto bad = check_contacts(sim, sim.wall_contacts(), false, max_overlap_fraction_, smallest, deepest_overlap_)) {
    return bad;
  }
  if (suspect && suspect->one_size) {
    std::ostringstream s;
    s.precision(6);
    s << header(suspect->step, suspect->time) << "a contact overlapped by " << suspect->overlap << " m = "
      << suspect->overlap / suspect->radius << " of the spheres' radius (bound: " << max_overlap_fraction_ << ", [guard] max_overlap); by the next step, "
      << "whose contacts the guard kept to name it, none was that deep any more";
    return s.str();
  }
  return std::nullopt;
}

void RunGuard::enforce(const Simulation& sim) const {
  if (auto bad = inspect(sim)) {
    throw RunGuardError(*bad + "\nthe frames already written to run.h5 are all from before this step");
  }
}

std::string RunGuard::overlap_report() const {
  std::ostringstream s;
  s.precision(4);
  s << "deepest overlap seen by the guard: " << deepest_overlap_ << " m = " << deepest_overlap_fraction()
    << " of the smallest radius";
  if (deepest_overlap_fraction() > kLargeOverlap) {
    s << " (warning: above " << kLargeOverlap << ", where the Hertz law's small-overlap assumption is stretched;"
      << " a stiffer material or a smaller load keeps it small)";
  }
  return s.str();
}

std::string RunGuard::describe() const {
  std::ostringstream s;
  s.precision(4);
  s << "stops on NaN/Inf, an overlap above " << max_overlap_fraction_ << " of the smaller radius, or a speed above "
    << max_speed_ << " m/s; checked every " << check_every_ << " step" << (check_every_ > 1 ? "s" : "");
  return s.str();
}

}  // namespace sandpile
