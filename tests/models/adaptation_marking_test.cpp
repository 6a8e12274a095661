// The marking of MODEL.md 8 on spheres with phi0 = tanh(alpha x): the refine set is the band of
// elements with a node where |phi| < 1 - delta plus the buffer layers (compared with a count from
// the node positions and vertex graph distances), coarsening stops at the base generation,
// repeated mark/refine cycles reach the interface spacing in the band and the curvature bound
// everywhere, and the swap marks raise the minimum angle.
#include "models/adaptation_marking.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <memory>

#include "common/error.hpp"
#include "mesh/edge_swap.hpp"
#include "mesh/ellipsoid.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/mesh_quality.hpp"
#include "mesh/newest_vertex_bisection.hpp"
#include "models/initial_conditions.hpp"
#include "models/surface_modification.hpp"

namespace vesicle {
namespace {

const QuadratureRule& rule() { return triangle_quadrature(8); }

// Only the interface rule: every band element is coarser than interface_h, and the curvature
// bound is out of reach.
MarkingParameters band_only(Real delta, int buffer) {
  MarkingParameters par;
  par.delta = delta;
  par.buffer_layers = buffer;
  par.interface_h = 1e-6;
  par.curvature_bound = 1e9;
  return par;
}

std::vector<int> generations(const NewestVertexBisection& bisection) {
  std::vector<int> g(bisection.mesh().n_triangles());
  for (Index t = 0; t < bisection.mesh().n_triangles(); ++t) g[t] = bisection.generation(t);
  return g;
}

// The band with buffer counted another way: a P2 node of the element lies at |x| < atanh(1 -
// delta) / alpha (where |tanh(alpha x)| < 1 - delta), or, with a buffer of L > 0 layers, one of
// its vertices is at vertex graph distance <= L - 1 from a vertex of such an element.
std::vector<Index> brute_force_band(const SurfaceMeshData& data, Real alpha, Real delta,
                                    int buffer) {
  const TriangleMesh& mesh = data.mesh;
  const Real x_max = std::atanh(1.0 - delta) / alpha;
  std::vector<bool> core(mesh.n_triangles(), false);
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    for (Index i : mesh.p2_nodes(t)) core[t] = core[t] || std::abs(data.nodes(i, 0)) < x_max;
  }
  std::vector<int> distance(mesh.n_vertices(), -1);
  std::deque<Index> queue;
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    if (!core[t]) continue;
    for (Index v : mesh.triangle(t)) {
      if (distance[v] < 0) {
        distance[v] = 0;
        queue.push_back(v);
      }
    }
  }
  std::vector<std::vector<Index>> neighbours(mesh.n_vertices());
  for (const auto& e : mesh.edges()) {
    neighbours[e[0]].push_back(e[1]);
    neighbours[e[1]].push_back(e[0]);
  }
  while (!queue.empty()) {
    const Index v = queue.front();
    queue.pop_front();
    for (Index w : neighbours[v]) {
      if (distance[w] < 0) {
        distance[w] = distance[v] + 1;
        queue.push_back(w);
      }
    }
  }
  std::vector<Index> band;
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    bool in = core[t];
    for (Index v : mesh.triangle(t)) {
      in = in || (buffer > 0 && distance[v] >= 0 && distance[v] <= buffer - 1);
    }
    if (in) band.push_back(t);
  }
  return band;
}

