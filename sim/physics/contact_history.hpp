#pragma once
// Carries contact history across neighbour-list rebuilds: the tangential displacement d_t and,
// under the EPSD rolling model, the rolling spring torque M_k and twist M_tw. Rows change at a
// rebuild (the particles are re-sorted by cell, and sunk ones dropped), so each contact of the
// old list is found in the new one through the particles' ids: old row -> id -> new row, then
// the new row's few candidates are scanned for its partner. The new list stores each pair as
// (lower row, higher row), so a pair may come back the other way round: d_t and M_k, quantities
// on `particle`, then flip sign; M_tw does not, as the normal and the relative spin both flip.
// Each old contact lands in its own new slot, so the carry runs in parallel, with no sort.
#include <cstdint>
#include <span>
#include <vector>

#include "sim/physics/contact_list.hpp"

namespace sandpile {

// For each particle id in `old_ids`, its row in `ids` (after the rebuild), or kGone if the
// rebuild dropped it.
constexpr std::uint32_t kGone = 0xffffffffu;
std::vector<std::uint32_t> rows_of_ids(std::span<const std::uint32_t> ids, std::span<const std::uint32_t> old_ids);

// Copies the non-zero histories of `old_list` (rows of the particles whose ids were `old_ids`)
// into `fresh` (built after prepare() and its index_by_particle(); rows through `row_of_id`).
// Contacts not found again start at zero. `pairs`: particle pairs; else particle-wall contacts,
// whose `other` is a wall index.
void carry_history(const ContactList& old_list, std::span<const std::uint32_t> old_ids,
                   const std::vector<std::uint32_t>& row_of_id, ContactList& fresh, bool pairs);

}  // namespace sandpile
