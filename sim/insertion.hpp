#pragma once
// The running side of `[insertion]` (sim/scene/insertion.hpp): at each insertion event it places
// the planned spheres that have fallen due, at random inside the region, each clear of every
// sphere and every wall present, as LIGGGHTS's fix insert/stream and LAMMPS's fix pour promise.
// Spheres go in the plan's order, so those inserted are always the plan's first ones and their
// ids run on from the start's; a sphere that finds no room waits, with those after it, for the
// next event. What it keeps across a checkpoint is two numbers (InsertionProgress).
#include <cstdint>
#include <vector>

#include "sim/physics/particles.hpp"
#include "sim/physics/wall.hpp"
#include "sim/scene/insertion.hpp"

namespace sandpile {

struct InsertionProgress {
  std::uint64_t inserted = 0;   // the plan's first `inserted` spheres are in the run
  std::int64_t last_event = -1;  // the last event that tried to place spheres (-1: none yet)
};

class Inserter {
 public:
  // The inserted spheres get ids first_id, first_id + 1, ... in the plan's order.
  Inserter(const Insertion& insertion, std::uint32_t first_id, std::uint64_t seed, double density);

  // Whether an event at or before `time` has spheres to place that have not been placed.
  bool due(double time) const;
  // Places what the latest event by `time` has due (and what earlier events could not place),
  // with velocity `velocity` (the stream's, less what the step's closing half kick will add).
  // Returns how many it placed.
  std::size_t insert(double time, ParticleArrays& particles, const std::vector<Wall>& walls,
                     const Vec3& velocity);

  std::size_t planned() const { return insertion_.plan.size(); }
  std::size_t inserted() const { return std::size_t(progress_.inserted); }
  double inserted_mass() const;
  const InsertionProgress& progress() const { return progress_; }
  // A checkpoint's progress at `time`; refuses (std::runtime_error) one this stream cannot have reached.
  void restore(const InsertionProgress& progress, double time);

 private:
  std::int64_t event_at(double time) const;  // the latest event at or before `time` (-1 before start)

  Insertion insertion_;
  std::uint32_t first_id_;
  std::uint64_t seed_;
  double density_;
  InsertionProgress progress_;
};

}  // namespace sandpile
