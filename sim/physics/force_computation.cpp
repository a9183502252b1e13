#include "sim/physics/force_computation.hpp"

#include <omp.h>

#include "sim/physics/contact/contact_law.hpp"
#include "sim/physics/contact_batch.hpp"
#include "sim/physics/integrator.hpp"
#include "sim/physics/pair_batch.hpp"
#include "sim/physics/parallel.hpp"
#include "sim/physics/rolling_springs.hpp"
#include "sim/physics/wall_batch.hpp"

namespace sandpile {
namespace {

void store(ContactList& contacts, std::size_t c, const ContactForces& f, const Vec3& normal,
           double overlap) {
  contacts.normal_force[c] = f.normal_force;
  contacts.tangential_force[c] = f.tangential_force;
  contacts.tangential_moment[c] = normal.cross(f.tangential_force);
  contacts.overlap[c] = overlap;
  contacts.rolling_resistance[c] = f.rolling_resistance;
}

// A contact's results added to the force sums (ContactBatch::accumulate for one contact): to i,
// and for a pair (j given) the opposite force and the same n x F_t to j.
void add_to_sums(const ForceSums& sums, std::uint32_t i, const std::uint32_t* j, const ContactForces& f,
                 const Vec3& normal) {
  const Vec3 force = f.normal_force + f.tangential_force;
  const Vec3 moment = normal.cross(f.tangential_force);
  sums.force[i] += force;
  sums.moment[i] += moment;
  sums.rolling[i] += f.rolling_resistance;
  if (j) {
    sums.force[*j] -= force;
    sums.moment[*j] += moment;
    sums.rolling[*j] += f.rolling_resistance;
  }
}

void clear(ContactList& contacts, std::size_t c, double overlap, bool has_history) {
  contacts.normal_force[c].setZero();
  contacts.tangential_force[c].setZero();
  contacts.tangential_moment[c].setZero();
  contacts.overlap[c] = overlap;
  contacts.rolling_resistance[c] = 0.0;
  if (has_history) contacts.tangential_displacement[c].setZero();  // an opened contact forgets
}

// Whether contact c touched at the last step, or holds a tangential history (one carried over
// by a rebuild has a zero overlap until it is evaluated): a contact that is now apart must then
// be cleared, and one that is not needs no store.
// Takes the list's overlap and tangential_displacement arrays (kernels hold them in locals).
template <bool kTangential>
inline bool touched_before(const double* overlap, const Vec3* history, std::int64_t c) {
  return overlap[c] > 0.0 || (kTangential && !history[c].isZero(0.0));
}

// A candidate farther apart than this squared distance is certainly not touching (the margin
// covers the rounding of reach * reach); the law decides every closer one exactly.
inline bool surely_apart(double squared_distance, double reach) {
  return squared_distance > reach * reach * (1.0 + 1e-12);
}

// One near contact through the one-contact law: the path of models PairBatch does not cover.
template <class Law, bool kTangential>
void evaluate_one(const ContactParameters& params, const ParticleArrays& p, ContactList& pairs, std::int64_t c,
                  std::uint32_t i, std::uint32_t j, const Vec3& delta, double time_step, const ForceSums* sums) {
  const double distance = delta.norm();
  const double overlap = p.radius[i] + p.radius[j] - distance;
  // Coincident centres have no normal; the contact is skipped rather than made NaN.
  if (overlap <= 0.0 || distance == 0.0) {
    clear(pairs, c, 0.0, kTangential);
    return;
  }
  const Vec3 normal = delta / distance;
  const Vec3 relative_velocity = p.velocity[j] - p.velocity[i] - p.angular_velocity[j].cross(p.radius[j] * normal) -
                                 p.angular_velocity[i].cross(p.radius[i] * normal);
  const ContactKinematics k{normal, overlap, relative_velocity, p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]),
                            p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j])};
  Vec3* history = kTangential ? &pairs.tangential_displacement[c] : nullptr;
  const ContactForces f = Law::evaluate(params, k, time_step, history);
  if (sums) {
    add_to_sums(*sums, i, &j, f, normal);
  } else {
    store(pairs, c, f, normal, overlap);
  }
}

