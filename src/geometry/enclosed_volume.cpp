#include "geometry/enclosed_volume.hpp"

#include "common/error.hpp"
#include "geometry/element_sum.hpp"

namespace vesicle {

VecX volume_variation(const SurfaceGeometry& geometry) {
  const TriangleMesh& mesh = geometry.mesh();
  const Index n = mesh.n_p2_nodes();
  VecX c = VecX::Zero(3 * n);
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    const auto dofs = mesh.p2_nodes(t);
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const QuadraturePointGeometry& g = geometry.at(t, q);
      for (int a = 0; a < 6; ++a) {
        const Real w = g.JxW * geometry.tables().p2_values[q][a];
        for (int i = 0; i < 3; ++i) c[i * n + dofs[a]] += w * g.nu[i];
      }
    }
  }
  return c;
}

Real volume_after(const SurfaceGeometry& geometry, const VecX& Y) {
  const TriangleMesh& mesh = geometry.mesh();
  const Index n = mesh.n_p2_nodes();
  VESICLE_CHECK(Y.size() == 3 * n, "volume_after: expected a blocked (P2)^3 displacement of "
                                       << 3 * n << " values, got " << Y.size());
  const ReferenceTables& ref = geometry.tables();
  return sum_over_elements(geometry, [&](Index t) {
           ElementNodes X = geometry.element_nodes(t);
           const auto dofs = mesh.p2_nodes(t);
           for (int a = 0; a < 6; ++a) {
             for (int i = 0; i < 3; ++i) X(i, a) += Y[i * n + dofs[a]];
           }
           Real sum = 0;
           for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
             const Mat32 J = X * ref.p2_gradients[q];
             sum += ref.rule->weights[q] * (X * ref.p2_values[q]).dot(J.col(0).cross(J.col(1)));
           }
           return sum;
         }) /
         3.0;
}

}  // namespace vesicle
