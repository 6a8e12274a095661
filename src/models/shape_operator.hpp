#pragma once
// The shape operator B_h used by the model terms (beta, the GL normal force, K), per quadrature
// point, by either method of MODEL.md 3.3.
#include <vector>

#include "assembly/element_coloring.hpp"
#include "geometry/surface_geometry.hpp"
#include "models/model_parameters.hpp"

namespace vesicle {

/// B_h at every quadrature point (element-major, like SurfaceGeometry::at), for one surface.
class ShapeOperatorField {
 public:
  /// p2_map: copies SurfaceGeometry's B. projected_normal: B = -P grad(Pi_h nu_h) with Pi_h the
  /// L2 projection of the pointwise normal onto (P2)^3 (three solves with the P2 mass matrix),
  /// symmetrised (the exact B is symmetric; -P grad(Pi nu) is only up to O(h^2)).
  ShapeOperatorField(const SurfaceGeometry& geometry, const ElementColoring& coloring,
                     ShapeOperatorMethod method);

  const Mat3& at(Index t, Index q) const { return B_[static_cast<std::size_t>(t) * nq_ + q]; }

 private:
  Index nq_;
  std::vector<Mat3> B_;
};

}  // namespace vesicle
