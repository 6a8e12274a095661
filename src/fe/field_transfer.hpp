#pragma once
// P2 and P1 fields, and the P2 node positions themselves, carried across a MeshChange (MODEL.md 8):
// a new node that is an old node takes its value; any other is the old field evaluated at its point
// of the old reference triangle. On a refinement this is exact (the old P2 and P1 spaces restricted
// to a sub-triangle are P2 and P1); on a coarsening or a swap it is interpolation of the old field.
#include "fe/lagrange.hpp"
#include "mesh/mesh_change.hpp"

namespace vesicle {

/// The new P2 node positions: the old P2 map at each new node (row i = new P2 node i). old_nodes:
/// one row per P2 node of old_mesh.
Points transfer_nodes(const MeshChange& change, const TriangleMesh& old_mesh,
                      const Points& old_nodes);

/// A P2 field of `components` components (component-blocked for 3, surface_fields.hpp) on old_mesh,
/// on the new mesh. Throws vesicle::Error if its size is not components * n_p2_nodes.
VecX transfer_p2(const MeshChange& change, const TriangleMesh& old_mesh, const VecX& field,
                 int components = 1);

/// A P1 field (one value per vertex) on old_mesh, on the new mesh's vertices. Throws like
/// transfer_p2.
VecX transfer_p1(const MeshChange& change, const TriangleMesh& old_mesh, const VecX& field);

}  // namespace vesicle
