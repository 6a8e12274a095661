#include "models/rigid_motion.hpp"

#include "common/error.hpp"
#include "geometry/element_sum.hpp"
#include "models/surface_fields.hpp"

namespace vesicle {

namespace {

// int f(t, q, g) over the surface for a fixed-size Eigen Value, by the geometry's quadrature.
template <class Value, class F>
Value integrate(const SurfaceGeometry& geometry, F&& f) {
  return sum_over_elements(geometry, [&](Index t) {
    Value sum = Value::Zero();
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const QuadraturePointGeometry& g = geometry.at(t, q);
      sum += g.JxW * f(t, q, g);
    }
    return sum;
  });
}

struct AreaAndCentroid {
  Real area;
  Vec3 centroid;
};

// From the cached quadrature points (SurfaceGeometry::area() re-evaluates the P2 map).
AreaAndCentroid area_and_centroid(const SurfaceGeometry& geometry) {
  const Eigen::Vector4d m =
      integrate<Eigen::Vector4d>(geometry, [](Index, Index, const QuadraturePointGeometry& g) {
        return Eigen::Vector4d(1, g.x[0], g.x[1], g.x[2]);
      });
  return {m[0], m.tail<3>() / m[0]};
}

}  // namespace

Momenta momenta(const SurfaceGeometry& geometry, const VecX& u) {
  const Index n = geometry.mesh().n_p2_nodes();
  VESICLE_CHECK(u.size() == 3 * n, "momenta: expected a blocked (P2)^3 field of " << 3 * n
                                                                                  << " values, got "
                                                                                  << u.size());
  const Vec3 c = area_and_centroid(geometry).centroid;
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
  const AreaAndCentroid s = area_and_centroid(geometry);
  const Mat3 I = integrate<Mat3>(geometry, [&](Index, Index, const QuadraturePointGeometry& g) {
    const Vec3 r = g.x - s.centroid;
    return Mat3(r.squaredNorm() * Mat3::Identity() - r * r.transpose());
  });
  RigidVelocity v;
  v.centre = s.centroid;
  v.U = m.linear / s.area;
  v.omega = I.ldlt().solve(m.angular);
  return v;
}

}  // namespace vesicle