TEST(AdaptationMarking, RefinesTheInterfaceBandWithItsBuffer) {
  const SurfaceMeshData data = make_icosphere(3);
  const DiscreteSurface surface(data, rule(), ShapeOperatorMethod::p2_map);
  const Real alpha = 1.0 / (std::sqrt(2.0) * 0.05);
  const VecX phi = phi0(data.nodes, alpha);
  const std::vector<int> generation(data.mesh.n_triangles(), 0);
  std::size_t previous = 0;
  for (int buffer = 0; buffer <= 2; ++buffer) {
    SCOPED_TRACE(buffer);
    const AdaptationMarks marks = mark_adaptation(surface, phi, generation, band_only(0.1, buffer));
    const std::vector<Index> expected = brute_force_band(data, alpha, 0.1, buffer);
    EXPECT_EQ(marks.refine, expected);
    EXPECT_GT(marks.refine.size(), previous) << "each layer adds elements";
    EXPECT_LT(marks.refine.size(), data.mesh.n_triangles() / 2u);
    EXPECT_TRUE(marks.coarsen.empty()) << "nothing is below the base generation 0";
    previous = marks.refine.size();
    std::printf("buffer %d: %zu of %d triangles in the band\n", buffer, marks.refine.size(),
                data.mesh.n_triangles());
  }
}

// Refined everywhere twice (base generation 2) and then twice around the interface; marking with
// a narrower band coarsens only outside it, only above the base generation, and repeated marking
// and coarsening stops with every element at the base generation or above.
TEST(AdaptationMarking, CoarsensOutsideTheBandNeverBelowTheBaseGeneration) {
  const SurfaceMeshData data = make_icosphere(1);
  DiscreteSurface surface(data, rule(), ShapeOperatorMethod::p2_map);
  SurfaceFields fields;
  const Real alpha = 1.0 / (std::sqrt(2.0) * 0.1);
  fields.phi = phi0(data.nodes, alpha);
  NewestVertexBisection bisection(data.mesh, data.nodes);
  for (int round = 0; round < 2; ++round) {
    std::vector<Index> all(bisection.mesh().n_triangles());
    for (Index t = 0; t < static_cast<Index>(all.size()); ++t) all[t] = t;
    modify_surface(surface, fields, bisection.refine(all));
  }
  for (int round = 0; round < 2; ++round) {
    const AdaptationMarks marks =
        mark_adaptation(surface, fields.phi, generations(bisection), band_only(0.1, 2));
    modify_surface(surface, fields, bisection.refine(marks.refine));
  }
  const Index refined = surface.mesh().n_triangles();
  MarkingParameters par = band_only(0.1, 0);
  par.interface_h = 1.0;  // nothing to refine
  par.base_generation = 2;
  int rounds = 0;
  for (;; ++rounds) {
    ASSERT_LT(rounds, 10);
    const std::vector<int> g = generations(bisection);
    const AdaptationMarks marks = mark_adaptation(surface, fields.phi, g, par);
    ASSERT_TRUE(marks.refine.empty());
    const std::vector<bool> band = interface_band(surface.mesh(), fields.phi, par.delta, 0);
    for (Index t : marks.coarsen) {
      EXPECT_GT(g[t], par.base_generation);
      EXPECT_FALSE(band[t]);
    }
    for (Index t = 0; t < surface.mesh().n_triangles(); ++t) {
      const bool expected = !band[t] && g[t] > par.base_generation;
      EXPECT_EQ(std::binary_search(marks.coarsen.begin(), marks.coarsen.end(), t), expected);
    }
    const MeshChange change = bisection.coarsen(marks.coarsen, par.base_generation);
    if (change.mesh.n_triangles() == surface.mesh().n_triangles()) break;
    modify_surface(surface, fields, change);
  }
  const std::vector<int> g = generations(bisection);
  EXPECT_GE(*std::min_element(g.begin(), g.end()), par.base_generation);
  EXPECT_LT(surface.mesh().n_triangles(), refined);
  std::printf("coarsened from %d to %d triangles in %d rounds (generation %d to %d)\n", refined,
              surface.mesh().n_triangles(), rounds, *std::min_element(g.begin(), g.end()),
              *std::max_element(g.begin(), g.end()));
}

