// Contact history across a rebuild (sim/physics/contact_history.hpp): each old contact's d_t
// and rolling springs land on the same pair in the new list, found by particle id, with the
// sign of the quantities on `particle` flipped when the pair comes back the other way round.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <tuple>
#include <vector>

#include "sim/physics/contact_history.hpp"

namespace sandpile {
namespace {

ContactEffects sliding_and_torsion() {
  ContactEffects e;
  e.tangential = e.rolling = e.epsd_rolling = e.rolling_torsion = true;
  return e;
}

// A list of the given (particle, other) rows over `rows` particles, prepared and indexed.
ContactList list_of(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& contacts, std::size_t rows) {
  ContactList l;
  for (const auto& [a, b] : contacts) {
    l.particle.push_back(a);
    l.other.push_back(b);
  }
  l.prepare(sliding_and_torsion());
  l.index_by_particle(rows);
  return l;
}

TEST(ContactHistory, RowsOfIdsFollowTheNewOrderAndMarkTheDropped) {
  const std::vector<std::uint32_t> ids = {5, 2}, old_ids = {2, 9, 5};
  const auto row = rows_of_ids(ids, old_ids);
  ASSERT_EQ(row.size(), 10u);
  EXPECT_EQ(row[5], 0u);
  EXPECT_EQ(row[2], 1u);
  EXPECT_EQ(row[9], kGone);
}

TEST(ContactHistory, APairKeptInItsOrderKeepsItsSigns) {
  // Old rows: id 3, id 7; new rows: id 3, id 9, id 7. Pair (id 3, id 7) was (0, 1), is now (0, 2).
  ContactList old = list_of({{0, 1}}, 2);
  old.tangential_displacement[0] = Vec3(1e-6, -2e-6, 3e-6);
  old.rolling_spring[0] = Vec3(0, 4e-7, 0);
  old.rolling_twist[0] = -5e-7;
  const std::vector<std::uint32_t> old_ids = {3, 7}, new_ids = {3, 9, 7};
  ContactList fresh = list_of({{0, 1}, {0, 2}, {1, 2}}, 3);
  carry_history(old, old_ids, rows_of_ids(new_ids, old_ids), fresh, true);
  EXPECT_EQ(fresh.tangential_displacement[1], old.tangential_displacement[0]);
  EXPECT_EQ(fresh.rolling_spring[1], old.rolling_spring[0]);
  EXPECT_EQ(fresh.rolling_twist[1], old.rolling_twist[0]);
  // The other candidates, new pairs, start at zero.
  for (int c : {0, 2}) {
    EXPECT_TRUE(fresh.tangential_displacement[c].isZero(0.0));
    EXPECT_TRUE(fresh.rolling_spring[c].isZero(0.0));
    EXPECT_EQ(fresh.rolling_twist[c], 0.0);
  }
}

TEST(ContactHistory, APairStoredTheOtherWayRoundFlipsWhatActsOnParticle) {
  // Old rows: id 7, id 3, pair (0, 1) on id 7. New rows: id 3, id 7: the pair is (0, 1) on id 3.
  ContactList old = list_of({{0, 1}}, 2);
  old.tangential_displacement[0] = Vec3(1e-6, -2e-6, 3e-6);
  old.rolling_spring[0] = Vec3(0, 4e-7, 0);
  old.rolling_twist[0] = -5e-7;
  const std::vector<std::uint32_t> old_ids = {7, 3}, new_ids = {3, 7};
  ContactList fresh = list_of({{0, 1}}, 2);
  carry_history(old, old_ids, rows_of_ids(new_ids, old_ids), fresh, true);
  EXPECT_EQ(fresh.tangential_displacement[0], Vec3(-1e-6, 2e-6, -3e-6));
  EXPECT_EQ(fresh.rolling_spring[0], Vec3(0, -4e-7, 0));
  EXPECT_EQ(fresh.rolling_twist[0], -5e-7);  // along the normal, which flipped too
}

TEST(ContactHistory, ADroppedParticleTakesItsContactsWithIt) {
  ContactList old = list_of({{0, 1}, {1, 2}}, 3);
  old.tangential_displacement[0] = Vec3(1e-6, 0, 0);
  old.tangential_displacement[1] = Vec3(0, 2e-6, 0);
  const std::vector<std::uint32_t> old_ids = {4, 5, 6}, new_ids = {5, 6};  // id 4 sank
  ContactList fresh = list_of({{0, 1}}, 2);
  carry_history(old, old_ids, rows_of_ids(new_ids, old_ids), fresh, true);
  EXPECT_EQ(fresh.tangential_displacement[0], Vec3(0, 2e-6, 0));
}

TEST(ContactHistory, WallContactsKeepTheirWallAndNeverFlip) {
  // Old rows: id 7 (touching wall 2), id 3; new rows: id 3, id 7, whose candidates are walls 0 and 2.
  ContactList old = list_of({{0, 2}}, 2);
  old.tangential_displacement[0] = Vec3(1e-6, -2e-6, 0);
  const std::vector<std::uint32_t> old_ids = {7, 3}, new_ids = {3, 7};
  ContactList fresh = list_of({{0, 2}, {1, 0}, {1, 2}}, 2);
  carry_history(old, old_ids, rows_of_ids(new_ids, old_ids), fresh, false);
  EXPECT_TRUE(fresh.tangential_displacement[0].isZero(0.0));  // id 3 on wall 2: another contact
  EXPECT_TRUE(fresh.tangential_displacement[1].isZero(0.0));  // id 7 on wall 0
  EXPECT_EQ(fresh.tangential_displacement[2], Vec3(1e-6, -2e-6, 0));
}

TEST(ContactHistory, OnlyATwistIsStillCarried) {
  ContactList old = list_of({{0, 1}}, 2);
  old.rolling_twist[0] = 2e-7;  // d_t and M_k zero
  const std::vector<std::uint32_t> ids = {4, 5};
  ContactList fresh = list_of({{0, 1}}, 2);
  carry_history(old, ids, rows_of_ids(ids, ids), fresh, true);
  EXPECT_EQ(fresh.rolling_twist[0], 2e-7);
}

// A history whose only non-zero component is one axis (sliding along a vertical wall leaves
// d_t with a z alone) is a history, for a pair kept in its order, a pair stored the other way
// round, and a wall contact.
TEST(ContactHistory, AHistoryOnOneAxisAloneIsCarried) {
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 d = Vec3::Zero(), m = Vec3::Zero();
    d[axis] = 3e-7, m[axis] = -2e-7;
    for (const bool flip : {false, true}) {
      ContactList old = list_of({{0, 1}}, 2);
      old.tangential_displacement[0] = d;
      old.rolling_spring[0] = m;
      const std::vector<std::uint32_t> old_ids = {3, 7}, new_ids = flip ? std::vector<std::uint32_t>{7, 3} : old_ids;
      ContactList fresh = list_of({{0, 1}}, 2);
      carry_history(old, old_ids, rows_of_ids(new_ids, old_ids), fresh, true);
      EXPECT_EQ(fresh.tangential_displacement[0], flip ? Vec3(-d) : d) << "axis " << axis;
      EXPECT_EQ(fresh.rolling_spring[0], flip ? Vec3(-m) : m) << "axis " << axis;
    }
    ContactList old_wall = list_of({{0, 0}}, 1);
    old_wall.tangential_displacement[0] = d;
    ContactList fresh_wall = list_of({{0, 0}}, 1);
    const std::vector<std::uint32_t> ids = {5};
    carry_history(old_wall, ids, rows_of_ids(ids, ids), fresh_wall, false);
    EXPECT_EQ(fresh_wall.tangential_displacement[0], d) << "axis " << axis;
  }
}

// Many contacts, half of them with a d_t, over rows shuffled and partly dropped, with only d_t
// held (sliding friction without the EPSD springs): each lands on the pair of the same two ids,
// signed by which id is `particle` now, as a search by ids over the whole new list finds it.
TEST(ContactHistory, ShuffledRowsCarryEachHistoryToThePairOfTheSameIds) {
  ContactEffects sliding;
  sliding.tangential = true;
  const std::uint32_t n = 300;
  std::mt19937 rng(3);
  std::vector<std::uint32_t> old_ids(n);
  for (std::uint32_t r = 0; r < n; ++r) old_ids[r] = 1000 + r;
  std::vector<std::uint32_t> new_ids;  // a shuffle of the ids, every seventh dropped
  for (std::uint32_t r = 0; r < n; ++r) {
    if (r % 7 != 3) new_ids.push_back(old_ids[r]);
  }
  std::shuffle(new_ids.begin(), new_ids.end(), rng);
  // The same id pairs in both lists: each row with the 4 rows after it (a half list by row).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> id_pairs;
  for (std::uint32_t r = 0; r + 4 < n; ++r) {
    for (std::uint32_t k = 1; k <= 4; ++k) id_pairs.emplace_back(1000 + r, 1000 + r + k);
  }
  ContactList old;
  for (const auto& [a, b] : id_pairs) old.particle.push_back(a - 1000), old.other.push_back(b - 1000);
  old.prepare(sliding);
  std::uniform_real_distribution<double> u(-1e-6, 1e-6);
  for (std::size_t c = 0; c < old.size(); ++c) {
    if (c % 2 == 0) old.tangential_displacement[c] = Vec3(u(rng), u(rng), u(rng));
  }
  const auto row_of_id = rows_of_ids(new_ids, old_ids);
  ContactList fresh;
  std::vector<std::tuple<std::uint32_t, std::uint32_t, std::size_t>> by_row;  // (lower row, higher row, pair)
  for (std::size_t k = 0; k < id_pairs.size(); ++k) {
    const std::uint32_t a = row_of_id[id_pairs[k].first], b = row_of_id[id_pairs[k].second];
    if (a == kGone || b == kGone) continue;
    by_row.emplace_back(std::min(a, b), std::max(a, b), k);
  }
  std::sort(by_row.begin(), by_row.end());
  for (const auto& [lo, hi, k] : by_row) fresh.particle.push_back(lo), fresh.other.push_back(hi);
  fresh.prepare(sliding);
  fresh.index_by_particle(new_ids.size());
  carry_history(old, old_ids, row_of_id, fresh, true);
  int carried = 0;
  for (std::size_t c = 0; c < fresh.size(); ++c) {
    const auto& [lo, hi, k] = by_row[c];
    const Vec3 before = old.tangential_displacement[k];  // old contact k is id pair k, in id order
    const bool flipped = new_ids[lo] != id_pairs[k].first;
    EXPECT_EQ(fresh.tangential_displacement[c], flipped ? Vec3(-before) : before) << "contact " << c;
    carried += before.isZero(0.0) ? 0 : 1;
  }
  EXPECT_GT(carried, 200);
}

TEST(ContactHistory, TakeHistoryLeavesTheResultStorageBehind) {
  ContactList l = list_of({{0, 1}}, 2);
  l.tangential_displacement[0] = Vec3(1, 2, 3);
  const ContactList old = l.take_history();
  EXPECT_EQ(old.size(), 1u);
  EXPECT_EQ(old.tangential_displacement[0], Vec3(1, 2, 3));
  EXPECT_EQ(l.size(), 0u);
  EXPECT_GE(l.normal_force.capacity(), 1u);
}

}  // namespace
}  // namespace sandpile
