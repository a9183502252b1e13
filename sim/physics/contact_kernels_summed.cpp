// The contact kernels whose results are added into the force sums (contact_kernels.hpp).
#include "sim/physics/contact_kernels_impl.hpp"

namespace sandpile::contact_kernels {

Kernels summed(const Effects& effects) { return kernels_for<true>(effects); }

}  // namespace sandpile::contact_kernels
