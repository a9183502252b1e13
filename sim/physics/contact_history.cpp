#include "sim/physics/contact_history.hpp"

#include <algorithm>
#include <cstdint>

#include "sim/physics/parallel.hpp"

namespace sandpile {

std::vector<std::uint32_t> rows_of_ids(std::span<const std::uint32_t> ids, std::span<const std::uint32_t> old_ids) {
  std::uint32_t largest = 0;
  for (std::uint32_t id : old_ids) largest = std::max(largest, id);
  for (std::uint32_t id : ids) largest = std::max(largest, id);
  std::vector<std::uint32_t> row(std::size_t(largest) + 1, kGone);
  for (std::size_t r = 0; r < ids.size(); ++r) row[ids[r]] = std::uint32_t(r);
  return row;
}

namespace {

inline bool nonzero(const Vec3& v) { return (v.x() != 0.0) | (v.y() != 0.0) | (v.z() != 0.0); }

// The carry of old contacts [begin, end), for the histories the lists hold (the flags). The
// contacts with a history, about half of a settled bed's and at random, are first listed without
// a branch; the search of the new row for the partner takes its one match without an early exit.
// Both branches would otherwise be mispredicted about every other contact.
template <bool kTangential, bool kRolling, bool kTwisting>
void carry_block(const ContactList& old_list, const std::uint32_t* new_row, ContactList& fresh, bool pairs,
                 std::int64_t begin, std::int64_t end) {
  std::vector<std::uint32_t> with_history(std::size_t(end - begin));
  std::size_t count = 0;
  for (std::int64_t c = begin; c < end; ++c) {
    with_history[count] = std::uint32_t(c);
    bool kept = false;
    if constexpr (kTangential) kept |= nonzero(old_list.tangential_displacement[c]);
    if constexpr (kRolling) kept |= nonzero(old_list.rolling_spring[c]);
    if constexpr (kTwisting) kept |= old_list.rolling_twist[c] != 0.0;
    count += kept ? 1 : 0;
  }
  const std::uint32_t* const by_particle = fresh.by_particle.data();
  const std::uint32_t* const others = fresh.other.data();
  for (std::size_t e = 0; e < count; ++e) {
    const std::uint32_t c = with_history[e];
    const std::uint32_t a = new_row[old_list.particle[c]];
    if (a == kGone) continue;
    std::uint32_t row = a, partner = old_list.other[c];  // walls keep their index
    bool reversed = false;
    if (pairs) {
      const std::uint32_t b = new_row[old_list.other[c]];
      if (b == kGone) continue;
      reversed = b < a;
      row = reversed ? b : a;
      partner = reversed ? a : b;
    }
    std::uint32_t found = kGone;  // a row holds each partner once
    for (std::uint32_t k = by_particle[row]; k < by_particle[row + 1]; ++k) found = others[k] == partner ? k : found;
    if (found == kGone) continue;
    if constexpr (kTangential) {
      const Vec3& d = old_list.tangential_displacement[c];
      fresh.tangential_displacement[found] = reversed ? Vec3(-d) : d;
    }
    if constexpr (kRolling) {
      const Vec3& m = old_list.rolling_spring[c];
      fresh.rolling_spring[found] = reversed ? Vec3(-m) : m;
    }
    if constexpr (kTwisting) fresh.rolling_twist[found] = old_list.rolling_twist[c];
  }
}

}  // namespace

void carry_history(const ContactList& old_list, std::span<const std::uint32_t> old_ids,
                   const std::vector<std::uint32_t>& row_of_id, ContactList& fresh, bool pairs) {
  const bool tangential = !old_list.tangential_displacement.empty() && !fresh.tangential_displacement.empty();
  const bool rolling = !old_list.rolling_spring.empty() && !fresh.rolling_spring.empty();
  const bool twisting = !old_list.rolling_twist.empty() && !fresh.rolling_twist.empty();
  if (!tangential && !rolling) return;
  // Old row -> new row once per row, not twice per contact through the id.
  std::vector<std::uint32_t> new_row(old_ids.size());
  for (std::size_t r = 0; r < old_ids.size(); ++r) new_row[r] = row_of_id[old_ids[r]];
  // A loop for each combination of the histories held, so none tests a flag per contact.
  using Block = void (*)(const ContactList&, const std::uint32_t*, ContactList&, bool, std::int64_t, std::int64_t);
  static constexpr Block kBlocks[8] = {&carry_block<false, false, false>, &carry_block<false, false, true>,
                                       &carry_block<false, true, false>,  &carry_block<false, true, true>,
                                       &carry_block<true, false, false>,  &carry_block<true, false, true>,
                                       &carry_block<true, true, false>,   &carry_block<true, true, true>};
  const Block block = kBlocks[(tangential ? 4 : 0) + (rolling ? 2 : 0) + (twisting ? 1 : 0)];
  parallel_blocks(std::int64_t(old_list.size()), [&](std::int64_t begin, std::int64_t end) {
    block(old_list, new_row.data(), fresh, pairs, begin, end);
  });
}

}  // namespace sandpile
