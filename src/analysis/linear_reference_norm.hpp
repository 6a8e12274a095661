#pragma once
// L2 norms of P2 fields on the piecewise linear reference surface S_h^lin (paper 3.2, 4.2):
// the flat triangles of the vertices of the reference triangulation, with the P2 field mapped
// affinely onto each flat triangle (its nodal values at the vertices and flat edge midpoints).
#include <vector>

#include "mesh/triangle_mesh.hpp"

namespace vesicle {

class LinearReferenceNorm {
 public:
  /// `vertices`: positions of the mesh's vertices (at least n_vertices() rows; further rows,
  /// e.g. P2 edge nodes, are ignored). Throws vesicle::Error for a degenerate flat triangle.
  LinearReferenceNorm(const TriangleMesh& mesh, const Points& vertices);

  /// ||f||_{L2(S_h^lin)} of a P2 field: scalar (one value per P2 node, components = 1) or a
  /// component-blocked (P2)^3 field (components = 3, the Euclidean norm pointwise). Exact: the
  /// element mass matrix is 2 |T| times the reference P2 mass matrix.
  Real l2_norm(const VecX& f, int components) const;

  /// Sum of the flat triangle areas.
  Real area() const;

 private:
  const TriangleMesh* mesh_;
  std::vector<Real> areas_;                   ///< |T| per flat triangle
  Eigen::Matrix<double, 6, 6> reference_mass_;  ///< int_ref N_a N_b (reference area 1/2)
};

}  // namespace vesicle
