#pragma once
// Step 2 of the scheme (MODEL.md 3.3, paper Problem 4): surface Navier-Stokes with bending and
// Ginzburg-Landau forces, coupled implicitly to the mean curvature H and the surface update Y
// (Barrett-Garcke-Nuernberg redistribution), one linear system for (u, p, H, Y) on S^{n-1}.
// In the overdamped limit (ModelParameters::has_inertia false) the momentum equation loses the
// material derivative and the viscous stress and keeps the friction (u, v): the same system
// with the mass matrix as its (u, u) block, a Darcy-like flow u = forces - grad p on the surface,
// and the Cahn-Hilliard equations join the system (solves_phase_field): phi is transported by
// u^n - Y^n/tau and b_T = mu^n grad phi^{n-1}, so that their powers cancel as in the
// continuous energy law, while the forces take phi^{n-1}.
// On a stationary surface (MODEL.md 6) the same momentum and continuity equations are solved
// with u.nu_h = 0 imposed by a P2 Lagrange multiplier lambda and the mean pressure fixed to zero.
// On a moving surface with parameters.conserve_momentum, the momentum and the angular momentum
// of u^n are constraints of the solve, held at the input's target by six Lagrange multipliers
// (a bordered system), so that they change only by the friction gamma as in the continuous
// model: the discrete forces have a net force and torque of the size of the discretization
// error (net_force_test.cpp), and with gamma = 0 nothing else keeps the vesicle from
// accelerating and spinning as a whole (docs/model.md). With parameters.volume_constraint the
// enclosed volume of S^n is held at the input's target by one more multiplier, an osmotic
// pressure lambda with the force lambda nu.
#include <cstdint>
#include <memory>

#include "assembly/system_matrix.hpp"
#include "linalg/linear_solver.hpp"
#include "models/discrete_surface.hpp"
#include "models/model_parameters.hpp"
#include "models/rigid_motion.hpp"
#include "models/surface_fields.hpp"

namespace vesicle {

/// Inputs of one flow step, all nodal values on the current surface S^{n-1}.
struct FlowStepInput {
  /// phi^n (P2); constant phase if the model has none; phi^{n-1} if the step
  /// solves_phase_field (then the forces take phi at n-1, and mu is not read)
  const VecX* phi = nullptr;
  const VecX* mu = nullptr;     ///< mu^n (P2)
  const VecX* u_old = nullptr;  ///< u^{n-1} (P2)^3 blocked
  const VecX* w = nullptr;      ///< relative velocity w^{n-1} = u^{n-1} - Y^{n-1}/tau, blocked
  Real tau = 0;
  /// The momenta u^n must have when parameters.conserve_momentum is on (moving surface). A
  /// simulation passes its initial momenta times the friction decay so far (zero from rest).
  Momenta momenta{};
  /// H^{n-1} (P2): needed on a moving surface with MeshRedistribution::incremental, and for
  /// the bending part of mu when the step solves_phase_field.
  const VecX* H_old = nullptr;
  /// The enclosed volume V^0 that S^n = S^{n-1} + Y^n must have when
  /// parameters.volume_constraint is on (a simulation passes its initial volume).
  Real volume = 0;
};

/// Result of one flow step.
struct FlowStepResult {
  VecX u, p, H, Y;  ///< H and Y are empty on a stationary surface; p is P1 (a constant with
                    ///< the global area multiplier)
  VecX phi, mu;     ///< phi^n, mu^n if the step solves_phase_field, else empty
  VecX lambda;      ///< normal-velocity multiplier (stationary surface only)
  /// conserve_momentum: |lambda| of the multipliers of the momentum and of the angular momentum
  /// constraints (the net force and torque they apply), and the power -lambda . g of their
  /// forces on u^n (0 without the constraints)
  Real constraint_force = 0, constraint_torque = 0, constraint_power = 0;
  /// volume_constraint: the multiplier lambda of the volume constraint, an osmotic pressure
  /// (force lambda nu, outward for lambda > 0), and its power lambda int u^n . nu on S^{n-1}
  Real osmotic_pressure = 0, osmotic_power = 0;
  int iterations = 0;
  Real relative_residual = 0;
  Real assembly_seconds = 0, solve_seconds = 0;
};

/// Works on one DiscreteSurface (which must outlive it) and owns what it derives from the
/// surface's connectivity: the block layout and the sparsity pattern of the flow system,
/// rebuilt (with a new symbolic analysis by the solver, which it also owns) when the surface's
/// topology revision changes. Each solve() assembles on the current surface S^{n-1}, its
/// geometry and B_h. The solver should eliminate the eliminable_constraints()
/// (make_linear_solver(name, border)): a plain sparse direct solver factorizes their dense
/// rows, at a cost that grows much faster.
class SurfaceFlowStep {
 public:
  SurfaceFlowStep(const DiscreteSurface& surface, const ModelParameters& parameters,
                  std::unique_ptr<LinearSolver> solver);
  // The layout and the matrix point into this object: neither copyable nor movable.
  SurfaceFlowStep(const SurfaceFlowStep&) = delete;
  SurfaceFlowStep& operator=(const SurfaceFlowStep&) = delete;

