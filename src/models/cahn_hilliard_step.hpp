#pragma once
// Step 1 of the scheme (MODEL.md 3.2, paper Problem 3): the surface Cahn-Hilliard equation on
// S^{n-1}, semi-implicit Euler with the double well linearized by a first-order Taylor
// expansion about phi^{n-1}, one linear system for (phi^n, mu^n) in P2 x P2.
#include <cstdint>
#include <memory>

#include "assembly/system_matrix.hpp"
#include "linalg/linear_solver.hpp"
#include "models/discrete_surface.hpp"
#include "models/model_parameters.hpp"

namespace vesicle {

/// Result of one Cahn-Hilliard step.
struct CahnHilliardResult {
  VecX phi;  ///< phi^n (P2)
  VecX mu;   ///< mu^n (P2)
  int iterations = 0;         ///< linear solver iterations (1 for a direct solve)
  Real relative_residual = 0; ///< ||b - A x|| / ||b|| of the linear solve
  Real assembly_seconds = 0, solve_seconds = 0;
};

/// Works on one DiscreteSurface (which must outlive it) and owns what it derives from the
/// surface's connectivity: the block layout {phi: P2, mu: P2} and the sparsity pattern, rebuilt
/// (with a new symbolic analysis by the solver, which it also owns) when the surface's topology
/// revision changes. Each solve() assembles on the current surface S^{n-1}. For all
/// (psi, xi) in P2 x P2 it solves
///
///   (phi, psi) + tau (w . grad phi, psi) + tau m (grad mu, grad psi) = (phi_old, psi)
///   (mu, xi) - s~ eps (grad phi, grad xi) - (s~/eps) ((3 phi_old^2 - 1) phi, xi)
///       = (s~/eps) (-2 phi_old^3, xi) + (k'(phi_old)/2 (H_old - H0(phi_old))^2, xi)
///         - (k(phi_old) H0'(phi_old) (H_old - H0(phi_old)), xi)
///
/// i.e. MODEL.md 3.2 with the first equation multiplied by tau (both rows are then of the size
/// of a mass matrix). s~ = parameters.s_tilde(); k, H0 from parameters (value and derivative at
/// the quadrature points, phi_old and H_old interpolated from their nodal values).
///
/// \note psi = 1 (the sum of all P2 basis functions) in the first row gives
///   (phi^n, 1) = (phi^{n-1}, 1) - tau (w . grad phi^n, 1): with w = 0 the integral of phi is
///   conserved exactly, up to the linear solver residual.
/// \note The linearized double well is not unconditionally energy stable: for w = 0 and the
///   bending terms absent the Ginzburg-Landau energy decreases if, roughly,
///   tau <= 8 eps^3 / (s~ m) (the Taylor remainder -(s~/2eps) W''(phi_old) (phi^n - phi^{n-1})^2
///   must be absorbed by the dissipation; see cahn_hilliard_step_test.cpp).
class CahnHilliardStep {
 public:
  CahnHilliardStep(const DiscreteSurface& surface, const ModelParameters& parameters,
                   std::unique_ptr<LinearSolver> solver);
  // The layout and the matrix point into this object: neither copyable nor movable.
  CahnHilliardStep(const CahnHilliardStep&) = delete;
  CahnHilliardStep& operator=(const CahnHilliardStep&) = delete;

  /// One step on the surface's current state S^{n-1}.
  ///  - phi_old: phi^{n-1} (P2, one value per P2 node).
  ///  - H_old: the mean curvature unknown H^{n-1} (P2). May be empty when k and H0 are both
  ///    constant (the bending terms then vanish identically).
  ///  - w: the relative velocity w^{n-1} ((P2)^3, component-blocked). Empty means w = 0.
  ///  - tau > 0: time step.
  /// Throws vesicle::Error on wrong sizes, tau <= 0 or a non-finite solution.
  CahnHilliardResult solve(const VecX& phi_old, const VecX& H_old, const VecX& w, Real tau);

  const BlockLayout& layout() const { return system_->layout; }
  /// Unknowns of the system on `mesh`: 2 n_P2 (phi, mu).
  static Index system_size(const TriangleMesh& mesh) { return 2 * mesh.n_p2_nodes(); }
  const ModelParameters& parameters() const { return parameters_; }
  /// The system matrix and right-hand side of the last solve() (for benchmarks and tests).
  const SparseMatrix& matrix() const { return system_->matrix.matrix(); }
  const VecX& rhs() const { return rhs_; }

 private:
  // What the connectivity determines; the layout and the matrix point into it.
  struct System {
    explicit System(const TriangleMesh& mesh);
    ScalarSpace p2;
    BlockLayout layout;  // phi, mu
    SystemMatrix matrix;
  };
  void follow_topology();
  void assemble(const VecX& phi_old, const VecX& H_old, const VecX& w, Real tau);

  const DiscreteSurface* surface_;
  ModelParameters parameters_;
  std::unique_ptr<System> system_;
  std::uint64_t topology_revision_;  // of the surface when system_ was built
  bool pattern_analyzed_ = false;    // by solver_, for system_'s pattern
  VecX rhs_;
  std::unique_ptr<LinearSolver> solver_;
  VecX last_solution_;  // (phi, mu) of the last solve on this topology, empty at first
};

}  // namespace vesicle
