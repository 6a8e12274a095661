#include "assembly/scalar_forms.hpp"

namespace vesicle {

Eigen::VectorXd shape_values(const SurfaceGeometry& geometry, LagrangeOrder order, Index q) {
  if (order == LagrangeOrder::P2) return geometry.tables().p2_values[q];
  return geometry.tables().p1_values[q];
}

Eigen::MatrixXd shape_gradients(const SurfaceGeometry& geometry, LagrangeOrder order, Index t,
                                Index q) {
  const QuadraturePointGeometry& g = geometry.at(t, q);
  if (order == LagrangeOrder::P2) return g.grad_p2;
  return g.grad_p1;
}

Eigen::MatrixXd element_mass(const SurfaceGeometry& geometry, Index t, LagrangeOrder row,
                             LagrangeOrder col) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n_shape_functions(row), n_shape_functions(col));
  for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
    m.noalias() += geometry.at(t, q).JxW * shape_values(geometry, row, q) *
                   shape_values(geometry, col, q).transpose();
  }
  return m;
}

Eigen::MatrixXd element_stiffness(const SurfaceGeometry& geometry, Index t,
                                  LagrangeOrder order) {
  const int n = n_shape_functions(order);
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n);
  for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
    const Eigen::MatrixXd G = shape_gradients(geometry, order, t, q);
    k.noalias() += geometry.at(t, q).JxW * G.transpose() * G;
  }
  return k;
}

VecX assemble_load(const SurfaceGeometry& geometry, const ElementColoring& coloring,
                   const ScalarSpace& space, const PointFunction& f) {
  VecX b = VecX::Zero(space.n_dofs());
  for_each_element(coloring, [&](Index t) {
    const auto dofs = space.element_dofs(t);
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const QuadraturePointGeometry& g = geometry.at(t, q);
      const Eigen::VectorXd N = shape_values(geometry, space.order(), q);
      const Real fq = f(g) * g.JxW;
      for (int i = 0; i < space.dofs_per_element(); ++i) b[dofs[i]] += fq * N[i];
    }
  });
  return b;
}

void add_mass_stiffness(SystemMatrix& matrix, const SurfaceGeometry& geometry,
                        const ElementColoring& coloring, Index field, Real c_mass,
                        Real c_stiffness) {
  const LagrangeOrder order = matrix.layout().field(field).space->order();
  for_each_element(coloring, [&](Index t) {
    const Eigen::MatrixXd local = c_mass * element_mass(geometry, t, order, order) +
                                  c_stiffness * element_stiffness(geometry, t, order);
    matrix.add(t, field, 0, field, 0, local);
  });
}

}  // namespace vesicle