// Evaluates a full (or the last) batch of contacts, writes the results back (or adds them to
// the force sums, given) and empties it.
template <bool kDamping, bool kTangential, bool kRolling, class Batch>
void flush(Batch& batch, const ContactParameters& params, double time_step, ContactList& contacts,
           const ForceSums* sums, bool pair) {
  batch.template evaluate<kDamping, kTangential, kRolling>(params, time_step);
  if (sums) {
    batch.accumulate(*sums, contacts, kTangential, pair);
  } else {
    batch.store(contacts, kTangential);
  }
  batch.count = 0;
}

// Whether the list has its index by particle row (always, after a rebuild).
inline bool indexed(const ContactList& contacts, std::size_t particle_count) {
  return contacts.by_particle.size() == particle_count + 1;
}

// The contacts of particle rows `rows`, when the list is indexed by particle; else an even
// share of the list, so the team still covers every contact once.
RowShare contacts_of(const ContactList& contacts, std::size_t particle_count, RowShare rows) {
  if (indexed(contacts, particle_count)) {
    return {std::int64_t(contacts.by_particle[rows.begin]), std::int64_t(contacts.by_particle[rows.end])};
  }
  return share_by_work(std::int64_t(contacts.size()), [](std::int64_t c) { return c; });
}

// Called by each thread of a team for the contacts of its particle rows (or serially for all).
// Distant candidates are settled here, without a square root and, when they were apart at the
// last step too, without a store. The near ones go through PairBatch in groups (the paper's
// law), or one at a time through ContactLaw for the linear tangential spring. Given `sums` (one
// thread, all rows), their results go straight into the particles' force sums instead of the
// list; then only a contact's d_t is written, and a distant one is still cleared as before.
template <bool kDamping, bool kTangential, bool kRolling, bool kLinear>
void pair_kernel(const ContactParameters& params, const ParticleArrays& p, ContactList& pairs,
                 double time_step, RowShare rows, const ForceSums* sums) {
  using Law = ContactLaw<kDamping, kTangential, kRolling, kLinear>;
  const RowShare share = contacts_of(pairs, p.size(), rows);
  {
    PairBatch batch;
    // Sphere i's state, read once per row rather than once per candidate: the stores into the
    // contact list could alias the particle arrays, so the compiler would load it again each time.
    std::uint32_t row = std::uint32_t(-1);
    PairBatch::Sphere sphere_i{};
    // The arrays of the distant-candidate test, held in locals: the batch's stores (a history
    // pointer among them) could otherwise alias the vectors' own pointers, which the compiler
    // would then load again for every candidate.
    const std::uint32_t* const firsts = pairs.particle.data();
    const std::uint32_t* const seconds = pairs.other.data();
    const Vec3* const position = p.position.data();
    const double* const radius = p.radius.data();
    const double* const overlap = pairs.overlap.data();
    const Vec3* const history = pairs.tangential_displacement.data();
    for (std::int64_t c = share.begin; c < share.end; ++c) {
      const std::uint32_t i = firsts[c], j = seconds[c];
      if (i != row) {
        row = i;
        sphere_i = PairBatch::Sphere::of(p, i);
      }
      const Vec3 delta = position[j] - sphere_i.position;
      if (surely_apart(delta.squaredNorm(), sphere_i.radius + radius[j])) {
        if (touched_before<kTangential>(overlap, history, c)) clear(pairs, c, 0.0, kTangential);
        continue;
      }
      if constexpr (kLinear) {
        evaluate_one<Law, kTangential>(params, p, pairs, c, i, j, delta, time_step, sums);
        continue;
      }
      batch.add(std::uint32_t(c), i, sphere_i, j, p, delta, kTangential ? &pairs.tangential_displacement[c] : nullptr);
      if (batch.full()) flush<kDamping, kTangential, kRolling>(batch, params, time_step, pairs, sums, true);
    }
    if (batch.count > 0) flush<kDamping, kTangential, kRolling>(batch, params, time_step, pairs, sums, true);
  }
}

