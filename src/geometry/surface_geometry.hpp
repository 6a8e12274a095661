#pragma once
// The curved P2 isoparametric surface: a (P2)^3 field of node positions on a TriangleMesh,
// with the geometry at every quadrature point cached per element (STYLE.md 2, 3).
#include <memory>
#include <vector>

#include "fe/reference_tables.hpp"
#include "mesh/triangle_mesh.hpp"

namespace vesicle {

/// Geometry of the curved element at one quadrature point (MODEL.md 1 conventions).
struct QuadraturePointGeometry {
  Vec3 x;             ///< position X(xi)
  Mat32 J;            ///< Jacobian [d_1 X, d_2 X]
  Mat2 g_inv;         ///< inverse metric (J^T J)^{-1}
  Real area_element;  ///< sqrt(det g)
  Real JxW;           ///< area_element times the quadrature weight
  Vec3 nu;            ///< unit normal d_1 X x d_2 X / |.|, outward for a well-oriented mesh
  Mat2 II;            ///< second fundamental form II_ij = d_i d_j X . nu
  Mat3 B;             ///< shape operator J g^{-1} II g^{-1} J^T (unit sphere: B = -P)
  Real H;             ///< mean curvature tr B (unit sphere: -2)
  Real K;             ///< Gaussian curvature ((tr B)^2 - |B|^2) / 2 (unit sphere: 1)
  Eigen::Matrix<double, 3, 6> grad_p2;  ///< column a: surface gradient of P2 shape function a
  Eigen::Matrix<double, 3, 3> grad_p1;  ///< column a: surface gradient of P1 shape function a
  /// Tangential projection P = I - nu nu^T.
  Mat3 P() const { return Mat3::Identity() - nu * nu.transpose(); }
};

/// The P2 surface S_h: mesh connectivity (not owned; must outlive this object), node positions
/// (owned), one quadrature rule, and the cached per-quadrature-point geometry.
///
/// The cache is computed on construction and recomputed only by set_nodes()/move_nodes(): moving
/// the surface updates a field, never the mesh. Element loops are OpenMP-parallel.
class SurfaceGeometry {
 public:
  SurfaceGeometry(const TriangleMesh& mesh, Points nodes, const QuadratureRule& rule);

  const TriangleMesh& mesh() const { return *mesh_; }
  /// P2 node positions, one row per node (TriangleMesh numbering).
  const Points& nodes() const { return nodes_; }
  const QuadratureRule& rule() const { return *tables_->rule; }
  const ReferenceTables& tables() const { return *tables_; }
  Index n_elements() const { return mesh_->n_triangles(); }
  Index n_quadrature_points() const { return tables_->rule->size(); }

  /// Geometry at quadrature point q of element t.
  const QuadraturePointGeometry& at(Index t, Index q) const {
    return cache_[static_cast<std::size_t>(t) * n_quadrature_points() + q];
  }

  /// Replaces the node positions and recomputes the cache. Throws vesicle::Error naming the
  /// element if an element degenerates (zero area element at a quadrature point) or a position
  /// is not finite.
  void set_nodes(Points nodes);
  /// X <- X + Y for every P2 node, then recomputes the cache.
  void move_nodes(const Points& Y);

  /// Geometry of element t at an arbitrary reference point (not cached; for output at nodes).
  QuadraturePointGeometry evaluate(Index t, const Vec2& xi) const;

  /// Integral of 1 (area |S_h|).
  Real area() const;
  /// Enclosed volume (1/3) int x . nu.
  Real volume() const;

 private:
  void update();

  const TriangleMesh* mesh_;
  Points nodes_;
  std::shared_ptr<const ReferenceTables> tables_;
  std::vector<QuadraturePointGeometry> cache_;
};

}  // namespace vesicle
