#pragma once
// The discrete unknowns of MODEL.md 1 as nodal vectors. Scalar P2 fields have one value per P2
// node; (P2)^3 fields are component-blocked (all x values, then y, then z), the same layout as
// BlockLayout, so they drop into and out of block systems without reordering.
#include <array>

#include "common/types.hpp"

namespace vesicle {

struct SurfaceFields {
  VecX phi;  ///< phase field (P2)
  VecX mu;   ///< chemical potential (P2)
  VecX u;    ///< material velocity ((P2)^3, blocked)
  VecX p;    ///< surface pressure (P1)
  VecX H;    ///< mean curvature unknown (P2)
  VecX Y;    ///< last surface update X^n - X^{n-1} ((P2)^3, blocked)
};

/// Node i of a component-blocked (P2)^3 vector of n nodes.
inline Vec3 node_vector(const VecX& f, Index n, Index i) { return {f[i], f[n + i], f[2 * n + i]}; }

/// The 6 nodal values of a scalar P2 field on one element (dofs from TriangleMesh::p2_nodes).
inline Eigen::Matrix<double, 6, 1> element_values(const VecX& f, const std::array<Index, 6>& dofs) {
  Eigen::Matrix<double, 6, 1> v;
  for (int a = 0; a < 6; ++a) v[a] = f[dofs[a]];
  return v;
}

/// The 6 nodal vectors (row a = local node a) of a blocked (P2)^3 field of n nodes on one element.
inline Eigen::Matrix<double, 6, 3> element_vectors(const VecX& f, Index n,
                                                   const std::array<Index, 6>& dofs) {
  Eigen::Matrix<double, 6, 3> v;
  for (int a = 0; a < 6; ++a) v.row(a) = node_vector(f, n, dofs[a]).transpose();
  return v;
}

/// Component-blocked vector -> one row per node.
inline Points to_points(const VecX& f) {
  const Index n = f.size() / 3;
  Points x(n, 3);
  for (int c = 0; c < 3; ++c) x.col(c) = f.segment(c * n, n);
  return x;
}

/// One row per node -> component-blocked vector.
inline VecX to_blocked(const Points& x) {
  VecX f(3 * x.rows());
  for (int c = 0; c < 3; ++c) f.segment(c * x.rows(), x.rows()) = x.col(c);
  return f;
}

}  // namespace vesicle
