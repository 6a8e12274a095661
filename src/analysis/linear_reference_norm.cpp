#include "analysis/linear_reference_norm.hpp"

#include <numeric>

#include "common/error.hpp"
#include "fe/lagrange.hpp"
#include "fe/quadrature.hpp"

namespace vesicle {

LinearReferenceNorm::LinearReferenceNorm(const TriangleMesh& mesh, const Points& vertices)
    : mesh_(&mesh) {
  VESICLE_CHECK(vertices.rows() >= mesh.n_vertices(),
                "linear reference surface: " << vertices.rows() << " positions for "
                                             << mesh.n_vertices() << " vertices");
  areas_.resize(mesh.n_triangles());
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    const auto& v = mesh.triangle(t);
    const Vec3 a = vertices.row(v[0]), b = vertices.row(v[1]), c = vertices.row(v[2]);
    areas_[t] = 0.5 * (b - a).cross(c - a).norm();
    VESICLE_CHECK(areas_[t] > 0, "linear reference surface: triangle " << t << " is degenerate");
  }
  // Products of two P2 shape functions have degree 4.
  const QuadratureRule& rule = triangle_quadrature(4);
  reference_mass_.setZero();
  for (Index q = 0; q < rule.size(); ++q) {
    const Eigen::VectorXd N = lagrange_values(LagrangeOrder::P2, rule.points[q]);
    reference_mass_ += rule.weights[q] * N * N.transpose();
  }
}

Real LinearReferenceNorm::l2_norm(const VecX& f, int components) const {
  const Index n = mesh_->n_p2_nodes();
  VESICLE_CHECK((components == 1 || components == 3) && f.size() == components * n,
                "l2_norm: expected " << components << " x " << n << " values, got " << f.size());
  Real sum = 0;
  for (Index t = 0; t < mesh_->n_triangles(); ++t) {
    const std::array<Index, 6> dofs = mesh_->p2_nodes(t);
    for (int c = 0; c < components; ++c) {
      Eigen::Matrix<double, 6, 1> v;
      for (int a = 0; a < 6; ++a) v[a] = f[c * n + dofs[a]];
      sum += 2 * areas_[t] * v.dot(reference_mass_ * v);
    }
  }
  return std::sqrt(sum);
}

Real LinearReferenceNorm::area() const { return std::accumulate(areas_.begin(), areas_.end(), 0.0); }

}  // namespace vesicle
