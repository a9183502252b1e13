#include "sim/physics/contact_history.hpp"

#include <algorithm>
#include <cstdint>

#include "sim/physics/parallel.hpp"

namespace sandpile {

std::vector<std::uint32_t> rows_of_ids(const std::vector<std::uint32_t>& ids, const std::vector<std::uint32_t>& old_ids) {
  std::uint32_t largest = 0;
  for (std::uint32_t id : old_ids) largest = std::max(largest, id);
  for (std::uint32_t id : ids) largest = std::max(largest, id);
  std::vector<std::uint32_t> row(std::size_t(largest) + 1, kGone);
  for (std::size_t r = 0; r < ids.size(); ++r) row[ids[r]] = std::uint32_t(r);
  return row;
}

void carry_history(const ContactList& old_list, const std::vector<std::uint32_t>& old_ids,
                   const std::vector<std::uint32_t>& row_of_id, ContactList& fresh, bool pairs) {
  const bool tangential = !old_list.tangential_displacement.empty() && !fresh.tangential_displacement.empty();
  const bool rolling = !old_list.rolling_spring.empty() && !fresh.rolling_spring.empty();
  const bool twisting = !old_list.rolling_twist.empty() && !fresh.rolling_twist.empty();
  if (!tangential && !rolling) return;
  // Old row -> new row once per row, not twice per contact through the id.
  std::vector<std::uint32_t> new_row(old_ids.size());
  for (std::size_t r = 0; r < old_ids.size(); ++r) new_row[r] = row_of_id[old_ids[r]];
  const std::int64_t n = std::int64_t(old_list.size());
  parallel_for(n, [&](std::int64_t c) {
    const Vec3 d = tangential ? old_list.tangential_displacement[c] : Vec3::Zero();
    const Vec3 m = rolling ? old_list.rolling_spring[c] : Vec3::Zero();
    const double t = twisting ? old_list.rolling_twist[c] : 0.0;
    if (d.isZero(0.0) && m.isZero(0.0) && t == 0.0) return;
    const std::uint32_t a = new_row[old_list.particle[c]];
    if (a == kGone) return;
    std::uint32_t row = a, partner = old_list.other[c];  // walls keep their index
    bool reversed = false;
    if (pairs) {
      const std::uint32_t b = new_row[old_list.other[c]];
      if (b == kGone) return;
      reversed = b < a;
      row = reversed ? b : a;
      partner = reversed ? a : b;
    }
    for (std::uint32_t k = fresh.by_particle[row]; k < fresh.by_particle[row + 1]; ++k) {
      if (fresh.other[k] != partner) continue;
      if (tangential) fresh.tangential_displacement[k] = reversed ? Vec3(-d) : d;
      if (rolling) fresh.rolling_spring[k] = reversed ? Vec3(-m) : m;
      if (twisting) fresh.rolling_twist[k] = t;
      break;
    }
  });
}

}  // namespace sandpile
