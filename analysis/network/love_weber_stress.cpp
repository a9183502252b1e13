#include "analysis/network/love_weber_stress.hpp"

#include <cmath>
#include <numbers>

namespace sandpile {

Vec3 branch_inside(const NetworkContactList& list, const PairContact& p) {
  Vec3 inside = Vec3::Zero();
  if (p.i < list.region_particles) inside += p.branch_i;
  if (p.j < list.region_particles) inside += p.branch - p.branch_i;
  return inside;
}

Mat3 pair_stress_moment(const NetworkContactList& list, const PairContact& p) {
  return p.force_on_j() * branch_inside(list, p).transpose();
}

Mat3 wall_stress_moment(const WallContact& w) {
  return -(w.normal_force + w.tangential_force) * w.branch.transpose();
}

RegionStress region_stress(const NetworkContactList& list, std::optional<double> volume) {
  RegionStress out;
  for (const PairContact& p : list.pairs) out.pair_moment += pair_stress_moment(list, p);
  for (const WallContact& w : list.walls) out.wall_moment += wall_stress_moment(w);
  out.volume = volume;
  if (volume && *volume > 0.0) out.stress = out.moment() / *volume;
  return out;
}

std::vector<Mat3> particle_stresses(const NetworkContactList& list) {
  std::vector<Mat3> moment(list.region_particles, Mat3::Zero());
  for (const PairContact& p : list.pairs) {
    // i feels F, j feels -F; each takes its own part of the branch.
    const Vec3 on_j = p.force_on_j();
    if (p.i < list.region_particles) moment[p.i] += on_j * p.branch_i.transpose();
    if (p.j < list.region_particles) moment[p.j] += on_j * (p.branch - p.branch_i).transpose();
  }
  for (const WallContact& w : list.walls) moment[w.i] += wall_stress_moment(w);
  for (std::size_t i = 0; i < list.region_particles; ++i) {
    const double r = list.particles[i].radius;
    moment[i] /= 4.0 / 3.0 * std::numbers::pi * r * r * r;
  }
  return moment;
}

double mean_stress(const Mat3& sigma) { return sigma.trace() / 3.0; }

double deviatoric_stress(const Mat3& sigma) {
  const Mat3 s = deviator(sigma);
  return std::sqrt(1.5 * double_dot(s, s));
}

}  // namespace sandpile
