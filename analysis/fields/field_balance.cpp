#include "analysis/fields/field_balance.hpp"

#include <algorithm>
#include <cmath>

namespace sandpile {

Vec3 stress_divergence(const CoarseGrainedFields& fields, int i, int j, int k) {
  const FieldGrid& g = fields.grid;
  const std::array<int, 3> at{i, j, k};
  Vec3 divergence = Vec3::Zero();
  for (int b = 0; b < 3; ++b) {
    std::array<int, 3> up = at, down = at;
    ++up[b];
    --down[b];
    const Mat3 difference = fields.stress(g.index(up[0], up[1], up[2])) - fields.stress(g.index(down[0], down[1], down[2]));
    divergence += difference.col(b) / (2.0 * g.spacing);  // d sigma_ab / d x_b
  }
  return divergence;
}

MomentumBalance momentum_balance(const CoarseGrainedFields& fields, const Vec3& gravity, double material_share) {
  const FieldGrid& g = fields.grid;
  MomentumBalance balance;
  balance.residual.assign(g.size(), Vec3::Zero());
  const double densest = fields.density.empty() ? 0.0 : *std::max_element(fields.density.begin(), fields.density.end());
  double residual_squares = 0.0, gravity_squares = 0.0;
  for (int k = 1; k + 1 < g.points[2]; ++k) {
    for (int j = 1; j + 1 < g.points[1]; ++j) {
      for (int i = 1; i + 1 < g.points[0]; ++i) {
        const std::size_t n = g.index(i, j, k);
        const Vec3 body = fields.density[n] * gravity;
        const Vec3 r = stress_divergence(fields, i, j, k) - body - fields.wall_force_density[n];
        balance.residual[n] = r;
        if (densest > 0.0 && fields.density[n] >= material_share * densest) {
          ++balance.interior_points;
          residual_squares += r.squaredNorm();
          gravity_squares += body.squaredNorm();
          balance.max_residual = std::max(balance.max_residual, r.norm());
        }
      }
    }
  }
  if (balance.interior_points > 0) {
    balance.rms_residual = std::sqrt(residual_squares / double(balance.interior_points));
    balance.rms_gravity = std::sqrt(gravity_squares / double(balance.interior_points));
  }
  const double cell = g.spacing * g.spacing * g.spacing;
  for (const Vec3& t : fields.wall_force_density) balance.wall_force += cell * t;
  return balance;
}

}  // namespace sandpile
