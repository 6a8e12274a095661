// The Cahn-Hilliard step (MODEL.md 3.2) on a fixed unit sphere: exact invariants of the scheme
// (mass, fixed points, the bending source of mu), its energy decay, its time order and the
// advection term.
#include "models/cahn_hilliard_step.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <numbers>
#include <vector>

#include "common/observed_order.hpp"
#include "common/error.hpp"
#include "fe/quadrature.hpp"
#include "linalg/make_linear_solver.hpp"
#include "mesh/icosphere.hpp"
#include "models/energies.hpp"
#include "models/material_functions.hpp"

namespace vesicle {
namespace {

/// A fixed P2 unit sphere with everything a step needs. Not copyable (the steps point to the
/// surface).
struct Sphere {
  explicit Sphere(int level, int degree = 8)
      : data(make_icosphere(level)),
        surface(data, triangle_quadrature(degree), ShapeOperatorMethod::p2_map),
        geometry(surface.geometry()) {}
  Sphere(const Sphere&) = delete;
  Sphere& operator=(const Sphere&) = delete;

  Index n() const { return data.mesh.n_p2_nodes(); }
  VecX nodal(const std::function<Real(const Vec3&)>& f) const {
    VecX v(n());
    for (Index i = 0; i < n(); ++i) v[i] = f(data.nodes.row(i).transpose());
    return v;
  }

