#include "sim/insertion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "sim/scene/occupancy_grid.hpp"
#include "sim/scene/unit_uniform.hpp"

namespace sandpile {
namespace {

// Tries per sphere before it waits for the next event (LIGGGHTS's fix insert's maxattempt is
// of this order). A batch the scene accepted (sim/scene/insertion.cpp: at most kMaxBatchFraction
// of the region's volume) fails only where earlier spheres still sit in the region.
constexpr int kTriesPerSphere = 1000;

// Event e's engine: its own seed sequence from the scene's seed and e, so a resumed run draws what
// the uninterrupted one drew without storing an engine.
std::mt19937_64 event_engine(std::uint64_t seed, std::int64_t event) {
  const std::uint64_t e = std::uint64_t(event);
  std::seed_seq sequence{std::uint32_t(seed), std::uint32_t(seed >> 32), std::uint32_t(0x696E73),
                         std::uint32_t(e), std::uint32_t(e >> 32)};
  return std::mt19937_64(sequence);
}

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
  if (time < insertion_.spec.start) return -1;
  return std::int64_t(std::floor((time - insertion_.spec.start) / insertion_.spec.every));
}

bool Inserter::due(double time) const {
  if (progress_.inserted >= planned()) return false;
  const std::int64_t e = event_at(time);
  return e > progress_.last_event && insertion_.plan.due_by(event_time(e)) > progress_.inserted;
}

std::size_t Inserter::insert(double time, ParticleArrays& particles, const std::vector<Wall>& walls,
                             const Vec3& velocity) {
  if (!due(time)) return 0;
  const std::int64_t e = event_at(time);
  progress_.last_event = e;
  const InsertionPlan& plan = insertion_.plan;
  const std::size_t first = std::size_t(progress_.inserted), end = plan.due_by(event_time(e));
  double largest = *std::max_element(plan.diameters.begin() + first, plan.diameters.begin() + end);
  for (double r : particles.radius) largest = std::max(largest, 2.0 * r);
  // The spheres that could touch a new one: those within a largest diameter of the region.
  const Vec3 lo = insertion_.spec.region.lower_corner().array() - largest;
  const Vec3 hi = insertion_.spec.region.upper_corner().array() + largest;
  OccupancyGrid grid(largest);
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const Vec3& x = particles.position[i];
    if ((x.array() >= lo.array()).all() && (x.array() <= hi.array()).all()) grid.add(x, particles.radius[i]);
  }
  std::mt19937_64 engine = event_engine(seed_, e);
  std::size_t placed = 0;
  for (std::size_t k = first; k < end; ++k) {
    const double r = 0.5 * plan.diameters[k];
    bool done = false;
    for (int tries = 0; tries < kTriesPerSphere && !done; ++tries) {
      const double u1 = unit_uniform(engine), u2 = unit_uniform(engine), u3 = unit_uniform(engine);
      const auto x = insertion_.spec.region.centre(r, u1, u2, u3);
      if (!x || grid.overlaps(*x, r) || !clear_of_walls(walls, time, *x, r)) continue;
      grid.add(*x, r);
      particles.add(first_id_ + std::uint32_t(k), *x, velocity, Vec3::Zero(), r, density_);
      done = true;
    }
    if (!done) break;  // it and those after it wait for the next event, keeping the ids in order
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

void Inserter::restore(const InsertionProgress& progress) {
  if (progress.inserted > planned()) {
    throw std::runtime_error("the saved state does not fit this scene: it has inserted " +
                             std::to_string(progress.inserted) + " spheres of a stream of " +
                             std::to_string(planned()));
  }
  progress_ = progress;
}

}  // namespace sandpile
