#pragma once
// The particle-pair contact law for a batch of near contacts at once, over plain arrays, so the
// compiler evaluates several contacts per instruction. One contact at a time the law is a chain
// of about nine square roots and ten divisions, each waiting for the last: latency-bound. Each
// line repeats an operation of ContactLaw<...>::evaluate (sim/physics/contact/) in the same order,
// so the results are the same to the last bit; tests/test_pair_batch.cpp holds the two together.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "sim/physics/contact/contact_parameters.hpp"
#include "sim/physics/contact_list.hpp"
#include "sim/physics/particles.hpp"

namespace sandpile {

struct PairBatch {
  // A multiple of every vector width: batches are padded to it, so each contact goes through
  // the vector loop body (never a scalar remainder) whatever batch it lands in.
  static constexpr int kCapacity = 64;
  static constexpr int kPadding = 8;

  int count = 0;
  std::uint32_t contact[kCapacity];
  // Inputs: centre offset j - i, radii, masses, velocities, spins and the stored d_t.
  double dx[kCapacity], dy[kCapacity], dz[kCapacity];
  double ri[kCapacity], rj[kCapacity], mi[kCapacity], mj[kCapacity];
  double vx[kCapacity], vy[kCapacity], vz[kCapacity];  // v_j - v_i
  double wix[kCapacity], wiy[kCapacity], wiz[kCapacity], wjx[kCapacity], wjy[kCapacity], wjz[kCapacity];
  double tx[kCapacity], ty[kCapacity], tz[kCapacity];  // d_t in, then out
  // Outputs (forces on i); zero, and d_n = 0, where the pair does not touch.
  double fnx[kCapacity], fny[kCapacity], fnz[kCapacity], ftx[kCapacity], fty[kCapacity], ftz[kCapacity];
  double mx[kCapacity], my[kCapacity], mz[kCapacity], overlap[kCapacity], rolling[kCapacity];

  bool full() const { return count == kCapacity; }

  void add(std::uint32_t c, std::uint32_t i, std::uint32_t j, const ParticleArrays& p, const Vec3& delta,
           const Vec3* history) {
    const int k = count++;
    contact[k] = c;
    dx[k] = delta.x(), dy[k] = delta.y(), dz[k] = delta.z();
    ri[k] = p.radius[i], rj[k] = p.radius[j], mi[k] = p.mass[i], mj[k] = p.mass[j];
    const Vec3 v = p.velocity[j] - p.velocity[i];
    vx[k] = v.x(), vy[k] = v.y(), vz[k] = v.z();
    const Vec3 &wi = p.angular_velocity[i], &wj = p.angular_velocity[j];
    wix[k] = wi.x(), wiy[k] = wi.y(), wiz[k] = wi.z(), wjx[k] = wj.x(), wjy[k] = wj.y(), wjz[k] = wj.z();
    if (history) tx[k] = history->x(), ty[k] = history->y(), tz[k] = history->z();
  }

  // Fills the lanes up to the padding with copies of the last contact; their results are unused.
  int padded_count() {
    const int padded = std::min(kCapacity, (count + kPadding - 1) / kPadding * kPadding);
    for (int k = count; k < padded; ++k) copy_lane(count - 1, k);
    return padded;
  }

  template <bool kDamping, bool kTangential, bool kRolling>
  void evaluate(const ContactParameters& p, double time_step);

  // Writes the results of the real lanes back to their contacts, and the new d_t.
  void store(ContactList& contacts, bool has_history) const;

