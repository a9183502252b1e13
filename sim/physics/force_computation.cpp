#include "sim/physics/force_computation.hpp"

#include <omp.h>

#include <algorithm>

#include "sim/physics/contact_batch.hpp"
#include "sim/physics/integrator.hpp"
#include "sim/physics/parallel.hpp"
#include "sim/physics/rolling_springs.hpp"

namespace sandpile {
namespace {
// Adds particle i's stored contact forces and moments, from contact `from` of the pair list on,
// to the sums it is given, and writes them: its own slots, in a fixed order. The order is that
// of the contacts in the list (the ones where i is `other` lie in earlier rows, so they come
// first), then the walls: the order in which the one-thread path adds them as it goes
// (ContactBatch::accumulate), so both paths give the same sums to the bit. Given the sums of the
// contacts before `from`, it finishes them in that order.
inline void gather_from(ParticleArrays& p, const ContactList& pairs, const ContactList& wall_contacts, std::int64_t i,
                        std::uint32_t from, Vec3 force, Vec3 moment, double rolling) {
  // moment: the sum of n x F_t; times R_i it is the torque.
  // As body j of a pair: the force is opposite, and the torque R_j n x F_t has the same sign.
  for (std::uint32_t e = pairs.by_other[i]; e < pairs.by_other[i + 1]; ++e) {
    const std::uint32_t c = pairs.by_other_entries[e];
    if (c < from) continue;
    force -= pairs.normal_force[c] + pairs.tangential_force[c];
    moment += pairs.tangential_moment[c];
    rolling += pairs.rolling_resistance[c];
  }
  for (std::uint32_t c = std::max(pairs.by_particle[i], from); c < pairs.by_particle[i + 1]; ++c) {
    force += pairs.normal_force[c] + pairs.tangential_force[c];
    moment += pairs.tangential_moment[c];
    rolling += pairs.rolling_resistance[c];
  }
  for (std::uint32_t c = wall_contacts.by_particle[i]; c < wall_contacts.by_particle[i + 1]; ++c) {
    force += wall_contacts.normal_force[c] + wall_contacts.tangential_force[c];
    moment += wall_contacts.tangential_moment[c];
    rolling += wall_contacts.rolling_resistance[c];
  }
  p.force[i] = force;
  p.torque[i] = p.radius[i] * moment;
  p.rolling_resistance[i] = rolling;
}

// Rows' sums from their SumRows (sums[i - first] for row i) to the particle arrays, the moment
// times R_i as the torque. The arrays in locals: each store could otherwise alias the vectors'
// own pointers, which the compiler would then load again for every row.
inline void unpack_sums(ParticleArrays& p, RowShare rows, const SumRow* sums, std::int64_t first) {
  const double* const radius = p.radius.data();
  Vec3* const force = p.force.data();
  Vec3* const torque = p.torque.data();
  double* const rolling = p.rolling_resistance.data();
  for (std::int64_t i = rows.begin; i < rows.end; ++i) {
    const SumRow& row = sums[i - first];
    force[i] = row.force();
    torque[i] = radius[i] * row.moment();
    rolling[i] = row.rolling();
  }
}

// Particle i's whole sum: gravity, then every stored contact.
inline void gather_one(ParticleArrays& p, const ContactList& pairs, const ContactList& wall_contacts,
                       const Vec3& gravity, std::int64_t i) {
  gather_from(p, pairs, wall_contacts, i, 0, p.mass[i] * gravity, Vec3::Zero(), 0.0);
}

}  // namespace

ForceComputation::ForceComputation(const Effects& effects,
                                   const ContactParameters& particle_particle,
                                   const ContactParameters& particle_wall, const Vec3& gravity)
    : particle_particle_(particle_particle),
      particle_wall_(particle_wall),
      // -0 as +0: a distant contact the sums skip then adds nothing, as its stored zeros do.
      gravity_(gravity + Vec3::Zero()),
      stored_(contact_kernels::stored(effects)),
      summed_(contact_kernels::summed(effects)),
      pair_rolling_springs_(effects.particle_particle.epsd_rolling),
      wall_rolling_springs_(effects.particle_wall.epsd_rolling) {}

RowShare ForceComputation::particle_share(const ParticleArrays& p, const ContactList& pairs,
                                          const ContactList& wall_contacts) const {
  // A particle row's work in the gather and kicks, in units of one contact read: its contacts
  // as `particle` and as `other`, its wall contacts, and about two more for the kicks and sums.
  const std::int64_t n = std::int64_t(p.size());
  const bool rows_known = pairs.indexed_by_particle(p.size()) && pairs.by_other.size() == p.size() + 1 &&
                          wall_contacts.indexed_by_particle(p.size());
  return share_by_work(n, [&](std::int64_t i) {
    return rows_known ? 2 * i + pairs.by_particle[i] + pairs.by_other[i] + wall_contacts.by_particle[i] : i;
  }, &particle_balance_, kRowsPerLine);
}

std::int64_t ForceComputation::kernel_share_start(int t, int team, const ParticleArrays& p, const ContactList& pairs,
                                                 const ContactList& wall_contacts) const {
  if (t <= 0) return 0;
  if (t >= team) return std::int64_t(p.size());
  if (kernel_split_.fits(team, p, pairs, wall_contacts, kernel_balance_)) return kernel_split_.start[t];
  return search_kernel_share_start(t, team, p, pairs, wall_contacts);
}

void ForceComputation::split_kernel_rows(int team, const ParticleArrays& p, const ContactList& pairs,
                                         const ContactList& wall_contacts) {
  kernel_split_.team = 0;  // searched for below, not looked up
  if (team < 2 || team > TeamBalance::kMaxTeam) return;
  KernelSplit split{team, std::int64_t(p.size()), pairs.size(), wall_contacts.size(), kernel_balance_.changes(), {}};
  for (int t = 0; t <= team; ++t) split.start[t] = search_kernel_share_start(t, team, p, pairs, wall_contacts);
  kernel_split_ = split;
}

std::int64_t ForceComputation::search_kernel_share_start(int t, int team, const ParticleArrays& p,
                                                        const ContactList& pairs,
                                                        const ContactList& wall_contacts) const {
  // A particle row's work in the contact kernels, in units of a distant candidate's test: its own
  // pair candidates (1 each, and 5 more each touching one) and its wall candidates (3 each: the
  // closest-point search and the law).
  const std::int64_t n = std::int64_t(p.size());
  const bool rows_known = pairs.indexed_by_particle(p.size()) && wall_contacts.indexed_by_particle(p.size());
  const bool counted = pairs.touching_before.size() == pairs.size() + 1;
  return share_start(t, team, n, [&](std::int64_t i) {
    if (!rows_known) return i;
    const std::int64_t own = pairs.by_particle[i];
    return own + (counted ? 5 * std::int64_t(pairs.touching_before[own]) : 0) +
           3 * std::int64_t(wall_contacts.by_particle[i]);
  }, &kernel_balance_, kRowsPerLine);
}

RowShare ForceComputation::kernel_share(const ParticleArrays& p, const ContactList& pairs,
                                        const ContactList& wall_contacts) const {
  const int team = sandpile::team_size(), rank = sandpile::team_rank();
  if (team == 1) return {0, std::int64_t(p.size())};
  return {kernel_share_start(rank, team, p, pairs, wall_contacts),
          kernel_share_start(rank + 1, team, p, pairs, wall_contacts)};
}

int ForceComputation::team_size(const ParticleArrays& p, const ContactList& pairs, const ContactList& wall_contacts) {
  const bool enough = std::int64_t(p.size()) >= kMinParallelLoop ||
                      std::int64_t(pairs.size() + wall_contacts.size()) >= kMinParallelLoop;
  return enough ? omp_get_max_threads() : 1;
}

bool ForceComputation::sums_in_team(const ParticleArrays& p, const ContactList& pairs, bool keep_contact_results) {
  // A team needs to know which of its rows the rows before them reach (known after a rebuild;
  // a resumed run goes without until its first).
  return !keep_contact_results && (sandpile::team_size() == 1 || pairs.reached_before.size() == p.size() + 1);
}

RowShare ForceComputation::first_pass_share(const ParticleArrays& p, const ContactList& pairs,
                                            const ContactList& wall_contacts, bool keep_contact_results) const {
  // The rows this thread will kick after the forces: in cache for the next step's first kick.
  return sums_in_team(p, pairs, keep_contact_results) ? kernel_share(p, pairs, wall_contacts)
                                                       : particle_share(p, pairs, wall_contacts);
}

void ForceComputation::compute_in_team(ParticleArrays& p, ContactList& pairs, ContactList& wall_contacts,
                                       const std::vector<Wall>& walls, double time_step, const Kick* then_kick,
                                       bool keep_contact_results) {
  if (sums_in_team(p, pairs, keep_contact_results)) {
    sum_in_team(p, pairs, wall_contacts, walls, time_step, then_kick);
    return;
  }
  // Each thread evaluates the contacts of a block of particle rows, then gathers and kicks a
  // block of rows: two splits, each balanced for its phase (the barrier between them makes each
  // phase wait for its slowest thread), which cut the rows at nearly the same places, so what a
  // thread writes mostly stays in its core's cache. The kernels write only their own contacts,
  // so a thread goes on to the walls without waiting; the one barrier is before the gather,
  // which reads every contact of its particles.
  const double started = omp_get_wtime();
  const RowShare kernel_rows = kernel_share(p, pairs, wall_contacts);
  stored_.pair(particle_particle_, p, pairs, time_step, kernel_rows, nullptr);
  stored_.wall(particle_wall_, p, wall_contacts, walls, time_step, kernel_rows, nullptr);
  const double kernels_done = omp_get_wtime();
  team_barrier();
  const double gather_started = omp_get_wtime();
  const RowShare mine = particle_share(p, pairs, wall_contacts);
  for (std::int64_t start = mine.begin; start < mine.end; start += kKickRows) {
    const RowShare rows{start, std::min(start + kKickRows, mine.end)};
    for (std::int64_t i = rows.begin; i < rows.end; ++i) gather_one(p, pairs, wall_contacts, gravity_, i);
    if (then_kick) kick_rows(p, rows, *then_kick->scales, then_kick->rolling_friction);
  }
  // The time this thread was busy in each phase, the barrier's wait left out.
  const int rank = sandpile::team_rank(), team = sandpile::team_size();
  kernel_balance_.report(rank, team, kernels_done - started);
  particle_balance_.report(rank, team, omp_get_wtime() - gather_started);
}

void ForceComputation::sum_in_team(ParticleArrays& p, ContactList& pairs, ContactList& wall_contacts,
                                   const std::vector<Wall>& walls, double time_step, const Kick* then_kick) {
  // Each thread evaluates the contacts of its block of rows and adds each straight into both
  // bodies' sums as it goes: no store of its forces and no gather reading them back. That gives
  // the gather's sums only where the sum's contacts come in the gather's order, lowest contact
  // first (a pair's j is always above its i). So the first few rows of block t, the ones below
  // reached_before[b_t] that lower blocks' pairs reach, are summed in two parts: thread t - 1
  // adds its own pairs into them, which come first in their order, and after the barrier thread
  // t adds the rest from the stored contacts. That holds where no block below t - 1 reaches
  // block t and block t - 1 reaches no further than block t (always so for two threads);
  // elsewhere thread t gathers those rows whole, from every pair that touches them. One thread
  // has no such rows. The sums start as the gather's do: gravity, zero moment, zero rolling
  // resistance.
  const double started = omp_get_wtime();
  const int rank = sandpile::team_rank(), team = sandpile::team_size();
  const auto block_start = [&](int t) { return kernel_share_start(t, team, p, pairs, wall_contacts); };
  const RowShare rows =
      team == 1 ? RowShare{0, std::int64_t(p.size())} : RowShare{block_start(rank), block_start(rank + 1)};
  const auto reached_from = [&](std::int64_t row) { return std::int64_t(pairs.reached_before[row]); };
  // Whether thread t adds its pairs into the reached rows of block t + 1. Threads t and t + 1
  // both ask, from t alone, so they cannot disagree: a pair summed ahead is not stored.
  const auto sums_ahead = [&](int t) {
    if (t < 0 || t + 1 >= team) return false;
    const std::int64_t next = block_start(t + 1);
    return reached_from(block_start(t)) <= next && reached_from(next) <= block_start(t + 2);
  };
  const bool started_below = sums_ahead(rank - 1);  // the block below began this block's reached rows' sums
  const bool sums_into_next = sums_ahead(rank);
  // Rank 0 has no rows reached from below (and one thread may go without reached_before).
  const std::int64_t reached = rank == 0 ? rows.begin : std::clamp(reached_from(rows.begin), rows.begin, rows.end);
  const RowShare own{reached, rows.end};  // the rows of the block that it sums whole
  const RowShare summed{own.begin, sums_into_next ? std::max(rows.end, reached_from(rows.end)) : rows.end};
  ThreadSums& mine = thread_sums_[rank];
  mine.first = summed.begin;
  if (mine.rows.size() < std::size_t(summed.end - summed.begin)) mine.rows.resize(summed.end - summed.begin);
  SumRow* const rows_summed = mine.rows.data();
  for (std::int64_t i = summed.begin; i < summed.end; ++i) {
    rows_summed[i - summed.begin] = SumRow::starting_with(p.mass[i] * gravity_);
  }
  double deepest = 0.0;
  const ForceSums sums{rows_summed, std::uint32_t(summed.begin), std::uint32_t(summed.end), team == 1, &deepest};
  summed_.pair(particle_particle_, p, pairs, time_step, rows, &sums);
  summed_.wall(particle_wall_, p, wall_contacts, walls, time_step, rows, &sums);
  if (rank == 0) summed_team_ = team;
  mine.deepest_overlap = deepest;  // the team's end orders it before anyone reads it
  for (std::int64_t start = own.begin; start < own.end; start += kKickRows) {
    const RowShare block{start, std::min(start + kKickRows, own.end)};
    unpack_sums(p, block, rows_summed, summed.begin);
    if (then_kick) kick_rows(p, block, *then_kick->scales, then_kick->rolling_friction);
  }
  // The work before the barrier, as the stored path reports its kernels: what the split balances.
  kernel_balance_.report(rank, team, omp_get_wtime() - started);
  if (team == 1) return;
  team_barrier();
  // The reached rows: the stored contacts of this block (of every block, unless the block below
  // summed its own into them) finish their sums.
  const RowShare gathered{rows.begin, own.begin};
  const std::uint32_t from = pairs.by_particle[rows.begin];
  for (std::int64_t i = gathered.begin; i < gathered.end; ++i) {
    if (started_below) {
      const ThreadSums& below = thread_sums_[rank - 1];
      const SumRow& row = below.rows[i - below.first];
      gather_from(p, pairs, wall_contacts, i, from, row.force(), row.moment(), row.rolling());
    } else {
      gather_one(p, pairs, wall_contacts, gravity_, i);
    }
  }
  if (then_kick) kick_rows(p, gathered, *then_kick->scales, then_kick->rolling_friction);
}

void ForceComputation::compute(ParticleArrays& p, ContactList& pairs, ContactList& wall_contacts,
                               const std::vector<Wall>& walls, double time_step, const Kick* then_kick,
                               bool keep_contact_results) {
  const int threads = team_size(p, pairs, wall_contacts);
  size_thread_sums(threads);
  split_kernel_rows(threads, p, pairs, wall_contacts);  // the lists may be new (a rebuild)
  if (fits_in_team()) {
    in_team(threads, [&] {
      compute_in_team(p, pairs, wall_contacts, walls, time_step, then_kick, keep_contact_results);
    });
    return;
  }
  // The EPSD rolling springs: their pass needs every contact's new normal force, and their
  // torques join each particle's after its gather.
  in_team(threads, [&] {
    const RowShare kernel_rows = kernel_share(p, pairs, wall_contacts);
    stored_.pair(particle_particle_, p, pairs, time_step, kernel_rows, nullptr);
    stored_.wall(particle_wall_, p, wall_contacts, walls, time_step, kernel_rows, nullptr);
  });
  if (pair_rolling_springs_) advance_pair_rolling_springs(particle_particle_, p, pairs, time_step);
  if (wall_rolling_springs_) advance_wall_rolling_springs(particle_wall_, p, wall_contacts, walls, time_step);
  in_team(threads, [&] {
    const RowShare rows = share_by_work(std::int64_t(p.size()), [](std::int64_t i) { return i; });
    for (std::int64_t i = rows.begin; i < rows.end; ++i) gather_one(p, pairs, wall_contacts, gravity_, i);
  });
  add_rolling_spring_torques(p, pairs, wall_contacts);
  if (then_kick) kick(p, *then_kick->scales, then_kick->rolling_friction);
}

}  // namespace sandpile
