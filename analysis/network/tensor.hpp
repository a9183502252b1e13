#pragma once
// The 3x3 tensors of the network measures (fabric, stress) and the few operations they need.
#include <Eigen/Core>

#include "sim/physics/vector.hpp"

namespace sandpile {

using Mat3 = Eigen::Matrix3d;

// The deviator s = t - (tr t / 3) I of the symmetric part of t.
Mat3 deviator(const Mat3& t);
// s : t = sum_ab s_ab t_ab.
double double_dot(const Mat3& s, const Mat3& t);

// Eigenvalues of the symmetric part, largest first, and the eigenvector of the largest, its sign
// fixed so that its largest component is positive (the same direction whatever Eigen returns).
struct Principal {
  Vec3 values = Vec3::Zero();
  Vec3 major_direction = Vec3::UnitZ();
};
Principal principal(const Mat3& t);

}  // namespace sandpile
