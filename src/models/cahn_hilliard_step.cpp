#include "models/cahn_hilliard_step.hpp"



#include "common/error.hpp"
#include "common/stopwatch.hpp"
#include "models/material_functions.hpp"
#include "models/surface_fields.hpp"

namespace vesicle {

namespace {


constexpr Index kPhi = 0, kMu = 1;
// Local numbering of the 12 x 12 element matrix: phi (a), mu (6 + a).
constexpr int lphi(int a) { return a; }
constexpr int lmu(int a) { return 6 + a; }

using LocalMatrix = Eigen::Matrix<double, 12, 12>;
using LocalVector = Eigen::Matrix<double, 12, 1>;

std::vector<BlockCoupling> ch_couplings(const BlockLayout& layout) {
  std::vector<BlockCoupling> c;
  for (Index r : {kPhi, kMu}) {
    for (Index s : {kPhi, kMu}) {
      const auto more = all_components(layout, r, s);
      c.insert(c.end(), more.begin(), more.end());
    }
  }
  return c;
}

}  // namespace

CahnHilliardStep::System::System(const TriangleMesh& mesh)
    : p2(mesh, LagrangeOrder::P2),
      layout({{"phi", &p2, 1}, {"mu", &p2, 1}}),
      matrix(layout, ch_couplings(layout)) {}

CahnHilliardStep::CahnHilliardStep(const DiscreteSurface& surface,
                                   const ModelParameters& parameters,
                                   std::unique_ptr<LinearSolver> solver)
    : surface_(&surface),
      parameters_(parameters),
      system_(std::make_unique<System>(surface.mesh())),
      topology_revision_(surface.topology_revision()),
      solver_(std::move(solver)) {
  VESICLE_CHECK(solver_ != nullptr, "Cahn-Hilliard step needs a linear solver");
  VESICLE_CHECK(parameters_.eps > 0,
                "Cahn-Hilliard step: eps must be > 0, got " << parameters_.eps);
  VESICLE_CHECK(parameters_.m >= 0, "Cahn-Hilliard step: mobility m must be >= 0, got "
                                        << parameters_.m);
}

void CahnHilliardStep::follow_topology() {
  if (surface_->topology_revision() == topology_revision_) return;
  system_ = std::make_unique<System>(surface_->mesh());
  topology_revision_ = surface_->topology_revision();
  pattern_analyzed_ = false;
  last_solution_.resize(0);
}

void CahnHilliardStep::assemble(const VecX& phi_old, const VecX& H_old, const VecX& w,
                                Real tau) {
  const ModelParameters& par = parameters_;
  const SurfaceGeometry& geometry = surface_->geometry();
  const ScalarSpace& p2 = system_->p2;
  const BlockLayout& layout = system_->layout;
  SystemMatrix& matrix = system_->matrix;
  const Index n2 = p2.n_dofs();
  const Real s = par.s_tilde();
  const Real eps = par.eps;
  const Real tau_m = tau * par.m;
  const bool bending = H_old.size() > 0;
  const bool flow = w.size() > 0;
  const std::vector<BlockCoupling> couplings = ch_couplings(layout);
  matrix.set_zero();
  rhs_ = VecX::Zero(layout.size());

  for_each_element(surface_->coloring(), [&](Index t) {
    LocalMatrix L = LocalMatrix::Zero();
    LocalVector r = LocalVector::Zero();
    const auto dofs = p2.element_dofs(t);
    const auto phi_e = element_values(phi_old, dofs);
    Eigen::Matrix<double, 6, 1> H_e = Eigen::Matrix<double, 6, 1>::Zero();
    if (bending) H_e = element_values(H_old, dofs);
    Eigen::Matrix<double, 6, 3> w_e = Eigen::Matrix<double, 6, 3>::Zero();
    if (flow) {
      for (int a = 0; a < 6; ++a) {
        for (int c = 0; c < 3; ++c) w_e(a, c) = w[c * n2 + dofs[a]];
      }
    }
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const QuadraturePointGeometry& g = geometry.at(t, q);
      const Eigen::Matrix<double, 6, 1>& N = geometry.tables().p2_values[q];
      const auto& G = g.grad_p2;
      const Real JxW = g.JxW;
      const Real phi = N.dot(phi_e);
      const Vec3 wq = w_e.transpose() * N;
      // Linearized double well: W'(phi) ~ -2 phi_old^3 + (3 phi_old^2 - 1) phi.
      const Real reaction = (s / eps) * (3.0 * phi * phi - 1.0);
      Real mu_source = (s / eps) * (-2.0 * phi * phi * phi);
      if (bending) {
        const Real H = N.dot(H_e);
        const Real dH = H - par.H0.value(phi);
        mu_source += 0.5 * par.k.derivative(phi) * dH * dH -
                     par.k.value(phi) * par.H0.derivative(phi) * dH;
      }
      const Eigen::Matrix<double, 6, 1> w_grad = G.transpose() * wq;  // w . grad phi_b
      for (int a = 0; a < 6; ++a) {
        for (int b = 0; b < 6; ++b) {
          const Real NN = JxW * N[a] * N[b];
          const Real GG = JxW * G.col(a).dot(G.col(b));
          // row psi_a: (phi, psi) + tau (w . grad phi, psi) + tau m (grad mu, grad psi)
          L(lphi(a), lphi(b)) += NN + tau * JxW * N[a] * w_grad[b];
          L(lphi(a), lmu(b)) += tau_m * GG;
          // row xi_a: (mu, xi) - s eps (grad phi, grad xi) - (s/eps)(3 phi_old^2 - 1)(phi, xi)
          L(lmu(a), lmu(b)) += NN;
          L(lmu(a), lphi(b)) -= s * eps * GG + reaction * NN;
        }
        r[lphi(a)] += JxW * phi * N[a];
        r[lmu(a)] += JxW * mu_source * N[a];
      }
    }
    for (const BlockCoupling& c : couplings) {
      matrix.add(t, c.row_field, 0, c.col_field, 0,
                  L.block<6, 6>(6 * c.row_field, 6 * c.col_field));
    }
    for (int a = 0; a < 6; ++a) {
      rhs_[layout.global(kPhi, 0, dofs[a])] += r[lphi(a)];
      rhs_[layout.global(kMu, 0, dofs[a])] += r[lmu(a)];
    }
  });
}

