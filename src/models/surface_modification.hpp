#pragma once
// A change of the triangulation applied to S_h and the fields on it (MODEL.md 8).
#include "mesh/mesh_change.hpp"
#include "models/discrete_surface.hpp"
#include "models/surface_fields.hpp"

namespace vesicle {

/// Replaces the surface by the change's mesh with the old P2 map at every new node, and carries
/// every non-empty field across (phi, mu, H, u, Y as P2 fields, p as P1). On a refinement this
/// changes neither the surface nor any field; otherwise the surface and the fields are interpolated
/// from the old surface, and phi is shifted by the constant that restores its integral exactly (to
/// round-off). Momentum conservation is not restored here. Throws vesicle::Error if the new surface
/// has a degenerate element (the surface and fields are then unchanged) or a field has the wrong
/// size.
void modify_surface(DiscreteSurface& surface, SurfaceFields& fields, const MeshChange& change);

}  // namespace vesicle
