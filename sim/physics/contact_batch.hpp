#pragma once
// The paper's contact law for a batch of near contacts at once, over plain arrays, so the
// compiler evaluates several contacts per instruction. One contact at a time the law is a chain
// of about nine square roots and ten divisions, each waiting for the last: latency-bound.
// A batch holds each contact's kinematics (normal, d_n, relative velocity, R*, m*, d_t); the
// front ends fill them: PairBatch (pair_batch.hpp) from two spheres, WallBatch (wall_batch.hpp)
// from a sphere and its closest wall point. Each line of evaluate_law() repeats an operation of
// ContactLaw<...>::evaluate (sim/physics/contact/) in the same order, so the results are the same
// to the last bit; tests/test_pair_batch.cpp and test_wall_batch.cpp hold them together.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "sim/physics/contact/contact_parameters.hpp"
#include "sim/physics/contact_list.hpp"
#include "sim/physics/sum_row.hpp"

namespace sandpile {

// The particles' force sums, which the kernels add each contact into as it is evaluated
// (instead of storing it for the gather): the force, the sum of n x F_t (times R_i it is the
// torque) and the rolling resistance. Each sum takes its contacts in the gather's order. Only
// rows [first, end) are summed here; a contact that touches a row outside them is stored as
// well, for that row's gather (ForceComputation::sum_in_team).
struct ForceSums {
  SumRow* rows;  // rows[i - first]: row i's sums
  std::uint32_t first, end;
  bool every_row;  // [first, end) holds every row (one thread): nothing is stored
  // Raised to the deepest overlap of the contacts summed (m): the run guard's look at a step
  // whose overlaps are not stored (RunGuard::inspect).
  double* deepest_overlap;
  bool has(std::uint32_t row) const { return row >= first && row < end; }
};

struct ContactBatch {
  // A multiple of every vector width: batches are padded to it, so each contact goes through
  // the vector loop body (never a scalar remainder) whatever batch it lands in.
  static constexpr int kCapacity = 64;
  static constexpr int kPadding = 8;

  int count = 0;
  std::uint32_t contact[kCapacity];
  std::uint32_t body_i[kCapacity], body_j[kCapacity];  // the rows of i and j (j: pairs only)
  // Kinematics: unit normal i -> j (or -> wall), d_n (0 where not touching), V of j relative to
  // i at the contact point, R*, m*, and the stored d_t.
  double nx[kCapacity], ny[kCapacity], nz[kCapacity], dn[kCapacity];
  double relx[kCapacity], rely[kCapacity], relz[kCapacity], rstar[kCapacity], mstar[kCapacity];
  double tx[kCapacity], ty[kCapacity], tz[kCapacity];  // d_t in, then out
  // Outputs (forces on i); zero, and d_n = 0, where the contact does not touch.
  double fnx[kCapacity], fny[kCapacity], fnz[kCapacity], ftx[kCapacity], fty[kCapacity], ftz[kCapacity];
  double mx[kCapacity], my[kCapacity], mz[kCapacity], overlap[kCapacity], rolling[kCapacity];

  bool full() const { return count == kCapacity; }
  static int padded(int count) { return std::min(kCapacity, (count + kPadding - 1) / kPadding * kPadding); }

  // The law on lanes [0, n), n a multiple of the padding.
  template <bool kDamping, bool kTangential, bool kRolling>
  void evaluate_law(const ContactParameters& p, double time_step, int n);

  // Writes the results of the real lanes back to their contacts, and the new d_t.
  void store(ContactList& contacts, bool has_history) const;
  // Adds the results of the real lanes to the force sums of i (and, for a pair, the opposite
  // force and the same n x F_t to j), in contact order, as the gather would; writes the new d_t
  // to the contacts, and the rest only for a contact that touches a row the sums leave out. The
  // sums are those of store() then gather_one(), to the bit.
  void accumulate(ForceSums sums, ContactList& contacts, bool has_history, bool pair) const;

