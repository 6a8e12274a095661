#include "models/rigid_motion.hpp"

#include <vector>

#include "common/error.hpp"
#include "models/surface_fields.hpp"

namespace vesicle {

namespace {

// Integrals over the surface of per-quadrature-point values f(t, q, g) (any Eigen fixed-size
// type): element sums in parallel, added in element order (deterministic for any thread count).
template <class Value, class F>
Value integrate(const SurfaceGeometry& geometry, F&& f) {
  const Index ne = geometry.n_elements();
  std::vector<Value> partial(static_cast<std::size_t>(ne), Value::Zero());
#pragma omp parallel for schedule(static)
  for (Index t = 0; t < ne; ++t) {
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const QuadraturePointGeometry& g = geometry.at(t, q);
      partial[static_cast<std::size_t>(t)] += g.JxW * f(t, q, g);
    }
  }
  Value total = Value::Zero();
  for (const Value& p : partial) total += p;
  return total;
}

Vec3 centroid(const SurfaceGeometry& geometry) {
  return integrate<Vec3>(geometry, [](Index, Index, const QuadraturePointGeometry& g) {
           return g.x;
         }) / geometry.area();
}

}  // namespace

Momenta momenta(const SurfaceGeometry& geometry, const VecX& u) {
  const Index n = geometry.mesh().n_p2_nodes();
  VESICLE_CHECK(u.size() == 3 * n, "momenta: expected a blocked (P2)^3 field of " << 3 * n
                                                                                  << " values, got "
                                                                                  << u.size());
  const Vec3 c = centroid(geometry);
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  const Vec6 m = integrate<Vec6>(geometry, [&](Index t, Index q, const QuadraturePointGeometry& g) {
    const Vec3 v = element_vectors(u, n, geometry.mesh().p2_nodes(t)).transpose() *
                   geometry.tables().p2_values[q];
    Vec6 r;
    r << v, (g.x - c).cross(v);
    return r;
  });
  return {m.head<3>(), m.tail<3>()};
}

RigidVelocity rigid_velocity(const SurfaceGeometry& geometry, const Momenta& m) {
  RigidVelocity v;
  v.centre = centroid(geometry);
  const Mat3 I = integrate<Mat3>(geometry, [&](Index, Index, const QuadraturePointGeometry& g) {
    const Vec3 r = g.x - v.centre;
    return Mat3(r.squaredNorm() * Mat3::Identity() - r * r.transpose());
  });
  v.U = m.linear / geometry.area();
  v.omega = I.ldlt().solve(m.angular);
  return v;
}

}  // namespace vesicle
