#pragma once
// Connectivity of a closed triangulated surface: triangles, edges, neighbours and the P2 node
// numbering. No coordinates live here (STYLE.md 2: mesh != geometry); node positions are a
// (P2)^3 field owned by geometry/, or a plain Points array next to the mesh (SurfaceMeshData).
#include <array>
#include <string>
#include <vector>

#include "common/types.hpp"

namespace vesicle {

/// Triangle connectivity with edges and the P2 node numbering.
///
/// Conventions (shared with VTK_QUADRATIC_TRIANGLE and Gmsh's 6-node triangle):
///  - local vertices 0, 1, 2 in counter-clockwise order seen from outside (normal outward);
///  - local edge j joins local vertices j and (j+1) % 3, so local P2 node 3 + j is its midpoint;
///  - P2 node numbering: vertex v is node v, edge e is node n_vertices() + e.
/// Connectivity never changes while the surface moves; a change of topology is a new mesh, and
/// what was built from the old one (DoF maps, sparsity patterns) is rebuilt (DiscreteSurface).
class TriangleMesh {
 public:
  using Triangle = std::array<Index, 3>;
  using Edge = std::array<Index, 2>;  ///< vertex indices, first < second

  TriangleMesh() = default;
  /// Builds edges and neighbours. Checks indices are in [0, n_vertices) and no triangle repeats
  /// a vertex; throws vesicle::Error naming the triangle otherwise. Surface-level checks
  /// (closed, manifold, oriented) are separate: see check_closed_surface.
  TriangleMesh(Index n_vertices, std::vector<Triangle> triangles);

  Index n_vertices() const { return n_vertices_; }
  Index n_triangles() const { return static_cast<Index>(triangles_.size()); }
  Index n_edges() const { return static_cast<Index>(edges_.size()); }
  /// Number of P2 nodes: vertices plus edge midpoints.
  Index n_p2_nodes() const { return n_vertices_ + n_edges(); }

  const std::vector<Triangle>& triangles() const { return triangles_; }
  const Triangle& triangle(Index t) const { return triangles_[t]; }
  const std::vector<Edge>& edges() const { return edges_; }
  const Edge& edge(Index e) const { return edges_[e]; }
  /// Global edge index of local edge j (vertices j, j+1) of triangle t.
  Index triangle_edge(Index t, int j) const { return triangle_edges_[t][j]; }
  /// The (at most two on a manifold) triangles sharing edge e, in order of appearance.
  const std::vector<Index>& edge_triangles(Index e) const { return edge_triangles_[e]; }
  /// The 6 P2 nodes of triangle t: 3 vertices, then edge nodes of local edges 0, 1, 2.
  std::array<Index, 6> p2_nodes(Index t) const;

  /// V - E + F (2 for a sphere, 0 for a torus on a closed surface).
  Index euler_characteristic() const { return n_vertices_ - n_edges() + n_triangles(); }

  /// Throws vesicle::Error (prefixed by `source`, e.g. the file name) at the first defect:
  /// an edge not shared by exactly two triangles (open or non-manifold), two triangles that
  /// traverse a shared edge in the same direction (inconsistent orientation), duplicate
  /// triangles, isolated vertices, or a vertex whose triangle fan is not a single disc
  /// (non-manifold vertex).
  void check_closed_surface(const std::string& source) const;

 private:
  Index n_vertices_ = 0;
  std::vector<Triangle> triangles_;
  std::vector<Edge> edges_;
  std::vector<std::array<Index, 3>> triangle_edges_;
  std::vector<std::vector<Index>> edge_triangles_;
};

/// A mesh as it comes from a generator or a file: connectivity plus the position of every P2
/// node (row i = node i in TriangleMesh's numbering).
struct SurfaceMeshData {
  TriangleMesh mesh;
  Points nodes;
};

}  // namespace vesicle
