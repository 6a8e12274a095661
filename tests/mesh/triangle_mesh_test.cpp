// Connectivity, P2 numbering and the topological checks of TriangleMesh::check_closed_surface,
// on small in-memory meshes (the file-level catalogue of bad inputs is in tests/io).
#include "mesh/triangle_mesh.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.hpp"

namespace vesicle {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

// Outward-oriented octahedron: vertices +-x, +-y, +-z.
std::vector<TriangleMesh::Triangle> octahedron() {
  // 0:+x 1:-x 2:+y 3:-y 4:+z 5:-z
  return {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
}

std::string closed_surface_error(Index n_vertices, std::vector<TriangleMesh::Triangle> triangles) {
  try {
    TriangleMesh(n_vertices, std::move(triangles)).check_closed_surface("test");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(TriangleMesh, OctahedronCountsAndP2Numbering) {
  const TriangleMesh mesh(6, octahedron());
  EXPECT_EQ(mesh.n_vertices(), 6);
  EXPECT_EQ(mesh.n_triangles(), 8);
  EXPECT_EQ(mesh.n_edges(), 12);
  EXPECT_EQ(mesh.n_p2_nodes(), 18);
  EXPECT_EQ(mesh.euler_characteristic(), 2);
  EXPECT_NO_THROW(mesh.check_closed_surface("octahedron"));
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    const auto nodes = mesh.p2_nodes(t);
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(nodes[j], mesh.triangle(t)[j]);
      // Local edge j joins local vertices j and j+1.
      const auto& e = mesh.edge(nodes[3 + j] - mesh.n_vertices());
      const Index a = mesh.triangle(t)[j];
      const Index b = mesh.triangle(t)[(j + 1) % 3];
      EXPECT_EQ(e[0], std::min(a, b));
      EXPECT_EQ(e[1], std::max(a, b));
    }
  }
  for (Index e = 0; e < mesh.n_edges(); ++e) EXPECT_EQ(mesh.edge_triangles(e).size(), 2u);
}

TEST(TriangleMesh, RejectsOutOfRangeAndRepeatedVertex) {
  EXPECT_THROW(TriangleMesh(3, {{0, 1, 3}}), Error);
  try {
    TriangleMesh(3, {{0, 1, 1}});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("repeated vertex"));
  }
}

TEST(TriangleMesh, OpenSurface) {
  auto triangles = octahedron();
  triangles.pop_back();
  EXPECT_THAT(closed_surface_error(6, triangles),
              AllOf(HasSubstr("test: surface is not closed"), HasSubstr("only triangle")));
}

TEST(TriangleMesh, NonManifoldEdge) {
  // Two tetrahedra sharing only the edge (0, 1).
  const std::vector<TriangleMesh::Triangle> triangles = {
      {0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {0, 2, 3}, {0, 1, 4}, {0, 5, 1}, {1, 5, 4}, {0, 4, 5}};
  EXPECT_THAT(closed_surface_error(6, triangles),
              AllOf(HasSubstr("non-manifold edge (0, 1)"), HasSubstr("shared by 4 triangles")));
}

TEST(TriangleMesh, InconsistentOrientation) {
  auto triangles = octahedron();
  std::swap(triangles[3][0], triangles[3][1]);
  EXPECT_THAT(closed_surface_error(6, triangles), HasSubstr("inconsistent orientation"));
}

TEST(TriangleMesh, DuplicateTriangle) {
  auto triangles = octahedron();
  triangles.push_back({2, 4, 0});
  EXPECT_THAT(closed_surface_error(6, triangles),
              HasSubstr("duplicate triangle 8 (same vertices as triangle 0)"));
}

TEST(TriangleMesh, IsolatedVertex) {
  EXPECT_THAT(closed_surface_error(7, octahedron()), HasSubstr("isolated vertex 6"));
}

TEST(TriangleMesh, NonManifoldVertex) {
  // Two octahedra glued at one vertex (vertex 0 = +x of the first = -x of the second).
  auto triangles = octahedron();
  const std::array<Index, 6> second = {10, 0, 6, 7, 8, 9};  // +x -x +y -y +z -z
  for (const auto& t : octahedron())
    triangles.push_back({second[t[0]], second[t[1]], second[t[2]]});
  EXPECT_THAT(closed_surface_error(11, triangles), HasSubstr("non-manifold vertex 0"));
}

}  // namespace
}  // namespace vesicle
