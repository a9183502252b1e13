#pragma once
// The contact kernels' templates (contact_kernels.hpp says what they do), included only by the
// two files that instantiate them: contact_kernels_stored.cpp (results stored in the lists) and
// contact_kernels_summed.cpp (results added into the force sums).
#include <algorithm>
#include <cstdint>
#include <vector>

#include "sim/physics/contact/contact_law.hpp"
#include "sim/physics/contact_batch.hpp"
#include "sim/physics/contact_kernels.hpp"
#include "sim/physics/pair_batch.hpp"
#include "sim/physics/wall_batch.hpp"
#include "sim/physics/work_share.hpp"

namespace sandpile::contact_kernels {

// One contact's results to its slot (the one-contact law's path).
inline void store(ContactList& contacts, std::size_t c, const ContactForces& f, const Vec3& normal,
                  double overlap) {
  contacts.normal_force[c] = f.normal_force;
  contacts.tangential_force[c] = f.tangential_force;
  contacts.tangential_moment[c] = normal.cross(f.tangential_force);
  contacts.overlap[c] = overlap;
  contacts.rolling_resistance[c] = f.rolling_resistance;
}

// A contact's results added to the force sums (ContactBatch::accumulate for one contact): to i,
// and for a pair (j given) the opposite force and the same n x F_t to j; stored too where it
// touches a row the sums leave out.
inline void add_to_sums(const ForceSums& sums, ContactList& contacts, std::size_t c, std::uint32_t i,
                        const std::uint32_t* j, const ContactForces& f, const Vec3& normal, double overlap) {
  const Vec3 force = f.normal_force + f.tangential_force;
  const Vec3 moment = normal.cross(f.tangential_force);
  const bool i_here = sums.has(i), j_here = !j || sums.has(*j);
  *sums.deepest_overlap = std::max(*sums.deepest_overlap, overlap);
  if (i_here) {
    double* row = sums.rows[i - sums.first].value;
    for (int a = 0; a < 3; ++a) row[a] += force[a], row[3 + a] += moment[a];
    row[6] += f.rolling_resistance;
  }
  if (j && j_here) {
    double* row = sums.rows[*j - sums.first].value;
    for (int a = 0; a < 3; ++a) row[a] -= force[a], row[3 + a] += moment[a];
    row[6] += f.rolling_resistance;
  }
  if (!(i_here && j_here)) store(contacts, c, f, normal, overlap);
}

inline void clear(ContactList& contacts, std::size_t c, double overlap, bool has_history) {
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
template <class Law, bool kTangential, bool kSums>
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
  if constexpr (kSums) {
    add_to_sums(*sums, pairs, c, i, &j, f, normal, overlap);
  } else {
    store(pairs, c, f, normal, overlap);
  }
}

// Evaluates a full (or the last) batch of contacts, writes the results back (or, kSums, adds
// them to the force sums) and empties it.
template <bool kDamping, bool kTangential, bool kRolling, bool kSums, class Batch>
void flush(Batch& batch, const ContactParameters& params, double time_step, ContactList& contacts,
           const ForceSums* sums, bool pair) {
  batch.template evaluate<kDamping, kTangential, kRolling>(params, time_step);
  if constexpr (kSums) {
    batch.accumulate(*sums, contacts, kTangential, pair);
  } else {
    batch.store(contacts, kTangential);
  }
  batch.count = 0;
}

// The contacts of particle rows `rows`, when the list is indexed by particle; else an even
// share of the list, so the team still covers every contact once.
inline RowShare contacts_of(const ContactList& contacts, std::size_t particle_count, RowShare rows) {
  if (contacts.indexed_by_particle(particle_count)) {
    return {std::int64_t(contacts.by_particle[rows.begin]), std::int64_t(contacts.by_particle[rows.end])};
  }
  return share_by_work(std::int64_t(contacts.size()), [](std::int64_t c) { return c; });
}

// Called by each thread of a team for the contacts of its particle rows (or serially for all).
// Distant candidates are settled here, without a square root and, when they were apart at the
// last step too, without a store. The near ones go through PairBatch in groups (the paper's
// law), or one at a time through ContactLaw for the linear tangential spring. kSums: their
// results go straight into the particles' force `sums` instead of the list; then only a
// contact's d_t is written (and the rest where it touches a row the sums leave out), and a
// distant one is still cleared as before.
template <bool kDamping, bool kTangential, bool kRolling, bool kLinear, bool kSums>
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
        evaluate_one<Law, kTangential, kSums>(params, p, pairs, c, i, j, delta, time_step, sums);
        continue;
      }
      batch.add(std::uint32_t(c), i, sphere_i, j, p, delta, kTangential ? &pairs.tangential_displacement[c] : nullptr);
      if (batch.full()) flush<kDamping, kTangential, kRolling, kSums>(batch, params, time_step, pairs, sums, true);
    }
    if (batch.count > 0) flush<kDamping, kTangential, kRolling, kSums>(batch, params, time_step, pairs, sums, true);
  }
}

