#pragma once
// The coupled time stepping of MODEL.md 3.4: on S^{n-1}, (1) Cahn-Hilliard for (phi^n, mu^n),
// (2) flow + bending + surface update for (u^n, p^n, H^n, Y^n); (3) move all P2 nodes by Y^n;
// (4) lift every field by keeping its nodal values. Reads top-down: initialize(), step().
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "mesh/exact_surface.hpp"
#include "models/cahn_hilliard_step.hpp"
#include "models/energies.hpp"
#include "models/surface_adaptation.hpp"
#include "models/surface_flow_step.hpp"
#include "time/step_diagnostics.hpp"

namespace vesicle {

enum class InitialPhase { phi0, phi1, constant };

/// Local mesh adaptation (MODEL.md 8) between steps.
struct MeshAdaptationSettings {
  MarkingParameters marking;
  int interval = 10;  ///< adapt every this many steps, and whenever the interface leaves the band
  /// The exact initial surface, if known: the initial adaptation puts its nodes on it (else they
  /// stay on the base mesh's P2 surface, with the base mesh's curvature error in the band).
  SurfaceRetraction initial_surface;
};

/// Everything a simulation needs besides the surface (the surface comes from cli/ or a test).
struct SimulationSettings {
  ModelParameters model;
  InitialPhase initial_phase = InitialPhase::phi0;
  Real alpha = 100;            ///< phi0 = tanh(alpha x)
  Real beta = 100;             ///< phi1 Gaussian width parameter
  int n_gaussians = 0;         ///< phi1: N (N+1 Gaussians); 0 = smallest N with equal areas
  std::uint64_t seed = 1;      ///< phi1 centres
  Real phi_constant = 0;       ///< constant phase (and the phase of one-component models)
  Real initial_rotation = 0;   ///< omega of an initial rigid rotation u0 = omega e_z x x
  Real tau = 1e-3;
  int quadrature_degree = 8;
  std::string linear_solver = "lagged_mumps_single";
  Real relax_tolerance = 1e-5;    ///< pre-relaxation stops when max |Y| < this times max edge
  int relax_max_iterations = 100;
  Real min_angle_limit = 2;       ///< degrees: a moving-surface step whose mesh has a smaller angle fails
  /// Adapt the mesh to the fields (the surface given to Simulation is the base mesh); none: the
  /// mesh keeps its triangulation.
  std::optional<MeshAdaptationSettings> adaptation;
};

/// Everything the next step depends on besides the settings and the mesh connectivity: what a
/// checkpoint stores and what a rejected step goes back to.
struct SimulationState {
  Points nodes;                ///< P2 node positions of S^n
  SurfaceFields fields;        ///< phi^n, mu^n, u^n, p^n, H^n, Y^n
  VecX w;                      ///< w^n = u^n - Y^n / tau_n
  Real t = 0;
  Index step = 0;
  StepDiagnostics diagnostics; ///< of step n (E^n enters the energy residual of step n+1)
  int relaxation_iterations = 0;
  int n_gaussians = 0;
  /// What conserve_momentum holds the momenta of u^n to: those of u^0 times the friction decay
  /// prod 1/(1 + gamma tau_k) (rigid_motion.hpp)
  Momenta momenta;
  /// What volume_constraint holds the enclosed volume of S^n to: that of S^0 (after the
  /// pre-relaxation)
  Real volume = 0;
};

class Simulation {
 public:
  /// Takes the initial surface (P2 nodes on the exact surface) into its DiscreteSurface.
  /// Nothing is solved yet.
  Simulation(SurfaceMeshData surface, SimulationSettings settings);
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Pre-relaxes the mesh of a moving surface (MODEL.md 3.3 "First step"), sets the initial
  /// fields on the relaxed nodes and measures step 0. With adaptation the mesh is refined where
  /// the initial fields need it, then relaxed and the fields set again, until it stays.
  const StepDiagnostics& initialize();
  /// One time step of MODEL.md 3.4 of length tau. Throws vesicle::Error if a solve fails, a
  /// field is not finite, or the moved mesh is degenerate, folded or below min_angle_limit; the
  /// state is then that of the last good step.
  const StepDiagnostics& step(Real tau);
  /// step(settings().tau)
  const StepDiagnostics& step() { return step(settings_.tau); }

