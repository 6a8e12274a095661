#pragma once
// Edge swaps of a closed triangulation for mesh quality (MODEL.md 8): the two triangles on an edge
// are replaced by the two on the quadrilateral's other diagonal. The new edge's P2 node is placed
// on the old surface at the new edge's midpoint in the unfolded parameter domain of the two old
// triangles: their flat vertex triangles turned about the old edge into one plane.
#include <vector>

#include "mesh/mesh_change.hpp"

namespace vesicle {

/// The smallest interior angle (degrees) of the two flat vertex triangles on an edge, as they are
/// and after a swap, and whether the edge can be swapped: the unfolded quadrilateral is strictly
/// convex (the swap folds nothing) and the other diagonal is not an edge already (a vertex of
/// valence 3). The bend is the angle (degrees) between the two flat triangles' normals: the swap
/// moves the P2 surface by its interpolation error, which grows with it.
struct SwapQuality {
  Real min_angle_before = 0;
  Real min_angle_after = 0;
  Real bend_degrees = 0;
  bool swappable = false;
};

/// The SwapQuality of every edge (index = edge index). vertices: row v = position of vertex v (at
/// least n_vertices rows, e.g. all P2 nodes).
std::vector<SwapQuality> edge_swap_qualities(const TriangleMesh& mesh, const Points& vertices);

/// Swaps the given edges, no two of which may share a triangle. Triangles keep their indices (the
/// two of a swapped edge get the new pair); vertices are unchanged; every node is an old node but
/// the new edges', which lie on the old surface as above. Throws vesicle::Error naming the edge if
/// one is not swappable or two share a triangle.
MeshChange swap_edges(const TriangleMesh& mesh, const Points& vertices,
                      const std::vector<Index>& edges);

}  // namespace vesicle
