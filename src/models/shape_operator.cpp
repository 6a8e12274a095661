#include "models/shape_operator.hpp"

#include "common/error.hpp"

namespace vesicle {

namespace {
/// The L2 projection's relative residual: the Jacobi-scaled P2 mass matrix has a condition
/// number bounded independently of h and of the element shapes, so about 25 iterations reach it.
constexpr Real kProjectionTolerance = 1e-13;
constexpr Index kProjectionMaxIterations = 200;
}  // namespace

ShapeOperatorField::NormalProjection::NormalProjection(const TriangleMesh& mesh)
    : space(mesh, LagrangeOrder::P2),
      layout({{"nu", &space, 1}}),
      mass(layout, {{0, 0, 0, 0}}) {
  solver.setTolerance(kProjectionTolerance);
  solver.setMaxIterations(kProjectionMaxIterations);
}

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
  // One pass over the cached geometry for the mass matrix (phi_b, phi_a) and the three loads
  // (nu_c, phi_a).
  Eigen::MatrixX3d loads = Eigen::MatrixX3d::Zero(space.n_dofs(), 3);
  const auto& values = geometry.tables().p2_values;
  for_each_element(coloring, [&](Index t) {
    Eigen::Matrix<double, 6, 6> mass = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 3> load = Eigen::Matrix<double, 6, 3>::Zero();
    for (Index q = 0; q < nq_; ++q) {
      const QuadraturePointGeometry& g = geometry.at(t, q);
      mass.noalias() += g.JxW * values[q] * values[q].transpose();
      load.noalias() += (g.JxW * values[q]) * g.nu.transpose();
    }
    M.add(t, 0, 0, 0, 0, mass);
    const auto dofs = space.element_dofs(t);
    for (int a = 0; a < 6; ++a) loads.row(dofs[a]) += load.row(a);
  });
  auto& solver = projection_->solver;
  solver.compute(M.matrix());
  const Eigen::MatrixX3d nodal = solver.solve(loads);
  VESICLE_CHECK(solver.info() == Eigen::Success,
                "projected normal: conjugate gradients on the P2 mass matrix did not reach the "
                "relative residual "
                    << kProjectionTolerance << " in " << kProjectionMaxIterations
                    << " iterations (error " << solver.error() << ")");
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
