#include "analysis/network/strong_network.hpp"

#include "analysis/network/love_weber_stress.hpp"

namespace sandpile {

StrongNetwork strong_network(const NetworkContactList& list) {
  StrongNetwork out;
  out.contacts = list.pairs.size();
  if (out.contacts == 0) return out;
  double total_force = 0.0;
  for (const PairContact& p : list.pairs) total_force += p.normal_force.norm();
  out.mean_normal_force = total_force / double(out.contacts);
  if (!(total_force > 0.0)) return out;

  double strong_force = 0.0;
  Mat3 strong = Mat3::Zero(), all = Mat3::Zero();
  for (const PairContact& p : list.pairs) {
    const Mat3 moment = pair_stress_moment(list, p);
    all += moment;
    const double f = p.normal_force.norm();
    if (f <= out.mean_normal_force) continue;
    ++out.strong_contacts;
    strong_force += f;
    strong += moment;
  }
  out.contact_share = double(out.strong_contacts) / double(out.contacts);
  out.normal_force_share = strong_force / total_force;
  if (all.trace() != 0.0) out.mean_stress_share = strong.trace() / all.trace();
  const Mat3 s = deviator(all);
  const double s_s = double_dot(s, s);
  if (s_s > 0.0) out.deviatoric_stress_share = double_dot(deviator(strong), s) / s_s;
  return out;
}

}  // namespace sandpile
