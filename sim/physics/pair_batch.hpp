#pragma once
// The batched contact law (contact_batch.hpp) for particle pairs: add() copies the two spheres'
// state, and evaluate() finds every lane's normal, d_n and relative velocity in one vector loop
// before the law. The kinematics repeat the one-contact path of force_computation.cpp
// operation for operation, so the results are the same to the last bit.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "sim/physics/contact_batch.hpp"
#include "sim/physics/particles.hpp"

namespace sandpile {

struct PairBatch : ContactBatch {
  // Inputs: centre offset j - i, radii, masses, velocities and spins.
  double dx[kCapacity], dy[kCapacity], dz[kCapacity];
  double ri[kCapacity], rj[kCapacity], mi[kCapacity], mj[kCapacity];
  double vx[kCapacity], vy[kCapacity], vz[kCapacity];  // v_j - v_i
  double wix[kCapacity], wiy[kCapacity], wiz[kCapacity], wjx[kCapacity], wjy[kCapacity], wjz[kCapacity];

  // The state of sphere i of a pair, which its row's candidates share.
  struct Sphere {
    Vec3 position = Vec3::Zero(), velocity = Vec3::Zero(), spin = Vec3::Zero();
    double radius = 0.0, mass = 0.0;
    static Sphere of(const ParticleArrays& p, std::uint32_t i) {
      return {p.position[i], p.velocity[i], p.angular_velocity[i], p.radius[i], p.mass[i]};
    }
  };

  // Contact c between sphere i (its state `a`) and row j, centres delta = x_j - x_i apart.
  void add(std::uint32_t c, std::uint32_t i, const Sphere& a, std::uint32_t j, const ParticleArrays& p,
           const Vec3& delta, const Vec3* history) {
    const int k = count++;
    contact[k] = c;
    body_i[k] = i, body_j[k] = j;
    dx[k] = delta.x(), dy[k] = delta.y(), dz[k] = delta.z();
    ri[k] = a.radius, rj[k] = p.radius[j], mi[k] = a.mass, mj[k] = p.mass[j];
    const Vec3 v = p.velocity[j] - a.velocity;
    vx[k] = v.x(), vy[k] = v.y(), vz[k] = v.z();
    const Vec3 &wi = a.spin, &wj = p.angular_velocity[j];
    wix[k] = wi.x(), wiy[k] = wi.y(), wiz[k] = wi.z(), wjx[k] = wj.x(), wjy[k] = wj.y(), wjz[k] = wj.z();
    if (history) tx[k] = history->x(), ty[k] = history->y(), tz[k] = history->z();
  }

  template <bool kDamping, bool kTangential, bool kRolling>
  void evaluate(const ContactParameters& p, double time_step) {
    const int n = padded(count);
    for (int k = count; k < n; ++k) copy_inputs(count - 1, k);
    kinematics(n);
    evaluate_law<kDamping, kTangential, kRolling>(p, time_step, n);
  }

 private:
  // Out of line: inlined into pair_kernel, as GCC chose after an unrelated change to a header the
  // kernel includes, the base run on one thread took 3-16% longer (four paired runs).
  [[gnu::noinline]] void kinematics(int n) {
#pragma omp simd
    for (int k = 0; k < n; ++k) {
      const double squared_distance = (dx[k] * dx[k] + dy[k] * dy[k]) + dz[k] * dz[k];
      const double distance = std::sqrt(squared_distance);
      const double gap_overlap = (ri[k] + rj[k]) - distance;
      // Not touching, or coincident centres (no normal): d_n = 0, and the law gives zeros.
      const bool touching = (gap_overlap > 0.0) & (distance != 0.0);  // & not &&: no branch
      dn[k] = touching ? gap_overlap : 0.0;
      const double safe_distance = touching ? distance : 1.0;
      const double nxk = dx[k] / safe_distance, nyk = dy[k] / safe_distance, nzk = dz[k] / safe_distance;
      nx[k] = nxk, ny[k] = nyk, nz[k] = nzk;
      // V = v_j - v_i - w_j x (R_j n) - w_i x (R_i n)
      const double rjnx = rj[k] * nxk, rjny = rj[k] * nyk, rjnz = rj[k] * nzk;
      const double rinx = ri[k] * nxk, riny = ri[k] * nyk, rinz = ri[k] * nzk;
      relx[k] = (vx[k] - (wjy[k] * rjnz - wjz[k] * rjny)) - (wiy[k] * rinz - wiz[k] * riny);
      rely[k] = (vy[k] - (wjz[k] * rjnx - wjx[k] * rjnz)) - (wiz[k] * rinx - wix[k] * rinz);
      relz[k] = (vz[k] - (wjx[k] * rjny - wjy[k] * rjnx)) - (wix[k] * riny - wiy[k] * rinx);
      rstar[k] = ri[k] * rj[k] / (ri[k] + rj[k]);
      mstar[k] = mi[k] * mj[k] / (mi[k] + mj[k]);
    }
  }

  void copy_inputs(int from, int to) {
    double* lanes[] = {dx, dy, dz, ri, rj, mi, mj, vx, vy, vz, wix, wiy, wiz, wjx, wjy, wjz, tx, ty, tz};
    for (double* lane : lanes) lane[to] = lane[from];
  }
};

}  // namespace sandpile
