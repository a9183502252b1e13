#pragma once
// The second surface method: the exposed surface spheres of the heap, found as the vertices of
// upward-facing boundary facets of a CGAL alpha shape of the sphere centres. Every exposed sphere
// is a profile point (not one per bin), so the line fit sees the whole rough face.
#include "analysis/surface_profile.hpp"

namespace sandpile {

// probe_radius: sqrt(alpha), the radius of the ball that carves the shape (pockets narrower than
// it are treated as filled); about one diameter keeps sub-surface spheres hidden. The spheres'
// mirror images behind the front and rear walls (where the plate gives them) keep the faces
// against those walls from counting as surface.
// Facets count as the top surface when they face the open air (not a cavity inside the heap)
// and their outward normal is within 60 degrees of +z.
SurfaceProfile alpha_shape_profile(const Frame& frame, const PlateGeometry& plate, double probe_radius);

}  // namespace sandpile
