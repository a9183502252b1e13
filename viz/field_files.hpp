#pragma once
// Coarse-grained fields (analysis/fields/) as VTK image data (.vti, binary, zlib-compressed) for
// ParaView; one file per frame, played as a series through a .pvd (write_pvd, vtk_files.hpp).
#include <filesystem>

#include "analysis/fields/coarse_grain.hpp"
#include "analysis/fields/field_balance.hpp"

namespace sandpile {

// Point data: density, velocity, stress (total, 9 components), contact_stress, wall_stress,
// kinetic_stress, pressure (tr/3), deviatoric_stress (q), wall_force_density, balance_residual.
void write_fields_vti(const CoarseGrainedFields& fields, const MomentumBalance& balance, const std::filesystem::path& file);

}  // namespace sandpile
