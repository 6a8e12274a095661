#pragma once
// The shape operator B_h used by the model terms (beta, the GL normal force, K), per quadrature
// point, by either method of MODEL.md 3.3.
#include <Eigen/IterativeLinearSolvers>

#include <memory>
#include <vector>

#include "assembly/element_coloring.hpp"
#include "assembly/system_matrix.hpp"
#include "geometry/surface_geometry.hpp"
#include "models/model_parameters.hpp"

namespace vesicle {

/// B_h at every quadrature point (element-major, like SurfaceGeometry::at) of a surface; kept
/// for one mesh and recomputed by update() after the nodes move.
class ShapeOperatorField {
 public:
  /// p2_map: copies SurfaceGeometry's B. projected_normal: B = -P grad(Pi_h nu_h) with Pi_h the
  /// L2 projection of the pointwise normal onto (P2)^3 (three solves with the P2 mass matrix),
  /// symmetrised (the exact B is symmetric; -P grad(Pi nu) is only up to O(h^2)).
  ShapeOperatorField(const SurfaceGeometry& geometry, const ElementColoring& coloring,
                     ShapeOperatorMethod method);
  ShapeOperatorField(const ShapeOperatorField&) = delete;
  ShapeOperatorField& operator=(const ShapeOperatorField&) = delete;

  /// Recomputes B_h on the (moved) surface of the same mesh. The projected normal's mass matrix
  /// pattern is kept from the first computation; its three solves are conjugate gradients with
  /// the Jacobi preconditioner from a zero guess (no factorization, and nothing carried from
  /// step to step that a restart would have to rebuild).
  void update(const SurfaceGeometry& geometry, const ElementColoring& coloring);

  const Mat3& at(Index t, Index q) const { return B_[static_cast<std::size_t>(t) * nq_ + q]; }

 private:
  // The L2 projection onto (P2)^3 of the projected_normal method (null for p2_map); the layout
  // and matrix refer to the space, hence the stable heap objects.
  struct NormalProjection {
    explicit NormalProjection(const TriangleMesh& mesh);
    ScalarSpace space;
    BlockLayout layout;
    SystemMatrix mass;
    Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper> solver;
  };

  ShapeOperatorMethod method_;
  Index nq_;
  std::vector<Mat3> B_;
  std::unique_ptr<NormalProjection> projection_;
};

}  // namespace vesicle