  FlowStepResult solve(const FlowStepInput& input);

  const BlockLayout& layout() const { return system_->layout; }
  /// Unknowns of the system solve() factorizes on `mesh`: 7 n_P2 + n_P1 (u, p, H, Y) on a
  /// moving surface (9 n_P2 + n_P1 with phi, mu if it solves_phase_field), plus 6 momentum multipliers with conserve_momentum and 1 volume multiplier
  /// with volume_constraint, 4 n_P2 + n_P1 + 1 (u, p, lambda and the mean-pressure multiplier)
  /// on a stationary one.
  static Index system_size(const TriangleMesh& mesh, const ModelParameters& parameters);
  /// The constraint rows at the end of the matrix solve() factorizes that a solver may
  /// eliminate (make_linear_solver's border): on a moving surface the six momentum constraints
  /// with conserve_momentum, then the volume constraint with volume_constraint; else 0 (the
  /// stationary surface's zero-mean pressure row borders a singular block, which must be
  /// factorized with it).
  static int eliminable_constraints(const ModelParameters& parameters);
  /// Whether the step solves the Cahn-Hilliard equations too, in one system with the flow: in
  /// the overdamped limit, where u responds at once to mu grad phi and the lagged transport of
  /// a separate Cahn-Hilliard step is unstable (the tangential velocity grew by a factor 1.3
  /// per step on the shifted ellipsoid of tests/time/overdamped_test.cpp at tau = 0.01).
  static bool solves_phase_field(const ModelParameters& parameters);
  /// Whether the pressure is one global multiplier, the overdamped limit with
  /// AreaConstraint::global: a border column (int div_P v) of the system, after the momentum
  /// constraints and before the volume constraint, instead of the P1 field p; the result's p is
  /// that constant on P1.
  static bool global_area_multiplier(const ModelParameters& parameters);

  /// Indices of the fields in the layout of the system; -1 for a field it does not have.
  struct Fields {
    Index u = -1, p = -1, H = -1, Y = -1, phi = -1, mu = -1, lambda = -1;
  };
  /// The system matrix and right-hand side of the last solve() (for benchmarks and tests).
  const SparseMatrix& matrix() const { return system_->matrix.matrix(); }
  const VecX& rhs() const { return rhs_; }

 private:
  // What the connectivity determines; the layout and the matrix point into it.
  struct System {
    System(const TriangleMesh& mesh, const ModelParameters& parameters);
    ScalarSpace p2, p1;
    // u, p, H, Y (moving; then phi, mu if solves_phase_field; no p with the global area
    // multiplier) or u, p, lambda (stationary)
    BlockLayout layout;
    Fields fields;
    SystemMatrix matrix;
  };
  void follow_topology();
  void assemble(const FlowStepInput& input);
  // Corrects the solution x of the bordered system so that V(X^{n-1} + Y^n) = V0 (its last
  // row is the volume row; volume_variation_u its column on the u rows). Returns the
  // iterations of the extra solve.
  int enforce_volume(Index volume_row, const VecX& volume_variation_u, Real V0, VecX& x);

  const DiscreteSurface* surface_;
  ModelParameters parameters_;
  bool moving_;
  bool with_phase_;  // solves_phase_field(parameters_)
  std::unique_ptr<System> system_;
  std::uint64_t topology_revision_;  // of the surface when system_ was built
  bool pattern_analyzed_ = false;    // by solver_, for system_'s pattern
  VecX rhs_;
  VecX p1_mass_;  // (1, q) for the zero-mean pressure constraint (stationary only)
  VecX area_variation_;  // int div_P v on the u rows (global_area_multiplier only)
  std::unique_ptr<LinearSolver> solver_;
  // Of the system solved (augmented on a stationary surface) on this topology; empty at first.
  VecX last_solution_;
  VecX last_volume_response_;  // of enforce_volume, likewise
};

/// Pre-relaxation of the initial P2 mesh (MODEL.md 3.3 "First step"): solves the curvature and
/// redistribution equations with zero normal motion,
///   (Y.nu, s) = 0,   (H nu, Z) + (grad_C Y, grad_C Z) = -(grad_C X, grad_C Z),
/// moves the nodes by Y and repeats until max |Y| < tolerance or max_iterations. Returns H of
/// the last solve (the initial mean curvature H^0) and reports the iterations and final max |Y|.
struct MeshRelaxation {
  VecX H;
  int iterations = 0;
  Real last_max_update = 0;
};
MeshRelaxation relax_mesh(DiscreteSurface& surface, Real tolerance, int max_iterations);

/// The curvature identity alone (MODEL.md 3.3, 7): the solution H of the mesh equations above
/// on a fixed surface (one solve of relax_mesh, nodes not moved).
VecX discrete_mean_curvature(const DiscreteSurface& surface);

}  // namespace vesicle
