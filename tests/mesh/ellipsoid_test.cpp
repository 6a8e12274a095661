#include "mesh/ellipsoid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/error.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/mesh_quality.hpp"

namespace vesicle {
namespace {

TEST(Ellipsoid, EveryP2NodeOnTheExactEllipsoid) {
  const Real a = 2.0, b = 1.0, c = 0.5;
  const SurfaceMeshData data = make_ellipsoid(3, a, b, c);
  ASSERT_EQ(data.nodes.rows(), data.mesh.n_p2_nodes());
  for (Index i = 0; i < data.nodes.rows(); ++i) {
    const Real x = data.nodes(i, 0) / a, y = data.nodes(i, 1) / b, z = data.nodes(i, 2) / c;
    EXPECT_NEAR(x * x + y * y + z * z, 1.0, 4e-15) << "node " << i;
  }
}

TEST(Ellipsoid, EdgeNodesAreImagesOfArcMidpoints) {
  const Real a = 1.5, b = 0.75, c = 1.2;
  const SurfaceMeshData sphere = make_icosphere(2);
  const SurfaceMeshData data = make_ellipsoid(2, a, b, c);
  ASSERT_EQ(data.mesh.triangles(), sphere.mesh.triangles());
  const Eigen::RowVector3d scale(a, b, c);
  for (Index i = 0; i < data.nodes.rows(); ++i) {
    EXPECT_EQ(data.nodes.row(i), sphere.nodes.row(i).cwiseProduct(scale)) << "node " << i;
  }
}

TEST(Ellipsoid, TopologyOrientationAndVolume) {
  const Real a = 2.0, b = 1.0, c = 0.5;
  const SurfaceMeshData data = make_ellipsoid(5, a, b, c);
  EXPECT_NO_THROW(data.mesh.check_closed_surface("ellipsoid"));
  EXPECT_NO_THROW(check_surface_geometry(data.mesh, data.nodes, "ellipsoid"));
  const MeshQuality q = mesh_quality(data.mesh, data.nodes);
  EXPECT_EQ(q.euler_characteristic, 2);
  // The flat volume is exactly (a b c) times the flat volume of the unit icosphere.
  const SurfaceMeshData unit_sphere = make_icosphere(5);
  const MeshQuality sphere = mesh_quality(unit_sphere.mesh, unit_sphere.nodes);
  EXPECT_NEAR(q.volume, a * b * c * sphere.volume, 1e-13);
  EXPECT_NEAR(q.volume, 4.0 / 3.0 * std::numbers::pi * a * b * c, 3e-3);
}

TEST(Ellipsoid, RejectsBadInput) {
  EXPECT_THROW(make_ellipsoid(-1, 1, 1, 1), Error);
  EXPECT_THROW(make_ellipsoid(1, 0, 1, 1), Error);
  EXPECT_THROW(make_ellipsoid(1, 1, -1, 1), Error);
  EXPECT_THROW(make_ellipsoid(1, 1, 1, std::nan("")), Error);
}

TEST(Spheroid, ShapeAndTheSphere) {
  const Vec3 prolate = spheroid_semi_axes(0.9, SpheroidShape::prolate);
  const Vec3 oblate = spheroid_semi_axes(0.9, SpheroidShape::oblate);
  EXPECT_GT(prolate[0], prolate[1]);
  EXPECT_LT(oblate[0], oblate[1]);
  EXPECT_EQ(prolate[1], prolate[2]);
  EXPECT_EQ(oblate[1], oblate[2]);
  EXPECT_EQ(spheroid_semi_axes(1.0, SpheroidShape::oblate), Vec3::Ones());
  // The sphere's reduced volume is 1.
  EXPECT_NEAR(reduced_volume(4.0 / 3.0 * std::numbers::pi, 4.0 * std::numbers::pi), 1.0, 1e-15);
}

TEST(Spheroid, RejectsReducedVolumesOutsideTheRange) {
  EXPECT_THROW(spheroid_semi_axes(0.0, SpheroidShape::prolate), Error);
  EXPECT_THROW(spheroid_semi_axes(1.01, SpheroidShape::prolate), Error);
  EXPECT_THROW(spheroid_semi_axes(std::nan(""), SpheroidShape::oblate), Error);
  EXPECT_THROW(spheroid_semi_axes(1e-5, SpheroidShape::prolate), Error);
}

}  // namespace
}  // namespace vesicle
