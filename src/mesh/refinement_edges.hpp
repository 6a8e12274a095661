#pragma once
// The refinement edges of a base mesh for newest-vertex bisection (MODEL.md 8).
#include <vector>

#include "mesh/triangle_mesh.hpp"

namespace vesicle {

/// A refinement edge (local edge index 0, 1 or 2) for every triangle of a closed mesh, chosen so
/// that neighbours share it: a perfect matching of the triangles across edges (the matching
/// condition under which bisecting every triangle twice is one uniform refinement and under which
/// conforming meshes have neighbours at most one generation apart). Greedy over edges, longest
/// first (shape: bisecting long edges first), completed by augmenting paths (Edmonds' blossom
/// algorithm). A triangle left unmatched (a closed manifold mesh always has a perfect matching when
/// its dual graph is bridgeless, Petersen 1891; we do not rely on it) gets its longest edge.
/// vertices: row v = position of vertex v (at least n_vertices rows).
std::vector<int> matching_refinement_edges(const TriangleMesh& mesh, const Points& vertices);

}  // namespace vesicle