  SurfaceMeshData data;  ///< the initial nodes (the surface never moves here)
  DiscreteSurface surface;
  const SurfaceGeometry& geometry;
};

ModelParameters ch_parameters(Real eps, Real m) {
  ModelParameters p;
  p.eps = eps;
  p.m = m;
  p.k = {0.1, 0.1};
  p.H0 = {0.0, 0.0};
  return p;
}

CahnHilliardStep make_step(const Sphere& s, const ModelParameters& p) {
  return CahnHilliardStep(s.surface, p, make_linear_solver("umfpack"));
}

// phi0-like but shifted off the great circle, so its integral is not 0 by symmetry
// (MODEL.md 7) and its profile tanh(10 x) is sharper than the equilibrium tanh(x/(sqrt2 eps)).
Real shifted_tanh(const Vec3& x) { return std::tanh(10.0 * (x[0] - 0.3)); }

// n steps of size tau from phi, w = 0, H_old = -2 (the sphere).
VecX run(CahnHilliardStep& step, const Sphere& s, VecX phi, int n, Real tau,
         const VecX& w = VecX()) {
  const VecX H = VecX::Constant(s.n(), -2.0);
  for (int i = 0; i < n; ++i) phi = step.solve(phi, H, w, tau).phi;
  return phi;
}

// int phi x over the surface (the first moment), from the P2 field at the quadrature points.
Vec3 first_moment(const Sphere& s, const VecX& phi) {
  Vec3 m = Vec3::Zero();
  for (Index t = 0; t < s.geometry.n_elements(); ++t) {
    const auto dofs = s.data.mesh.p2_nodes(t);
    for (Index q = 0; q < s.geometry.n_quadrature_points(); ++q) {
      const QuadraturePointGeometry& g = s.geometry.at(t, q);
      Real value = 0;
      for (int a = 0; a < 6; ++a) value += s.geometry.tables().p2_values[q][a] * phi[dofs[a]];
      m += g.JxW * value * g.x;
    }
  }
  return m;
}

// psi = 1 in the first row: (phi^n, 1) = (phi^{n-1}, 1) exactly when w = 0. The tolerance 1e-10
// (relative) only allows for the direct solver's round-off accumulated over 20 steps.
TEST(CahnHilliardStep, IntegralOfPhiConservedWithoutFlow) {
  const Sphere s(3);
  CahnHilliardStep step = make_step(s, ch_parameters(0.1, 0.1));
  const VecX phi_start = s.nodal(shifted_tanh);
  const Real mass0 = integral(s.geometry, phi_start);
  VecX phi = phi_start;
  const VecX H = VecX::Constant(s.n(), -2.0);
  for (int n = 1; n <= 20; ++n) {
    const CahnHilliardResult r = step.solve(phi, H, VecX(), 1e-3);
    EXPECT_LT(r.relative_residual, 1e-12);
    if (n == 1) {
      std::printf("level 3 step: %d unknowns, assembly %.3f s, solve %.3f s\n",
                  static_cast<int>(2 * s.n()), r.assembly_seconds, r.solve_seconds);
    }
    phi = r.phi;
    EXPECT_NEAR(integral(s.geometry, phi), mass0, 1e-10 * std::abs(mass0)) << "step " << n;
  }
  // Not trivially conserved: the field itself changed by O(1) somewhere.
  EXPECT_GT((phi - phi_start).lpNorm<Eigen::Infinity>(), 1e-2);
  std::printf("int phi = %.15e, max |phi_20 - phi_0| = %.3e\n", mass0,
              (phi - phi_start).lpNorm<Eigen::Infinity>());
}

// With w = 0 and constant k, H0 the bending terms vanish and the scheme is a gradient flow of
// E_GL. Testing with (mu^n, d) and (d, mu^n), d = phi^n - phi^{n-1}, gives
//   E^n - E^{n-1} = -tau m ||grad mu^n||^2 - s~ eps/2 ||grad d||^2
//                   + (s~/eps) int( -W''(phi^{n-1}) d^2/2 + phi^{n-1} d^3 + d^4/4 ),
// whose last (Taylor remainder) term can be positive. Bounding (s~/2eps)||d||^2 by the two
// dissipation terms (||d||^2 <= ||d||_{-1} ||grad d||, ||d||_{-1} = tau m ||grad mu||) gives
// stability for tau <= 8 eps^3 / (s~ m) = 0.075 at eps = 0.1, m = 0.1; tau = 1e-3 is far inside,
// so the energy must decrease at every step (no tolerance: strict decrease).
TEST(CahnHilliardStep, GinzburgLandauEnergyDecreasesEveryStep) {
  const Sphere s(3);
  const ModelParameters p = ch_parameters(0.1, 0.1);
  ASSERT_LT(1e-3, 8.0 * std::pow(p.eps, 3) / (p.s_tilde() * p.m));
  CahnHilliardStep step = make_step(s, p);
  VecX phi = s.nodal(shifted_tanh);
  const VecX H = VecX::Zero(s.n());
  Real E = ginzburg_landau_energy(s.geometry, phi, p);
  const Real E0 = E;
  Real smallest_decrease = 1e300;
  for (int n = 1; n <= 50; ++n) {
    const CahnHilliardResult r = step.solve(phi, H, VecX(), 1e-3);
    phi = r.phi;
    const Real E_new = ginzburg_landau_energy(s.geometry, phi, p);
    EXPECT_LT(E_new, E) << "step " << n;
    // The dissipation tau m ||grad mu||^2 is the leading part of the decrease.
    const Real dissipation = 1e-3 * p.m * std::pow(l2_norm_gradient(s.geometry, r.mu), 2);
    if (n == 1 || n == 50) {
      std::printf("step %2d: E_GL %.8f, decrease %.3e, tau m |grad mu|^2 %.3e\n", n, E_new,
                  E - E_new, dissipation);
    }
    smallest_decrease = std::min(smallest_decrease, E - E_new);
    E = E_new;
  }
  std::printf("E_GL: %.8f -> %.8f over 50 steps, smallest decrease per step %.3e\n", E0, E,
              smallest_decrease);
  EXPECT_LT(E, E0);
}

// phi = c constant: grad phi = 0, and mu = s~ W'(c)/eps solves the second row exactly
// ((s~/eps)(-2c^3 + (3c^2 - 1)c) = (s~/eps)(c^3 - c)); the first row then gives phi^n = c.
// A nonzero tangential w must not matter (w . grad c = 0). Tolerance 1e-10 on |mu| ~ 20:
// solver round-off.
TEST(CahnHilliardStep, ConstantPhaseIsFixedPoint) {
  const Sphere s(2);
  const ModelParameters p = ch_parameters(0.02, 1e-3);
  CahnHilliardStep step = make_step(s, p);
  const Real c = 0.4;
  const Index n = s.n();
  VecX w(3 * n);
  for (Index i = 0; i < n; ++i) {
    const Vec3 x = s.data.nodes.row(i).transpose();
    const Vec3 v = Vec3::UnitZ().cross(x);
    for (int k = 0; k < 3; ++k) w[k * n + i] = v[k];
  }
  const CahnHilliardResult r = step.solve(VecX::Constant(n, c), VecX(), w, 1e-3);
  const Real mu_exact = p.s_tilde() * double_well_derivative(c) / p.eps;
  EXPECT_LT((r.phi.array() - c).abs().maxCoeff(), 1e-12);
  EXPECT_LT((r.mu.array() - mu_exact).abs().maxCoeff(), 1e-10);
  std::printf("mu = %.15f (exact %.15f)\n", r.mu[0], mu_exact);
}

// k1 != k2 (and H0 phase dependent): for constant phi = c the bending source is constant,
// so mu = s~ W'(c)/eps + k'(c)/2 (H - H0(c))^2 - k(c) H0'(c) (H - H0(c)) exactly, with H = -2
// the unit sphere's mean curvature. Tolerance 1e-8: round-off only.
TEST(CahnHilliardStep, BendingCouplingEntersMu) {
  const Sphere s(2);
  const Real c = 0.3, H = -2.0;
  for (const bool spontaneous : {false, true}) {
    ModelParameters p = ch_parameters(0.02, 1e-3);
    p.k = {0.5, 0.02};
    p.H0 = spontaneous ? PhaseInterpolation{1.0, -0.5} : PhaseInterpolation{0.0, 0.0};
    CahnHilliardStep step = make_step(s, p);
    const CahnHilliardResult r =
        step.solve(VecX::Constant(s.n(), c), VecX::Constant(s.n(), H), VecX(), 1e-3);
    const Real dH = H - p.H0.value(c);
    const Real bending =
        0.5 * p.k.derivative(c) * dH * dH - p.k.value(c) * p.H0.derivative(c) * dH;
    const Real mu_exact = p.s_tilde() * double_well_derivative(c) / p.eps + bending;
    EXPECT_LT((r.phi.array() - c).abs().maxCoeff(), 1e-12);
    EXPECT_LT((r.mu.array() - mu_exact).abs().maxCoeff(), 1e-8) << "H0 varies: " << spontaneous;
    std::printf("H0 %s: bending part of mu %.10f, mu %.12f (exact %.12f)\n",
                spontaneous ? "phase dependent" : "0", bending, r.mu[0], mu_exact);
  }
}

// Semi-implicit Euler is first order in time. On a fixed mesh the spatial error is the same
// for every tau, so differences isolate the time error: e(tau) = ||phi_tau - phi_{tau/8}||
// at T = 0.02. Against a reference at tau/8 the observed orders are biased upwards
// (log2(7/3) = 1.22 and log2(3) = 1.58 for an exact first-order error), the successive
// differences ||phi_tau - phi_{tau/2}|| give the unbiased order: both must exceed 0.8.
// tau = 0.005 <= 8 eps^3/(s~ m) = 0.0075 (eps = 0.1, m = 1): every run is stable.
TEST(CahnHilliardStep, FirstOrderInTime) {
  const Sphere s(2);
  const ModelParameters p = ch_parameters(0.1, 1.0);
  const Real T = 0.02;
  std::vector<VecX> phi;
  for (int level = 0; level <= 3; ++level) {
    CahnHilliardStep step = make_step(s, p);
    const int n = 4 << level;
    phi.push_back(run(step, s, s.nodal(shifted_tanh), n, T / n));
  }
  std::vector<Real> taus, errors, differences;
  for (int level = 0; level < 3; ++level) {
    taus.push_back(T / (4 << level));
    errors.push_back(l2_norm(s.geometry, phi[level] - phi[3]));
  }
  for (int level = 0; level < 3; ++level) {
    differences.push_back(l2_norm(s.geometry, phi[level] - phi[level + 1]));
  }
  const std::vector<Real> orders = observed_orders(taus, errors);
  const std::vector<Real> diff_orders = observed_orders(taus, differences);
  for (int level = 0; level < 3; ++level) {
    std::printf("tau %.6f  ||phi - phi_ref|| %.4e  ||phi_tau - phi_tau/2|| %.4e\n", taus[level],
                errors[level], differences[level]);
  }
  std::printf("orders vs tau/8: %.3f %.3f; successive: %.3f %.3f\n", orders[0], orders[1],
              diff_orders[0], diff_orders[1]);
  for (Real o : orders) EXPECT_GT(o, 0.8);
  for (Real o : diff_orders) EXPECT_GT(o, 0.8);
  // And not second order either (the scheme is first order, so a high order would be a bug).
  EXPECT_LT(diff_orders.back(), 1.5);
}

// w = omega e_z x x is tangential on the sphere, divergence free: with negligible mobility the
// step transports phi, d_t phi + w . grad phi = 0, i.e. rotates it by omega T about z. The first
// moment int phi x only sees the degree-1 spherical harmonic part, which backward Euler rotates
// by atan(omega tau) per step (phase error (omega tau)^2/3 = 3e-5 relative) while damping its
// amplitude; space discretization adds a small error. A few percent tolerance: 2 %.
TEST(CahnHilliardStep, AdvectionRotatesPattern) {
  const Sphere s(2);
  const ModelParameters p = ch_parameters(0.1, 1e-8);
  CahnHilliardStep step = make_step(s, p);
  const Index n = s.n();
  const Real omega = 1.0, T = 1.0, tau = 0.01;
  VecX w(3 * n);
  for (Index i = 0; i < n; ++i) {
    const Vec3 v = omega * Vec3::UnitZ().cross(Vec3(s.data.nodes.row(i).transpose()));
    for (int k = 0; k < 3; ++k) w[k * n + i] = v[k];
  }
  const Vec3 center = Vec3(1.0, 0.0, 0.3).normalized();
  const VecX phi_start = s.nodal(
      [&](const Vec3& x) { return -1.0 + 2.0 * std::exp(-5.0 * (x - center).squaredNorm()); });
  const int n_steps = static_cast<int>(std::lround(T / tau));
  const VecX phi = run(step, s, phi_start, n_steps, tau, w);
  const Vec3 m0 = first_moment(s, phi_start), m1 = first_moment(s, phi);
  const Real angle = std::atan2(m1[1], m1[0]) - std::atan2(m0[1], m0[0]);
  std::printf("rotation angle %.6f (expected %.6f), |moment| %.4f -> %.4f, z %.4f -> %.4f\n",
              angle, omega * T, m0.head<2>().norm(), m1.head<2>().norm(), m0[2], m1[2]);
  EXPECT_NEAR(angle, omega * T, 0.02 * omega * T);
  // Rotation about z keeps the z-moment; the degree-1 amplitude is damped, not amplified.
  EXPECT_NEAR(m1[2], m0[2], 0.02 * std::abs(m0[2]));
  EXPECT_LE(m1.head<2>().norm(), m0.head<2>().norm() * (1 + 1e-6));
}

TEST(CahnHilliardStep, RejectsBadInput) {
  const Sphere s(1);
  ModelParameters p = ch_parameters(0.1, 0.1);
  CahnHilliardStep step = make_step(s, p);
  const VecX phi = VecX::Zero(s.n());
  EXPECT_THROW(step.solve(VecX::Zero(3), VecX(), VecX(), 1e-3), Error);
  EXPECT_THROW(step.solve(phi, VecX(), VecX::Zero(5), 1e-3), Error);
  EXPECT_THROW(step.solve(phi, VecX(), VecX(), 0.0), Error);
  p.k = {0.5, 0.02};  // bending terms present: H_old is required
  CahnHilliardStep bending = make_step(s, p);
  EXPECT_THROW(bending.solve(phi, VecX(), VecX(), 1e-3), Error);
  EXPECT_THROW(CahnHilliardStep(s.surface, p, nullptr), Error);
}

// Energies on the unit sphere against closed forms.
TEST(Energies, ClosedFormsOnSphere) {
  const Sphere s(3);
  ModelParameters p = ch_parameters(0.1, 0.1);
  p.k = {0.5, 0.02};
  const Real area = 4.0 * std::numbers::pi;
  const Index n = s.n();
  // Constant phi = c: E_GL = s~ W(c)/eps |S|, E_H = k(c)/2 (H - H0)^2 |S| with H = -2.
  const Real c = 0.3;
  const Real area_h = s.geometry.area();
  // Exact up to the round-off of summing ~2e4 quadrature terms: 1e-12 relative.
  const Real E_GL = p.s_tilde() * double_well(c) / p.eps * area_h;
  const Real E_H = 0.5 * p.k.value(c) * 4.0 * area_h;
  EXPECT_NEAR(ginzburg_landau_energy(s.geometry, VecX::Constant(n, c), p), E_GL, 1e-12 * E_GL);
  EXPECT_NEAR(helfrich_energy(s.geometry, VecX::Constant(n, c), VecX::Constant(n, -2.0), p), E_H,
              1e-12 * E_H);
  // int x^2 = 4 pi / 3, ||grad z||^2 = int |P e_z|^2 = int (1 - z^2) = 8 pi / 3,
  // E_K of u = e_z x x: int (x^2 + y^2)/2 = 4 pi / 3. P2 geometry error O(h^4) on level 3 ~ 1e-5.
  const VecX x2 = s.nodal([](const Vec3& x) { return x[0] * x[0]; });
  const VecX z = s.nodal([](const Vec3& x) { return x[2]; });
  EXPECT_NEAR(integral(s.geometry, x2), area / 3.0, 1e-4);
  EXPECT_NEAR(l2_norm_gradient(s.geometry, z), std::sqrt(2.0 * area / 3.0), 1e-4);
  EXPECT_NEAR(l2_norm(s.geometry, z), std::sqrt(area / 3.0), 1e-4);
  VecX u(3 * n);
  for (Index i = 0; i < n; ++i) {
    const Vec3 v = Vec3::UnitZ().cross(Vec3(s.data.nodes.row(i).transpose()));
    for (int k = 0; k < 3; ++k) u[k * n + i] = v[k];
  }
  EXPECT_NEAR(kinetic_energy(s.geometry, u), area / 3.0, 1e-4);
  EXPECT_THROW(integral(s.geometry, VecX::Zero(3)), Error);
}

}  // namespace
}  // namespace vesicle
