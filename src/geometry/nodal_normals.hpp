#pragma once
// A unit normal per P2 node of the curved surface, for splitting a node displacement into its
// normal and tangential parts (the pointwise normal nu_h jumps across edges, so a node has none).
#include "geometry/surface_geometry.hpp"

namespace vesicle {

/// Row i: the normalized sum of the pointwise normals nu_h at node i of every element that has
/// node i. Either cache mode.
Points nodal_normals(const SurfaceGeometry& geometry);

}  // namespace vesicle
