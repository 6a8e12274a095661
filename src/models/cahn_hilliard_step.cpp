#include "models/cahn_hilliard_step.hpp"

#include "common/error.hpp"
#include "common/stopwatch.hpp"
#include "models/cahn_hilliard_terms.hpp"
#include "models/surface_fields.hpp"

namespace vesicle {

namespace {

constexpr Index kPhi = 0, kMu = 1;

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
  const int phi_rows = layout.element_offset(kPhi), mu_rows = layout.element_offset(kMu);
  matrix.set_zero();
  rhs_ = VecX::Zero(layout.size());

  for_each_element(surface_->coloring(), [&](Index t) {
    ElementMatrix L = ElementMatrix::Zero(layout.element_size(), layout.element_size());
    ElementVector r = ElementVector::Zero(layout.element_size());
    const auto dofs = p2.element_dofs(t);
    const Vec6 phi_e = element_values(phi_old, dofs);
    const Vec6 H_e = bending ? element_values(H_old, dofs) : Vec6::Zero();
    const Eigen::Matrix<double, 6, 3> w_e =
        flow ? element_vectors(w, n2, dofs) : Eigen::Matrix<double, 6, 3>::Zero();
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const BasisAtPoint x(geometry.at(t, q), geometry.tables(), q);
      const Real phi = x.N.dot(phi_e);
      add_phase_transport(L, r, x, phi_rows, tau, w_e.transpose() * x.N, phi);
      add_mobility(L, x, phi_rows, mu_rows, tau_m);
      add_chemical_potential(L, x, mu_rows);
      add_ginzburg_landau(L, r, x, mu_rows, phi_rows, s, eps, phi);
      if (bending) {
        add_bending_potential(r, x, mu_rows, par.k.value(phi), par.k.derivative(phi),
                              par.H0.value(phi), par.H0.derivative(phi), x.N.dot(H_e));
      }
    }
    matrix.add_element(t, L);
    add_element_vector(rhs_, layout, t, r);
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
