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

Vec3 centroid(const SurfaceGeometry& geometry) { return area_and_centroid(geometry).centroid; }

Eigen::MatrixXd momentum_functionals(const SurfaceGeometry& geometry) {
  const TriangleMesh& mesh = geometry.mesh();
  const Index n = mesh.n_p2_nodes();
  const Vec3 c = centroid(geometry);
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(3 * n, 6);
  // Element by element in order: the sums do not depend on the thread count.
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    const auto dofs = mesh.p2_nodes(t);
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const QuadraturePointGeometry& g = geometry.at(t, q);
      const Vec3 r = g.x - c;
      for (int a = 0; a < 6; ++a) {
        const Real w = g.JxW * geometry.tables().p2_values[q][a];
        for (int i = 0; i < 3; ++i) {
          const Index row = i * n + dofs[a];
          C(row, i) += w;
          C.block<1, 3>(row, 3) += w * r.cross(Vec3::Unit(i)).transpose();
        }
      }
    }
  }
  return C;
}

Momenta momenta(const SurfaceGeometry& geometry, const VecX& u) {
  const Index n = geometry.mesh().n_p2_nodes();
  VESICLE_CHECK(u.size() == 3 * n, "momenta: expected a blocked (P2)^3 field of " << 3 * n
                                                                                  << " values, got "
                                                                                  << u.size());
  const Eigen::Matrix<double, 6, 1> m = momentum_functionals(geometry).transpose() * u;
  return {m.head<3>(), m.tail<3>()};
}

}  // namespace vesicle
