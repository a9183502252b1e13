#include "sim/insertion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "sim/scene/occupancy_grid.hpp"

namespace sandpile {
namespace {

bool clear_of_walls(const std::vector<Wall>& walls, double time, const Vec3& x, double r) {
  for (const Wall& w : walls) {
    if (!is_active(w, time)) continue;
    const auto touch = closest_point(w, x, false);
    // A signed distance below r is a touch or a centre behind a one-sided wall: refused either way.
    if (touch && touch->distance < r) return false;
  }
  return true;
}

}  // namespace

Inserter::Inserter(const Insertion& insertion, std::uint32_t first_id, std::uint64_t seed, double density)
    : insertion_(insertion), first_id_(first_id), seed_(seed), density_(density) {}

std::int64_t Inserter::event_at(double time) const {
  const InsertionSpec& spec = insertion_.spec;
  if (time < spec.start) return -1;
  // The scene keeps (end - start) / every far below 2^53; the clamp only guards the cast.
  const double e = std::floor((time - spec.start) / spec.every);
  return e < 9.0e18 ? std::int64_t(e) : std::numeric_limits<std::int64_t>::max();
}

bool Inserter::due(double time) const {
  if (progress_.inserted >= planned()) return false;
  const std::int64_t e = event_at(time);
  return e > progress_.last_event && insertion_.plan.due_by(insertion_.spec.event_time(e)) > progress_.inserted;
}

std::size_t Inserter::insert(double time, ParticleArrays& particles, const std::vector<Wall>& walls,
                             const Vec3& velocity) {
  if (!due(time)) return 0;
  const std::int64_t e = event_at(time);
  progress_.last_event = e;
  const InsertionPlan& plan = insertion_.plan;
  const InsertionRegion& region = insertion_.spec.region;
  const std::size_t first = std::size_t(progress_.inserted), end = plan.due_by(insertion_.spec.event_time(e));
  double largest = *std::max_element(plan.diameters.begin() + first, plan.diameters.begin() + end);
  for (double r : particles.radius) largest = std::max(largest, 2.0 * r);
  // The spheres that could touch a new one: those within a largest diameter of the region.
  const Vec3 lo = region.lower_corner().array() - largest, hi = region.upper_corner().array() + largest;
  OccupancyGrid grid(largest);
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const Vec3& x = particles.position[i];
    if ((x.array() >= lo.array()).all() && (x.array() <= hi.array()).all()) grid.add(x, particles.radius[i]);
  }
  std::mt19937_64 engine = insertion_event_engine(seed_, e);
  std::size_t placed = 0;
  for (std::size_t k = first; k < end; ++k) {
    const double r = 0.5 * plan.diameters[k];
    const auto x = draw_clear_centre(region, grid, r, engine, [&](const Vec3& c) { return clear_of_walls(walls, time, c, r); });
    if (!x) break;  // it and those after it wait for the next event, keeping the ids in order
    grid.add(*x, r);
    particles.add(first_id_ + std::uint32_t(k), *x, velocity, Vec3::Zero(), r, density_);
    ++placed;
  }
  progress_.inserted += placed;
  return placed;
}

double Inserter::inserted_mass() const {
  double mass = 0.0;
  for (std::size_t k = 0; k < inserted(); ++k) {
    const double d = insertion_.plan.diameters[k];
    mass += density_ * std::numbers::pi * d * d * d / 6.0;
  }
  return mass;
}

void Inserter::restore(const InsertionProgress& progress, double time) {
  auto refuse = [](const std::string& what) {
    throw std::runtime_error("the saved state does not fit this scene's [insertion]: " + what);
  };
  if (progress.inserted > planned()) {
    refuse("it has inserted " + std::to_string(progress.inserted) + " spheres of a stream of " + std::to_string(planned()));
  }
  if (progress.last_event < -1 || progress.last_event > event_at(time)) refuse("its last event is not one before its time");
  const std::size_t due = progress.last_event < 0 ? 0 : insertion_.plan.due_by(insertion_.spec.event_time(progress.last_event));
  if (progress.inserted > due) refuse("it has inserted more spheres than were due by its last event");
  progress_ = progress;
}

}  // namespace sandpile
