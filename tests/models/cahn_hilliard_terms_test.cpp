// The element kernels of the Cahn-Hilliard step (models/cahn_hilliard_terms.hpp), each against
// an independent quadrature of its weak form on single curved elements of a P2 ellipsoid, plus
// exact identities of the discrete surface: the mass integrates the element's area and the
// stiffness of the coordinate functions integrates tr P = 2.
#include "models/cahn_hilliard_terms.hpp"

#include <gtest/gtest.h>

#include <functional>

#include "fe/quadrature.hpp"
#include "mesh/ellipsoid.hpp"

namespace vesicle {
namespace {

constexpr int kPhi = 0, kMu = 6, kSize = 12;  // element numbering of {phi: P2, mu: P2}
const std::vector<Index> kElements{0, 37, 101, 250};

const SurfaceGeometry& geometry() {
  static const SurfaceMeshData data = make_ellipsoid(2, 1.0, 0.8, 0.6);
  static const SurfaceGeometry g(data.mesh, data.nodes, triangle_quadrature(8));
  return g;
}

using Kernel = std::function<void(ElementMatrix&, ElementVector&, const BasisAtPoint&)>;
std::pair<ElementMatrix, ElementVector> integrate(Index t, const Kernel& kernel) {
  ElementMatrix L = ElementMatrix::Zero(kSize, kSize);
  ElementVector r = ElementVector::Zero(kSize);
  for (Index q = 0; q < geometry().n_quadrature_points(); ++q) {
    kernel(L, r, BasisAtPoint(geometry().at(t, q), geometry().tables(), q));
  }
  return {L, r};
}

// The reference: integrand(L, r, x, a, b) adds the entry of test a and trial b at one point
// (and, for b == 0, the right side of test a).
using Integrand =
    std::function<void(ElementMatrix&, ElementVector&, const BasisAtPoint&, int, int)>;
std::pair<ElementMatrix, ElementVector> reference(Index t, const Integrand& integrand) {
  ElementMatrix L = ElementMatrix::Zero(kSize, kSize);
  ElementVector r = ElementVector::Zero(kSize);
  for (Index q = 0; q < geometry().n_quadrature_points(); ++q) {
    const BasisAtPoint x(geometry().at(t, q), geometry().tables(), q);
    for (int a = 0; a < 6; ++a) {
      for (int b = 0; b < 6; ++b) integrand(L, r, x, a, b);
    }
  }
  return {L, r};
}

Real relative_difference(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  EXPECT_GT(B.cwiseAbs().maxCoeff(), 0.0);
  return (A - B).cwiseAbs().maxCoeff() / B.cwiseAbs().maxCoeff();
}

Real phi_old_at(const BasisAtPoint& x) { return 0.4 - 0.5 * x.g.x[0] * x.g.x[1]; }

TEST(CahnHilliardTerms, PhaseTransportIsMassPlusTauTimesAdvection) {
  const Real tau = 1e-2;
  const Vec3 w(0.3, -0.2, 0.5);
  for (Index t : kElements) {
    const auto [L, r] = integrate(t, [&](ElementMatrix& L, ElementVector& r, const BasisAtPoint& x) {
      add_phase_transport(L, r, x, kPhi, tau, w, phi_old_at(x));
    });
    const auto [L_ref, r_ref] = reference(t, [&](ElementMatrix& L, ElementVector& r,
                                                 const BasisAtPoint& x, int a, int b) {
      const Vec3 grad_phi_b = x.G.col(b);
      L(kPhi + a, kPhi + b) += x.JxW * (x.N[b] * x.N[a] + tau * w.dot(grad_phi_b) * x.N[a]);
      if (b == 0) r[kPhi + a] += x.JxW * phi_old_at(x) * x.N[a];
    });
    EXPECT_LT(relative_difference(L, L_ref), 1e-13) << "element " << t;
    EXPECT_LT(relative_difference(r, r_ref), 1e-13) << "element " << t;
    // w = 0: the mass, whose entries sum to the element's area.
    const ElementMatrix M = integrate(t, [&](ElementMatrix& L, ElementVector& r, const BasisAtPoint& x) {
      add_phase_transport(L, r, x, kPhi, tau, Vec3::Zero(), 0.0);
    }).first;
    Real area = 0;
    for (Index q = 0; q < geometry().n_quadrature_points(); ++q) area += geometry().at(t, q).JxW;
    EXPECT_NEAR(M.sum(), area, 1e-14 * area);
  }
}

TEST(CahnHilliardTerms, MobilityAndChemicalPotential) {
  const Real tau_m = 3e-3;
  for (Index t : kElements) {
    const ElementMatrix L = integrate(t, [&](ElementMatrix& L, ElementVector&, const BasisAtPoint& x) {
      add_mobility(L, x, kPhi, kMu, tau_m);
      add_chemical_potential(L, x, kMu);
    }).first;
    const ElementMatrix L_ref = reference(t, [&](ElementMatrix& L, ElementVector&,
                                                 const BasisAtPoint& x, int a, int b) {
      L(kPhi + a, kMu + b) += x.JxW * tau_m * x.G.col(a).dot(x.G.col(b));
      L(kMu + a, kMu + b) += x.JxW * x.N[a] * x.N[b];
    }).first;
    EXPECT_LT(relative_difference(L, L_ref), 1e-13) << "element " << t;
    // The stiffness of the coordinate functions x_k integrates |grad_S x_k|^2 = P_kk: summed over
    // k, tr P = 2 times the area (grad_C X = P exactly on the discrete surface).
    const Eigen::MatrixXd K = L.block(kPhi, kMu, 6, 6) / tau_m;
    const ElementNodes X = geometry().element_nodes(t);
    Real energy = 0, area = 0;
    for (int k = 0; k < 3; ++k) energy += X.row(k) * K * X.row(k).transpose();
    for (Index q = 0; q < geometry().n_quadrature_points(); ++q) area += geometry().at(t, q).JxW;
    EXPECT_NEAR(energy, 2 * area, 1e-12 * area);
    EXPECT_LT((K * Vec6::Ones()).norm(), 1e-12 * K.norm());  // constants have no gradient
  }
}

TEST(CahnHilliardTerms, GinzburgLandauWithTheLinearizedDoubleWell) {
  const Real s = 1.0607, eps = 0.05;
  for (Index t : kElements) {
    const auto [L, r] = integrate(t, [&](ElementMatrix& L, ElementVector& r, const BasisAtPoint& x) {
      add_ginzburg_landau(L, r, x, kMu, kPhi, s, eps, phi_old_at(x));
    });
    const auto [L_ref, r_ref] = reference(t, [&](ElementMatrix& L, ElementVector& r,
                                                 const BasisAtPoint& x, int a, int b) {
      const Real p = phi_old_at(x);
      // W'(phi) = phi^3 - phi linearized about p: W'(p) + W''(p) (phi - p) = -2 p^3 + (3 p^2 - 1) phi
      L(kMu + a, kPhi + b) -= x.JxW * (s * eps * x.G.col(a).dot(x.G.col(b)) +
                                       (s / eps) * (3 * p * p - 1) * x.N[a] * x.N[b]);
      if (b == 0) r[kMu + a] += x.JxW * (s / eps) * (-2 * p * p * p) * x.N[a];
    });
    EXPECT_LT(relative_difference(L, L_ref), 1e-13) << "element " << t;
    EXPECT_LT(relative_difference(r, r_ref), 1e-13) << "element " << t;
  }
}

TEST(CahnHilliardTerms, BendingPotential) {
  const Real k = 0.02, dk = 0.1, H0 = -0.5, dH0 = 0.3;
  for (Index t : kElements) {
    const auto [L, r] = integrate(t, [&](ElementMatrix&, ElementVector& r, const BasisAtPoint& x) {
      add_bending_potential(r, x, kMu, k, dk, H0, dH0, x.g.H);
    });
    EXPECT_EQ(L.cwiseAbs().maxCoeff(), 0.0);
    const ElementVector r_ref = reference(t, [&](ElementMatrix&, ElementVector& r,
                                                 const BasisAtPoint& x, int a, int b) {
      // d/dphi of k(phi)/2 (H - H0(phi))^2
      const Real dH = x.g.H - H0;
      if (b == 0) r[kMu + a] += x.JxW * (dk / 2 * dH * dH - k * dH0 * dH) * x.N[a];
    }).second;
    EXPECT_LT(relative_difference(r, r_ref), 1e-13) << "element " << t;
  }
}

}  // namespace
}  // namespace vesicle
