#include "analysis/network/fabric.hpp"

namespace sandpile {

Fabric fabric(const NetworkContactList& list) {
  Fabric out;
  out.contacts = list.pairs.size();
  if (out.contacts == 0) return out;
  for (const PairContact& p : list.pairs) {
    const Vec3 n = p.normal();
    out.tensor += n * n.transpose();
  }
  out.tensor /= double(out.contacts);
  const Principal axes = principal(out.tensor);
  out.eigenvalues = axes.values;
  out.principal_direction = axes.major_direction;
  out.anisotropy = 2.5 * (axes.values[0] - axes.values[2]);
  return out;
}

}  // namespace sandpile