  /// With adaptation, adapts the mesh to the fields if it is due (every interval steps, or the
  /// interface has left the refined band) and returns the report; the next step's diagnostics
  /// carry the energy jump. Call it between steps (RunLoop does); state() afterwards is of the
  /// new mesh. Throws vesicle::Error like modify_surface; the state is then unchanged.
  std::optional<AdaptationReport> adapt_if_due();
  /// Puts back the mesh and state from before the adaptation that adapt_if_due() made at the
  /// current step, if it made one and no step has been taken since; returns whether it did.
  /// For a step that fails for good right after an adaptation: the last good step is then the
  /// state before the adaptation, which a checkpoint keeps and a restart adapts again exactly as
  /// the run did (adapting an adapted mesh once more is not the same mesh).
  bool undo_adaptation();
  /// The refinement history of the adapted mesh (null without adaptation): what a checkpoint
  /// stores besides state().
  const SurfaceAdaptation* adaptation() const { return adaptation_.get(); }
  /// Continues a checkpoint's mesh: the leaf mesh of `history` (NewestVertexBisection::history)
  /// with `nodes`, before restore(). Throws vesicle::Error naming `what` if the history is not
  /// one of this base mesh's or this simulation does not adapt.
  void restore_mesh(const std::vector<std::int64_t>& history, const Points& nodes,
                    const std::string& what);

  SimulationState state() const;
  /// Continues from `state` (of this mesh): a rejected step's predecessor or a checkpoint.
  /// Valid before initialize() too (a restart does not initialize).
  void restore(const SimulationState& state);
  /// Drops the solvers' lagged factorizations, so the next step factorizes afresh, as a run
  /// restarted here does: done at every checkpoint, it makes restarts bitwise reproducible.
  void refresh_solvers();

  const StepDiagnostics& diagnostics() const { return diagnostics_; }
  /// S^n: its mesh, geometry and B_h.
  const DiscreteSurface& surface() const { return surface_; }
  const SurfaceFields& fields() const { return fields_; }
  const SimulationSettings& settings() const { return settings_; }
  Real time() const { return t_; }
  Index step_count() const { return step_; }
  /// Pre-relaxation iterations and the number of Gaussians used for phi1 (0 otherwise).
  int relaxation_iterations() const { return relaxation_iterations_; }
  int n_gaussians() const { return n_gaussians_; }

 private:
  void make_solvers();
  /// The initial fields on the current nodes, after the pre-relaxation of a moving surface.
  void set_initial_fields();
  void check_moved_mesh(const StepDiagnostics& d) const;
  /// The energy split of step(): the energies of `next` on S^{n-1} with every node moved by
  /// tau (u^n . n) n (n its nodal normal); sets d.max_redistribution from the update Y.
  EnergyParts energy_after_normal_motion(const SurfaceFields& next, Real tau, const VecX& Y,
                                         StepDiagnostics& d) const;

  SimulationSettings settings_;
  DiscreteSurface surface_;
  std::unique_ptr<CahnHilliardStep> cahn_hilliard_;
  std::unique_ptr<SurfaceFlowStep> flow_;
  bool has_state_ = false;  ///< set by initialize() and restore()
  SurfaceFields fields_;
  VecX w_;  ///< w^{n-1} = u^{n-1} - Y^{n-1}/tau
  StepDiagnostics diagnostics_;
  Real t_ = 0;
  Index step_ = 0;
  int relaxation_iterations_ = 0;
  int n_gaussians_ = 0;
  Momenta momenta_;
  Real volume_ = 0;
  std::unique_ptr<SurfaceAdaptation> adaptation_;
  /// Of the adaptation before the next step: its energy jump and wall time.
  Real adapt_energy_jump_ = 0, adapt_s_ = 0;
  /// What undo_adaptation() puts back: the state and bisection history before the last change.
  struct BeforeAdaptation {
    SimulationState state;
    std::vector<std::int64_t> history;
  };
  std::optional<BeforeAdaptation> before_adaptation_;
};

}  // namespace vesicle
