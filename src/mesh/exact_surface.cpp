#include "mesh/exact_surface.hpp"

namespace vesicle {

SurfaceRetraction sphere_retraction(Real radius) {
  return [radius](const Vec3& x) -> Vec3 { return radius * x.normalized(); };
}

SurfaceRetraction ellipsoid_retraction(Real a, Real b, Real c) {
  const Vec3 axes(a, b, c);
  return [axes](const Vec3& x) -> Vec3 {
    return axes.cwiseProduct(x.cwiseQuotient(axes).normalized());
  };
}

SurfaceRetraction torus_retraction(Real R, Real r) {
  return [R, r](const Vec3& x) -> Vec3 {
    const Vec3 core = R * Vec3(x[0], x[1], 0).normalized();
    return core + r * (x - core).normalized();
  };
}

Points place_on_surface(const TriangleMesh& mesh, const Points& X, const SurfaceRetraction& exact) {
  Points Y(X.rows(), 3);
  for (Index v = 0; v < mesh.n_vertices(); ++v) Y.row(v) = exact(X.row(v).transpose()).transpose();
  for (Index e = 0; e < mesh.n_edges(); ++e) {
    const auto [a, b] = mesh.edge(e);
    const Vec3 midpoint = 0.5 * (Y.row(a) + Y.row(b)).transpose();
    Y.row(mesh.n_vertices() + e) = exact(midpoint).transpose();
  }
  return Y;
}

}  // namespace vesicle
