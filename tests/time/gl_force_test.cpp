// The Ginzburg-Landau force cross-check of MODEL.md 7 on a curved P2 ellipsoid: the weak
// "divergence form" of the force (minus the first variation of E_GL under a deformation v, phi
// carried along),
//   D(v) = s~ eps (grad phi (x) grad phi, grad_C v) - s~ (eps/2 |grad phi|^2 + W(phi)/eps, div_P v),
// must equal the strong form the flow step assembles,
//   S(v) = (mu_GL grad phi, v) + (b_N^GL, v),
//   mu_GL = s~ (-eps Lap_S phi + W'(phi)/eps),
//   b_N^GL = s~ [ (eps/2 |grad phi|^2 + W(phi)/eps) H - eps grad phi . B grad phi ] nu,
// up to discretization error, for every test function v in (P2)^3. This checks the sign (and
// the presence) of the B term of the GL normal force: with the opposite sign the two sides differ
// by 2 s~ eps (grad phi . B grad phi) nu, an O(1) relative amount that does not shrink.
#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <cmath>
#include <cstdio>
#include <vector>

#include "common/observed_order.hpp"
#include "fe/quadrature.hpp"
#include "geometry/surface_geometry.hpp"
#include "mesh/ellipsoid.hpp"
#include "mesh/mesh_quality.hpp"
#include "models/material_functions.hpp"
#include "models/model_parameters.hpp"

namespace vesicle {
namespace {

// P2 mass matrix M and stiffness matrix K of a scalar field on the surface.
struct ScalarMatrices {
  SparseMatrix M, K;
};

ScalarMatrices assemble_mass_and_stiffness(const SurfaceGeometry& geometry) {
  const Index n = geometry.mesh().n_p2_nodes();
  std::vector<Eigen::Triplet<double, Index>> mass, stiffness;
  for (Index t = 0; t < geometry.n_elements(); ++t) {
    const auto dofs = geometry.mesh().p2_nodes(t);
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const QuadraturePointGeometry& g = geometry.at(t, q);
      const auto& N = geometry.tables().p2_values[q];
      for (int a = 0; a < 6; ++a) {
        for (int b = 0; b < 6; ++b) {
          mass.emplace_back(dofs[a], dofs[b], g.JxW * N[a] * N[b]);
          stiffness.emplace_back(dofs[a], dofs[b],
                                 g.JxW * g.grad_p2.col(a).dot(g.grad_p2.col(b)));
        }
      }
    }
  }
  ScalarMatrices m{SparseMatrix(n, n), SparseMatrix(n, n)};
  m.M.setFromTriplets(mass.begin(), mass.end());
  m.K.setFromTriplets(stiffness.begin(), stiffness.end());
  return m;
}

struct CrossCheck {
  Real h = 0;
  Real relative_difference = 0;          // ||D - S|| / ||D|| (Euclidean norm of the vectors)
  Real relative_difference_l2 = 0;       // the same in the M^{-1} norm (L2 norm of the Riesz
                                         // representers: an h-independent scaling)
  Real relative_difference_flipped = 0;  // with the sign of the B term flipped, M^{-1} norm
  Real relative_B_term = 0;              // ||(s~ eps grad phi.B grad phi nu, v)|| / ||D||, M^{-1}
};

// Both forms as vectors over all (P2)^3 basis functions (component-blocked, 3 n entries).
CrossCheck cross_check(int level) {
  const SurfaceMeshData data = make_ellipsoid(level, 1.2, 1.0, 0.8);
  const SurfaceGeometry geometry(data.mesh, data.nodes, triangle_quadrature(8));
  ModelParameters par;
  par.eps = 0.1;
  const Real s = par.s_tilde(), eps = par.eps;
  const Index n = data.mesh.n_p2_nodes();

  // phi = P2 interpolant of a smooth, non-symmetric interface profile.
  VecX phi(n);
  for (Index i = 0; i < n; ++i) {
    phi[i] = std::tanh((data.nodes(i, 0) + 0.2 * data.nodes(i, 1)) / 0.3);
  }
  // -Lap_S phi as the L2 projection: (mu_L, xi) = (grad phi, grad xi).
  const ScalarMatrices m = assemble_mass_and_stiffness(geometry);
  Eigen::SimplicialLDLT<SparseMatrix> mass_solver(m.M);
  const VecX minus_laplacian = mass_solver.solve(m.K * phi);

  VecX D = VecX::Zero(3 * n), S = VecX::Zero(3 * n), Bterm = VecX::Zero(3 * n);
  for (Index t = 0; t < geometry.n_elements(); ++t) {
    const auto dofs = data.mesh.p2_nodes(t);
    Eigen::Matrix<double, 6, 1> phi_e, lap_e;
    for (int a = 0; a < 6; ++a) {
      phi_e[a] = phi[dofs[a]];
      lap_e[a] = minus_laplacian[dofs[a]];
    }
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const QuadraturePointGeometry& g = geometry.at(t, q);
      const auto& N = geometry.tables().p2_values[q];
      const Real phi_q = N.dot(phi_e);
      const Vec3 grad_phi = g.grad_p2 * phi_e;
      const Real density = 0.5 * eps * grad_phi.squaredNorm() + double_well(phi_q) / eps;
      const Real mu_GL = s * (eps * N.dot(lap_e) + double_well_derivative(phi_q) / eps);
      const Real b_term = s * eps * grad_phi.dot(g.B * grad_phi);
      const Real b_N = s * density * g.B.trace() - b_term;  // geometric H = tr B_h, B_h
      for (int a = 0; a < 6; ++a) {
        const Vec3 grad_a = g.grad_p2.col(a);
        for (int i = 0; i < 3; ++i) {
          // v = N_a e_i: grad_C v = e_i (x) grad N_a, div_P v = (grad N_a)_i.
          const Index row = i * n + dofs[a];
          D[row] += g.JxW * s * (eps * grad_phi[i] * grad_phi.dot(grad_a) - density * grad_a[i]);
          S[row] += g.JxW * N[a] * (mu_GL * grad_phi[i] + b_N * g.nu[i]);
          Bterm[row] += g.JxW * N[a] * b_term * g.nu[i];
        }
      }
    }
  }
  // M^{-1} norm of a component-blocked dual vector: sqrt(sum_c r_c^T M^{-1} r_c).
  auto dual_norm = [&](const VecX& r) {
    Real sum = 0;
    for (int c = 0; c < 3; ++c) {
      const VecX rc = r.segment(c * n, n);
      sum += rc.dot(mass_solver.solve(rc));
    }
    return std::sqrt(sum);
  };
  CrossCheck result;
  result.h = mesh_quality(data.mesh, data.nodes).max_edge_length;
  result.relative_difference = (D - S).norm() / D.norm();
  result.relative_difference_l2 = dual_norm(D - S) / dual_norm(D);
  // Flipping the sign of the B term changes S by +2 Bterm.
  result.relative_difference_flipped = dual_norm(D - (S + 2.0 * Bterm)) / dual_norm(D);
  result.relative_B_term = dual_norm(Bterm) / dual_norm(D);
  return result;
}

