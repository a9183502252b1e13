#pragma once
// Coordination numbers of a region: Z over pair contacts, wall contacts counted apart, and the
// mechanical coordination Z_m once rattlers are removed (docs/NETWORK.md gives the definitions).
#include <optional>
#include <vector>

#include "analysis/network/contact_list.hpp"

namespace sandpile {

struct Coordination {
  std::size_t particles = 0;          // N: particles whose centre is in the region
  std::size_t pair_contacts = 0;      // pair contacts with at least one particle in the region
  std::size_t crossing_contacts = 0;  // of those, the ones with one particle outside
  // Z = (1/N) sum_i z_i over the region's particles, z_i its pair contacts: 2 N_c / N for a
  // region no contact crosses, (2 N_inside + N_crossing) / N in general.
  double coordination_number = 0.0;
  std::size_t wall_contacts = 0;       // of the region's particles, not in Z
  double wall_contacts_per_particle = 0.0;
};

Coordination coordination(const NetworkContactList& list);

// Rattlers: region particles with fewer than `min_contacts` force-bearing contacts (normal force
// above force_threshold; wall contacts count, being fixed supports), removed one after another
// until none is left, since removing one can leave a neighbour short. Partners outside the
// region are never removed (the rest of the packing holds them). Z_m is Z over the remaining
// particles and their force-bearing pair contacts with each other (and with outside partners).
struct MechanicalCoordination {
  int min_contacts = 4;  // d + 1 in three dimensions
  double force_threshold = 0.0;  // N
  std::size_t rattlers = 0;
  double rattler_fraction = 0.0;  // rattlers / N
  double mechanical_coordination_number = 0.0;  // Z_m; 0 when every particle is a rattler
  std::vector<bool> rattler;  // per NetworkContactList particle (false for outside partners)
};

// The rattler rule's k where none is asked for: two contacts within their friction cones can hold
// a sphere, while without friction normal forces need d + 1 = 4 (docs/NETWORK.md). The contacts are
// frictional when mu_s > 0 is known, or, with no mu_s, when some pair carries a tangential force.
int default_rattler_min_contacts(const NetworkContactList& list, const std::optional<double>& sliding_friction);

MechanicalCoordination mechanical_coordination(const NetworkContactList& list, double force_threshold = 0.0,
                                               int min_contacts = 4);

}  // namespace sandpile
