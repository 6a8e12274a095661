#pragma once
#include "mesh/triangle_mesh.hpp"

namespace vesicle {

/// Icosphere of refinement level L (20 * 4^L triangles) and radius r, centred at the origin.
/// Each refinement splits every triangle into four; new vertices are projected radially onto the
/// sphere. P2 edge nodes are the radial projections of the edge midpoints, i.e. the midpoints of
/// the great-circle arcs, so every P2 node lies on the exact sphere. Triangles are oriented with
/// outward normals. Throws for level < 0, level > 12 (the counts would overflow the 32-bit
/// Index) or radius <= 0.
SurfaceMeshData make_icosphere(int level, Real radius = 1.0);

}  // namespace vesicle
