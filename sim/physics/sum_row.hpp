#pragma once
// One particle's force sums in one cache line, as a step forms them (ForceComputation::
// sum_in_team): the force (lanes 0-2), the sum of n x F_t (3-5) and the rolling resistance (6).
// A contact then adds into a body with one vector load, add and store, where three separate
// arrays took seven scalar ones and three lines.
namespace sandpile {

struct alignas(64) SumRow {
  double value[8];
};
// The eight lanes of a SumRow as one vector (GCC's vector extension).
typedef double SumLanes __attribute__((vector_size(64)));

}  // namespace sandpile