// Called as pair_kernel. The wall search stays per contact; the touching contacts go through
// WallBatch in groups (the paper's law), or one at a time through ContactLaw for the linear
// tangential spring.
template <bool kDamping, bool kTangential, bool kRolling, bool kLinear>
void wall_kernel(const ContactParameters& params, const ParticleArrays& p, ContactList& contacts,
                 const std::vector<Wall>& walls, double time_step, RowShare rows, const ForceSums* sums) {
  using Law = ContactLaw<kDamping, kTangential, kRolling, kLinear>;
  const RowShare share = contacts_of(contacts, p.size(), rows);
  {
    WallBatch batch;
    const double* const overlaps = contacts.overlap.data();  // in locals, as in pair_kernel
    const Vec3* const histories = contacts.tangential_displacement.data();
    for (std::int64_t c = share.begin; c < share.end; ++c) {
      const std::uint32_t i = contacts.particle[c];
      const auto touch = closest_point(walls[contacts.other[c]], p.position[i]);
      const double overlap = touch ? p.radius[i] - touch->distance : 0.0;
      if (!touch || overlap <= 0.0) {
        // Most wall candidates are apart step after step (the side walls of a thin box): a
        // store only where the contact was touching, or kept a history, at the last step.
        if (touched_before<kTangential>(overlaps, histories, c)) clear(contacts, c, 0.0, kTangential);
        continue;
      }
      const Vec3& normal = touch->normal;
      Vec3* history = kTangential ? &contacts.tangential_displacement[c] : nullptr;
      if constexpr (kLinear) {
        // The wall is at rest: V = -v_i - w_i x (R_i n).
        const Vec3 relative_velocity = -p.velocity[i] - p.angular_velocity[i].cross(p.radius[i] * normal);
        const ContactKinematics k{normal, overlap, relative_velocity, p.radius[i], p.mass[i]};
        const ContactForces f = Law::evaluate(params, k, time_step, history);
        if (sums) {
          add_to_sums(*sums, i, nullptr, f, normal);
        } else {
          store(contacts, c, f, normal, overlap);
        }
        continue;
      }
      batch.add(std::uint32_t(c), i, p, normal, overlap, history);
      if (batch.full()) flush<kDamping, kTangential, kRolling>(batch, params, time_step, contacts, sums, false);
    }
    if (batch.count > 0) flush<kDamping, kTangential, kRolling>(batch, params, time_step, contacts, sums, false);
  }
}

