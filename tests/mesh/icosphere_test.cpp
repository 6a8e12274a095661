#include "mesh/icosphere.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/error.hpp"
#include "common/observed_order.hpp"
#include "mesh/mesh_quality.hpp"

namespace vesicle {
namespace {

constexpr Real pi = std::numbers::pi;

TEST(Icosphere, CountsTopologyAndOrientation) {
  for (int level = 0; level <= 4; ++level) {
    SCOPED_TRACE("level " + std::to_string(level));
    const SurfaceMeshData data = make_icosphere(level);
    const TriangleMesh& mesh = data.mesh;
    const Index four_l = Index(1) << (2 * level);
    EXPECT_EQ(mesh.n_triangles(), 20 * four_l);
    EXPECT_EQ(mesh.n_vertices(), 10 * four_l + 2);
    EXPECT_EQ(mesh.n_edges(), 30 * four_l);
    EXPECT_EQ(mesh.euler_characteristic(), 2);
    EXPECT_EQ(data.nodes.rows(), mesh.n_p2_nodes());
    EXPECT_NO_THROW(mesh.check_closed_surface("icosphere"));
    EXPECT_NO_THROW(check_surface_geometry(mesh, data.nodes, "icosphere"));
    EXPECT_GT(mesh_quality(mesh, data.nodes).volume, 0.0);
  }
}

TEST(Icosphere, EveryP2NodeOnTheSphere) {
  for (const Real radius : {1.0, 2.5}) {
    const SurfaceMeshData data = make_icosphere(3, radius);
    for (Index i = 0; i < data.nodes.rows(); ++i) {
      EXPECT_NEAR(data.nodes.row(i).norm() / radius, 1.0, 1e-15) << "node " << i;
    }
  }
}

TEST(Icosphere, EdgeNodesAreArcMidpoints) {
  const SurfaceMeshData data = make_icosphere(2);
  const TriangleMesh& mesh = data.mesh;
  for (Index e = 0; e < mesh.n_edges(); ++e) {
    const Vec3 a = data.nodes.row(mesh.edge(e)[0]);
    const Vec3 b = data.nodes.row(mesh.edge(e)[1]);
    const Vec3 m = data.nodes.row(mesh.n_vertices() + e);
    EXPECT_NEAR((m - a).norm(), (m - b).norm(), 1e-15) << "edge " << e;
  }
}

// Flat area and volume of the inscribed polyhedron converge to 4 pi and 4/3 pi at order 2 in h.
TEST(Icosphere, FlatAreaAndVolumeConvergeAtOrderTwo) {
  std::vector<Real> h, area_error, volume_error;
  for (int level = 1; level <= 6; ++level) {
    const SurfaceMeshData data = make_icosphere(level);
    const MeshQuality q = mesh_quality(data.mesh, data.nodes);
    h.push_back(q.max_edge_length);
    area_error.push_back(std::abs(q.area - 4.0 * pi));
    volume_error.push_back(std::abs(q.volume - 4.0 / 3.0 * pi));
    // Inscribed polyhedron: both are below the exact values.
    EXPECT_LT(q.area, 4.0 * pi);
    EXPECT_LT(q.volume, 4.0 / 3.0 * pi);
  }
  const std::vector<Real> area_orders = observed_orders(h, area_error);
  const std::vector<Real> volume_orders = observed_orders(h, volume_error);
  for (std::size_t i = 0; i < area_orders.size(); ++i) {
    std::cout << "  h " << h[i + 1] << "  area error " << area_error[i + 1] << " order "
              << area_orders[i] << "  volume error " << volume_error[i + 1] << " order "
              << volume_orders[i] << "\n";
  }
  // Asymptotic range: the finest three refinements.
  for (std::size_t i = area_orders.size() - 3; i < area_orders.size(); ++i) {
    EXPECT_NEAR(area_orders[i], 2.0, 0.05) << "refinement " << i;
    EXPECT_NEAR(volume_orders[i], 2.0, 0.05) << "refinement " << i;
  }
}

TEST(Icosphere, RejectsBadInput) {
  EXPECT_THROW(make_icosphere(-1), Error);
  EXPECT_THROW(make_icosphere(1, 0.0), Error);
  EXPECT_THROW(make_icosphere(13), Error);
}

}  // namespace
}  // namespace vesicle
