// Mesh modification of S_h (MODEL.md 8). Refinement changes nothing: area, volume, every energy,
// the curvature of the P2 map and every P2 and P1 field at every point are those of the old
// surface to round-off. Refining and coarsening back gives the original mesh, nodes and fields.
// Coarsening a moved surface and swapping an edge interpolate the old surface, with phi's integral
// restored exactly, and the swap's change of area and volume falls at the interpolation order.
#include "models/surface_modification.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "common/observed_order.hpp"
#include "fe/field_transfer.hpp"
#include "io/mesh_reader.hpp"
#include "linalg/make_linear_solver.hpp"
#include "mesh/edge_swap.hpp"
#include "mesh/ellipsoid.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/newest_vertex_bisection.hpp"
#include "mesh/torus.hpp"
#include "mesh_fixtures.hpp"
#include "models/cahn_hilliard_step.hpp"
#include "models/energies.hpp"
#include "models/initial_conditions.hpp"
#include "models/surface_flow_step.hpp"

namespace vesicle {
namespace {

// The steps' default rule, and the highest one: on the refined surfaces here its quadrature error
// is below round-off, so integrals are compared for the surface, not for the rule. (At degree 8
// the area and the energies change under refinement by the quadrature error, measured up to
// 1.8e-8 relative in E_GL on the level-1 Gmsh sphere, while the volume, a polynomial integrand of
// degree 4, stays at round-off.)
const QuadratureRule& rule() { return triangle_quadrature(8); }
const QuadratureRule& exact_rule() { return triangle_quadrature(max_triangle_quadrature_degree()); }

ModelParameters parameters() {
  ModelParameters par;
  par.eps = 0.2;
  par.k = {0.1, 0.02};
  return par;
}

// Smooth fields without symmetry on every P2 node (u, Y blocked), and P1 p at the vertices.
SurfaceFields smooth_fields(const DiscreteSurface& surface) {
  const Points& X = surface.geometry().nodes();
  const Index n = X.rows();
  SurfaceFields f;
  f.phi = phi0(X, 3.0);
  f.mu = VecX(n);
  f.u = VecX(3 * n);
  for (Index i = 0; i < n; ++i) {
    const Vec3 x = X.row(i).transpose();
    f.mu[i] = x[0] * x[1] + std::sin(x[2]);
    const Vec3 u(x[1] * x[2], x[0] * x[0] - 0.3, std::cos(2.0 * x[0] + x[2]));
    for (int c = 0; c < 3; ++c) f.u[c * n + i] = u[c];
  }
  f.Y = 0.01 * f.u;
  f.H = discrete_mean_curvature(surface);
  f.p = VecX(surface.mesh().n_vertices());
  for (Index v = 0; v < f.p.size(); ++v) f.p[v] = X(v, 1) * X(v, 1) - X(v, 2);
  return f;
}

// Everything MODEL.md 8 says a refinement keeps.
struct Invariants {
  Real area, volume, E_GL, E_H, E_K, phi_integral;
};

Invariants invariants(const DiscreteSurface& surface, const SurfaceFields& f) {
  const SurfaceGeometry& g = surface.geometry();
  const ModelParameters par = parameters();
  return {g.area(),
          g.volume(),
          ginzburg_landau_energy(g, f.phi, par),
          helfrich_energy(g, f.phi, f.H, par),
          kinetic_energy(g, f.u),
          integral(g, f.phi)};
}

// The triangles with a node in the interface band |phi| < 0.9.
std::vector<Index> interface_band(const TriangleMesh& mesh, const VecX& phi) {
  std::vector<Index> band;
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    for (Index i : mesh.p2_nodes(t)) {
      if (std::abs(phi[i]) < 0.9) {
        band.push_back(t);
        break;
      }
    }
  }
  return band;
}

// Point xi of a new triangle in the reference coordinates of the old triangle it lies in.
Vec2 in_old_triangle(const TriangleOrigin& origin, const Vec2& xi) {
  const auto& c = origin.corners;
  return c[0] + (c[1] - c[0]) * xi.x() + (c[2] - c[0]) * xi.y();
}

// Scalar P2 (or, order P1, vertex) field f at point xi of triangle t.
Real value_at(const TriangleMesh& mesh, LagrangeOrder order, const VecX& f, Index t, const Vec2& xi,
              Index offset = 0) {
  const Eigen::VectorXd N = lagrange_values(order, xi);
  const auto dofs = mesh.p2_nodes(t);
  Real sum = 0.0;
  for (int a = 0; a < N.size(); ++a) sum += N[a] * f[offset + dofs[a]];
  return sum;
}

struct NamedSurface {
  const char* name;
  SurfaceMeshData data;
};

std::vector<NamedSurface> test_surfaces() {
  return {{"sphere", make_icosphere(2)},
          {"ellipsoid", make_ellipsoid(2, 1.0, 0.8, 0.6)},
          {"torus", make_torus(1.0, 0.4, 24, 10)},
          {"Gmsh icosphere", read_mesh(testing::data_dir() + "/meshes/icosphere1_p2_v41.msh")}};
}

TEST(Refinement, ChangesNeitherTheSurfaceNorAnyField) {
  for (const auto& [name, data] : test_surfaces()) {
    SCOPED_TRACE(name);
    const DiscreteSurface original(data, exact_rule(), ShapeOperatorMethod::p2_map);
    const SurfaceFields original_fields = smooth_fields(original);
    const Invariants before = invariants(original, original_fields);

    DiscreteSurface surface(data, exact_rule(), ShapeOperatorMethod::p2_map);
    SurfaceFields fields = original_fields;
    NewestVertexBisection bisection(data.mesh, data.nodes);
    // Where each triangle lies in the original mesh, composed over the refinements.
    std::vector<TriangleOrigin> in_original(data.mesh.n_triangles());
    for (Index t = 0; t < data.mesh.n_triangles(); ++t) {
      in_original[t] = {t, {Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)}};
    }
    for (int round = 0; round < 3; ++round) {
      const MeshChange change = bisection.refine(interface_band(bisection.mesh(), fields.phi));
      ASSERT_TRUE(change.is_refinement());
      modify_surface(surface, fields, change);
      std::vector<TriangleOrigin> composed(change.triangles.size());
      for (std::size_t t = 0; t < composed.size(); ++t) {
        const TriangleOrigin& o = change.triangles[t];
        composed[t].old_triangle = in_original[o.old_triangle].old_triangle;
        for (int k = 0; k < 3; ++k) {
          composed[t].corners[k] = in_old_triangle(in_original[o.old_triangle], o.corners[k]);
        }
      }
      in_original = std::move(composed);
    }
    ASSERT_GT(surface.mesh().n_triangles(), data.mesh.n_triangles() * 3 / 2)
        << "the band must be refined, or the test shows nothing";

    const Invariants after = invariants(surface, fields);
    const Real tol = 1e-13;
    EXPECT_NEAR(after.area, before.area, tol * before.area);
    EXPECT_NEAR(after.volume, before.volume, tol * before.volume);
    EXPECT_NEAR(after.E_GL, before.E_GL, tol * before.E_GL);
    EXPECT_NEAR(after.E_H, before.E_H, tol * before.E_H);
    EXPECT_NEAR(after.E_K, before.E_K, tol * before.E_K);
    EXPECT_NEAR(after.phi_integral, before.phi_integral, tol * before.area);

    // Pointwise at every quadrature point of the refined surface.
    const TriangleMesh& mesh = surface.mesh();
    const TriangleMesh& old_mesh = original.mesh();
    const Index n = mesh.n_p2_nodes();
    const Index n_old = old_mesh.n_p2_nodes();
    Real geometry_error = 0.0;
    Real curvature_error = 0.0;
    Real field_error = 0.0;
    for (Index t = 0; t < mesh.n_triangles(); ++t) {
      for (Index q = 0; q < exact_rule().size(); ++q) {
        const Vec2 xi = exact_rule().points[q];
        const Index t0 = in_original[t].old_triangle;
        const Vec2 xi0 = in_old_triangle(in_original[t], xi);
        const QuadraturePointGeometry& g = surface.geometry().at(t, q);
        const QuadraturePointGeometry g0 = original.geometry().evaluate(t0, xi0);
        geometry_error = std::max({geometry_error, (g.x - g0.x).norm(), (g.nu - g0.nu).norm()});
        curvature_error = std::max(
            {curvature_error, std::abs(g.H - g0.H), std::abs(g.K - g0.K), (g.B - g0.B).norm()});
        for (const auto& [f, f0] : {std::pair{&fields.phi, &original_fields.phi},
                                    std::pair{&fields.mu, &original_fields.mu},
                                    std::pair{&fields.H, &original_fields.H}}) {
          field_error =
              std::max(field_error, std::abs(value_at(mesh, LagrangeOrder::P2, *f, t, xi) -
                                             value_at(old_mesh, LagrangeOrder::P2, *f0, t0, xi0)));
        }
        for (int c = 0; c < 3; ++c) {
          field_error = std::max(
              field_error, std::abs(value_at(mesh, LagrangeOrder::P2, fields.u, t, xi, c * n) -
                                    value_at(old_mesh, LagrangeOrder::P2, original_fields.u, t0,
                                             xi0, c * n_old)));
        }
        field_error =
            std::max(field_error,
                     std::abs(value_at(mesh, LagrangeOrder::P1, fields.p, t, xi) -
                              value_at(old_mesh, LagrangeOrder::P1, original_fields.p, t0, xi0)));
      }
    }
    EXPECT_LT(geometry_error, 1e-13);
    EXPECT_LT(curvature_error, 1e-11);
    EXPECT_LT(field_error, 1e-14);
  }
}

