// Round trips: the committed files of tests/data/meshes (written by make_test_meshes.py) read
// back with the expected counts and positions.
#include "io/mesh_reader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "io/gmsh_reader.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/mesh_quality.hpp"
#include "mesh_fixtures.hpp"

namespace vesicle {
namespace {

using ::testing::HasSubstr;

std::string mesh_file(const std::string& name) {
  return vesicle::testing::data_dir() + "/meshes/" + name;
}

// The octahedron of make_test_meshes.py: vertices +-x, +-y, +-z.
Points octahedron_vertices() {
  Points x(6, 3);
  x << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1;
  return x;
}
const std::vector<TriangleMesh::Triangle> octahedron_triangles = {
    {0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};

// Linear formats and 3-node Gmsh: vertices as given, edge nodes at the edge midpoints.
void expect_linear(const SurfaceMeshData& data, const Points& vertices,
                   const std::vector<TriangleMesh::Triangle>& triangles, Real tolerance) {
  const TriangleMesh& mesh = data.mesh;
  ASSERT_EQ(mesh.n_vertices(), vertices.rows());
  ASSERT_EQ(mesh.triangles(), triangles);
  ASSERT_EQ(data.nodes.rows(), mesh.n_p2_nodes());
  EXPECT_LE((data.nodes.topRows(mesh.n_vertices()) - vertices).cwiseAbs().maxCoeff(), tolerance);
  for (Index e = 0; e < mesh.n_edges(); ++e) {
    const auto& edge = mesh.edge(e);
    const Eigen::RowVector3d midpoint = 0.5 * (vertices.row(edge[0]) + vertices.row(edge[1]));
    EXPECT_LE((data.nodes.row(mesh.n_vertices() + e) - midpoint).cwiseAbs().maxCoeff(), tolerance)
        << "edge " << e;
  }
}

class OctahedronFile : public ::testing::TestWithParam<std::string> {};

TEST_P(OctahedronFile, ReadsCountsAndPositions) {
  const SurfaceMeshData data = read_mesh(mesh_file(GetParam()));
  expect_linear(data, octahedron_vertices(), octahedron_triangles, 0.0);
  const MeshQuality q = mesh_quality(data.mesh, data.nodes);
  EXPECT_EQ(q.n_edges, 12);
  EXPECT_EQ(q.euler_characteristic, 2);
  EXPECT_NEAR(q.volume, 4.0 / 3.0, 1e-15);
}

INSTANTIATE_TEST_SUITE_P(AllFormats, OctahedronFile,
                         ::testing::Values("octahedron.off", "octahedron.obj", "octahedron.ply",
                                           "octahedron_v22.msh", "octahedron_v41.msh"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name) {
                             if (c == '.') c = '_';
                           }
                           return name;
                         });

class Icosphere1File : public ::testing::TestWithParam<std::string> {};

TEST_P(Icosphere1File, MatchesMakeIcosphere) {
  const SurfaceMeshData expected = make_icosphere(1);
  const SurfaceMeshData data = read_mesh(mesh_file(GetParam()));
  EXPECT_EQ(data.mesh.n_triangles(), 80);
  EXPECT_EQ(data.mesh.n_vertices(), 42);
  expect_linear(data, expected.nodes.topRows(42), expected.mesh.triangles(), 1e-15);
}

INSTANTIATE_TEST_SUITE_P(AllFormats, Icosphere1File,
                         ::testing::Values("icosphere1.off", "icosphere1.obj", "icosphere1.ply",
                                           "icosphere1_v22.msh"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name) {
                             if (c == '.') c = '_';
                           }
                           return name;
                         });

// 6-node triangles: the edge nodes come from the file (here on the sphere, not the chord
// midpoints), through arbitrary node tags written in scrambled order.
class QuadraticGmshFile : public ::testing::TestWithParam<std::string> {};

TEST_P(QuadraticGmshFile, MatchesMakeIcosphereP2Nodes) {
  const SurfaceMeshData expected = make_icosphere(1);
  const SurfaceMeshData data = read_gmsh(mesh_file(GetParam()));
  ASSERT_EQ(data.mesh.triangles(), expected.mesh.triangles());
  ASSERT_EQ(data.mesh.edges(), expected.mesh.edges());
  ASSERT_EQ(data.nodes.rows(), expected.nodes.rows());
  EXPECT_LE((data.nodes - expected.nodes).cwiseAbs().maxCoeff(), 1e-15);
  for (Index i = 0; i < data.nodes.rows(); ++i) {
    EXPECT_NEAR(data.nodes.row(i).norm(), 1.0, 1e-15) << "node " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(BothVersions, QuadraticGmshFile,
                         ::testing::Values("icosphere1_p2_v22.msh", "icosphere1_p2_v41.msh"),
                         [](const auto& info) {
                           return info.param.substr(info.param.size() - 7, 3);
                         });

TEST(ObjReader, CornerFormsRelativeIndicesAndIgnoredStatements) {
  const SurfaceMeshData data = read_mesh(mesh_file("tetrahedron.obj"));
  Points vertices(4, 3);
  vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  expect_linear(data, vertices, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}, 0.0);
  EXPECT_NEAR(mesh_quality(data.mesh, data.nodes).volume, 1.0 / 6.0, 1e-15);
}

TEST(MeshReader, ExtensionIsCaseInsensitive) {
  const auto path = std::filesystem::temp_directory_path() / "vesicle_octahedron.OFF";
  std::filesystem::copy_file(mesh_file("octahedron.off"), path,
                             std::filesystem::copy_options::overwrite_existing);
  EXPECT_EQ(read_mesh(path.string()).mesh.n_triangles(), 8);
  std::filesystem::remove(path);
}

TEST(MeshReader, SupportedExtensions) {
  EXPECT_THAT(supported_mesh_extensions(), ::testing::ElementsAre(".msh", ".obj", ".off", ".ply"));
}

}  // namespace
}  // namespace vesicle
