// The volume constraint of the flow step (volume_constraint): one more border column, the
// multiplier lambda an osmotic pressure with the force lambda nu. One step holds the volume of
// the moved surface to round-off, and on a sphere the multiplier's force is the constant mode
// of the pressure term p H nu, which is why a simulation refuses to start from one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/observed_order.hpp"
#include "geometry/enclosed_volume.hpp"
#include "mesh/ellipsoid.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/mesh_quality.hpp"
#include "models/material_functions.hpp"
#include "models/rigid_motion.hpp"
#include "models/surface_flow_step.hpp"
#include "flow_solver.hpp"

namespace vesicle {
namespace {

// A prolate spheroid of reduced volume 0.9 with a phase interface off its waist: the GL and
// Helfrich forces move it normally from rest.
struct Prolate {
  explicit Prolate(const ModelParameters& par)
      : data(spheroid(2)), surface(data, triangle_quadrature(8), par.shape_operator),
        n(data.mesh.n_p2_nodes()), phi(n), mu(n) {
    for (Index i = 0; i < n; ++i) {
      phi[i] = std::tanh((data.nodes(i, 0) + 0.3) / (std::sqrt(2.0) * par.eps));
      mu[i] = par.s_tilde() * double_well_derivative(phi[i]) / par.eps;
    }
  }
  static SurfaceMeshData spheroid(int level) {
    const Vec3 axes = spheroid_semi_axes(0.9, SpheroidShape::prolate);
    return make_ellipsoid(level, axes[0], axes[1], axes[2]);
  }
  SurfaceMeshData data;
  DiscreteSurface surface;
  Index n;
  VecX phi, mu;
};

ModelParameters parameters(bool conserve_momentum, bool volume_constraint) {
  ModelParameters par;
  par.eps = 0.2;
  par.m = 0.01;
  par.Re = 1.0;
  par.k = {0.1, 0.1};
  par.conserve_momentum = conserve_momentum;
  par.volume_constraint = volume_constraint;
  return par;
}

// One step of tau = 0.01 from rest with the target 1e-4 above the current volume (a drift to
// take out): V(X + Y^n) = V^0 to round-off, with or without the momentum constraints beside
// it, while the linearized constraint int Y^n . nu = V^0 - V^{n-1} alone is off by the O(|Y|^2)
// remainder (what enforce_volume corrects).
TEST(VolumeConstraint, OneStepHoldsTheVolumeOfTheMovedSurface) {
  for (const bool conserve : {false, true}) {
    const ModelParameters par = parameters(conserve, true);
    Prolate s(par);
    const SurfaceGeometry& geometry = s.surface.geometry();
    const Real V = geometry.volume(), V0 = V * (1 + 1e-4), tau = 0.01;
    const VecX zero = VecX::Zero(3 * s.n);
    SurfaceFlowStep step(s.surface, par, testing::flow_solver(par));
    const FlowStepResult r = step.solve({&s.phi, &s.mu, &zero, &zero, tau, {}, nullptr, V0});
    const Real error = std::abs(volume_after(geometry, r.Y) - V0) / V0;
    const Real linearization =
        std::abs(volume_variation(geometry).dot(r.Y) - (V0 - V)) / V0;
    std::printf("conserve_momentum %d: |V^n - V^0| / V^0 = %.2e, remainder of the linearization "
                "%.2e, lambda %.4f, max |Y| %.3e\n",
                conserve, error, linearization, r.osmotic_pressure, r.Y.cwiseAbs().maxCoeff());
    EXPECT_LT(error, 1e-12);
    EXPECT_GT(linearization, 1e-9);
    // The kinematic rows carry the constraint from u to Y: int Y . nu = tau int u . nu.
    EXPECT_NEAR(volume_variation(geometry).dot(r.Y), tau * volume_variation(geometry).dot(r.u),
                1e-12 * V);
    EXPECT_NEAR(r.osmotic_power, r.osmotic_pressure * volume_variation(geometry).dot(r.u),
                1e-14 * std::abs(r.osmotic_power));
    if (conserve) {
      const Momenta m = momenta(geometry, r.u);
      EXPECT_LT(m.linear.norm() + m.angular.norm(), 1e-12);
    }
  }
}

// lambda nu is an outward pressure for lambda > 0: asking for more volume raises lambda, and
// the step without the constraint changes the volume by more than the round-off.
TEST(VolumeConstraint, TheMultiplierIsAnOutwardPressure) {
  const ModelParameters par = parameters(true, true);
  Prolate s(par);
  const SurfaceGeometry& geometry = s.surface.geometry();
  const Real V = geometry.volume(), tau = 0.01;
  const VecX zero = VecX::Zero(3 * s.n);
  SurfaceFlowStep step(s.surface, par, testing::flow_solver(par));
  const Real kept =
      step.solve({&s.phi, &s.mu, &zero, &zero, tau, {}, nullptr, V}).osmotic_pressure;
  const Real inflated = step.solve({&s.phi, &s.mu, &zero, &zero, tau, {}, nullptr, V * (1 + 1e-3)})
                            .osmotic_pressure;
  const ModelParameters free = parameters(true, false);
  SurfaceFlowStep unconstrained(s.surface, free, testing::flow_solver(free));
  const FlowStepResult r = unconstrained.solve({&s.phi, &s.mu, &zero, &zero, tau});
  const Real drift = std::abs(volume_after(geometry, r.Y) - V) / V;
  std::printf("lambda %.4f (volume kept), %.4f (volume + 1e-3); without: |V^n - V| / V = %.2e, "
              "lambda %g\n",
              kept, inflated, drift, r.osmotic_pressure);
  EXPECT_GT(inflated, kept);
  EXPECT_GT(drift, 1e-8);
  EXPECT_EQ(r.osmotic_pressure, 0.0);
}

// The volume row's column on the u rows, c_v = int v . nu, against the constant pressure mode
// of the momentum rows, -(1, div_P v) = -(int div_S(P v) - int H v . nu): on the unit sphere
// (H = -2) the latter is -2 c_v up to the discretization, so the multiplier lambda and the
// constant pressure are one unknown (the bordered system is singular in the limit) and a
// simulation refuses volume_constraint on a sphere; on the prolate spheroid they differ by O(1).
Real distance_from_constant_pressure_mode(const SurfaceMeshData& data) {
  const ModelParameters par = parameters(false, false);
  DiscreteSurface surface(data, triangle_quadrature(8), par.shape_operator);
  const Index n = data.mesh.n_p2_nodes();
  const VecX phi = VecX::Ones(n), mu = VecX::Zero(n), zero = VecX::Zero(3 * n);
  SurfaceFlowStep step(surface, par, testing::flow_solver(par));
  step.solve({&phi, &mu, &zero, &zero, 0.01});
  const BlockLayout& layout = step.layout();
  const SparseMatrix block = step.matrix().block(layout.offset(0), layout.offset(1),
                                                 layout.field_size(0), layout.field_size(1));
  const VecX pressure_mode = block * VecX::Ones(layout.field_size(1));
  const VecX c = volume_variation(surface.geometry());
  // Distance of the pressure mode from the line of c, relative.
  const VecX rest = pressure_mode - (c.dot(pressure_mode) / c.squaredNorm()) * c;
  return rest.norm() / pressure_mode.norm();
}

TEST(VolumeConstraint, OnTheSphereTheMultiplierIsTheConstantPressureMode) {
  std::vector<Real> h, distance;
  for (int level = 1; level <= 3; ++level) {
    const SurfaceMeshData sphere = make_icosphere(level);
    h.push_back(mesh_quality(sphere.mesh, sphere.nodes).max_edge_length);
    distance.push_back(distance_from_constant_pressure_mode(sphere));
  }
  const Real prolate = distance_from_constant_pressure_mode(Prolate::spheroid(3));
  const Real order = observed_orders(h, distance).back();
  std::printf("sphere: distance of the pressure mode from c %.3e %.3e %.3e (order %.2f); "
              "prolate v = 0.9: %.3e\n",
              distance[0], distance[1], distance[2], order, prolate);
  EXPECT_LT(distance.back(), 1e-2);
  EXPECT_GT(order, 1.5);
  EXPECT_GT(prolate, 100 * distance.back());
}

}  // namespace
}  // namespace vesicle
