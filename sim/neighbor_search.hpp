#pragma once
// Cell list feeding a Verlet list with skin: candidates are pairs closer than the sum of radii
// plus the skin, so the list stays valid until some particle has moved half the skin.
#include <vector>

#include "sim/contact_list.hpp"
#include "sim/particles.hpp"
#include "sim/wall.hpp"

namespace sandpile {

// Re-orders the particle rows by cell (for memory locality), dropping rows whose `keep` is false.
void sort_by_cell(ParticleArrays& particles, double cell_size, const std::vector<bool>& keep);

// Half list: each touching-or-near pair once, with particle < other (row indices).
void find_pair_candidates(const ParticleArrays& particles, double skin, ContactList& pairs);

// Active walls within radius + skin of each particle.
void find_wall_candidates(const ParticleArrays& particles, const std::vector<Wall>& walls,
                          double time, double skin, ContactList& wall_contacts);

}  // namespace sandpile
