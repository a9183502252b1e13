#pragma once
// The strong network of Radjai et al. (PRL 80, 61, 1998): the pair contacts whose normal force
// exceeds the mean, and its share of the contacts, of the force and of the pair-contact stress.
#include "analysis/network/contact_list.hpp"

namespace sandpile {

struct StrongNetwork {
  double mean_normal_force = 0.0;  // <|F_n|> over the region's pair contacts (N)
  std::size_t contacts = 0, strong_contacts = 0;
  double contact_share = 0.0;       // strong / all
  double normal_force_share = 0.0;  // sum |F_n| over strong / over all
  // With sigma = sigma_strong + sigma_weak the Love-Weber sums over pair contacts (wall contacts
  // apart): tr(sigma_strong) / tr(sigma), and s_strong : s / s : s with s the deviators, the
  // projection of the strong part on the whole deviator, so strong and weak shares add to 1.
  double mean_stress_share = 0.0;
  double deviatoric_stress_share = 0.0;
};

// All shares are 0 without pair contacts or when no contact carries a force.
StrongNetwork strong_network(const NetworkContactList& list);

}  // namespace sandpile
