#include "models/bgn_defect.hpp"

#include "common/error.hpp"

namespace vesicle {

Points bgn_defect(const SurfaceGeometry& geometry, const VecX& H) {
  const TriangleMesh& mesh = geometry.mesh();
  VESICLE_CHECK(H.size() == mesh.n_p2_nodes(), "bgn_defect: H is not a P2 field of this mesh");
  Points R = Points::Zero(mesh.n_p2_nodes(), 3);
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    const auto dofs = mesh.p2_nodes(t);
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const QuadraturePointGeometry& g = geometry.at(t, q);
      const Eigen::Matrix<double, 6, 1>& N = geometry.tables().p2_values[q];
      Real Hq = 0;
      for (int a = 0; a < 6; ++a) Hq += N[a] * H[dofs[a]];
      // grad_C X = P, so (grad_C X, grad_C (phi_a e_i)) = (P grad phi_a)_i = (grad phi_a)_i.
      for (int a = 0; a < 6; ++a) {
        R.row(dofs[a]) += g.JxW * (Hq * N[a] * g.nu + g.grad_p2.col(a)).transpose();
      }
    }
  }
  return R;
}

Points tangential_part(const Points& R, const Points& nodal_normals) {
  VESICLE_CHECK(R.rows() == nodal_normals.rows(), "tangential_part: one normal per row needed");
  const Eigen::VectorXd normal = (R.array() * nodal_normals.array()).rowwise().sum();
  return R - (nodal_normals.array().colwise() * normal.array()).matrix();
}

}  // namespace vesicle
