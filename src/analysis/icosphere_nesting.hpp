#pragma once
// The nested refinement of two icosphere levels in the reference (parameter) domain: which
// coarse triangle, and where in it, every fine triangle and every fine P2 node lies. Nestedness
// is a property of the connectivity, not of the node positions, so it survives any motion of
// the nodes (pre-relaxation, time stepping): a coarse P2 field is a function on the coarse
// reference triangles and can be evaluated on the fine ones at any time.
#include <array>
#include <vector>

#include "mesh/triangle_mesh.hpp"

namespace vesicle {

/// A point of the coarse reference domain: a coarse triangle and reference coordinates
/// (xi, eta) in it (barycentric l0 = 1 - xi - eta, l1 = xi, l2 = eta).
struct CoarsePoint {
  Index triangle = 0;
  Vec2 xi = Vec2::Zero();
};

/// Nesting of make_icosphere(fine_level) in make_icosphere(coarse_level).
///
/// Relies on make_icosphere's refinement order: triangle t of one level has the children
/// 4t, 4t+1, 4t+2, 4t+3 with corners (v0, m01, m20), (v1, m12, m01), (v2, m20, m12),
/// (m01, m12, m20), where m_ij is the new vertex at the midpoint of edge (v_i, v_j), and old
/// vertices keep their numbers. The constructor checks this against the two meshes: every fine
/// corner that maps to a coarse vertex must be that vertex, and every fine P2 node must map to
/// the same coarse point from each triangle that contains it (throws vesicle::Error otherwise).
class IcosphereNesting {
 public:
  IcosphereNesting(const TriangleMesh& coarse, int coarse_level, const TriangleMesh& fine,
                   int fine_level);

  /// The coarse point of fine P2 node i (TriangleMesh numbering of the fine mesh).
  const CoarsePoint& node(Index i) const { return nodes_[i]; }
  Index n_fine_nodes() const { return static_cast<Index>(nodes_.size()); }

  /// Exact P2 prolongation: the coarse P2 field (one value per coarse P2 node, or a
  /// component-blocked (P2)^3 field when components = 3) evaluated at every fine P2 node. The
  /// coarse P2 space restricted to a fine reference triangle (an affine image of a part of a
  /// coarse one) is P2, so the result represents the coarse function exactly.
  VecX prolongate(const VecX& coarse_field, int components) const;

 private:
  const TriangleMesh* coarse_;
  std::vector<CoarsePoint> nodes_;
};

}  // namespace vesicle