CahnHilliardResult CahnHilliardStep::solve(const VecX& phi_old, const VecX& H_old, const VecX& w,
                                           Real tau) {
  follow_topology();
  const Index n2 = system_->p2.n_dofs();
  VESICLE_CHECK(tau > 0, "Cahn-Hilliard step: tau must be > 0, got " << tau);
  VESICLE_CHECK(phi_old.size() == n2,
                "Cahn-Hilliard step: phi_old has " << phi_old.size() << " values, expected " << n2);
  const bool bending_terms = !(parameters_.k.is_constant() && parameters_.H0.is_constant());
  VESICLE_CHECK(H_old.size() == n2 || (H_old.size() == 0 && !bending_terms),
                "Cahn-Hilliard step: H_old has " << H_old.size() << " values, expected " << n2
                                                 << (bending_terms ? "" : " (or 0)"));
  VESICLE_CHECK(w.size() == 3 * n2 || w.size() == 0,
                "Cahn-Hilliard step: w has " << w.size() << " values, expected " << 3 * n2
                                             << " (or 0 for w = 0)");
  CahnHilliardResult result;
  auto start = Clock::now();
  assemble(phi_old, H_old, w, tau);
  result.assembly_seconds = seconds_since(start);

  start = Clock::now();
  const SparseMatrix& A = system_->matrix.matrix();
  // A new pattern gets a new symbolic analysis (of the assembled values: MUMPS scales with them).
  if (!pattern_analyzed_) solver_->analyze(A);
  pattern_analyzed_ = true;
  solver_->factorize(A);
  // The last solution is the initial guess of an iterative solver (direct solvers ignore it).
  VecX x = last_solution_;
  const SolveStats stats = solver_->solve(rhs_, x);
  last_solution_ = x;
  result.solve_seconds = seconds_since(start);
  result.iterations = stats.iterations;
  result.relative_residual = stats.relative_residual;
  VESICLE_CHECK(x.allFinite(), "Cahn-Hilliard step: the solution contains NaN or Inf");
  result.phi = x.segment(system_->layout.offset(kPhi), n2);
  result.mu = x.segment(system_->layout.offset(kMu), n2);
  return result;
}

}  // namespace vesicle
