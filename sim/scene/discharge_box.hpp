#pragma once
// The reference container of MODEL.md (Zhou et al. 2001, Fig. 2 as reconstructed), every size
// in units of the particle diameter d: side walls at x = +-width/2, front and rear walls at
// y = 0 and y = thickness, floor at z = 0, a middle plate of plate_width with its top at
// plate_height, and gates closing the two outlets beside it until gates_open_at.
#include <vector>

#include "sim/scene/scene.hpp"

namespace sandpile {

struct DischargeBox {
  double width = 40, thickness = 4, height = 60;  // units of d
  double plate_width = 30, plate_height = 20;     // units of d
  double fill_clearance = 0.5;                    // fill starts this far above the plate (d)
  double gates_open_at = 1.0;                     // seconds
};

// Adds the walls, fill region and heap region of the box to `scene`, for spheres of diameter d.
void build_discharge_box(const DischargeBox& box, double diameter, Scene& scene);

}  // namespace sandpile
