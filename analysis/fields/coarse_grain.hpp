#pragma once
// Continuum fields of a frame by coarse graining (Goldhirsch 2010; Weinhart, Thornton, Luding &
// Bokhove 2012), on a grid (docs/NETWORK.md, "Coarse-grained fields"):
//   density      rho(r) = sum_i m_i phi(r - x_i)
//   momentum     p(r)   = sum_i m_i v_i phi(r - x_i), velocity V = p / rho
//   kinetic      s_k(r) = sum_i m_i v'_i (x) v'_i phi(r - x_i), v'_i = v_i - V(r)
//   contact      s_c(r) = sum_c f_c (x) l_c int_0^1 phi(r - x_i - s l_c) ds
//                (f_c the force i exerts on j, l_c = x_j - x_i: spread along the branch)
//   wall         s_w(r) = sum_w -F_w (x) b_w int_0^1 phi(r - x_i - s b_w) ds
//                (F_w the wall's force on i, b_w from x_i to the contact point)
//   wall force   t_w(r) = sum_w F_w phi(r - x_i - b_w): the walls' forces spread about their points
// Stresses are compression positive, as the Love-Weber stress of the network measures. For any
// kernel they satisfy div(s_k + s_c + s_w) = rho g + t_w - dp/dt - div(rho V V): at rest the
// stress's divergence balances gravity in the interior, and t_w carries the weight at the walls.
#include <vector>

#include "analysis/fields/field_grid.hpp"
#include "analysis/fields/kernel.hpp"
#include "analysis/frame.hpp"
#include "analysis/network/contact_list.hpp"
#include "analysis/network/tensor.hpp"

namespace sandpile {

struct CoarseGrainedFields {
  FieldGrid grid;
  std::vector<double> density;          // kg/m^3
  std::vector<Vec3> momentum;           // kg/(m^2 s)
  std::vector<Mat3> kinetic_stress;     // Pa
  std::vector<Mat3> contact_stress;     // Pa, pair contacts
  std::vector<Mat3> wall_stress;        // Pa, wall contacts
  std::vector<Vec3> wall_force_density;  // N/m^3

  Vec3 velocity(std::size_t n) const;  // p / rho; zero where no mass reaches
  Mat3 stress(std::size_t n) const;    // kinetic + contact + wall
};

// The fields of the frame's particles (masses in frame order, kg) and of the contacts of a list
// built from the same frame, at the grid's points. Throws std::invalid_argument when the masses
// do not match the frame.
CoarseGrainedFields coarse_grain(const Frame& frame, const std::vector<double>& masses, const NetworkContactList& contacts,
                                 const FieldGrid& grid, const CoarseGrainingKernel& kernel);

// Gauss-Legendre points along a segment of length `length` for its line integral: enough that
// neighbouring points lie within half a width of each other (at least 4).
int line_quadrature_points(double length, const CoarseGrainingKernel& kernel);

}  // namespace sandpile
