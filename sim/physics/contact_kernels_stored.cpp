// The contact kernels whose results are stored in the lists (contact_kernels.hpp).
#include "sim/physics/contact_kernels_impl.hpp"

namespace sandpile::contact_kernels {

Kernels stored(const Effects& effects) { return kernels_for<false>(effects); }

}  // namespace sandpile::contact_kernels