TEST(GinzburgLandauForce, DivergenceFormMatchesStrongForm) {
  std::vector<Real> h, error, error_l2;
  for (int level = 2; level <= 4; ++level) {
    const CrossCheck c = cross_check(level);
    std::printf("level %d h %.4f: |D - S|/|D| = %.3e (l2 vector), %.3e (M^-1 norm); "
                "B flipped %.3e; B term %.3e\n",
                level, c.h, c.relative_difference, c.relative_difference_l2,
                c.relative_difference_flipped, c.relative_B_term);
    h.push_back(c.h);
    error.push_back(c.relative_difference);
    error_l2.push_back(c.relative_difference_l2);
    // The B term is a visible part of the force here (tolerance: it must matter, else the
    // check below would not test its sign).
    EXPECT_GT(c.relative_B_term, 0.05);
    // With the B term's sign flipped the two forms disagree by about twice the B term at
    // every level (no convergence).
    EXPECT_GT(c.relative_difference_flipped, c.relative_B_term);
  }
  const std::vector<Real> orders = observed_orders(h, error);
  const std::vector<Real> orders_l2 = observed_orders(h, error_l2);
  std::printf("observed orders (l2 vector): %.2f %.2f; (M^-1 norm): %.2f %.2f\n", orders[0],
              orders[1], orders_l2[0], orders_l2[1]);
  // Measured: 2.3e-2, 8.0e-3, 2.6e-3 (M^-1 norm), orders 1.55 and 1.61; 1.5 in the Euclidean
  // norm too (1.69, 1.78). The two forms differ by integration by parts on curved P2 elements
  // whose normals and phi-gradients jump across edges by O(h^2), and by the O(h) error of the
  // L2-projected Laplacian: an order between 1 and 2 is expected; assert > 1.3.
  EXPECT_GT(orders[1], 1.3);
  EXPECT_GT(orders_l2[1], 1.3);
  EXPECT_LT(error_l2.back(), 5e-3);
}

}  // namespace
}  // namespace vesicle