// From level 2 (h about 0.3) with eps 0.05 and the interface target h = eps (P2 spacing eps/2):
// mark/refine until nothing is marked. Every band element then has h_T <= interface_h, and the
// coarsest ones are above interface_h / 2 (the last bisection was needed).
TEST(AdaptationMarking, RefineCyclesReachTheInterfaceSpacingInTheBand) {
  const SurfaceMeshData data = make_icosphere(2);
  DiscreteSurface surface(data, rule(), ShapeOperatorMethod::p2_map);
  SurfaceFields fields;
  const Real eps = 0.05;
  fields.phi = phi0(data.nodes, 1.0 / (std::sqrt(2.0) * eps));
  NewestVertexBisection bisection(data.mesh, data.nodes);
  MarkingParameters par = band_only(0.1, 1);
  par.interface_h = eps;
  int cycles = 0;
  for (;; ++cycles) {
    ASSERT_LT(cycles, 12);
    const AdaptationMarks marks = mark_adaptation(surface, fields.phi, generations(bisection), par);
    if (marks.refine.empty()) break;
    modify_surface(surface, fields, bisection.refine(marks.refine));
  }
  const std::vector<bool> band = interface_band(surface.mesh(), fields.phi, par.delta, 1);
  const std::vector<Real> h = element_sizes(surface.mesh(), surface.geometry().nodes());
  Real band_max = 0, band_min = 1e9, outside_max = 0;
  for (Index t = 0; t < surface.mesh().n_triangles(); ++t) {
    if (band[t]) {
      band_max = std::max(band_max, h[t]);
      band_min = std::min(band_min, h[t]);
    } else {
      outside_max = std::max(outside_max, h[t]);
    }
  }
  std::printf("%d cycles: %d triangles (uniform at the band's h: %d); band h in [%.4f, %.4f], "
              "outside up to %.4f\n",
              cycles, surface.mesh().n_triangles(), data.mesh.n_triangles() * 64, band_min,
              band_max, outside_max);
  EXPECT_LE(band_max, par.interface_h);
  EXPECT_GT(band_max, par.interface_h / 2);
  EXPECT_GT(outside_max, 4 * par.interface_h) << "the far field stays coarse";
  EXPECT_LT(surface.mesh().n_triangles(), data.mesh.n_triangles() * 64 / 2);
}

// Without an interface (phi = 1) on an ellipsoid, only the curvature rule refines: repeated
// marking ends with h_T |B_h|_T <= the bound everywhere, with fewer elements than everything at
// the finest generation.
TEST(AdaptationMarking, RefineCyclesReachTheCurvatureBound) {
  const SurfaceMeshData data = make_ellipsoid(2, 1.0, 0.5, 0.5);
  DiscreteSurface surface(data, rule(), ShapeOperatorMethod::p2_map);
  SurfaceFields fields;
  fields.phi = VecX::Ones(data.nodes.rows());
  NewestVertexBisection bisection(data.mesh, data.nodes);
  auto max_h_curvature = [&] {
    const std::vector<Real> h = element_sizes(surface.mesh(), surface.geometry().nodes());
    Real m = 0;
    for (Index t = 0; t < surface.mesh().n_triangles(); ++t) {
      for (Index q = 0; q < surface.geometry().n_quadrature_points(); ++q) {
        m = std::max(m, h[t] * surface.shape_operator().at(t, q).norm());
      }
    }
    return m;
  };
  MarkingParameters par = band_only(0.1, 1);
  par.curvature_bound = 0.5 * max_h_curvature();
  int cycles = 0;
  for (;; ++cycles) {
    ASSERT_LT(cycles, 8);
    const AdaptationMarks marks = mark_adaptation(surface, fields.phi, generations(bisection), par);
    if (marks.refine.empty()) break;
    modify_surface(surface, fields, bisection.refine(marks.refine));
  }
  const std::vector<int> g = generations(bisection);
  std::printf("%d cycles: %d triangles, generations %d to %d\n", cycles,
              surface.mesh().n_triangles(), *std::min_element(g.begin(), g.end()),
              *std::max_element(g.begin(), g.end()));
  EXPECT_LE(max_h_curvature(), par.curvature_bound);
  EXPECT_GT(cycles, 0);
  const int finest = *std::max_element(g.begin(), g.end());
  EXPECT_LT(surface.mesh().n_triangles(), data.mesh.n_triangles() << finest)
      << "fewer than everything bisected to the finest generation";
}

