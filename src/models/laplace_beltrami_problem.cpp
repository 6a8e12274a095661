#include "models/laplace_beltrami_problem.hpp"

#include <cmath>

#include "assembly/scalar_forms.hpp"
#include "common/stopwatch.hpp"
#include "geometry/exact_surfaces.hpp"
#include "linalg/make_linear_solver.hpp"
#include "mesh/ellipsoid.hpp"
#include "mesh/icosphere.hpp"

namespace vesicle {

namespace {

const Vec3 ellipsoid_axes(1.0, 0.8, 0.6);

ExactEllipsoid exact_surface(LaplaceBeltramiSurface surface) {
  if (surface == LaplaceBeltramiSurface::sphere) return {1.0, 1.0, 1.0};
  return {ellipsoid_axes[0], ellipsoid_axes[1], ellipsoid_axes[2]};
}


// f = xyz + x, its gradient and Hessian in R^3.
Real f_exact(const Vec3& x) { return x.x() * x.y() * x.z() + x.x(); }
Vec3 f_gradient(const Vec3& x) {
  return {x.y() * x.z() + 1.0, x.x() * x.z(), x.x() * x.y()};
}
Mat3 f_hessian(const Vec3& x) {
  Mat3 h;
  h << 0, x.z(), x.y(), x.z(), 0, x.x(), x.y(), x.x(), 0;
  return h;
}

// g = -Lap_S f + f with Lap_S f = Lap f - nu^T Hess f nu + H grad f . nu (H = tr B = -div nu).
Real rhs_exact(const ExactSurfacePoint& p) {
  const Mat3 hess = f_hessian(p.x);
  const Real lap_s = hess.trace() - p.nu.dot(hess * p.nu) + p.H * f_gradient(p.x).dot(p.nu);
  return -lap_s + f_exact(p.x);
}

}  // namespace

std::string to_string(LaplaceBeltramiSurface surface) {
  return surface == LaplaceBeltramiSurface::sphere ? "sphere" : "ellipsoid";
}

LaplaceBeltramiResult solve_laplace_beltrami(LaplaceBeltramiSurface surface, int level,
                                             const LaplaceBeltramiOptions& options) {
  LaplaceBeltramiResult result;
  result.level = level;
  auto start = Clock::now();
  SurfaceMeshData data = surface == LaplaceBeltramiSurface::sphere
                             ? make_icosphere(level)
                             : make_ellipsoid(level, ellipsoid_axes[0], ellipsoid_axes[1],
                                              ellipsoid_axes[2]);
  for (const auto& e : data.mesh.edges()) {
    result.h = std::max(result.h, (data.nodes.row(e[0]) - data.nodes.row(e[1])).norm());
  }
  const SurfaceGeometry geometry(data.mesh, data.nodes,
                                 triangle_quadrature(options.quadrature_degree));
  const ElementColoring coloring(data.mesh);
  const ScalarSpace space(data.mesh, LagrangeOrder::P2);
  const BlockLayout layout({{"f", &space, 1}});
  result.dofs = space.n_dofs();
  result.mesh_seconds = seconds_since(start);

  start = Clock::now();
  SystemMatrix A(layout, {{0, 0, 0, 0}});
  add_mass_stiffness(A, geometry, coloring, 0, 1.0, 1.0);
  const ExactEllipsoid exact = exact_surface(surface);
  const VecX b = assemble_load(geometry, coloring, space, [&](const QuadraturePointGeometry& g) {
    return rhs_exact(exact.lift(g.x));
  });
  result.assembly_seconds = seconds_since(start);

  start = Clock::now();
  auto solver = make_linear_solver(options.solver);
  solver->factorize(A.matrix());
  VecX f_h = VecX::Zero(space.n_dofs());
  solver->solve(b, f_h);
  result.solve_seconds = seconds_since(start);

  start = Clock::now();
  Real l2 = 0.0;
  Real h1 = 0.0;
  for (Index t = 0; t < geometry.n_elements(); ++t) {
    const auto dofs = space.element_dofs(t);
    Eigen::Matrix<double, 6, 1> local;
    for (int a = 0; a < 6; ++a) local[a] = f_h[dofs[a]];
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const QuadraturePointGeometry& g = geometry.at(t, q);
      const ExactSurfacePoint p = exact.lift(g.x);
      const Real value = geometry.tables().p2_values[q].dot(local);
      const Vec3 grad = g.grad_p2 * local;
      const Vec3 grad_exact = f_gradient(p.x) - f_gradient(p.x).dot(p.nu) * p.nu;
      l2 += g.JxW * std::pow(value - f_exact(p.x), 2);
      h1 += g.JxW * (grad - grad_exact).squaredNorm();
    }
  }
  result.l2_error = std::sqrt(l2);
  result.h1_error = std::sqrt(h1);
  result.error_seconds = seconds_since(start);
  return result;
}

std::vector<LaplaceBeltramiResult> laplace_beltrami_study(LaplaceBeltramiSurface surface,
                                                          int first_level, int last_level,
                                                          const LaplaceBeltramiOptions& options) {
  std::vector<LaplaceBeltramiResult> results;
  for (int level = first_level; level <= last_level; ++level) {
    results.push_back(solve_laplace_beltrami(surface, level, options));
  }
  return results;
}

}  // namespace vesicle