// Sums particle i's contact forces and moments (its own slots, in a fixed order) with gravity.
// The order is that of the contacts in the list (the ones where i is `other` lie in earlier
// rows, so they come first), then the walls: the order in which the one-thread path adds them
// as it goes (ContactBatch::accumulate), so both paths give the same sums to the bit.
inline void gather_one(ParticleArrays& p, const ContactList& pairs, const ContactList& wall_contacts,
                       const Vec3& gravity, std::int64_t i) {
  Vec3 force = p.mass[i] * gravity;
  Vec3 moment = Vec3::Zero();  // sum of n x F_t; times R_i it is the torque
  double rolling = 0.0;
  // As body j of a pair: the force is opposite, and the torque R_j n x F_t has the same sign.
  for (std::uint32_t e = pairs.by_other[i]; e < pairs.by_other[i + 1]; ++e) {
    const std::uint32_t c = pairs.by_other_entries[e];
    force -= pairs.normal_force[c] + pairs.tangential_force[c];
    moment += pairs.tangential_moment[c];
    rolling += pairs.rolling_resistance[c];
  }
  for (std::uint32_t c = pairs.by_particle[i]; c < pairs.by_particle[i + 1]; ++c) {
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

template <template <bool, bool, bool, bool> class Table, class Kernel>
Kernel select(const ContactEffects& e) {
  // The combinations, looked up once per scene; the linear tangential spring only matters with
  // tangential friction on.
  static constexpr Kernel table[12] = {
      Table<false, false, false, false>::kernel, Table<false, false, true, false>::kernel,
      Table<false, true, false, false>::kernel,  Table<false, true, true, false>::kernel,
      Table<true, false, false, false>::kernel,  Table<true, false, true, false>::kernel,
      Table<true, true, false, false>::kernel,   Table<true, true, true, false>::kernel,
      Table<false, true, false, true>::kernel,   Table<false, true, true, true>::kernel,
      Table<true, true, false, true>::kernel,    Table<true, true, true, true>::kernel};
  if (e.tangential && e.linear_tangential) return table[8 + (e.damping ? 2 : 0) + (e.rolling ? 1 : 0)];
  return table[(e.damping ? 4 : 0) + (e.tangential ? 2 : 0) + (e.rolling ? 1 : 0)];
}

template <bool D, bool T, bool R, bool L>
struct PairTable {
  static constexpr ForceComputation::PairKernel kernel = &pair_kernel<D, T, R, L>;
};
template <bool D, bool T, bool R, bool L>
struct WallTable {
  static constexpr ForceComputation::WallKernel kernel = &wall_kernel<D, T, R, L>;
};

}  // namespace

ForceComputation::ForceComputation(const Effects& effects,
                                   const ContactParameters& particle_particle,
                                   const ContactParameters& particle_wall, const Vec3& gravity)
    : particle_particle_(particle_particle),
      particle_wall_(particle_wall),
      gravity_(gravity + Vec3::Zero()),  // -0 as +0: a skipped distant contact then adds nothing, as its stored zeros do
      pair_kernel_(select<PairTable, PairKernel>(effects.particle_particle)),
      wall_kernel_(select<WallTable, WallKernel>(effects.particle_wall)),
      pair_rolling_springs_(effects.particle_particle.epsd_rolling),
      wall_rolling_springs_(effects.particle_wall.epsd_rolling) {}

RowShare ForceComputation::particle_share(const ParticleArrays& p, const ContactList& pairs,
                                          const ContactList& wall_contacts) const {
  // A particle row's work in the gather and kicks, in units of one contact read: its contacts
  // as `particle` and as `other`, its wall contacts, and about two more for the kicks and sums.
  const std::int64_t n = std::int64_t(p.size());
  const bool rows_known = indexed(pairs, p.size()) && pairs.by_other.size() == p.size() + 1 &&
                          indexed(wall_contacts, p.size());
  return share_by_work(n, [&](std::int64_t i) {
    return rows_known ? 2 * i + pairs.by_particle[i] + pairs.by_other[i] + wall_contacts.by_particle[i] : i;
  }, &particle_balance_);
}

RowShare ForceComputation::kernel_share(const ParticleArrays& p, const ContactList& pairs,
                                        const ContactList& wall_contacts) const {
  // A particle row's work in the contact kernels, in units of a distant candidate's test: its own
  // pair candidates (1 each, and 5 more each touching one) and its wall candidates (3 each: the
  // closest-point search and the law).
  const std::int64_t n = std::int64_t(p.size());
  const bool rows_known = indexed(pairs, p.size()) && indexed(wall_contacts, p.size());
  const bool counted = pairs.touching_before.size() == pairs.size() + 1;
  return share_by_work(n, [&](std::int64_t i) {
    if (!rows_known) return i;
    const std::int64_t own = pairs.by_particle[i];
    return own + (counted ? 5 * std::int64_t(pairs.touching_before[own]) : 0) +
           3 * std::int64_t(wall_contacts.by_particle[i]);
  }, &kernel_balance_);
}

int ForceComputation::team_size(const ParticleArrays& p, const ContactList& pairs, const ContactList& wall_contacts) {
  const bool enough = std::int64_t(p.size()) >= kMinParallelLoop ||
                      std::int64_t(pairs.size() + wall_contacts.size()) >= kMinParallelLoop;
  return enough ? omp_get_max_threads() : 1;
}

void ForceComputation::compute_in_team(ParticleArrays& p, ContactList& pairs, ContactList& wall_contacts,
                                       const std::vector<Wall>& walls, double time_step, const Kick* then_kick,
                                       bool keep_contact_results) {
  if (!keep_contact_results && omp_get_num_threads() == 1) {
    sum_on_one_thread(p, pairs, wall_contacts, walls, time_step, then_kick);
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
  pair_kernel_(particle_particle_, p, pairs, time_step, kernel_rows, nullptr);
  wall_kernel_(particle_wall_, p, wall_contacts, walls, time_step, kernel_rows, nullptr);
  const double kernels_done = omp_get_wtime();
#pragma omp barrier
  const double gather_started = omp_get_wtime();
  const RowShare mine = particle_share(p, pairs, wall_contacts);
  for (std::int64_t start = mine.begin; start < mine.end; start += kKickRows) {
    const RowShare rows{start, std::min(start + kKickRows, mine.end)};
    for (std::int64_t i = rows.begin; i < rows.end; ++i) gather_one(p, pairs, wall_contacts, gravity_, i);
    if (then_kick) kick_rows(p, rows, *then_kick->scales, then_kick->rolling_friction);
  }
  // The time this thread was busy in each phase, the barrier's wait left out.
  const int rank = omp_get_thread_num(), team = omp_get_num_threads();
  kernel_balance_.report(rank, team, kernels_done - started);
  particle_balance_.report(rank, team, omp_get_wtime() - gather_started);
}

void ForceComputation::sum_on_one_thread(ParticleArrays& p, ContactList& pairs, ContactList& wall_contacts,
                                         const std::vector<Wall>& walls, double time_step, const Kick* then_kick) {
  // One thread has every row, so each contact can go straight into both bodies' sums as it is
  // evaluated: no store of its forces and no gather reading them back. The sums start as the
  // gather's do (gravity, zero moment, zero rolling resistance) and take the contacts in its order.
  const std::int64_t n = std::int64_t(p.size());
  for (std::int64_t i = 0; i < n; ++i) {
    p.force[i] = p.mass[i] * gravity_;
    p.torque[i].setZero();  // the sum of n x F_t until the radius multiplies it below
    p.rolling_resistance[i] = 0.0;
  }
  const ForceSums sums{p.force.data(), p.torque.data(), p.rolling_resistance.data()};
  const RowShare all{0, n};
  pair_kernel_(particle_particle_, p, pairs, time_step, all, &sums);
  wall_kernel_(particle_wall_, p, wall_contacts, walls, time_step, all, &sums);
  for (std::int64_t start = 0; start < n; start += kKickRows) {
    const RowShare rows{start, std::min(start + kKickRows, n)};
    for (std::int64_t i = rows.begin; i < rows.end; ++i) p.torque[i] = p.radius[i] * p.torque[i];
    if (then_kick) kick_rows(p, rows, *then_kick->scales, then_kick->rolling_friction);
  }
}

void ForceComputation::compute(ParticleArrays& p, ContactList& pairs, ContactList& wall_contacts,
                               const std::vector<Wall>& walls, double time_step, const Kick* then_kick,
                               bool keep_contact_results) {
  const int threads = team_size(p, pairs, wall_contacts);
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
    pair_kernel_(particle_particle_, p, pairs, time_step, kernel_rows, nullptr);
    wall_kernel_(particle_wall_, p, wall_contacts, walls, time_step, kernel_rows, nullptr);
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