// The curvature rule reads the P2 surface, whatever B_h the model terms use. A level-2
// ellipsoid refined to generation 4 in an interface band (bisection keeps the P2 surface and
// its kinks at the old edges), then marked with the curvature rule alone until nothing is
// marked, once on a surface whose B_h is the projected normal and once on one whose B_h is the
// P2 map's: the same triangles (2,298). The projected normal's h_T |B_h|_T of the settled mesh
// is 0.478 against the bound 0.45: marking by it (as the rule once did) settles at 2,392.
TEST(AdaptationMarking, TheCurvatureRuleReadsTheP2SurfaceWhateverTheShapeOperator) {
  const SurfaceMeshData data = make_ellipsoid(2, 1.0, 0.5, 0.5);
  auto settle = [&](ShapeOperatorMethod method) {
    auto surface = std::make_unique<DiscreteSurface>(data, rule(), method);
    SurfaceFields fields;
    fields.phi = phi0(data.nodes, 10.0);
    NewestVertexBisection bisection(data.mesh, data.nodes);
    MarkingParameters band = band_only(0.1, 0);
    band.max_generation = 4;
    MarkingParameters curvature = band_only(0.1, 0);
    curvature.interface_h = 1e9;
    curvature.curvature_bound = 0.45;  // h_T |B|_T of the base mesh: up to 0.71
    for (const MarkingParameters* par : {&band, &curvature}) {
      for (int cycles = 0;; ++cycles) {
        EXPECT_LT(cycles, 10) << "the marking settles";
        if (cycles == 10) break;
        const AdaptationMarks marks =
            mark_adaptation(*surface, fields.phi, generations(bisection), *par);
        if (marks.refine.empty()) break;
        modify_surface(*surface, fields, bisection.refine(marks.refine));
      }
    }
    const std::vector<Real> h = element_sizes(surface->mesh(), surface->geometry().nodes());
    Real p2_map = 0, projected = 0;
    for (Index t = 0; t < surface->mesh().n_triangles(); ++t) {
      for (Index q = 0; q < surface->geometry().n_quadrature_points(); ++q) {
        p2_map = std::max(p2_map, h[t] * surface->geometry().at(t, q).B.norm());
        projected = std::max(projected, h[t] * surface->shape_operator().at(t, q).norm());
      }
    }
    std::printf("B_h by %s: %d triangles; max h_T |B|_T %.3f (P2 map), %.3f (B_h), bound %.2f\n",
                method == ShapeOperatorMethod::p2_map ? "p2_map" : "projected_normal",
                surface->mesh().n_triangles(), p2_map, projected, curvature.curvature_bound);
    EXPECT_LE(p2_map, curvature.curvature_bound);
    return surface->mesh().triangles();
  };
  const auto projected = settle(ShapeOperatorMethod::projected_normal);
  EXPECT_EQ(projected, settle(ShapeOperatorMethod::p2_map));
}

// Triangles with an angle below min_angle (degrees).
Index thin_triangles(const TriangleMesh& mesh, const Points& vertices, Real min_angle) {
  Index n = 0;
  for (const auto& t : mesh.triangles()) {
    n += min_angle_degrees(vertices.row(t[0]).transpose(), vertices.row(t[1]).transpose(),
                           vertices.row(t[2]).transpose()) < min_angle;
  }
  return n;
}

