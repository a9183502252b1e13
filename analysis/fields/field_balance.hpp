#pragma once
// How well the coarse-grained fields balance momentum, the check each field set reports of itself
// (docs/NETWORK.md): at rest, div(sigma) = rho g + t_w (coarse_grain.hpp), so the residual
//   R = div(sigma) - rho g - t_w,
// with div by central differences on the grid, is what the data's accelerations, the grid and the
// line quadrature leave. It is summed over the material's interior: points off the grid's faces
// whose density is at least `material_share` of the grid's largest. And the walls' force, the
// integral of t_w over the grid, against the weight of the particles.
#include <cstddef>
#include <vector>

#include "analysis/fields/coarse_grain.hpp"

namespace sandpile {

struct MomentumBalance {
  std::vector<Vec3> residual;         // N/m^3 at every point; zero on the grid's faces
  std::size_t interior_points = 0;    // the material's interior, as above
  double rms_residual = 0.0;          // N/m^3 over those points
  double rms_gravity = 0.0;           // |rho g| (N/m^3) over the same points
  double max_residual = 0.0;          // N/m^3
  double relative_residual() const { return rms_gravity > 0.0 ? rms_residual / rms_gravity : 0.0; }
  Vec3 wall_force = Vec3::Zero();     // N: t_w integrated over the grid (sum t_w h^3)
};

MomentumBalance momentum_balance(const CoarseGrainedFields& fields, const Vec3& gravity, double material_share = 0.5);

// div(sigma) at an interior point (i, j, k), central differences of the total stress (N/m^3).
Vec3 stress_divergence(const CoarseGrainedFields& fields, int i, int j, int k);

}  // namespace sandpile
