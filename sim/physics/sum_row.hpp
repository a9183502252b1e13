#pragma once
// One particle's force sums in one cache line, as a step forms them (ForceComputation::
// sum_in_team): the force (lanes 0-2), the sum of n x F_t (3-5) and the rolling resistance (6).
// A contact then adds into a body with one vector load, add and store, where three separate
// arrays took seven scalar ones and three lines.
#include "sim/physics/vector.hpp"

namespace sandpile {

// The eight lanes of a SumRow as one vector (GCC's vector extension).
typedef double SumLanes __attribute__((vector_size(64)));

struct alignas(64) SumRow {
  double value[8];

  // The row as one vector, for a contact's one add. GCC lets a vector type alias its element
  // type, so this view of value[] is sound there (not in ISO C++).
  SumLanes& lanes() { return *reinterpret_cast<SumLanes*>(value); }

  // A row's sums before its contacts: the weight, no moment, no rolling resistance.
  static SumRow starting_with(const Vec3& weight) {
    return {{weight.x(), weight.y(), weight.z(), 0.0, 0.0, 0.0, 0.0, 0.0}};
  }
  Vec3 force() const { return Vec3(value[0], value[1], value[2]); }
  Vec3 moment() const { return Vec3(value[3], value[4], value[5]); }  // the sum of n x F_t
  double rolling() const { return value[6]; }
};

}  // namespace sandpile