 protected:
  // Lane k's forces, moment, overlap and rolling resistance to its contact (not its d_t).
  void store_lane(ContactList& contacts, int k) const;
  template <bool kEveryRow>
  void accumulate_lanes(const ForceSums& sums, ContactList& contacts, bool has_history, bool pair) const;
  // Copies the kinematics of lane `from` into lane `to`: padding whose results are unused.
  void copy_kinematics(int from, int to);
};

template <bool kDamping, bool kTangential, bool kRolling>
void ContactBatch::evaluate_law(const ContactParameters& p, double time_step, int n) {
  const double modulus = p.effective_modulus, friction = p.sliding_friction, ratio = p.sliding_onset_ratio;
  const double damping = p.damping, rolling_length = p.rolling_friction_length;
#pragma omp simd
  for (int k = 0; k < n; ++k) {
    const double d_n = dn[k];
    const bool touching = d_n > 0.0;
    const double nxk = nx[k], nyk = ny[k], nzk = nz[k];
    const double rx = relx[k], ry = rely[k], rz = relz[k];
    const double contact_radius = std::sqrt(rstar[k] * d_n);
    const double normal_elastic = (4.0 / 3.0) * modulus * contact_radius * d_n;
    const double normal_speed = (rx * nxk + ry * nyk) + rz * nzk;
    double normal_total = normal_elastic;
    if constexpr (kDamping) {
      normal_total -= damping * std::sqrt(6.0 * mstar[k] * modulus * contact_radius) * normal_speed;
    }
    normal_total = std::max(normal_total, 0.0);
    normal_total = touching ? normal_total : 0.0;
    fnx[k] = -normal_total * nxk, fny[k] = -normal_total * nyk, fnz[k] = -normal_total * nzk;

    double fx = 0.0, fy = 0.0, fz = 0.0;
    if constexpr (kTangential) {
      const double vtx = rx - normal_speed * nxk, vty = ry - normal_speed * nyk, vtz = rz - normal_speed * nzk;
      // Into the current tangent plane, length kept (mindlin::rotate_into_tangent_plane).
      double hx = tx[k], hy = ty[k], hz = tz[k];
      const double length_before = std::sqrt((hx * hx + hy * hy) + hz * hz);
      const double along = (hx * nxk + hy * nyk) + hz * nzk;
      const double px = hx - along * nxk, py = hy - along * nyk, pz = hz - along * nzk;
      const double length_after = std::sqrt((px * px + py * py) + pz * pz);
      const bool vanishes = length_after <= 1e-12 * length_before;
      const double rescale = length_before / (vanishes ? 1.0 : length_after);
      hx = length_before == 0.0 ? hx : (vanishes ? 0.0 : px * rescale);
      hy = length_before == 0.0 ? hy : (vanishes ? 0.0 : py * rescale);
      hz = length_before == 0.0 ? hz : (vanishes ? 0.0 : pz * rescale);
      hx = hx + vtx * time_step, hy = hy + vty * time_step, hz = hz + vtz * time_step;

      const double max_displacement = ratio * d_n;
      double length = std::sqrt((hx * hx + hy * hy) + hz * hz);
      const bool no_spring = !(max_displacement > 0.0);
      const bool sliding = !no_spring & (length > max_displacement);
      const double cap = max_displacement / (sliding ? length : 1.0);
      hx = no_spring ? 0.0 : (sliding ? hx * cap : hx);
      hy = no_spring ? 0.0 : (sliding ? hy * cap : hy);
      hz = no_spring ? 0.0 : (sliding ? hz * cap : hz);
      length = no_spring ? 0.0 : (sliding ? max_displacement : length);
      const double x = max_displacement > 0.0 ? length / (no_spring ? 1.0 : max_displacement) : 0.0;
      const double root_of_remaining = std::sqrt(1.0 - x);
      const double coulomb_limit = friction * normal_elastic;
      const double s = root_of_remaining;
      const double loading = x * (1.0 + s + s * s) / (1.0 + s);
      const double spring = coulomb_limit * loading / (length > 0.0 ? length : 1.0);
      fx = length > 0.0 ? spring * hx : 0.0;
      fy = length > 0.0 ? spring * hy : 0.0;
      fz = length > 0.0 ? spring * hz : 0.0;
      if constexpr (kDamping) {
        const double force_per_displacement = (4.0 / 3.0) * modulus * contact_radius / ratio;
        const double beta =
            damping * std::sqrt(6.0 * mstar[k] * friction * force_per_displacement * root_of_remaining);
        fx += beta * vtx, fy += beta * vty, fz += beta * vtz;
      }
      const double magnitude = std::sqrt((fx * fx + fy * fy) + fz * fz);
      const bool capped = magnitude > coulomb_limit;
      const double coulomb = coulomb_limit / (capped ? magnitude : 1.0);
      fx = capped ? fx * coulomb : fx, fy = capped ? fy * coulomb : fy, fz = capped ? fz * coulomb : fz;
      fx = touching ? fx : 0.0, fy = touching ? fy : 0.0, fz = touching ? fz : 0.0;
      tx[k] = touching ? hx : 0.0, ty[k] = touching ? hy : 0.0, tz[k] = touching ? hz : 0.0;
    }
    ftx[k] = fx, fty[k] = fy, ftz[k] = fz;
    mx[k] = nyk * fz - nzk * fy, my[k] = nzk * fx - nxk * fz, mz[k] = nxk * fy - nyk * fx;
    overlap[k] = d_n;
    rolling[k] = kRolling && touching ? rolling_length * normal_elastic : 0.0;
  }
}

inline void ContactBatch::copy_kinematics(int from, int to) {
  double* lanes[] = {nx, ny, nz, dn, relx, rely, relz, rstar, mstar, tx, ty, tz};
  for (double* lane : lanes) lane[to] = lane[from];
}

inline void ContactBatch::store_lane(ContactList& contacts, int k) const {
  const std::uint32_t c = contact[k];
  contacts.normal_force[c] = Vec3(fnx[k], fny[k], fnz[k]);
  contacts.tangential_force[c] = Vec3(ftx[k], fty[k], ftz[k]);
  contacts.tangential_moment[c] = Vec3(mx[k], my[k], mz[k]);
  contacts.overlap[c] = overlap[k];
  contacts.rolling_resistance[c] = rolling[k];
}

inline void ContactBatch::store(ContactList& contacts, bool has_history) const {
  for (int k = 0; k < count; ++k) {
    store_lane(contacts, k);
    if (has_history) contacts.tangential_displacement[contact[k]] = Vec3(tx[k], ty[k], tz[k]);
  }
}

template <bool kEveryRow>
void ContactBatch::accumulate_lanes(const ForceSums& sums, ContactList& contacts, bool has_history, bool pair) const {
  double deepest = *sums.deepest_overlap;
  for (int k = 0; k < count; ++k) {
    deepest = std::max(deepest, overlap[k]);
    // As the gather: F_n + F_t formed first, then added (or, to j, taken away).
    const double fx = fnx[k] + ftx[k], fy = fny[k] + fty[k], fz = fnz[k] + ftz[k];
    const SumLanes on_i = {fx, fy, fz, mx[k], my[k], mz[k], rolling[k], 0.0};
    // x - y is x + (-y) to the bit, so j's sums take the same additions.
    const SumLanes on_j = {-fx, -fy, -fz, mx[k], my[k], mz[k], rolling[k], 0.0};
    const std::uint32_t i = body_i[k], j = body_j[k];
    const bool i_here = kEveryRow || sums.has(i), j_here = kEveryRow || !pair || sums.has(j);
    if (i_here) sums.rows[i - sums.first].lanes() += on_i;
    if (pair && j_here) sums.rows[j - sums.first].lanes() += on_j;
    if (!(i_here && j_here)) store_lane(contacts, k);
    if (has_history) contacts.tangential_displacement[contact[k]] = Vec3(tx[k], ty[k], tz[k]);
  }
  *sums.deepest_overlap = deepest;
}

inline void ContactBatch::accumulate(ForceSums sums, ContactList& contacts, bool has_history, bool pair) const {
  // One thread has every row: its loop goes without the tests, which cost it ~5%.
  if (sums.every_row) {
    accumulate_lanes<true>(sums, contacts, has_history, pair);
  } else {
    accumulate_lanes<false>(sums, contacts, has_history, pair);
  }
}

}  // namespace sandpile
