#include "mesh/torus.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/error.hpp"
#include "common/observed_order.hpp"
#include "mesh/mesh_quality.hpp"

namespace vesicle {
namespace {

constexpr Real pi = std::numbers::pi;

Real torus_residual(const Vec3& x, Real R, Real r) {
  const Real rho = std::hypot(x[0], x[1]) - R;
  return std::sqrt(rho * rho + x[2] * x[2]) - r;
}

TEST(Torus, CountsAndEulerCharacteristicZero) {
  const SurfaceMeshData data = make_torus(2.0, 0.5, 24, 12);
  const TriangleMesh& mesh = data.mesh;
  EXPECT_EQ(mesh.n_vertices(), 24 * 12);
  EXPECT_EQ(mesh.n_triangles(), 2 * 24 * 12);
  EXPECT_EQ(mesh.n_edges(), 3 * 24 * 12);
  EXPECT_EQ(mesh.euler_characteristic(), 0);
  EXPECT_EQ(data.nodes.rows(), mesh.n_p2_nodes());
  EXPECT_NO_THROW(mesh.check_closed_surface("torus"));
  EXPECT_NO_THROW(check_surface_geometry(mesh, data.nodes, "torus"));
  EXPECT_EQ(mesh_quality(mesh, data.nodes).euler_characteristic, 0);
}

TEST(Torus, EveryP2NodeOnTheExactTorus) {
  const Real R = 1.0, r = 0.3;
  const SurfaceMeshData data = make_torus(R, r, 16, 7);
  for (Index i = 0; i < data.nodes.rows(); ++i) {
    EXPECT_NEAR(torus_residual(data.nodes.row(i), R, r), 0.0, 1e-15) << "node " << i;
  }
}

// Edge nodes sit at the parametric midpoint: for an edge in the theta direction, the edge node
// has the same phi as its end points and the mean theta (also across the seam theta = 0).
TEST(Torus, EdgeNodesAtParametricMidpoints) {
  const Real R = 1.0, r = 0.3;
  const int n_major = 5, n_minor = 4;
  const SurfaceMeshData data = make_torus(R, r, n_major, n_minor);
  const TriangleMesh& mesh = data.mesh;
  auto angles = [&](const Vec3& x) {
    const Real theta = std::atan2(x[1], x[0]);
    const Real phi = std::atan2(x[2], std::hypot(x[0], x[1]) - R);
    return std::array<Real, 2>{theta, phi};
  };
  // Shortest signed angular difference.
  auto diff = [](Real a, Real b) { return std::remainder(a - b, 2 * pi); };
  for (Index e = 0; e < mesh.n_edges(); ++e) {
    const auto pa = angles(data.nodes.row(mesh.edge(e)[0]));
    const auto pb = angles(data.nodes.row(mesh.edge(e)[1]));
    const auto pm = angles(data.nodes.row(mesh.n_vertices() + e));
    for (int k = 0; k < 2; ++k) {
      EXPECT_NEAR(diff(pm[k], pa[k]), 0.5 * diff(pb[k], pa[k]), 1e-14) << "edge " << e;
    }
  }
}

TEST(Torus, OutwardOrientationAndAreaVolumeConvergeAtOrderTwo) {
  const Real R = 2.0, r = 0.5;
  std::vector<Real> h, area_error, volume_error;
  for (int n : {8, 16, 32, 64}) {
    const SurfaceMeshData data = make_torus(R, r, 2 * n, n);
    const MeshQuality q = mesh_quality(data.mesh, data.nodes);
    EXPECT_GT(q.volume, 0.0);
    h.push_back(q.max_edge_length);
    area_error.push_back(std::abs(q.area - 4 * pi * pi * R * r));
    volume_error.push_back(std::abs(q.volume - 2 * pi * pi * R * r * r));
  }
  for (const Real order : observed_orders(h, area_error)) EXPECT_NEAR(order, 2.0, 0.1);
  for (const Real order : observed_orders(h, volume_error)) EXPECT_NEAR(order, 2.0, 0.1);
}

TEST(Torus, RejectsBadInput) {
  using ::testing::HasSubstr;
  EXPECT_THROW(make_torus(1.0, 0.0, 8, 8), Error);
  EXPECT_THROW(make_torus(1.0, 1.0, 8, 8), Error);
  EXPECT_THROW(make_torus(1.0, 0.5, 2, 8), Error);
  EXPECT_THROW(make_torus(1.0, 0.5, 1 << 16, 1 << 16), Error);
  try {
    make_torus(1.0, 0.5, 8, 2);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("n_minor >= 3"));
  }
}

}  // namespace
}  // namespace vesicle
