#include "models/shape_operator.hpp"

#include "assembly/scalar_forms.hpp"
#include "linalg/make_linear_solver.hpp"

namespace vesicle {

ShapeOperatorField::NormalProjection::NormalProjection(const TriangleMesh& mesh)
    : space(mesh, LagrangeOrder::P2),
      layout({{"nu", &space, 1}}),
      mass(layout, {{0, 0, 0, 0}}),
      solver(make_linear_solver("mumps")) {}

ShapeOperatorField::ShapeOperatorField(const SurfaceGeometry& geometry,
                                       const ElementColoring& coloring,
                                       ShapeOperatorMethod method)
    : method_(method),
      nq_(geometry.n_quadrature_points()),
      B_(static_cast<std::size_t>(geometry.n_elements()) * nq_) {
  if (method_ == ShapeOperatorMethod::projected_normal) {
    projection_ = std::make_unique<NormalProjection>(geometry.mesh());
  }
  update(geometry, coloring);
}

void ShapeOperatorField::update(const SurfaceGeometry& geometry, const ElementColoring& coloring) {
  if (method_ == ShapeOperatorMethod::p2_map) {
    for (Index t = 0; t < geometry.n_elements(); ++t) {
      for (Index q = 0; q < nq_; ++q) B_[t * nq_ + q] = geometry.at(t, q).B;
    }
    return;
  }
  const ScalarSpace& space = projection_->space;
  SystemMatrix& M = projection_->mass;
  M.set_zero();
  add_mass_stiffness(M, geometry, coloring, 0, 1.0, 0.0);
  LinearSolver& solver = *projection_->solver;
  solver.factorize(M.matrix());
  Eigen::MatrixX3d nodal(space.n_dofs(), 3);
  for (int c = 0; c < 3; ++c) {
    const VecX b = assemble_load(geometry, coloring, space,
                                 [c](const SurfacePoint& g) { return g.nu[c]; });
    VecX x;
    solver.solve(b, x);
    nodal.col(c) = x;
  }
#pragma omp parallel for schedule(static)
  for (Index t = 0; t < geometry.n_elements(); ++t) {
    const auto dofs = space.element_dofs(t);
    Eigen::Matrix<double, 6, 3> local;
    for (int a = 0; a < 6; ++a) local.row(a) = nodal.row(dofs[a]);
    for (Index q = 0; q < nq_; ++q) {
      const QuadraturePointGeometry& g = geometry.at(t, q);
      // grad_C (Pi nu): row = component, column = direction.
      const Mat3 grad = local.transpose() * g.grad_p2.transpose();
      const Mat3 B = -g.P() * grad;
      B_[t * nq_ + q] = 0.5 * (B + B.transpose());
    }
  }
}

}  // namespace vesicle
