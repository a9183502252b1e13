#include "analysis/network/tensor.hpp"

#include <Eigen/Eigenvalues>

namespace sandpile {

Mat3 deviator(const Mat3& t) {
  const Mat3 symmetric = 0.5 * (t + t.transpose());
  return symmetric - symmetric.trace() / 3.0 * Mat3::Identity();
}

double double_dot(const Mat3& s, const Mat3& t) { return s.cwiseProduct(t).sum(); }

Principal principal(const Mat3& t) {
  // Eigen's self-adjoint solver sorts the eigenvalues in increasing order.
  const Eigen::SelfAdjointEigenSolver<Mat3> solver(0.5 * (t + t.transpose()));
  Principal p;
  p.values = solver.eigenvalues().reverse();
  Vec3 major = solver.eigenvectors().col(2);
  Eigen::Index largest = 0;
  major.cwiseAbs().maxCoeff(&largest);
  if (major[largest] < 0) major = -major;
  p.major_direction = major;
  return p;
}

}  // namespace sandpile
