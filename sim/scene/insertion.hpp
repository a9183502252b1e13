#pragma once
// Spheres poured into a running scene (`[insertion]`, docs/SCENE.md): from a region (a funnel's
// mouth, a box) at a number or mass rate, with an initial velocity, until a count or a time, as
// LIGGGHTS's fix insert/stream and LAMMPS's fix pour do. The scene states the stream; the plan
// below fixes, before the run, every sphere's diameter and the time it is due, so the count and
// the mass are exact and known to the snapshot file and to checkpoints from the start.
// sim/insertion.hpp places them as the run reaches them.
#include <cstdint>
#include <optional>
#include <vector>

#include "sim/physics/vector.hpp"
#include "sim/scene/occupancy_grid.hpp"
#include "sim/scene/size_distribution.hpp"
#include "sim/scene/unit_uniform.hpp"

namespace sandpile {

// Where the inserted spheres' bodies go: wholly inside a box or a finite cylinder.
struct InsertionRegion {
  enum class Shape { box, cylinder };
  Shape shape = Shape::box;
  Vec3 min = Vec3::Zero(), max = Vec3::Zero();  // box corners (m)
  Vec3 base_centre = Vec3::Zero();              // cylinder: the centre of one end face (m)
  Vec3 axis = Vec3::UnitZ();                    // cylinder: unit, from that face into the region
  double radius = 0.0, height = 0.0;            // cylinder (m)

  double volume() const;
  // Whether a sphere of radius r fits wholly inside.
  bool holds_sphere(double r) const;
  // A candidate centre for a sphere of radius r, from three uniform numbers in [0, 1): uniform
  // over the centres that keep the sphere inside (the cylinder's round side by rejection: empty
  // when the draw falls outside it).
  std::optional<Vec3> centre(double r, double u1, double u2, double u3) const;
  // The region's extent along a unit direction (to cross it at a speed, and for the time step).
  double extent_along(const Vec3& direction) const;
  // The corners of its bounding box (the time step's free fall, the inserter's search box).
  Vec3 lower_corner() const;
  Vec3 upper_corner() const;
};

// Tries per sphere before it waits for the next event (LIGGGHTS's fix insert's maxattempt is of
// this order).
constexpr int kInsertionTriesPerSphere = 1000;

// Up to kInsertionTriesPerSphere centres for a sphere of radius r drawn uniformly in the region; the first
// clear of the grid's spheres and accepted by `clear` (the walls), or nothing. The runtime places
// with it, and the scene's check of its largest batch dry-runs it in the empty region.
template <class Clear>
std::optional<Vec3> draw_clear_centre(const InsertionRegion& region, const OccupancyGrid& grid, double r,
                                      std::mt19937_64& engine, Clear clear) {
  for (int tries = 0; tries < kInsertionTriesPerSphere; ++tries) {
    const double u1 = unit_uniform(engine), u2 = unit_uniform(engine), u3 = unit_uniform(engine);
    const auto x = region.centre(r, u1, u2, u3);
    if (x && !grid.overlaps(*x, r) && clear(*x)) return x;
  }
  return std::nullopt;
}

// The stream as the scene states it.
struct InsertionSpec {
  InsertionRegion region;
  Vec3 velocity = Vec3::Zero();  // m/s, every sphere's velocity as it appears
  double start = 0.0;            // s, when the first sphere is due
  double every = 0.0;            // s between insertion events (each places what has fallen due)
  // One rate: spheres per second, or kg per second.
  std::optional<double> number_rate, mass_rate;
  // One end: a count of spheres, or the time after which no sphere is due.
  std::optional<std::uint64_t> count;
  std::optional<double> until;
  // The spheres' sizes: [particles]'s diameter or size distribution.
  double diameter = 0.0;
  std::optional<SizeDistributionSpec> size_distribution;

  // Event e happens at start + e every and places the spheres due by then; the first event that
  // covers a due time. The runtime and the scene's checks share these, so they group alike.
  double event_time(std::int64_t event) const { return start + double(event) * every; }
  std::int64_t first_event_covering(double due) const;
};

// Event k's engine: its own seed sequence from the scene's seed and k, so a resumed run draws
// what the uninterrupted one drew without storing an engine.
std::mt19937_64 insertion_event_engine(std::uint64_t seed, std::int64_t event);

// Every sphere of the stream, in the order of their ids: sphere k's diameter and the time it
// falls due (non-decreasing). Drawn from the scene's seed on a stream of its own, so the fill
// is the same with or without an insertion.
struct InsertionPlan {
  std::vector<double> diameters;
  std::vector<double> due;
  double total_mass = 0.0;  // kg, at the scene's density
  std::size_t due_by(double time) const;  // how many are due at `time`
  std::size_t size() const { return diameters.size(); }
};

// The spheres a stream can hold at most (its plan and their snapshot rows are kept in memory).
constexpr std::uint64_t kMaxInsertedSpheres = 10'000'000;

// How many spheres the stream would pour at most, before any is drawn (the smallest sphere's
// mass bounds a mass rate's count): a plan beyond kMaxInsertedSpheres is refused unbuilt.
double most_spheres(const InsertionSpec& spec, double density);

InsertionPlan plan_insertion(const InsertionSpec& spec, double density, std::uint64_t seed);

// The most spheres one insertion event must place, and their volume against the region's: the
// scene refuses a stream whose batches could not be placed without overlap.
struct BatchLoad {
  std::size_t largest_batch = 0;
  std::size_t first = 0;        // the largest batch: plan entries first .. first + largest_batch - 1
  std::int64_t event = 0;       // and its event
  double solid_fraction = 0.0;  // the largest batch's sphere volume over the region's volume
};
BatchLoad largest_batch(const InsertionSpec& spec, const InsertionPlan& plan);
// How many of the largest batch the runtime's placement puts into the empty region (from that
// event's engine): a thin region jams below the volume bound (centres in a slab place as discs).
std::size_t placed_in_empty_region(const InsertionSpec& spec, const InsertionPlan& plan, const BatchLoad& load,
                                   std::uint64_t seed);

struct Insertion {
  InsertionSpec spec;
  InsertionPlan plan;
  // When the event that places the last sphere comes, if none waits (s): the at-rest stop is not
  // checked before it (and not while a sphere is still to pour).
  double last_event_time() const {
    return plan.due.empty() ? spec.start : spec.event_time(spec.first_event_covering(plan.due.back()));
  }
};

}  // namespace sandpile
