#pragma once
// The per-step diagnostics of MODEL.md 4 (one row of diagnostics.csv).
#include <span>
#include <string>
#include <vector>

#include "geometry/surface_geometry.hpp"
#include "models/model_parameters.hpp"
#include "models/shape_operator.hpp"
#include "models/surface_fields.hpp"

namespace vesicle {

/// Everything reported per step. Energies and geometric quantities are evaluated on S^n with
/// the lifted fields; the dissipation D^n and ||div_P u^n|| on S^{n-1}, where step n was solved.
struct StepDiagnostics {
  Index step = 0;
  Real t = 0, tau = 0;
  Real E_K = 0, E_GL = 0, E_H = 0, E_total = 0;
  Real dissipation = 0;      ///< D^n = (2/Re)||sigma(u)||^2 + gamma ||u||^2 + m ||grad mu||^2
  Real energy_residual = 0;  ///< r^n = (E^n - E^{n-1})/tau + D^n (MODEL.md 3.3)
  /// (E^n - E^{n-1})/tau split by the stages of the step, each the change of E_total over the
  /// stage divided by tau (they add up to it), the results applied one after the other:
  /// Cahn-Hilliard (phi^n on S^{n-1}), kinetic (u^n on S^{n-1}), curvature (H^n on S^{n-1}),
  /// normal motion (every node moved by tau (u^n . n) n, n its nodal normal on S^{n-1}), and
  /// redistribution (the rest of Y^n, to S^n: the tangential BGN motion, with the lift). The
  /// node redistribution changes the discrete surface, not the shape it approximates; at rest it
  /// is all that moves, and its effect on the energy is in the redistribution column and,
  /// through H^n, in the curvature column.
  Real E_rate_ch = 0, E_rate_kinetic = 0, E_rate_curvature = 0;
  Real E_rate_normal = 0, E_rate_redistribution = 0;
  Real max_redistribution = 0;  ///< max over the nodes of |Y^n - tau (u^n . n) n|
  /// The E_H part of the stages (E_rate_curvature is all E_H): the Cahn-Hilliard stage (phi^n
  /// in k(phi) and H0(phi)), the normal motion and the redistribution. E_rate_curvature +
  /// E_H_rate_normal is the rate of change of E_H by the material motion at fixed phi: minus
  /// the power of the Helfrich force on u^n, up to the step's energy residual.
  Real E_H_rate_ch = 0, E_H_rate_normal = 0, E_H_rate_redistribution = 0;
  Real area = 0, volume = 0, phi_integral = 0;
  Real reduced_volume = 0;   ///< v = 6 sqrt(pi) volume / area^(3/2) (1 for the sphere)
  Real div_u_l2 = 0;         ///< ||div_P u^n||_{L2(S^{n-1})}
  Real u_normal_l2 = 0;      ///< ||u^n . nu||_{L2(S^{n-1})}
  Real momentum = 0;         ///< |int u^n| on S^n
  Real angular_momentum = 0; ///< |int (x - x_c) cross u^n| on S^n, x_c its centroid
  /// conserve_momentum: the net force and torque of the momentum constraints of step n, and
  /// the power of their forces on u^n (FlowStepResult)
  Real constraint_force = 0, constraint_torque = 0, constraint_power = 0;
  /// volume_constraint: the multiplier lambda of step n (an osmotic pressure, force lambda nu)
  /// and its power lambda int u^n . nu on S^{n-1} (FlowStepResult)
  Real osmotic_pressure = 0, osmotic_power = 0;
  /// Gaussian curvature of the discrete surface S^n itself (its P2 map) over the quadrature
  /// points: the critical-time criterion. That of B_h (K_min_B, K_max_B) is the same with
  /// shape_operator = p2_map; the projected normal's resolves the normal's kinks at element edges
  /// and scatters on adapted meshes (docs/results/adaptive_meshes.md).
  Real K_min = 0, K_max = 0;
  Real K_min_B = 0, K_max_B = 0;  ///< Gaussian curvature of B_h over the quadrature points
  Real H_min = 0, H_max = 0; ///< nodal values of the mean curvature unknown H_h
  Real trB_minus_H_l2 = 0;   ///< ||tr B_h - H_h||_{L2}
  Real H_int_phase_minus = 0, H_int_phase_plus = 0;    ///< int_{phi<0} H_h, int_{phi>0} H_h
  Real H_mean_phase_minus = 0, H_mean_phase_plus = 0;  ///< the same divided by the phase areas
  Real E_H_phase_minus = 0, E_H_phase_plus = 0;  ///< E_H over phi < 0 and over phi >= 0
  Real min_angle = 0;        ///< smallest angle of the vertex triangulation, degrees
  Index triangles = 0;       ///< of the triangulation of S^n
  Index flow_unknowns = 0;   ///< of the flow system on it (SurfaceFlowStep::system_size)
  /// Mesh adaptation before step n (MODEL.md 8): E_total after it minus E_total^{n-1} (0 if the
  /// mesh was not changed). r^n is measured from the adapted mesh's energy.
  Real adapt_energy_jump = 0;
  int ch_iterations = 0, flow_iterations = 0;
  /// Wall times: the two assemblies and solves, the geometry update after the move (nodes and
  /// B_h), the diagnostics of the new state, the whole step, and the mesh adaptation before it
  /// (not part of step_s).
  Real ch_assembly_s = 0, ch_solve_s = 0, flow_assembly_s = 0, flow_solve_s = 0;
  Real geometry_s = 0, measure_s = 0, step_s = 0, adapt_s = 0;

  static std::vector<std::string> columns();
  std::vector<double> values() const;
  /// The inverse of values() (a checkpoint stores the diagnostics of its step this way).
  static StepDiagnostics from_values(std::span<const double> values);
};

/// Fills the quantities of `d` that live on the surface S^n: energies, area, volume, phi
/// integral, momentum, K, H, tr B - H, per-phase curvature and E_H, minimum angle, mesh size.
void measure_state(const SurfaceGeometry& geometry, const ShapeOperatorField& B,
                   const SurfaceFields& fields, const ModelParameters& parameters,
                   StepDiagnostics& d);

/// The quantities of step n measured on S^{n-1} (before the nodes move): D^n, ||div_P u^n||,
/// ||u^n . nu||.
void measure_dissipation(const SurfaceGeometry& geometry, const SurfaceFields& fields,
                         const ModelParameters& parameters, StepDiagnostics& d);

}  // namespace vesicle
