#include "geometry/nodal_normals.hpp"

#include <array>

#include "fe/lagrange.hpp"

namespace vesicle {

Points nodal_normals(const SurfaceGeometry& geometry) {
  const TriangleMesh& mesh = geometry.mesh();
  const Eigen::MatrixX2d local_nodes = lagrange_nodes(LagrangeOrder::P2);
  std::array<Eigen::Matrix<double, 6, 2>, 6> gradients;  // P2 reference gradients at local node a
  for (int a = 0; a < 6; ++a) {
    gradients[a] = lagrange_gradients(LagrangeOrder::P2, local_nodes.row(a).transpose());
  }
  Points sum = Points::Zero(mesh.n_p2_nodes(), 3);
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    const ElementNodes X = geometry.element_nodes(t);
    const auto dofs = mesh.p2_nodes(t);
    for (int a = 0; a < 6; ++a) {
      const Mat32 J = X * gradients[a];
      sum.row(dofs[a]) += J.col(0).cross(J.col(1)).normalized().transpose();
    }
  }
  sum.rowwise().normalize();
  return sum;
}

}  // namespace vesicle
