#pragma once
// The curved P2 isoparametric surface: a (P2)^3 field of node positions on a TriangleMesh,
// with the geometry at every quadrature point cached per element (STYLE.md 2, 3).
#include <memory>
#include <vector>

#include "common/error.hpp"
#include "fe/reference_tables.hpp"
#include "mesh/triangle_mesh.hpp"

namespace vesicle {

/// Positions of the 6 P2 nodes of one element: column a = local node a.
using ElementNodes = Eigen::Matrix<double, 3, 6>;

/// First-order geometry of the curved element at one point: everything that needs only the
/// first derivatives of the P2 map, which is all that curvature-free forms (mass,
/// Laplace-Beltrami, loads) use.
struct SurfacePoint {
  Vec3 x;             ///< position X(xi)
  Mat32 J;            ///< Jacobian [d_1 X, d_2 X]
  Mat2 g_inv;         ///< inverse metric (J^T J)^{-1}
  Real area_element;  ///< sqrt(det g) = |d_1 X x d_2 X|
  Real JxW;           ///< area_element times the quadrature weight
  Vec3 nu;            ///< unit normal d_1 X x d_2 X / |.|, outward for a well-oriented mesh
};

/// Geometry of the curved element at one quadrature point (MODEL.md 1 conventions): the first
/// order, the curvature from the second derivatives, and the shape function surface gradients.
struct QuadraturePointGeometry : SurfacePoint {
  Mat2 II;            ///< second fundamental form II_ij = d_i d_j X . nu
  Mat3 B;             ///< shape operator J g^{-1} II g^{-1} J^T (unit sphere: B = -P)
  Real H;             ///< mean curvature tr B (unit sphere: -2)
  Real K;             ///< Gaussian curvature ((tr B)^2 - |B|^2) / 2 (unit sphere: 1)
  Eigen::Matrix<double, 3, 6> grad_p2;  ///< column a: surface gradient of P2 shape function a
  Eigen::Matrix<double, 3, 3> grad_p1;  ///< column a: surface gradient of P1 shape function a
  /// Tangential projection P = I - nu nu^T.
  Mat3 P() const { return Mat3::Identity() - nu * nu.transpose(); }
};

/// Surface gradients grad_S phi = J g^{-1} dphi (MODEL.md 1) of functions whose reference
/// gradients are the columns of `reference_gradients` (2 x N); column a of the result (3 x N)
/// belongs to column a of the input.
template <int N>
Eigen::Matrix<double, 3, N> surface_gradients(const SurfacePoint& g,
                                              const Eigen::Matrix<double, 2, N>& reference_gradients) {
  const Mat32 Jg = g.J * g.g_inv;
  return Jg * reference_gradients;
}

/// What SurfaceGeometry keeps per quadrature point.
enum class GeometryCache {
  full,  ///< QuadraturePointGeometry at every quadrature point (at()): the simulator's forms
  none   ///< nothing: forms evaluate surface_point() per element (saves 480 bytes per point)
};

/// The P2 surface S_h: mesh connectivity (not owned; must outlive this object), node positions
/// (owned), one quadrature rule, and (GeometryCache::full) the cached per-quadrature-point
/// geometry.
///
/// The cache is computed on construction and recomputed only by set_nodes()/move_nodes(): moving
/// the surface updates a field, never the mesh. Element loops are OpenMP-parallel. With
/// GeometryCache::none, construction and set_nodes() only check the elements, and at() must not
/// be called.
class SurfaceGeometry {
 public:
  SurfaceGeometry(const TriangleMesh& mesh, Points nodes, const QuadratureRule& rule,
                  GeometryCache cache = GeometryCache::full);

  const TriangleMesh& mesh() const { return *mesh_; }
  /// P2 node positions, one row per node (TriangleMesh numbering).
  const Points& nodes() const { return nodes_; }
  const QuadratureRule& rule() const { return *tables_->rule; }
  const ReferenceTables& tables() const { return *tables_; }
  Index n_elements() const { return mesh_->n_triangles(); }
  Index n_quadrature_points() const { return tables_->rule->size(); }

  GeometryCache cache() const { return cache_mode_; }

  /// Geometry at quadrature point q of element t (GeometryCache::full only).
  const QuadraturePointGeometry& at(Index t, Index q) const {
    VESICLE_ASSERT(cache_mode_ == GeometryCache::full);
    return cache_[static_cast<std::size_t>(t) * n_quadrature_points() + q];
  }

  /// Node positions of element t.
  ElementNodes element_nodes(Index t) const;
  /// First-order geometry at quadrature point q of the element with nodes X (from
  /// element_nodes), computed now, not cached. Thread-safe.
  SurfacePoint surface_point(const ElementNodes& X, Index q) const;

  /// Replaces the node positions and recomputes the cache. Throws vesicle::Error naming the
  /// element if an element degenerates (zero area element at a quadrature point) or a position
  /// is not finite.
  void set_nodes(Points nodes);
  /// X <- X + Y for every P2 node, then recomputes the cache.
  void move_nodes(const Points& Y);

  /// Geometry of element t at an arbitrary reference point (not cached; for output at nodes).
  QuadraturePointGeometry evaluate(Index t, const Vec2& xi) const;

  /// Integral of 1 (area |S_h|), from surface_point() (either cache mode).
  Real area() const;
  /// Enclosed volume (1/3) int x . nu, from surface_point() (either cache mode).
  Real volume() const;

 private:
  void update();

  const TriangleMesh* mesh_;
  GeometryCache cache_mode_;
  Points nodes_;
  std::shared_ptr<const ReferenceTables> tables_;
  std::vector<QuadraturePointGeometry> cache_;
};

}  // namespace vesicle
