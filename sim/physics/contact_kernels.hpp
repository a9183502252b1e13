#pragma once
// The contact kernels: each evaluates the candidate contacts of a share of the particle rows
// (pairs, or spheres and walls), instantiated for each combination of the scene's effects. The
// stored kernels write each contact's results to its own slot of the list, for the gather
// (force_computation.cpp); the summed ones add them straight into the particles' force sums
// instead, writing only each contact's d_t, except for a contact that touches a row the sums
// leave out (one that a lower thread's block reaches: ForceComputation::sum_in_team).
//
// The two sets are instantiated in two files, contact_kernels_stored.cpp and
// contact_kernels_summed.cpp: in one file together they passed GCC's inlining budget for a unit
// (--param inline-unit-growth), the batch's store stayed a call, and two threads ran the settled
// bed 5% slower.
#include "sim/physics/contact/contact_parameters.hpp"
#include "sim/physics/contact_list.hpp"
#include "sim/physics/effects.hpp"
#include "sim/physics/particles.hpp"
#include "sim/physics/wall.hpp"
#include "sim/physics/work_share.hpp"

namespace sandpile {

struct ForceSums;  // contact_batch.hpp

using PairKernel = void (*)(const ContactParameters&, const ParticleArrays&, ContactList&, double, RowShare,
                            const ForceSums*);
using WallKernel = void (*)(const ContactParameters&, const ParticleArrays&, ContactList&,
                            const std::vector<Wall>&, double, RowShare, const ForceSums*);

namespace contact_kernels {

struct Kernels {
  PairKernel pair;  // for the scene's particle-particle effects
  WallKernel wall;  // for its particle-wall effects
};

Kernels stored(const Effects& effects);  // results to the lists (the sums pointer unused)
Kernels summed(const Effects& effects);  // results into the force sums

}  // namespace contact_kernels
}  // namespace sandpile
