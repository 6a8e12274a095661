// The enclosed volume of the P2 surface as a function of its nodes: volume_after against the
// moved surface, and volume_variation as its exact first derivative.
#include "geometry/enclosed_volume.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mesh/ellipsoid.hpp"

namespace vesicle {
namespace {

// A smooth displacement with normal and tangential parts and a divergence (so int Y . nu,
// the volume integral of div Y, is not zero), blocked (P2)^3.
VecX displacement(const Points& X) {
  const Index n = X.rows();
  VecX Y(3 * n);
  for (Index a = 0; a < n; ++a) {
    const Vec3 x = X.row(a).transpose();
    const Vec3 y(std::sin(2 * x[1]) + 0.3 * x[0] * x[0], x[0] * x[2] + x[1],
                 std::cos(x[0] + x[1]) + 0.5 * x[2]);
    for (int i = 0; i < 3; ++i) Y[i * n + a] = y[i];
  }
  return Y;
}

TEST(EnclosedVolume, VolumeAfterIsTheVolumeOfTheMovedSurface) {
  const SurfaceMeshData d = make_ellipsoid(2, 1.3, 1.0, 0.8);
  const SurfaceGeometry geometry(d.mesh, d.nodes, triangle_quadrature(8));
  const Real V = geometry.volume();
  EXPECT_NEAR(volume_after(geometry, VecX::Zero(3 * d.nodes.rows())), V, 1e-14 * V);
  const VecX Y = 0.05 * displacement(d.nodes);
  Points moved = d.nodes;
  const Index n = moved.rows();
  for (int i = 0; i < 3; ++i) moved.col(i) += Y.segment(i * n, n);
  const SurfaceGeometry moved_geometry(d.mesh, moved, triangle_quadrature(8));
  EXPECT_NEAR(volume_after(geometry, Y), moved_geometry.volume(), 1e-14 * V);
}

// V(X + s Y) is a cubic in s, so the central difference D(s) = (V(s) - V(-s)) / (2 s) is
// c^T Y + s^2 K exactly and (4 D(s) - D(2 s)) / 3 = c^T Y up to round-off.
TEST(EnclosedVolume, VariationIsTheExactDerivative) {
  for (const int degree : {4, 8}) {
    const SurfaceMeshData d = make_ellipsoid(2, 1.3, 1.0, 0.8);
    const SurfaceGeometry geometry(d.mesh, d.nodes, triangle_quadrature(degree));
    const VecX Y = displacement(d.nodes);
    const auto D = [&](Real s) {
      return (volume_after(geometry, s * Y) - volume_after(geometry, -s * Y)) / (2 * s);
    };
    const Real s = 0.01;
    const Real derivative = (4 * D(s) - D(2 * s)) / 3;
    const Real cY = volume_variation(geometry).dot(Y);
    EXPECT_NEAR(derivative, cY, 1e-11 * std::abs(cY)) << "degree " << degree;
    // ... and not the tangent of a lower-order approximation: D(s) itself is off by s^2 K.
    EXPECT_GT(std::abs(D(s) - cY), 1e3 * std::abs(derivative - cY));
  }
}

}  // namespace
}  // namespace vesicle
