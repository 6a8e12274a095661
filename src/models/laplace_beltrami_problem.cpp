#include "models/laplace_beltrami_problem.hpp"

#include <chrono>
#include <cmath>
#include <ctime>
#include <numeric>

#include "assembly/scalar_forms.hpp"
#include "common/stopwatch.hpp"
#include "geometry/exact_surfaces.hpp"
#include "linalg/make_linear_solver.hpp"
#include "mesh/ellipsoid.hpp"
#include "mesh/icosphere.hpp"
#include "models/surface_fields.hpp"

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

// Wall and process CPU time since the last lap.
class PhaseClock {
 public:
  void lap(Real& wall, Real& cpu) {
    const auto now = Clock::now();
    const std::clock_t cpu_now = std::clock();
    wall = std::chrono::duration<Real>(now - wall_).count();
    cpu = static_cast<Real>(cpu_now - cpu_) / CLOCKS_PER_SEC;
    wall_ = now;
    cpu_ = cpu_now;
  }

 private:
  Clock::time_point wall_ = Clock::now();
  std::clock_t cpu_ = std::clock();
};

}  // namespace

std::string to_string(LaplaceBeltramiSurface surface) {
  return surface == LaplaceBeltramiSurface::sphere ? "sphere" : "ellipsoid";
}

LaplaceBeltramiResult solve_laplace_beltrami(LaplaceBeltramiSurface surface, int level,
                                             const LaplaceBeltramiOptions& options) {
  LaplaceBeltramiResult result;
  result.level = level;
  LaplaceBeltramiPhases& wall = result.seconds;
  LaplaceBeltramiPhases& cpu = result.cpu_seconds;
  PhaseClock whole;
  PhaseClock phase;
  SurfaceMeshData data = surface == LaplaceBeltramiSurface::sphere
                             ? make_icosphere(level)
                             : make_ellipsoid(level, ellipsoid_axes[0], ellipsoid_axes[1],
                                              ellipsoid_axes[2]);
  for (const auto& e : data.mesh.edges()) {
    result.h = std::max(result.h, (data.nodes.row(e[0]) - data.nodes.row(e[1])).norm());
  }
  phase.lap(wall.mesh, cpu.mesh);

  // No curvature here: the forms evaluate the first-order geometry per element instead of
  // caching 480 bytes per quadrature point.
  const SurfaceGeometry geometry(data.mesh, std::move(data.nodes),
                                 triangle_quadrature(options.quadrature_degree),
                                 GeometryCache::none);
  phase.lap(wall.geometry, cpu.geometry);

  const ElementColoring coloring(data.mesh);
  const ScalarSpace space(data.mesh, LagrangeOrder::P2);
  const BlockLayout layout({{"f", &space, 1}});
  result.dofs = space.n_dofs();
  SystemMatrix A(layout, {{0, 0, 0, 0}}, ValuePositions::searched);  // assembled once
  const ExactEllipsoid exact = exact_surface(surface);
  VecX b = VecX::Zero(space.n_dofs());
  add_mass_stiffness_and_load(A, b, geometry, coloring, 0, 1.0, 1.0, [&](const SurfacePoint& g) {
    return rhs_exact(exact.lift(g.x));
  });
  phase.lap(wall.assembly, cpu.assembly);

  auto solver = make_linear_solver(options.solver);
  solver->factorize(A.matrix());
  VecX f_h = VecX::Zero(space.n_dofs());
  solver->solve(b, f_h);
  phase.lap(wall.solve, cpu.solve);

  // Per-element squared errors, summed in element order: the same sums with any thread count.
  const ReferenceTables& tables = geometry.tables();
  std::vector<Real> l2(geometry.n_elements()), h1(geometry.n_elements());
#pragma omp parallel for schedule(static)
  for (Index t = 0; t < geometry.n_elements(); ++t) {
    const ElementNodes X = geometry.element_nodes(t);
    const Eigen::Matrix<double, 6, 1> local = element_values(f_h, space.element_dofs(t));
    l2[t] = 0.0;
    h1[t] = 0.0;
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const SurfacePoint g = geometry.surface_point(X, q);
      const ExactSurfacePoint p = exact.lift(g.x);
      const Real value = tables.p2_values[q].dot(local);
      const Vec3 grad = surface_gradients<1>(g, tables.p2_gradients[q].transpose() * local);
      const Vec3 grad_exact = f_gradient(p.x) - f_gradient(p.x).dot(p.nu) * p.nu;
      l2[t] += g.JxW * std::pow(value - f_exact(p.x), 2);
      h1[t] += g.JxW * (grad - grad_exact).squaredNorm();
    }
  }
  result.l2_error = std::sqrt(std::accumulate(l2.begin(), l2.end(), 0.0));
  result.h1_error = std::sqrt(std::accumulate(h1.begin(), h1.end(), 0.0));
  phase.lap(wall.error, cpu.error);
  whole.lap(wall.total, cpu.total);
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
