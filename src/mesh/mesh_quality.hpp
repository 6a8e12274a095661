#pragma once
// Shape and size statistics of the flat (vertex) triangulation, and the geometric load checks
// (finite coordinates, no degenerate triangle, outward orientation). The topological checks
// (closed, manifold, consistently oriented) are TriangleMesh::check_closed_surface.
#include <string>

#include "common/types.hpp"
#include "mesh/triangle_mesh.hpp"

namespace vesicle {

/// Statistics of the linear triangulation spanned by the vertices (P2 edge nodes are ignored).
struct MeshQuality {
  Index n_triangles = 0;
  Index n_vertices = 0;
  Index n_edges = 0;
  Real min_angle_degrees = 0;  ///< smallest interior angle of any triangle, in degrees
  Real max_angle_degrees = 0;  ///< largest interior angle of any triangle, in degrees
  Real min_edge_length = 0;
  Real max_edge_length = 0;  ///< the mesh size h
  Real area = 0;             ///< sum of flat triangle areas
  /// Enclosed volume by the divergence theorem, sum over triangles of x0 . (x1 x x2) / 6.
  /// \note Positive for outward orientation of a closed surface, negative for inward.
  Real volume = 0;
  Index euler_characteristic = 0;  ///< V - E + F
};

/// The angle between u and w in degrees, by atan2(|u x w|, u . w): accurate near 0 and 180.
Real angle_degrees(const Vec3& u, const Vec3& w);

/// The smallest interior angle of the flat triangle (a, b, c), in degrees.
Real min_angle_degrees(const Vec3& a, const Vec3& b, const Vec3& c);

/// Quality of the flat triangulation of `mesh` with vertex positions nodes.row(v),
/// v < mesh.n_vertices(). `nodes` may be the full P2 node array (n_p2_nodes x 3) or just the
/// vertices (n_vertices x 3). Throws vesicle::Error if nodes has fewer than n_vertices rows.
MeshQuality mesh_quality(const TriangleMesh& mesh, const Points& nodes);

/// Geometric load check; throws vesicle::Error (a single line prefixed by `source`, e.g. the
/// file name) at the first defect:
///  - `nodes` does not have n_p2_nodes rows;
///  - a coordinate of any P2 node is NaN or infinite (names the node, and its edge for edge nodes);
///  - a flat vertex triangle has (near) zero area: area <= 1e-12 * (its longest edge)^2, which
///    also catches coincident vertices (names the triangle and its vertices);
///  - the enclosed volume is negative (inward orientation) or zero relative to area^(3/2).
/// Call after TriangleMesh::check_closed_surface: the volume sign is meaningful only on a closed,
/// consistently oriented surface.
void check_surface_geometry(const TriangleMesh& mesh, const Points& nodes,
                            const std::string& source);

}  // namespace vesicle