TEST(Refinement, ThenCoarseningGivesBackTheMeshNodesAndFields) {
  const SurfaceMeshData data = make_ellipsoid(2, 1.0, 0.8, 0.6);
  DiscreteSurface surface(data, exact_rule(), ShapeOperatorMethod::p2_map);
  const SurfaceFields original = smooth_fields(surface);
  const Real phi_integral = integral(surface.geometry(), original.phi);
  SurfaceFields fields = original;
  NewestVertexBisection bisection(data.mesh, data.nodes);
  for (int round = 0; round < 4; ++round) {
    modify_surface(surface, fields, bisection.refine(interface_band(bisection.mesh(), fields.phi)));
  }
  ASSERT_GT(surface.mesh().n_triangles(), 2 * data.mesh.n_triangles());
  for (int round = 0; round < 4; ++round) {
    std::vector<Index> all(surface.mesh().n_triangles());
    std::iota(all.begin(), all.end(), 0);
    modify_surface(surface, fields, bisection.coarsen(all));
  }
  EXPECT_EQ(surface.mesh().triangles(), data.mesh.triangles());
  EXPECT_TRUE(surface.geometry().nodes() == data.nodes);
  EXPECT_TRUE(fields.mu == original.mu);
  EXPECT_TRUE(fields.u == original.u);
  EXPECT_TRUE(fields.p == original.p);
  EXPECT_TRUE(fields.H == original.H);
  EXPECT_TRUE(fields.Y == original.Y);
  // phi only up to the constant that restores its integral: of round-off size with the exact rule
  // (at degree 8, of the size of the quadrature error of the integral on the refined mesh, 3e-14).
  EXPECT_LT((fields.phi - original.phi).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_NEAR(integral(surface.geometry(), fields.phi), phi_integral, 1e-12);
}

TEST(Coarsening, OfAMovedSurfaceRestoresTheIntegralOfPhi) {
  const SurfaceMeshData data = make_icosphere(2);
  DiscreteSurface surface(data, rule(), ShapeOperatorMethod::p2_map);
  SurfaceFields fields = smooth_fields(surface);
  NewestVertexBisection bisection(data.mesh, data.nodes);
  for (int round = 0; round < 3; ++round) {
    modify_surface(surface, fields, bisection.refine(interface_band(bisection.mesh(), fields.phi)));
  }
  // Move the refined surface: its children no longer lie on their parents' quadratics.
  const Points& X = surface.geometry().nodes();
  Points Y(X.rows(), 3);
  for (Index i = 0; i < X.rows(); ++i) {
    Y.row(i) =
        0.02 *
        Vec3(std::sin(7.0 * X(i, 1)), X(i, 0) * X(i, 2), std::cos(5.0 * X(i, 0))).transpose();
  }
  surface.move_nodes(Y);
  const Real phi_integral = integral(surface.geometry(), fields.phi);
  std::vector<Index> all(surface.mesh().n_triangles());
  std::iota(all.begin(), all.end(), 0);
  const MeshChange change = bisection.coarsen(all);
  const VecX interpolated = transfer_p2(change, surface.mesh(), fields.phi);
  modify_surface(surface, fields, change);
  const Real interpolated_error =
      std::abs(integral(surface.geometry(), interpolated) - phi_integral);
  const Real restored_error = std::abs(integral(surface.geometry(), fields.phi) - phi_integral);
  EXPECT_GT(interpolated_error, 1e-7) << "interpolation alone changes the integral";
  EXPECT_LT(restored_error, 1e-14);
}

// The edge of `mesh` whose midpoint direction is closest to `direction`, among swappable ones.
Index swappable_edge_towards(const SurfaceMeshData& data, const Vec3& direction) {
  const std::vector<SwapQuality> quality = edge_swap_qualities(data.mesh, data.nodes);
  Index best = -1;
  Real best_cos = -2.0;
  for (Index e = 0; e < data.mesh.n_edges(); ++e) {
    const Vec3 m = data.nodes.row(data.mesh.n_vertices() + e).transpose();
    if (quality[e].swappable && m.normalized().dot(direction) > best_cos) {
      best = e;
      best_cos = m.normalized().dot(direction);
    }
  }
  return best;
}

// The change of area and volume is the interpolation error of the old surface at the new edge node
// (O(h^3) pointwise) over the pair (O(h^2)): order 5 at least. Measured on an edge near one fixed
// direction of icosphere levels 2 to 5, 5.93, 6.92 and 5.11 (area and volume alike).
TEST(EdgeSwap, ChangesAreaAndVolumeAtTheInterpolationOrder) {
  const Vec3 direction = Vec3(0.3, 0.5, 0.8).normalized();
  std::vector<Real> h, area_change, volume_change;
  for (int level = 2; level <= 5; ++level) {
    const SurfaceMeshData data = make_icosphere(level);
    const SurfaceGeometry before(data.mesh, data.nodes, rule(), GeometryCache::none);
    const MeshChange change =
        swap_edges(data.mesh, data.nodes, {swappable_edge_towards(data, direction)});
    const SurfaceGeometry after(change.mesh, transfer_nodes(change, data.mesh, data.nodes), rule(),
                                GeometryCache::none);
    h.push_back(std::ldexp(1.0, -level));
    area_change.push_back(std::abs(after.area() - before.area()));
    volume_change.push_back(std::abs(after.volume() - before.volume()));
  }
  const std::vector<Real> area_orders = observed_orders(h, area_change);
  const std::vector<Real> volume_orders = observed_orders(h, volume_change);
  for (std::size_t i = 0; i < area_orders.size(); ++i) {
    EXPECT_GT(area_orders[i], 4.8) << "levels " << i + 2 << ", " << i + 3;
    EXPECT_GT(volume_orders[i], 4.8) << "levels " << i + 2 << ", " << i + 3;
  }
  EXPECT_GT(observed_orders({h.front(), h.back()}, {area_change.front(), area_change.back()})[0],
            5.5);
  EXPECT_LT(area_change.front(), 1e-5) << "the node lies on the old surface";
}

TEST(EdgeSwap, KeepsTheIntegralOfPhi) {
  const SurfaceMeshData data = make_icosphere(3);
  DiscreteSurface surface(data, rule(), ShapeOperatorMethod::p2_map);
  SurfaceFields fields;
  fields.phi = phi0(data.nodes, 3.0).array() + 0.3;
  const Real phi_integral = integral(surface.geometry(), fields.phi);
  const std::vector<SwapQuality> quality = edge_swap_qualities(data.mesh, data.nodes);
  // Every swappable edge of a set that shares no triangle: a change of many pairs at once.
  std::vector<bool> used(data.mesh.n_triangles(), false);
  std::vector<Index> edges;
  for (Index e = 0; e < data.mesh.n_edges(); ++e) {
    const auto& pair = data.mesh.edge_triangles(e);
    if (quality[e].swappable && !used[pair[0]] && !used[pair[1]]) {
      edges.push_back(e);
      used[pair[0]] = used[pair[1]] = true;
    }
  }
  ASSERT_GT(edges.size(), 100u);
  const MeshChange change = swap_edges(data.mesh, data.nodes, edges);
  const VecX interpolated = transfer_p2(change, data.mesh, fields.phi);
  modify_surface(surface, fields, change);
  EXPECT_GT(std::abs(integral(surface.geometry(), interpolated) - phi_integral), 1e-9);
  EXPECT_NEAR(integral(surface.geometry(), fields.phi), phi_integral,
              1e-14 * surface.geometry().area());
}

// The coupled step of MODEL.md 3.4 by hand (what time/Simulation does, without its diagnostics):
// Cahn-Hilliard, then flow and surface update on S^{n-1}, then the move. Returns E^n.
struct CoupledRun {
  CoupledRun(const SurfaceMeshData& data, const ModelParameters& par)
      : par(par),
        surface(data, rule(), par.shape_operator),
        ch(surface, par, make_linear_solver("umfpack")),
        flow(surface, par,
             make_linear_solver("umfpack", SurfaceFlowStep::eliminable_constraints(par))) {
    const Index n = surface.mesh().n_p2_nodes();
    fields.phi = phi0(data.nodes, 1.0 / (std::sqrt(2.0) * par.eps));
    fields.mu = VecX::Zero(n);
    fields.u = VecX::Zero(3 * n);
    fields.p = VecX::Zero(surface.mesh().n_vertices());
    fields.H = discrete_mean_curvature(surface);
    fields.Y = VecX::Zero(3 * n);
  }
  Real energy() const { return total_energy(surface.geometry(), fields, par); }
  // The energy by the exact rule, free of the quadrature error that refinement changes.
  Real exact_energy() const {
    const SurfaceGeometry exact(surface.mesh(), surface.geometry().nodes(), exact_rule(),
                                GeometryCache::none);
    return total_energy(exact, fields, par);
  }
  Real step(Real tau) {
    const VecX w = fields.u - fields.Y / tau;
    const CahnHilliardResult c = ch.solve(fields.phi, fields.H, w, tau);
    const FlowStepResult f = flow.solve({&c.phi, &c.mu, &fields.u, &w, tau});
    surface.move_nodes(to_points(f.Y));
    fields = {c.phi, c.mu, f.u, f.p, f.H, f.Y};
    return energy();
  }
  ModelParameters par;
  DiscreteSurface surface;
  CahnHilliardStep ch;
  SurfaceFlowStep flow;
  SurfaceFields fields;
};

// A run refined twice around the interface of phi0 after its first step: the refinement leaves
// the energy as it was (by the exact rule; by the steps' degree-8 rule up to its quadrature error),
// the steps (their layouts, patterns and factorizations rebuilt from the topology revision) go on
// on the finer mesh, the energy keeps decreasing, and it stays near the energy of the same run
// without refinement. Measured (level 2, eps 0.2, tau 0.01): E 7.71434 after step 1; after step
// 3, 7.71288 uniform and 7.70872 adapted (the energy drops faster on the finer interface).
TEST(AdaptedSteps, RefinementKeepsTheEnergyAndTheNextStepsRun) {
  const ModelParameters par = parameters();
  const SurfaceMeshData data = make_icosphere(2);
  const Real tau = 1e-2;
  CoupledRun uniform(data, par);
  CoupledRun adapted(data, par);
  std::vector<Real> E_uniform{uniform.energy(), uniform.step(tau)};
  std::vector<Real> E_adapted{adapted.energy(), adapted.step(tau)};
  ASSERT_EQ(E_adapted[1], E_uniform[1]);
  const Real E_exact = adapted.exact_energy();

  NewestVertexBisection bisection(adapted.surface.mesh(), adapted.surface.geometry().nodes());
  for (int round = 0; round < 2; ++round) {
    modify_surface(adapted.surface, adapted.fields,
                   bisection.refine(interface_band(bisection.mesh(), adapted.fields.phi)));
  }
  ASSERT_GT(adapted.surface.mesh().n_triangles(), 2 * data.mesh.n_triangles());
  EXPECT_NEAR(adapted.exact_energy(), E_exact, 1e-13 * E_exact);
  EXPECT_NEAR(adapted.energy(), E_adapted[1], 1e-9 * E_adapted[1])
      << "the degree-8 quadrature error";
  for (int n = 2; n <= 3; ++n) {
    E_uniform.push_back(uniform.step(tau));
    E_adapted.push_back(adapted.step(tau));
  }
  for (std::size_t n = 0; n < E_adapted.size(); ++n) {
    std::printf("step %zu: E uniform %.10f adapted %.10f\n", n, E_uniform[n], E_adapted[n]);
  }
  for (std::size_t n = 2; n < E_adapted.size(); ++n) {
    EXPECT_LT(E_adapted[n], E_adapted[n - 1]) << "step " << n;
    EXPECT_NEAR(E_adapted[n], E_uniform[n], 1e-2 * E_uniform[n]) << "step " << n;
  }
}

}  // namespace
}  // namespace vesicle
