// SurfaceAdaptation (MODEL.md 8) on spheres with phi0 = tanh(alpha x): the band reaches the
// interface spacing and no further than max_generation; an interface moved away is coarsened back
// with phi's integral kept; the bisection history of a checkpoint continues bitwise.
#include "models/surface_adaptation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "mesh/ellipsoid.hpp"
#include "mesh/exact_surface.hpp"
#include "mesh/icosphere.hpp"
#include "models/energies.hpp"
#include "models/initial_conditions.hpp"
#include "models/surface_flow_step.hpp"

namespace vesicle {
namespace {

const QuadratureRule& rule() { return triangle_quadrature(8); }

MarkingParameters band(Real interface_h, int max_generation) {
  MarkingParameters par;
  par.delta = 0.1;
  par.buffer_layers = 1;
  par.interface_h = interface_h;
  par.curvature_bound = 1e9;
  par.max_generation = max_generation;
  par.min_angle_degrees = 0;
  return par;
}

SurfaceFields fields_for(const DiscreteSurface& s, Real alpha, Real shift) {
  const Index n = s.mesh().n_p2_nodes();
  Points X = s.geometry().nodes();
  X.col(0).array() -= shift;
  return {phi0(X, alpha), VecX::Zero(n), VecX::Zero(3 * n), VecX::Zero(s.mesh().n_vertices()),
          discrete_mean_curvature(s), VecX::Zero(3 * n)};
}

Real max_band_size(const DiscreteSurface& s, const VecX& phi) {
  const std::vector<bool> in = interface_band(s.mesh(), phi, 0.1, 0);
  const std::vector<Real> h = element_sizes(s.mesh(), s.geometry().nodes());
  Real m = 0;
  for (Index t = 0; t < s.mesh().n_triangles(); ++t) {
    if (in[t]) m = std::max(m, h[t]);
  }
  return m;
}

// Level-1 sphere (h_T about 0.65), band to h_T <= 0.2 (three to four bisections): the refinement
// stops at the spacing, or at max_generation when that comes first.
TEST(SurfaceAdaptation, RefinesTheInterfaceToTheSpacingOrTheFinestGeneration) {
  DiscreteSurface s(make_icosphere(1), rule(), ShapeOperatorMethod::projected_normal);
  SurfaceFields f = fields_for(s, 10, 0);
  SurfaceAdaptation adaptation(s, band(0.2, 8));
  EXPECT_TRUE(adaptation.interface_outside_band(s, f.phi));
  const AdaptationReport r = adaptation.refine(s, f);
  EXPECT_GE(r.bisection_rounds, 3);
  EXPECT_EQ(r.triangles_before, 80);
  EXPECT_EQ(r.triangles_after, s.mesh().n_triangles());
  EXPECT_LE(max_band_size(s, f.phi), 0.2);
  EXPECT_FALSE(adaptation.interface_outside_band(s, f.phi));
  // Far from the interface nothing was refined: the mesh is far below a uniform level 3 (1280).
  EXPECT_LT(s.mesh().n_triangles(), 1280);

  DiscreteSurface capped(make_icosphere(1), rule(), ShapeOperatorMethod::projected_normal);
  SurfaceFields g = fields_for(capped, 10, 0);
  SurfaceAdaptation two(capped, band(0.2, 2));
  two.refine(capped, g);
  for (int generation : two.generations()) EXPECT_LE(generation, 2);
  EXPECT_TRUE(two.interface_outside_band(capped, g.phi) == false);
}

// The interface moves from x = 0 to x = 0.6: adapt() coarsens the old band back towards the base
// mesh, refines the new one, keeps phi's integral to round-off and makes H the curvature identity's
// on the new mesh.
TEST(SurfaceAdaptation, FollowsAMovedInterfaceKeepingPhiIntegral) {
  DiscreteSurface s(make_icosphere(1), rule(), ShapeOperatorMethod::projected_normal);
  SurfaceFields f = fields_for(s, 10, 0);
  SurfaceAdaptation adaptation(s, band(0.2, 6));
  adaptation.refine(s, f);
  const Index refined_at_0 = s.mesh().n_triangles();
  f = fields_for(s, 10, 0.6);
  const Real phi_integral = integral(s.geometry(), f.phi);
  const AdaptationReport r = adaptation.adapt(s, f);
  EXPECT_GT(r.coarsened, 0);
  EXPECT_GT(r.bisection_rounds, 0);
  // Coarsening restores the integral to round-off; a refinement changes it by the quadrature
  // error of degree 8 on the finer elements (Refinement.* in surface_modification_test.cpp):
  // measured 1.9e-10, 1.5e-11 of the area.
  EXPECT_NEAR(integral(s.geometry(), f.phi), phi_integral, 1e-10 * s.geometry().area());
  EXPECT_LE(max_band_size(s, f.phi), 0.2);
  // The band at x = 0.6 is a shorter circle than the equator's.
  EXPECT_LT(s.mesh().n_triangles(), refined_at_0);
  const VecX H = discrete_mean_curvature(s);
  EXPECT_EQ((f.H - H).lpNorm<Eigen::Infinity>(), 0.0);
  // An adaptation with nothing to do changes nothing.
  const std::uint64_t revision = s.topology_revision();
  const AdaptationReport again = adaptation.adapt(s, f);
  EXPECT_FALSE(again.changed()) << again.coarsened << " coarsened, " << again.bisection_rounds
                                << " rounds, " << again.triangles_before << " -> "
                                << again.triangles_after;
  EXPECT_EQ(s.topology_revision(), revision);
}

// history() -> from_history() mid-way through a refine/coarsen/swap sequence: every later change
// is bitwise the same as the original's.
TEST(SurfaceAdaptation, BisectionHistoryContinuesBitwise) {
  const SurfaceMeshData base = make_icosphere(1);
  NewestVertexBisection a(base.mesh, base.nodes);
  a.refine({0, 5, 17, 40});
  a.refine({1, 2, 3, 60, 61});
  a.coarsen({0, 1, 2, 3, 4, 5, 6, 7});
  a.swap_edges({}, base.nodes);
  NewestVertexBisection b = NewestVertexBisection::from_history(a.history(), "test history");
  EXPECT_EQ(a.history(), b.history());
  EXPECT_EQ(a.mesh().triangles(), b.mesh().triangles());
  const std::vector<Index> marks{3, 7, 11, 50};
  const MeshChange ca = a.refine(marks), cb = b.refine(marks);
  EXPECT_EQ(ca.mesh.triangles(), cb.mesh.triangles());
  for (std::size_t i = 0; i < ca.nodes.size(); ++i) {
    EXPECT_EQ(ca.nodes[i].old_node, cb.nodes[i].old_node);
    EXPECT_EQ(ca.nodes[i].old_triangle, cb.nodes[i].old_triangle);
    EXPECT_EQ(ca.nodes[i].xi, cb.nodes[i].xi);
  }
  std::vector<Index> all(a.mesh().n_triangles());
  for (Index t = 0; t < a.mesh().n_triangles(); ++t) all[t] = t;
  EXPECT_EQ(a.coarsen(all).mesh.triangles(), b.coarsen(all).mesh.triangles());
  EXPECT_EQ(a.mesh().triangles(), base.mesh.triangles());
}

TEST(SurfaceAdaptation, ACorruptHistoryIsRefusedByName) {
  const SurfaceMeshData base = make_icosphere(1);
  NewestVertexBisection a(base.mesh, base.nodes);
  a.refine({0});
  std::vector<std::int64_t> h = a.history();
  h.pop_back();
  EXPECT_THROW(
      {
        try {
          NewestVertexBisection::from_history(h, "checkpoint 'x.vckp' (bisection history)");
        } catch (const Error& e) {
          EXPECT_NE(std::string(e.what()).find("x.vckp"), std::string::npos) << e.what();
          throw;
        }
      },
      Error);
  h = a.history();
  h[6] = 1 << 30;  // a vertex of the first element
  EXPECT_THROW(NewestVertexBisection::from_history(h, "h"), Error);
}

// Gaussian curvature of the ellipsoid (a, b, c) at a point of it.
Real ellipsoid_K(const Vec3& x, const Vec3& axes) {
  const Real s = x.cwiseQuotient(axes.cwiseAbs2()).squaredNorm();
  const Real abc = axes.prod();
  return 1 / (abc * abc * s * s);
}

struct CurvatureErrors {
  Real p2_map = 0, projected_normal = 0;  ///< max |K_h - K| over the quadrature points, |x| < 0.1
};

CurvatureErrors band_curvature_errors(const DiscreteSurface& s, const Vec3& axes) {
  CurvatureErrors e;
  const SurfaceGeometry& g = s.geometry();
  for (Index t = 0; t < g.n_elements(); ++t) {
    for (Index q = 0; q < g.n_quadrature_points(); ++q) {
      const QuadraturePointGeometry& p = g.at(t, q);
      if (std::abs(p.x[0]) > 0.1) continue;
      const Real K = ellipsoid_K(p.x, axes);
      const Mat3& B = s.shape_operator().at(t, q);
      const Real K_B = 0.5 * (B.trace() * B.trace() - B.squaredNorm());
      e.p2_map = std::max(e.p2_map, std::abs(p.K - K));
      e.projected_normal = std::max(e.projected_normal, std::abs(K_B - K));
    }
  }
  return e;
}

// Why K_min is the P2 map's: refinement keeps the P2 surface, so the refined band keeps the base
// mesh's curvature error in the P2 map's K, but its normal still has the base mesh's kinks at the
// old edges, and the projected normal of the finer mesh resolves them as curvature: its error
// grows with every refinement. With the nodes placed on the ellipsoid both converge (order 2).
// Measured (level-2 ellipsoid (1.2, 1, 0.8), band |x| < 0.1, generations 2 / 4 / 6): P2-placed,
// P2 map 0.082 / 0.088 / 0.092, projected normal 0.067 / 0.152 / 0.384; on the ellipsoid,
// P2 map 0.050 / 0.013 / 0.0033, projected normal 0.010 / 0.0029 / 0.0007.
TEST(SurfaceAdaptation, RefinementKeepsTheP2MapsCurvatureAndTheProjectedNormalSeesTheKinks) {
  const Vec3 axes(1.2, 1.0, 0.8);
  CurvatureErrors previous_kept, previous_placed;
  for (int generation = 2; generation <= 6; generation += 2) {
    DiscreteSurface s(make_ellipsoid(2, axes[0], axes[1], axes[2]), rule(),
                      ShapeOperatorMethod::projected_normal);
    SurfaceFields f = fields_for(s, 20, 0);
    SurfaceAdaptation adaptation(s, band(1e-3, generation));
    adaptation.refine(s, f);
    const CurvatureErrors kept = band_curvature_errors(s, axes);
    s.set_nodes(place_on_surface(s.mesh(), s.geometry().nodes(),
                                 ellipsoid_retraction(axes[0], axes[1], axes[2])));
    const CurvatureErrors placed = band_curvature_errors(s, axes);
    std::printf("generation %d: kept P2 map %.3g projected %.3g; placed P2 map %.3g projected %.3g\n",
                generation, kept.p2_map, kept.projected_normal, placed.p2_map,
                placed.projected_normal);
    if (generation > 2) {
      EXPECT_NEAR(kept.p2_map, previous_kept.p2_map, 0.2 * previous_kept.p2_map);
      EXPECT_GT(kept.projected_normal, 1.5 * previous_kept.projected_normal);
      EXPECT_GT(std::log2(previous_placed.p2_map / placed.p2_map), 1.5);
      EXPECT_GT(std::log2(previous_placed.projected_normal / placed.projected_normal), 1.5);
    }
    previous_kept = kept;
    previous_placed = placed;
  }
}

}  // namespace
}  // namespace vesicle
