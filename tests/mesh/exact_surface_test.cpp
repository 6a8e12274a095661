// The maps onto the generators' analytic surfaces: they land on the surface, fix its points, and
// place_on_surface reproduces the generators' own P2 nodes where their construction is the same.
#include "mesh/exact_surface.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mesh/ellipsoid.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/torus.hpp"

namespace vesicle {
namespace {

Real max_difference(const Points& a, const Points& b) { return (a - b).cwiseAbs().maxCoeff(); }

// The sphere and the ellipsoid place edge nodes at the image of the great-circle arc midpoint,
// which is the retraction of the chord midpoint: the same nodes, to round-off.
TEST(ExactSurface, PlacementReproducesTheSphereAndEllipsoidGenerators) {
  const SurfaceMeshData sphere = make_icosphere(3, 1.5);
  EXPECT_LT(max_difference(place_on_surface(sphere.mesh, sphere.nodes, sphere_retraction(1.5)),
                           sphere.nodes),
            1e-14);
  const SurfaceMeshData ellipsoid = make_ellipsoid(3, 1.2, 1.0, 0.8);
  EXPECT_LT(max_difference(place_on_surface(ellipsoid.mesh, ellipsoid.nodes,
                                            ellipsoid_retraction(1.2, 1.0, 0.8)),
                           ellipsoid.nodes),
            1e-14);
}

// Points off the torus land on it ((sqrt(x^2 + y^2) - R)^2 + z^2 = r^2) at their distance from
// it, and its own nodes stay.
TEST(ExactSurface, TorusRetractionIsTheClosestPoint) {
  const Real R = 1.0, r = 0.4;
  const SurfaceRetraction retract = torus_retraction(R, r);
  const SurfaceMeshData torus = make_torus(R, r, 16, 8);
  for (Index i = 0; i < torus.nodes.rows(); ++i) {
    const Vec3 x = torus.nodes.row(i).transpose();
    EXPECT_LT((retract(x) - x).norm(), 1e-15);
    // Off the surface along its normal (away from the core circle) by 0.05: back by 0.05.
    const Vec3 core = R * Vec3(x[0], x[1], 0).normalized();
    const Vec3 normal = (x - core).normalized();
    const Vec3 y = retract(x + 0.05 * normal);
    EXPECT_LT((y - x).norm(), 1e-14);
    const Vec3 z = retract(x + Vec3(0.03, -0.02, 0.01));
    EXPECT_NEAR(std::pow(std::hypot(z[0], z[1]) - R, 2) + z[2] * z[2], r * r, 1e-14);
  }
}

}  // namespace
}  // namespace vesicle
