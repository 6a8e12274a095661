#include "mesh/mesh_quality.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "mesh/icosphere.hpp"

namespace vesicle {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

// Unit right-corner tetrahedron (0, e1, e2, e3), outward oriented, with P2 edge midpoints.
SurfaceMeshData tetrahedron() {
  SurfaceMeshData data{TriangleMesh(4, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}), Points()};
  data.nodes.resize(data.mesh.n_p2_nodes(), 3);
  data.nodes.topRows(4) << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  for (Index e = 0; e < data.mesh.n_edges(); ++e) {
    const auto& ed = data.mesh.edge(e);
    data.nodes.row(4 + e) = 0.5 * (data.nodes.row(ed[0]) + data.nodes.row(ed[1]));
  }
  return data;
}

std::string geometry_error(const SurfaceMeshData& data) {
  try {
    check_surface_geometry(data.mesh, data.nodes, "tet");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(MeshQuality, Tetrahedron) {
  const SurfaceMeshData data = tetrahedron();
  const MeshQuality q = mesh_quality(data.mesh, data.nodes);
  EXPECT_EQ(q.n_triangles, 4);
  EXPECT_EQ(q.n_vertices, 4);
  EXPECT_EQ(q.n_edges, 6);
  EXPECT_EQ(q.euler_characteristic, 2);
  EXPECT_NEAR(q.min_angle_degrees, 45.0, 1e-12);
  EXPECT_NEAR(q.max_angle_degrees, 90.0, 1e-12);
  EXPECT_NEAR(q.min_edge_length, 1.0, 1e-15);
  EXPECT_NEAR(q.max_edge_length, std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(q.area, 1.5 + std::sqrt(3.0) / 2.0, 1e-15);
  EXPECT_NEAR(q.volume, 1.0 / 6.0, 1e-15);
  EXPECT_EQ(geometry_error(data), "");
}

TEST(MeshQuality, VolumeIsTranslationInvariant) {
  SurfaceMeshData data = make_icosphere(2);
  const Real volume = mesh_quality(data.mesh, data.nodes).volume;
  data.nodes.rowwise() += Eigen::RowVector3d(3.0, -7.0, 11.0);
  EXPECT_NEAR(mesh_quality(data.mesh, data.nodes).volume, volume, 1e-12);
}

TEST(MeshQuality, IcosahedronAngles) {
  const SurfaceMeshData data = make_icosphere(0);
  const MeshQuality q = mesh_quality(data.mesh, data.nodes);
  EXPECT_NEAR(q.min_angle_degrees, 60.0, 1e-12);
  EXPECT_NEAR(q.max_angle_degrees, 60.0, 1e-12);
  EXPECT_NEAR(q.min_edge_length, q.max_edge_length, 1e-15);
}

TEST(SurfaceGeometry, NonFiniteCoordinateNamesTheNode) {
  SurfaceMeshData data = tetrahedron();
  data.nodes(2, 1) = std::numeric_limits<Real>::quiet_NaN();
  EXPECT_THAT(geometry_error(data), AllOf(HasSubstr("tet: vertex 2"), HasSubstr("non-finite")));
  data = tetrahedron();
  data.nodes(5, 0) = std::numeric_limits<Real>::infinity();
  EXPECT_THAT(geometry_error(data),
              AllOf(HasSubstr("edge node 5 (of edge"), HasSubstr("non-finite")));
}

TEST(SurfaceGeometry, ZeroAreaTriangle) {
  SurfaceMeshData data = tetrahedron();
  data.nodes.row(3) = data.nodes.row(1);  // vertex 3 coincides with vertex 1
  EXPECT_THAT(geometry_error(data),
              AllOf(HasSubstr("tet: degenerate triangle 1"), HasSubstr("zero area")));
}

TEST(SurfaceGeometry, InwardOrientation) {
  SurfaceMeshData data = tetrahedron();
  data.nodes.col(0) *= -1.0;  // a reflection turns the outward normals inward
  EXPECT_THAT(geometry_error(data),
              AllOf(HasSubstr("tet: enclosed volume"), HasSubstr("normals point inward"),
                    HasSubstr("reverse the vertex order")));
}

TEST(SurfaceGeometry, WrongNodeCount) {
  SurfaceMeshData data = tetrahedron();
  data.nodes.conservativeResize(4, 3);
  EXPECT_THAT(geometry_error(data), HasSubstr("expected 10 P2 node positions"));
}

}  // namespace
}  // namespace vesicle