 private:
  void copy_lane(int from, int to);
};

template <bool kDamping, bool kTangential, bool kRolling>
void PairBatch::evaluate(const ContactParameters& p, double time_step) {
  const int n = padded_count();
  const double modulus = p.effective_modulus, friction = p.sliding_friction, ratio = p.sliding_onset_ratio;
  const double damping = p.damping, rolling_length = p.rolling_friction_length;
#pragma omp simd
  for (int k = 0; k < n; ++k) {
    const double squared_distance = (dx[k] * dx[k] + dy[k] * dy[k]) + dz[k] * dz[k];
    const double distance = std::sqrt(squared_distance);
    const double gap_overlap = (ri[k] + rj[k]) - distance;
    // Not touching, or coincident centres (no normal): zero results, forgotten history.
    const bool touching = (gap_overlap > 0.0) & (distance != 0.0);  // & not &&: no branch
    const double d_n = touching ? gap_overlap : 0.0;
    const double safe_distance = touching ? distance : 1.0;
    const double nx = dx[k] / safe_distance, ny = dy[k] / safe_distance, nz = dz[k] / safe_distance;
    // V = v_j - v_i - w_j x (R_j n) - w_i x (R_i n)
    const double rjnx = rj[k] * nx, rjny = rj[k] * ny, rjnz = rj[k] * nz;
    const double rinx = ri[k] * nx, riny = ri[k] * ny, rinz = ri[k] * nz;
    const double relx = (vx[k] - (wjy[k] * rjnz - wjz[k] * rjny)) - (wiy[k] * rinz - wiz[k] * riny);
    const double rely = (vy[k] - (wjz[k] * rjnx - wjx[k] * rjnz)) - (wiz[k] * rinx - wix[k] * rinz);
    const double relz = (vz[k] - (wjx[k] * rjny - wjy[k] * rjnx)) - (wix[k] * riny - wiy[k] * rinx);
    const double reduced_radius = ri[k] * rj[k] / (ri[k] + rj[k]);
    const double reduced_mass = mi[k] * mj[k] / (mi[k] + mj[k]);

    const double contact_radius = std::sqrt(reduced_radius * d_n);
    const double normal_elastic = (4.0 / 3.0) * modulus * contact_radius * d_n;
    const double normal_speed = (relx * nx + rely * ny) + relz * nz;
    double normal_total = normal_elastic;
    if constexpr (kDamping) {
      normal_total -= damping * std::sqrt(6.0 * reduced_mass * modulus * contact_radius) * normal_speed;
    }
    normal_total = std::max(normal_total, 0.0);
    normal_total = touching ? normal_total : 0.0;
    fnx[k] = -normal_total * nx, fny[k] = -normal_total * ny, fnz[k] = -normal_total * nz;

    double fx = 0.0, fy = 0.0, fz = 0.0;
    if constexpr (kTangential) {
      const double vtx = relx - normal_speed * nx, vty = rely - normal_speed * ny, vtz = relz - normal_speed * nz;
      // Into the current tangent plane, length kept (mindlin::rotate_into_tangent_plane).
      double hx = tx[k], hy = ty[k], hz = tz[k];
      const double length_before = std::sqrt((hx * hx + hy * hy) + hz * hz);
      const double along = (hx * nx + hy * ny) + hz * nz;
      const double px = hx - along * nx, py = hy - along * ny, pz = hz - along * nz;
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
            damping * std::sqrt(6.0 * reduced_mass * friction * force_per_displacement * root_of_remaining);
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
    mx[k] = ny * fz - nz * fy, my[k] = nz * fx - nx * fz, mz[k] = nx * fy - ny * fx;
    overlap[k] = d_n;
    rolling[k] = kRolling && touching ? rolling_length * normal_elastic : 0.0;
  }
}

inline void PairBatch::copy_lane(int from, int to) {
  double* lanes[] = {dx, dy, dz, ri, rj, mi, mj, vx, vy, vz, wix, wiy, wiz, wjx, wjy, wjz, tx, ty, tz};
  for (double* lane : lanes) lane[to] = lane[from];
}

inline void PairBatch::store(ContactList& contacts, bool has_history) const {
  for (int k = 0; k < count; ++k) {
    const std::uint32_t c = contact[k];
    contacts.normal_force[c] = Vec3(fnx[k], fny[k], fnz[k]);
    contacts.tangential_force[c] = Vec3(ftx[k], fty[k], ftz[k]);
    contacts.tangential_moment[c] = Vec3(mx[k], my[k], mz[k]);
    contacts.overlap[c] = overlap[k];
    contacts.rolling_resistance[c] = rolling[k];
    if (has_history) contacts.tangential_displacement[c] = Vec3(tx[k], ty[k], tz[k]);
  }
}

}  // namespace sandpile
