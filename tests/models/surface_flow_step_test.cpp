// The flow step (MODEL.md 3.3) and its stationary reduction against the exact solutions and
// invariants of MODEL.md 7.
#include "models/surface_flow_step.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/observed_order.hpp"
#include "linalg/make_linear_solver.hpp"
#include "geometry/exact_surfaces.hpp"
#include "mesh/ellipsoid.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/mesh_quality.hpp"
#include "models/material_functions.hpp"
#include "flow_solver.hpp"

namespace vesicle {
namespace {

struct Sphere {
  explicit Sphere(int level, int quadrature_degree = 8)
      : data(make_icosphere(level)),
        surface(data, triangle_quadrature(quadrature_degree),
                ModelParameters{}.shape_operator),
        geometry(surface.geometry()) {}
  SurfaceMeshData data;  ///< the initial nodes
  DiscreteSurface surface;
  const SurfaceGeometry& geometry;
  Index n2() const { return data.mesh.n_p2_nodes(); }
};

Real mesh_size(const SurfaceMeshData& d) { return mesh_quality(d.mesh, d.nodes).max_edge_length; }

// L2 norm of u.nu_h over the surface, and of |u|.
std::pair<Real, Real> normal_and_total(const SurfaceGeometry& geometry, const VecX& u) {
  const Index n = geometry.mesh().n_p2_nodes();
  Real normal = 0, total = 0;
  for (Index t = 0; t < geometry.n_elements(); ++t) {
    const auto dofs = geometry.mesh().p2_nodes(t);
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const auto& g = geometry.at(t, q);
      Vec3 uq = Vec3::Zero();
      for (int a = 0; a < 6; ++a) uq += geometry.tables().p2_values[q][a] * node_vector(u, n, dofs[a]);
      normal += g.JxW * std::pow(uq.dot(g.nu), 2);
      total += g.JxW * uq.squaredNorm();
    }
  }
  return {std::sqrt(normal), std::sqrt(total)};
}

// A sphere with constant phi and H0 = 0 is an equilibrium: the Helfrich force vanishes
// (beta = |B|^2 - H^2/2 = 0, grad H = 0) and the GL normal force s~ W(phi)/eps H nu is carried by
// the constant pressure p = s~ W(phi)/eps. One step from rest: the pressure matches and the
// velocity is only the discretization error of the force balance, shrinking under refinement.
TEST(SurfaceFlowStep, SphereWithConstantPhaseIsAnEquilibrium) {
  std::vector<Real> h, velocity;
  for (int level = 2; level <= 3; ++level) {
    Sphere s(level);
    relax_mesh(s.surface, 1e-5 * mesh_size(s.data), 20);
    ModelParameters par;
    par.Re = 1.0;
    par.k = {0.1, 0.1};
    const Real c = 0.5;
    const VecX phi = VecX::Constant(s.n2(), c);
    const VecX mu = VecX::Constant(s.n2(), par.s_tilde() * double_well_derivative(c) / par.eps);
    const VecX zero = VecX::Zero(3 * s.n2());
    SurfaceFlowStep step(s.surface, par, testing::flow_solver(par));
    const FlowStepResult r = step.solve({&phi, &mu, &zero, &zero, 1e-3});
    const Real p_exact = par.s_tilde() * double_well(c) / par.eps;
    const auto [normal, total] = normal_and_total(s.geometry, r.u);
    std::printf("level %d: p mean %.6f exact %.6f, ||u|| %.3e, ||u.nu|| %.3e\n", level, r.p.mean(),
                p_exact, total, normal);
    EXPECT_NEAR(r.p.mean(), p_exact, 2e-3 * p_exact);
    EXPECT_LT((r.p.array() - p_exact).abs().maxCoeff(), 2e-2 * p_exact);
    h.push_back(mesh_size(s.data));
    velocity.push_back(total);
  }
  // Measured 1.08e-2 -> 4.3e-3 (order 1.3; 2.8 from level 3 to 4): assert the decrease.
  EXPECT_GT(observed_orders(h, velocity).back(), 1.0);
}

// The stationary sphere keeps a rigid rotation u = omega e_z x x (gamma = 0) with pressure
// p = -omega^2 z^2 / 2 + c, and with friction it decays by 1/(1 + gamma tau) per step.
class RigidRotation : public ::testing::TestWithParam<Real> {};

TEST_P(RigidRotation, IsKeptOnTheStationarySphere) {
  const Real gamma = GetParam();
  Sphere s(3);
  ModelParameters par;
  par.model = ReducedModel::stationary_one_phase;
  par.Re = 1.0;
  par.gamma = gamma;
  const Real omega = 1.0, tau = 0.01;
  const Index n = s.n2();
  VecX u(3 * n);
  for (Index i = 0; i < n; ++i) {
    const Vec3 x = s.data.nodes.row(i).transpose();
    const Vec3 v = omega * Vec3::UnitZ().cross(x);
    for (int c = 0; c < 3; ++c) u[c * n + i] = v[c];
  }
  const VecX u0 = u;
  const VecX phi = VecX::Zero(n), mu = VecX::Zero(n);
  SurfaceFlowStep step(s.surface, par, testing::flow_solver(par));
  FlowStepResult r;
  const int steps = 10;
  for (int k = 0; k < steps; ++k) {
    r = step.solve({&phi, &mu, &u, &u, tau});
    u = r.u;
  }
  const Real decay = std::pow(1.0 + gamma * tau, -steps);
  const Real error = (u - decay * u0).norm() / (decay * u0.norm());
  // Pressure against the centripetal balance -omega^2 z^2/2 + omega^2/6 (zero mean), scaled by
  // the last step's advection (grad u^n) w with u^n = d^steps u0, w = d^(steps-1) u0, d = 1/(1+gamma tau).
  const Real scale = std::pow(1.0 + gamma * tau, -(2 * steps - 1));
  Real p_error = 0;
  for (Index v = 0; v < s.data.mesh.n_vertices(); ++v) {
    const Real z = s.data.nodes(v, 2);
    p_error = std::max(p_error,
                       std::abs(r.p[v] - scale * omega * omega * (-z * z / 2 + 1.0 / 6.0)));
  }
  const auto [normal, total] = normal_and_total(s.geometry, u);
  std::printf("gamma %.2f: relative velocity error %.3e, max pressure error %.3e, |u.nu| %.2e\n",
              gamma, error, p_error, normal);
  EXPECT_LT(error, 5e-3);
  EXPECT_LT(p_error, 2e-2);
  EXPECT_LT(normal, 1e-3 * total);
}

INSTANTIATE_TEST_SUITE_P(Friction, RigidRotation, ::testing::Values(0.0, 2.0));

// The weak curvature identity alone (MODEL.md 3.3, 7): H from (H nu, Z) + (grad Y, grad Z) =
// -(grad X, grad Z), (Y.nu, s) = 0 on a fixed surface converges to the exact mean curvature.
class CurvatureIdentity : public ::testing::TestWithParam<Vec3> {};

TEST_P(CurvatureIdentity, ConvergesToTheExactMeanCurvature) {
  const Vec3 axes = GetParam();
  const ExactEllipsoid exact(axes[0], axes[1], axes[2]);
  std::vector<Real> h, error;
  for (int level = 1; level <= 4; ++level) {
    const SurfaceMeshData data = make_ellipsoid(level, axes[0], axes[1], axes[2]);
    const DiscreteSurface surface(data, triangle_quadrature(8), ShapeOperatorMethod::p2_map);
    const SurfaceGeometry& geometry = surface.geometry();
    const VecX H = discrete_mean_curvature(surface);
    Real e2 = 0;
    for (Index t = 0; t < geometry.n_elements(); ++t) {
      const auto dofs = data.mesh.p2_nodes(t);
      for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
        Real Hq = 0;
        for (int a = 0; a < 6; ++a) Hq += geometry.tables().p2_values[q][a] * H[dofs[a]];
        e2 += geometry.at(t, q).JxW * std::pow(Hq - exact.lift(geometry.at(t, q).x).H, 2);
      }
    }
    h.push_back(mesh_size(data));
    error.push_back(std::sqrt(e2));
    std::printf("axes (%g, %g, %g) level %d h %.4e ||H_h - H|| %.4e\n", axes[0], axes[1], axes[2],
                level, h.back(), error.back());
  }
  const Real order = observed_orders(h, error).back();
  std::printf("observed order %.2f\n", order);
  EXPECT_GT(order, 1.8);
}

INSTANTIATE_TEST_SUITE_P(SphereAndEllipsoid, CurvatureIdentity,
                         ::testing::Values(Vec3(1, 1, 1), Vec3(1.2, 1.0, 0.8)));

}  // namespace
}  // namespace vesicle