// A thin ellipsoid has thin triangles: the marked swaps are accepted by swap_edges, share no
// triangle, each has a smaller angle below the bound that it raises, and the worst edge is marked.
TEST(AdaptationMarking, SwapsRaiseTheMinimumAngle) {
  const SurfaceMeshData data = make_ellipsoid(2, 1.0, 0.25, 0.25);
  const DiscreteSurface surface(data, rule(), ShapeOperatorMethod::p2_map);
  MarkingParameters par = band_only(0.1, 0);
  par.min_angle_degrees = 20;
  const AdaptationMarks marks =
      mark_adaptation(surface, VecX::Ones(data.nodes.rows()), std::vector<int>(data.mesh.n_triangles(), 0), par);
  ASSERT_FALSE(marks.swap.empty());
  const std::vector<SwapQuality> quality = edge_swap_qualities(data.mesh, data.nodes);
  for (Index e : marks.swap) {
    EXPECT_LT(quality[e].min_angle_before, par.min_angle_degrees);
    EXPECT_GT(quality[e].min_angle_after, quality[e].min_angle_before);
  }
  const MeshChange change = swap_edges(data.mesh, data.nodes, marks.swap);
  Points moved(change.mesh.n_vertices(), 3);
  for (Index v = 0; v < change.mesh.n_vertices(); ++v) moved.row(v) = data.nodes.row(v);
  const Index before = thin_triangles(data.mesh, data.nodes, par.min_angle_degrees);
  const Index after = thin_triangles(change.mesh, moved, par.min_angle_degrees);
  std::printf("%zu swaps: %d -> %d triangles with an angle below %.0f degrees\n",
              marks.swap.size(), before, after, par.min_angle_degrees);
  EXPECT_LT(after, before);
}

// A bend bound leaves the pairs that bend more unswapped and keeps the others.
TEST(AdaptationMarking, SwapsOnlyPairsThatBendWithinTheBound) {
  const SurfaceMeshData data = make_ellipsoid(2, 1.0, 0.25, 0.25);
  const DiscreteSurface surface(data, rule(), ShapeOperatorMethod::p2_map);
  MarkingParameters par = band_only(0.1, 0);
  par.min_angle_degrees = 20;
  const VecX phi = VecX::Ones(data.nodes.rows());
  const std::vector<int> g(data.mesh.n_triangles(), 0);
  const std::vector<Index> all = mark_adaptation(surface, phi, g, par).swap;
  const std::vector<SwapQuality> quality = edge_swap_qualities(data.mesh, data.nodes);
  std::vector<Real> bends;
  for (Index e : all) bends.push_back(quality[e].bend_degrees);
  std::sort(bends.begin(), bends.end());
  ASSERT_GE(bends.size(), 4u);
  ASSERT_LT(bends.front(), bends.back());
  par.max_swap_bend_degrees = bends[bends.size() / 2];
  const std::vector<Index> bounded = mark_adaptation(surface, phi, g, par).swap;
  std::printf("%zu swaps, bends %.1f to %.1f degrees; %zu within %.1f\n", all.size(),
              bends.front(), bends.back(), bounded.size(), par.max_swap_bend_degrees);
  ASSERT_FALSE(bounded.empty());
  EXPECT_LT(bounded.size(), all.size());
  for (Index e : bounded) EXPECT_LE(quality[e].bend_degrees, par.max_swap_bend_degrees);
}

TEST(AdaptationMarking, RejectsBadInput) {
  const SurfaceMeshData data = make_icosphere(1);
  const DiscreteSurface surface(data, rule(), ShapeOperatorMethod::p2_map);
  const VecX phi = VecX::Ones(data.nodes.rows());
  const std::vector<int> g(data.mesh.n_triangles(), 0);
  EXPECT_THROW(mark_adaptation(surface, VecX::Ones(3), g, band_only(0.1, 1)), Error);
  EXPECT_THROW(mark_adaptation(surface, phi, std::vector<int>(3, 0), band_only(0.1, 1)), Error);
  EXPECT_THROW(mark_adaptation(surface, phi, g, band_only(1.5, 1)), Error);
  EXPECT_THROW(mark_adaptation(surface, phi, g, band_only(0.1, -1)), Error);
}

}  // namespace
}  // namespace vesicle