// Called as pair_kernel. The wall search stays per contact; the touching contacts go through
// WallBatch in groups (the paper's law), or one at a time through ContactLaw for the linear
// tangential spring.
template <bool kDamping, bool kTangential, bool kRolling, bool kLinear, bool kSums>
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
      const Wall& wall = walls[contacts.other[c]];
      const auto touch = closest_point(wall, p.position[i]);
      const double overlap = touch ? p.radius[i] - touch->distance : 0.0;
      if (!touch || overlap <= 0.0) {
        // Most wall candidates are apart step after step (the side walls of a thin box): a
        // store only where the contact was touching, or kept a history, at the last step.
        if (touched_before<kTangential>(overlaps, histories, c)) clear(contacts, c, 0.0, kTangential);
        continue;
      }
      const Vec3& normal = touch->normal;
      Vec3* history = kTangential ? &contacts.tangential_displacement[c] : nullptr;
      // A still wall (all of them in most scenes) costs this one test.
      const Vec3 wall_velocity = wall.motion.moves() ? wall.surface_velocity(touch->point) : Vec3::Zero();
      if constexpr (kLinear) {
        // V = v_w - v_i - w_i x (R_i n), v_w the wall's surface velocity at the contact.
        const Vec3 relative_velocity =
            wall_velocity - p.velocity[i] - p.angular_velocity[i].cross(p.radius[i] * normal);
        const ContactKinematics k{normal, overlap, relative_velocity, p.radius[i], p.mass[i]};
        const ContactForces f = Law::evaluate(params, k, time_step, history);
        if constexpr (kSums) {
          add_to_sums(*sums, contacts, c, i, nullptr, f, normal, overlap);
        } else {
          store(contacts, c, f, normal, overlap);
        }
        continue;
      }
      batch.add(std::uint32_t(c), i, p, normal, overlap, history, wall_velocity);
      if (batch.full()) flush<kDamping, kTangential, kRolling, kSums>(batch, params, time_step, contacts, sums, false);
    }
    if (batch.count > 0) flush<kDamping, kTangential, kRolling, kSums>(batch, params, time_step, contacts, sums, false);
  }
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

template <bool kSums>
struct PairTables {
  template <bool D, bool T, bool R, bool L>
  struct Table {
    static constexpr PairKernel kernel = &pair_kernel<D, T, R, L, kSums>;
  };
};
template <bool kSums>
struct WallTables {
  template <bool D, bool T, bool R, bool L>
  struct Table {
    static constexpr WallKernel kernel = &wall_kernel<D, T, R, L, kSums>;
  };
};

// The kernels of the scene's effects, stored or summed.
template <bool kSums>
Kernels kernels_for(const Effects& effects) {
  return {select<PairTables<kSums>::template Table, PairKernel>(effects.particle_particle),
          select<WallTables<kSums>::template Table, WallKernel>(effects.particle_wall)};
}

}  // namespace sandpile::contact_kernels
