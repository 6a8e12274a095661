// Edge swaps: the quadrilateral's other diagonal, a closed oriented mesh afterwards, the swap that
// repairs a bad pair raises its smallest angle, and swaps that would fold or duplicate an edge are
// refused with the edge's name.
#include "mesh/edge_swap.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "mesh/edge_lookup.hpp"
#include "mesh/icosphere.hpp"

namespace vesicle {
namespace {

TEST(EdgeSwap, SwappingABadPairRaisesItsSmallestAngle) {
  const SurfaceMeshData data = make_icosphere(2);
  // A near-equilateral pair swapped is a bad pair (angles near 30 degrees) ...
  const std::vector<SwapQuality> good = edge_swap_qualities(data.mesh, data.nodes);
  ASSERT_TRUE(good[0].swappable);
  EXPECT_GT(good[0].min_angle_before, 50.0);
  EXPECT_LT(good[0].min_angle_after, 35.0);
  const MeshChange bad = swap_edges(data.mesh, data.nodes, {0});
  ASSERT_NO_THROW(bad.mesh.check_closed_surface("swapped mesh"));
  EXPECT_EQ(bad.mesh.n_edges(), data.mesh.n_edges());
  const auto [p, q] = data.mesh.edge(0);
  EXPECT_LT(EdgeLookup(bad.mesh).find(p, q), 0);
  // ... which the swap of its edge repairs: back to the original triangles.
  const auto& tris = data.mesh.edge_triangles(0);
  Index diagonal = -1;
  for (int j = 0; j < 3; ++j) {
    const Index e = bad.mesh.triangle_edge(tris[0], j);
    if (bad.mesh.edge_triangles(e) == tris ||
        bad.mesh.edge_triangles(e) == std::vector<Index>{tris[1], tris[0]}) {
      diagonal = e;
    }
  }
  ASSERT_GE(diagonal, 0);
  const SwapQuality repair = edge_swap_qualities(bad.mesh, data.nodes)[diagonal];
  EXPECT_TRUE(repair.swappable);
  EXPECT_NEAR(repair.min_angle_before, good[0].min_angle_after, 1e-12);
  EXPECT_GT(repair.min_angle_after, repair.min_angle_before + 15.0);
  const MeshChange repaired = swap_edges(bad.mesh, data.nodes, {diagonal});
  EXPECT_GE(EdgeLookup(repaired.mesh).find(p, q), 0);
  EXPECT_EQ(repaired.mesh.n_edges(), data.mesh.n_edges());
  ASSERT_NO_THROW(repaired.mesh.check_closed_surface("swapped back mesh"));
}

// The bend of a pair is the angle between its faces' normals: on the icosahedron the supplement
// of the dihedral angle arccos(-sqrt(5)/3), 41.81 degrees, at every edge; 0 where the pair is flat.
TEST(EdgeSwap, TheBendIsTheAngleBetweenThePairsNormals) {
  const SurfaceMeshData icosahedron = make_icosphere(0);
  const Real expected = 180.0 - std::acos(-std::sqrt(5.0) / 3.0) * 180.0 / M_PI;
  for (const SwapQuality& q : edge_swap_qualities(icosahedron.mesh, icosahedron.nodes)) {
    EXPECT_NEAR(q.bend_degrees, expected, 1e-12);
  }
  Points flat = icosahedron.nodes;
  const auto& pair = icosahedron.mesh.edge_triangles(0);
  const auto [p, q] = icosahedron.mesh.edge(0);
  // Move the pair's far vertex of the second triangle into the plane of the first.
  Index d = -1;
  for (Index v : icosahedron.mesh.triangle(pair[1])) {
    if (v != p && v != q) d = v;
  }
  Index c = -1;
  for (Index v : icosahedron.mesh.triangle(pair[0])) {
    if (v != p && v != q) c = v;
  }
  flat.row(d) = flat.row(p) + flat.row(q) - flat.row(c);
  EXPECT_NEAR(edge_swap_qualities(icosahedron.mesh, flat)[0].bend_degrees, 0.0, 1e-6);
}

TEST(EdgeSwap, TheNewEdgeNodeLiesInTheOldPairAndTheOthersAreOldNodes) {
  const SurfaceMeshData data = make_icosphere(1);
  const MeshChange change = swap_edges(data.mesh, data.nodes, {5});
  int located = 0;
  for (const NodeOrigin& node : change.nodes) {
    if (node.old_node >= 0) continue;
    ++located;
    const auto& pair = data.mesh.edge_triangles(5);
    EXPECT_TRUE(node.old_triangle == pair[0] || node.old_triangle == pair[1]);
    // On the symmetric icosphere pair the midpoint of the other diagonal is on the old edge.
    EXPECT_GE(node.xi.minCoeff(), -1e-12);
    EXPECT_LE(node.xi.sum(), 1.0 + 1e-12);
  }
  EXPECT_EQ(located, 1);
}

TEST(EdgeSwap, ASwapThatWouldDuplicateAnEdgeOrShareATriangleIsAnError) {
  // Tetrahedron: the other diagonal of every pair is an edge already.
  Points x(4, 3);
  x << 1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1;
  const TriangleMesh tetrahedron(4, {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}});
  ASSERT_NO_THROW(tetrahedron.check_closed_surface("tetrahedron"));
  EXPECT_FALSE(edge_swap_qualities(tetrahedron, x)[0].swappable);
  try {
    swap_edges(tetrahedron, x, {0});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("edge swap: edge 0 (0, 1) cannot be swapped"),
              std::string::npos)
        << e.what();
  }
  const SurfaceMeshData data = make_icosphere(1);
  const Index t = data.mesh.edge_triangles(0)[0];
  EXPECT_THROW(swap_edges(data.mesh, data.nodes,
                          {data.mesh.triangle_edge(t, 0), data.mesh.triangle_edge(t, 1)}),
               Error);
}

}  // namespace
}  // namespace vesicle
