// Newest-vertex bisection: conforming leaf meshes at every step, two bisections of everything are
// one uniform refinement, neighbours differ by at most one generation, and coarsening undoes
// refinement bitwise.
#include "mesh/newest_vertex_bisection.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "common/error.hpp"
#include "mesh/edge_lookup.hpp"
#include "mesh/edge_swap.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/refinement_edges.hpp"
#include "mesh/torus.hpp"

namespace vesicle {
namespace {

std::vector<Index> all_triangles(const TriangleMesh& mesh) {
  std::vector<Index> t(mesh.n_triangles());
  std::iota(t.begin(), t.end(), 0);
  return t;
}

// The triangles around one vertex: refined again and again, a point singularity of the size.
std::vector<Index> fan(const TriangleMesh& mesh, Index vertex) {
  std::vector<Index> t;
  for (Index i = 0; i < mesh.n_triangles(); ++i) {
    const auto& tri = mesh.triangle(i);
    if (std::find(tri.begin(), tri.end(), vertex) != tri.end()) t.push_back(i);
  }
  return t;
}

int largest_generation_jump(const NewestVertexBisection& bisection) {
  const TriangleMesh& mesh = bisection.mesh();
  int jump = 0;
  for (Index e = 0; e < mesh.n_edges(); ++e) {
    const auto& tris = mesh.edge_triangles(e);
    jump = std::max(jump, std::abs(bisection.generation(tris[0]) - bisection.generation(tris[1])));
  }
  return jump;
}

// Every triangle shares its refinement edge with the neighbour across it (a perfect matching), on
// the sphere and on a torus.
TEST(NewestVertexBisection, RefinementEdgesPairNeighbours) {
  for (const SurfaceMeshData& data :
       {make_icosphere(0), make_icosphere(3), make_icosphere(5), make_torus(1.0, 0.4, 24, 10)}) {
    const std::vector<int> edge = matching_refinement_edges(data.mesh, data.nodes);
    for (Index t = 0; t < data.mesh.n_triangles(); ++t) {
      const Index e = data.mesh.triangle_edge(t, edge[t]);
      const auto& pair = data.mesh.edge_triangles(e);
      const Index other = pair[0] == t ? pair[1] : pair[0];
      ASSERT_EQ(data.mesh.triangle_edge(other, edge[other]), e) << "triangle " << t;
    }
  }
}

TEST(NewestVertexBisection, BisectingEverythingTwiceGivesTheNextIcosphereLevel) {
  for (int level = 0; level <= 3; ++level) {
    const SurfaceMeshData coarse = make_icosphere(level);
    const SurfaceMeshData fine = make_icosphere(level + 1);
    NewestVertexBisection bisection(coarse.mesh, coarse.nodes);
    bisection.refine(all_triangles(bisection.mesh()));
    bisection.refine(all_triangles(bisection.mesh()));
    const TriangleMesh& mesh = bisection.mesh();
    EXPECT_EQ(mesh.n_triangles(), fine.mesh.n_triangles()) << "level " << level;
    EXPECT_EQ(mesh.n_vertices(), fine.mesh.n_vertices()) << "level " << level;
    EXPECT_EQ(mesh.n_edges(), fine.mesh.n_edges()) << "level " << level;
    for (Index t = 0; t < mesh.n_triangles(); ++t) ASSERT_EQ(bisection.generation(t), 2);
    EXPECT_NO_THROW(mesh.check_closed_surface("refined icosphere"));
  }
}

TEST(NewestVertexBisection, LocalRefinementIsConformingWithOneGenerationBetweenNeighbours) {
  const SurfaceMeshData sphere = make_icosphere(2);
  const SurfaceMeshData torus = make_torus(1.0, 0.4, 16, 8);
  for (const SurfaceMeshData* data : {&sphere, &torus}) {
    NewestVertexBisection bisection(data->mesh, data->nodes);
    int finest = 0;
    for (int step = 0; step < 10; ++step) {
      const MeshChange change = bisection.refine(fan(bisection.mesh(), 0));
      const TriangleMesh& mesh = bisection.mesh();
      ASSERT_NO_THROW(mesh.check_closed_surface("locally refined mesh"));
      EXPECT_EQ(mesh.euler_characteristic(), data->mesh.euler_characteristic());
      EXPECT_LE(largest_generation_jump(bisection), 1) << "step " << step;
      ASSERT_EQ(change.nodes.size(), static_cast<std::size_t>(mesh.n_p2_nodes()));
      ASSERT_EQ(change.triangles.size(), static_cast<std::size_t>(mesh.n_triangles()));
      for (const NodeOrigin& node : change.nodes) {
        ASSERT_TRUE(node.old_node >= 0 || node.old_triangle >= 0);
      }
      for (Index t = 0; t < mesh.n_triangles(); ++t) {
        finest = std::max(finest, bisection.generation(t));
      }
    }
    EXPECT_GE(finest, 10) << "the fan of vertex 0 is bisected on every step";
    EXPECT_LT(bisection.mesh().n_triangles(), 4 * data->mesh.n_triangles())
        << "refinement stays local";
  }
}

TEST(NewestVertexBisection, CoarseningEverythingGivesBackTheBaseMeshBitwise) {
  const SurfaceMeshData data = make_icosphere(2);
  NewestVertexBisection bisection(data.mesh, data.nodes);
  for (int step = 0; step < 6; ++step) bisection.refine(fan(bisection.mesh(), 3));
  bisection.refine(all_triangles(bisection.mesh()));
  ASSERT_GT(bisection.mesh().n_triangles(), 2 * data.mesh.n_triangles());
  for (int step = 0; step < 3; ++step) {
    const MeshChange change = bisection.coarsen(all_triangles(bisection.mesh()));
    EXPECT_FALSE(change.is_refinement());
    ASSERT_NO_THROW(bisection.mesh().check_closed_surface("coarsened mesh"));
    for (const NodeOrigin& node : change.nodes) ASSERT_GE(node.old_node, 0);
  }
  EXPECT_EQ(bisection.mesh().n_vertices(), data.mesh.n_vertices());
  EXPECT_EQ(bisection.mesh().triangles(), data.mesh.triangles());
  EXPECT_EQ(bisection.mesh().edges(), data.mesh.edges());
  // Nothing below the base mesh.
  bisection.coarsen(all_triangles(bisection.mesh()));
  EXPECT_EQ(bisection.mesh().triangles(), data.mesh.triangles());
}

// Everything bisected four times and all marked: coarsening cascades to the base mesh, unless
// merged parents at min_generation stop it there (the mesh of everything bisected twice).
TEST(NewestVertexBisection, CoarseningStopsAtTheMinimumGeneration) {
  const SurfaceMeshData data = make_icosphere(1);
  NewestVertexBisection bisection(data.mesh, data.nodes);
  for (int step = 0; step < 4; ++step) bisection.refine(all_triangles(bisection.mesh()));
  ASSERT_EQ(bisection.mesh().n_triangles(), 16 * data.mesh.n_triangles());
  NewestVertexBisection cascade = bisection;
  cascade.coarsen(all_triangles(cascade.mesh()));
  EXPECT_EQ(cascade.mesh().triangles(), data.mesh.triangles());
  bisection.coarsen(all_triangles(bisection.mesh()), 2);
  EXPECT_EQ(bisection.mesh().n_triangles(), 4 * data.mesh.n_triangles());
  for (Index t = 0; t < bisection.mesh().n_triangles(); ++t) {
    ASSERT_EQ(bisection.generation(t), 2);
  }
}

TEST(NewestVertexBisection, CoarseningOnlyWhereAllChildrenAreMarked) {
  const SurfaceMeshData data = make_icosphere(1);
  NewestVertexBisection bisection(data.mesh, data.nodes);
  bisection.refine(all_triangles(bisection.mesh()));
  const TriangleMesh refined = bisection.mesh();
  // One triangle of each child quadruple is missing: nothing can be undone.
  std::vector<Index> marked = all_triangles(refined);
  marked.erase(std::remove_if(marked.begin(), marked.end(), [](Index t) { return t % 2 == 0; }),
               marked.end());
  bisection.coarsen(marked);
  EXPECT_EQ(bisection.mesh().triangles(), refined.triangles());
  bisection.coarsen(fan(bisection.mesh(), data.mesh.n_vertices()));  // the first new vertex
  EXPECT_EQ(bisection.mesh().n_triangles(), refined.n_triangles() - 2);
  EXPECT_EQ(bisection.mesh().n_vertices(), refined.n_vertices() - 1);
  EXPECT_NO_THROW(bisection.mesh().check_closed_surface("coarsened mesh"));
}

TEST(NewestVertexBisection, MarkedIndexOutsideTheMeshIsAnError) {
  const SurfaceMeshData data = make_icosphere(0);
  NewestVertexBisection bisection(data.mesh, data.nodes);
  try {
    bisection.refine({0, 20});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "refine: marked triangle 20 outside [0, 20)");
  }
  EXPECT_THROW(bisection.coarsen({-1}), Error);
  EXPECT_EQ(bisection.mesh().n_triangles(), 20);
}

std::vector<TriangleMesh::Triangle> sorted_triangles(const TriangleMesh& mesh) {
  std::vector<TriangleMesh::Triangle> t;
  for (auto tri : mesh.triangles()) {
    std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
    t.push_back(tri);
  }
  std::sort(t.begin(), t.end());
  return t;
}

// Vertex positions after a change: the flat triangles' points (enough for a swap's decisions).
Points flat_vertices(const MeshChange& change, const TriangleMesh& old, const Points& x) {
  Points y(change.mesh.n_vertices(), 3);
  for (Index v = 0; v < y.rows(); ++v) {
    const NodeOrigin& o = change.nodes[v];
    if (o.old_node >= 0 && o.old_node < old.n_vertices()) {
      y.row(v) = x.row(o.old_node);
    } else {
      const auto& tri = old.triangle(o.old_triangle);
      y.row(v) = (1.0 - o.xi.x() - o.xi.y()) * x.row(tri[0]) + o.xi.x() * x.row(tri[1]) +
                 o.xi.y() * x.row(tri[2]);
    }
  }
  return y;
}

// A swap in the refined region: the history swaps as vesicle::swap_edges does (the same mesh up to
// the order of the triangles, the same node origins), and refinement and coarsening go on around
// the new pair, which coarsening keeps.
TEST(NewestVertexBisection, SwapsKeepRefiningAndCoarseningAroundThem) {
  const SurfaceMeshData data = make_icosphere(2);
  NewestVertexBisection bisection(data.mesh, data.nodes);
  Points x = data.nodes.topRows(data.mesh.n_vertices());
  // Refined around vertex 3 (where the swap goes) and around its antipode (which coarsening must
  // give back).
  Index antipode = 0;
  for (Index v = 0; v < data.mesh.n_vertices(); ++v) {
    if (x.row(v).dot(x.row(3)) < x.row(antipode).dot(x.row(3))) antipode = v;
  }
  for (const Index centre : {Index{3}, antipode}) {
    for (int step = 0; step < 3; ++step) {
      const TriangleMesh before = bisection.mesh();
      x = flat_vertices(bisection.refine(fan(bisection.mesh(), centre)), before, x);
    }
  }
  const TriangleMesh refined = bisection.mesh();
  const std::vector<SwapQuality> quality = edge_swap_qualities(refined, x);
  Index edge = -1;
  for (Index e = 0; e < refined.n_edges() && edge < 0; ++e) {
    const auto& pair = refined.edge_triangles(e);
    if (quality[e].swappable && bisection.generation(pair[0]) > 0 &&
        bisection.generation(pair[1]) > 0 && x.row(refined.edge(e)[0]).dot(x.row(3)) > 0.0) {
      edge = e;
    }
  }
  ASSERT_GE(edge, 0);
  const MeshChange plain = swap_edges(refined, x, {edge});
  const MeshChange change = bisection.swap_edges({edge}, x);
  EXPECT_EQ(sorted_triangles(change.mesh), sorted_triangles(plain.mesh));
  ASSERT_NO_THROW(bisection.mesh().check_closed_surface("swapped refined mesh"));
  const EdgeLookup plain_edges(plain.mesh);
  for (Index e = 0; e < change.mesh.n_edges(); ++e) {
    const NodeOrigin& a = change.nodes[change.mesh.n_vertices() + e];
    const NodeOrigin& b =
        plain.nodes[plain.mesh.n_vertices() +
                    plain_edges.find(change.mesh.edge(e)[0], change.mesh.edge(e)[1])];
    EXPECT_EQ(a.old_node, b.old_node);
    EXPECT_EQ(a.old_triangle, b.old_triangle);
  }
  // The new diagonal's ends, by position (coarsening renumbers the vertices).
  Index diagonal = 0;
  while (plain.nodes[plain.mesh.n_vertices() + diagonal].old_node >= 0) ++diagonal;
  const Vec3 c = x.row(plain.mesh.edge(diagonal)[0]).transpose();
  const Vec3 d = x.row(plain.mesh.edge(diagonal)[1]).transpose();
  // The new pair is refined with the rest, and survives coarsening everything.
  {
    const TriangleMesh before = bisection.mesh();
    x = flat_vertices(bisection.refine(all_triangles(bisection.mesh())), before, x);
  }
  ASSERT_NO_THROW(bisection.mesh().check_closed_surface("refined after a swap"));
  for (int step = 0; step < 6; ++step) {
    const TriangleMesh before = bisection.mesh();
    x = flat_vertices(bisection.coarsen(all_triangles(bisection.mesh())), before, x);
  }
  const TriangleMesh& coarse = bisection.mesh();
  ASSERT_NO_THROW(coarse.check_closed_surface("coarsened after a swap"));
  EXPECT_LT(coarse.n_triangles(), refined.n_triangles())
      << "the refinement at the antipode is undone";
  EXPECT_GT(coarse.n_triangles(), data.mesh.n_triangles()) << "the swapped pair's ancestors stay";
  Index c_now = -1, d_now = -1;
  for (Index v = 0; v < coarse.n_vertices(); ++v) {
    if (x.row(v).transpose() == c) c_now = v;
    if (x.row(v).transpose() == d) d_now = v;
  }
  ASSERT_TRUE(c_now >= 0 && d_now >= 0);
  EXPECT_GE(EdgeLookup(coarse).find(c_now, d_now), 0) << "the new diagonal stays";
}

// Swapping two base triangles and coarsening everything gives the base mesh with that pair
// swapped.
TEST(NewestVertexBisection, ASwapOfBaseTrianglesIsKeptByCoarsening) {
  const SurfaceMeshData data = make_icosphere(2);
  NewestVertexBisection bisection(data.mesh, data.nodes);
  // An edge that is the refinement edge of both its triangles: the swapped pair's neighbours keep
  // their partners. (Swapping any other edge leaves the two former partners unmatched; the closure
  // then bisects a few triangles more: 8 more of 1280 here for edge 7.)
  const std::vector<int> refinement_edge = matching_refinement_edges(data.mesh, data.nodes);
  const std::vector<SwapQuality> quality = edge_swap_qualities(data.mesh, data.nodes);
  Index edge = 0;
  while (!quality[edge].swappable ||
         data.mesh.triangle_edge(data.mesh.edge_triangles(edge)[0],
                                 refinement_edge[data.mesh.edge_triangles(edge)[0]]) != edge) {
    ++edge;
  }
  const MeshChange plain = swap_edges(data.mesh, data.nodes, {edge});
  bisection.swap_edges({edge}, data.nodes);
  bisection.refine(all_triangles(bisection.mesh()));
  bisection.refine(all_triangles(bisection.mesh()));
  EXPECT_EQ(bisection.mesh().n_triangles(), 4 * data.mesh.n_triangles())
      << "the new pair shares its refinement edge: two bisections of everything stay uniform";
  for (int step = 0; step < 3; ++step) bisection.coarsen(all_triangles(bisection.mesh()));
  EXPECT_EQ(sorted_triangles(bisection.mesh()), sorted_triangles(plain.mesh));
}

}  // namespace
}  // namespace vesicle
