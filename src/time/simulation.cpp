#include "time/simulation.hpp"

#include <cmath>

#include "common/error.hpp"
#include "common/stopwatch.hpp"
#include "linalg/make_linear_solver.hpp"
#include "mesh/mesh_quality.hpp"
#include "models/initial_conditions.hpp"
#include "models/material_functions.hpp"

namespace vesicle {

Simulation::Simulation(SurfaceMeshData surface, SimulationSettings settings)
    : surface_(std::move(surface)),
      settings_(std::move(settings)),
      geometry_(std::make_unique<SurfaceGeometry>(
          surface_.mesh, surface_.nodes, triangle_quadrature(settings_.quadrature_degree))),
      coloring_(surface_.mesh) {
  VESICLE_CHECK(settings_.tau > 0, "time step tau must be > 0, got " << settings_.tau);
  const ModelParameters& par = settings_.model;
  if (par.has_phase_field()) {
    cahn_hilliard_ = std::make_unique<CahnHilliardStep>(
        surface_.mesh, par, make_linear_solver(settings_.linear_solver));
  }
  flow_ = std::make_unique<SurfaceFlowStep>(surface_.mesh, par,
                                            make_linear_solver(settings_.linear_solver));
}

const StepDiagnostics& Simulation::initialize() {
  const ModelParameters& par = settings_.model;
  const Index n = surface_.mesh.n_p2_nodes();
  if (par.surface_moves()) {
    // The node updates of the relaxation shrink slowly (P2 BGN is a heuristic, MODEL.md 3.3):
    // stop once they are a small fraction of the mesh size.
    const Real h = mesh_quality(surface_.mesh, geometry_->nodes()).max_edge_length;
    const MeshRelaxation relaxed = relax_mesh(
        *geometry_, coloring_, settings_.relax_tolerance * h, settings_.relax_max_iterations);
    relaxation_iterations_ = relaxed.iterations;
    fields_.H = relaxed.H;
    fields_.Y = VecX::Zero(3 * n);
  } else {
    // Fixed surface: H enters only the Cahn-Hilliard bending terms; take the curvature identity.
    fields_.H = discrete_mean_curvature(*geometry_, coloring_);
  }
  const Points& X = geometry_->nodes();
  if (!par.has_phase_field() || settings_.initial_phase == InitialPhase::constant) {
    fields_.phi = constant_phase(n, settings_.phi_constant);
  } else if (settings_.initial_phase == InitialPhase::phi0) {
    fields_.phi = phi0(X, settings_.alpha);
  } else {
    const Phi1 p = phi1(X, geometry_.get(), settings_.beta, settings_.n_gaussians, settings_.seed);
    fields_.phi = p.phi;
    n_gaussians_ = p.n_gaussians;
  }
  fields_.mu = VecX::Zero(n);
  fields_.u = VecX::Zero(3 * n);
  for (Index i = 0; i < n; ++i) {
    const Vec3 v = settings_.initial_rotation * Vec3::UnitZ().cross(X.row(i).transpose());
    for (int c = 0; c < 3; ++c) fields_.u[c * n + i] = v[c];
  }
  fields_.p = VecX::Zero(surface_.mesh.n_vertices());
  w_ = fields_.u;  // Y^0 = 0
  B_ = std::make_unique<ShapeOperatorField>(*geometry_, coloring_, par.shape_operator);
  diagnostics_ = StepDiagnostics{};
  diagnostics_.tau = settings_.tau;
  measure_state(*geometry_, *B_, fields_, par, diagnostics_);
  return diagnostics_;
}

const StepDiagnostics& Simulation::step() {
  VESICLE_CHECK(B_ != nullptr, "Simulation::step called before initialize()");
  const auto start = Clock::now();
  const ModelParameters& par = settings_.model;
  const Real tau = settings_.tau;
  StepDiagnostics d;
  d.step = step_ + 1;
  d.t = t_ + tau;
  d.tau = tau;

  SurfaceFields next = fields_;
  // (1) Cahn-Hilliard on S^{n-1}.
  if (cahn_hilliard_) {
    const CahnHilliardResult ch =
        cahn_hilliard_->solve(*geometry_, coloring_, *B_, fields_.phi, fields_.H, w_, tau);
    next.phi = ch.phi;
    next.mu = ch.mu;
    d.ch_iterations = ch.iterations;
    d.ch_assembly_s = ch.assembly_seconds;
    d.ch_solve_s = ch.solve_seconds;
  }
  // (2) Flow, bending and surface update on S^{n-1}.
  const FlowStepResult flow =
      flow_->solve(*geometry_, coloring_, *B_, {&next.phi, &next.mu, &fields_.u, &w_, tau});
  next.u = flow.u;
  next.p = flow.p;
  d.flow_iterations = flow.iterations;
  d.flow_assembly_s = flow.assembly_seconds;
  d.flow_solve_s = flow.solve_seconds;
  measure_dissipation(*geometry_, next, par, d);
  // (3) Move the nodes, (4) lift: nodal values are kept as they are.
  if (par.surface_moves()) {
    const auto geometry_start = Clock::now();
    next.H = flow.H;
    next.Y = flow.Y;
    geometry_->move_nodes(to_points(flow.Y));
    w_ = next.u - next.Y / tau;
    B_->update(*geometry_, coloring_);
    d.geometry_s = seconds_since(geometry_start);
  } else {
    w_ = next.u;
  }
  VESICLE_CHECK(next.phi.allFinite() && next.u.allFinite() && next.p.allFinite(),
                "step " << d.step << " (t = " << d.t << "): a field is NaN or Inf");
  const Real E_previous = diagnostics_.E_total;
  fields_ = std::move(next);
  const auto measure_start = Clock::now();
  measure_state(*geometry_, *B_, fields_, par, d);
  d.measure_s = seconds_since(measure_start);
  d.energy_residual = (d.E_total - E_previous) / tau + d.dissipation;
  d.step_s = seconds_since(start);
  VESICLE_CHECK(std::isfinite(d.E_total),
                "step " << d.step << " (t = " << d.t << "): the total energy is not finite");
  diagnostics_ = d;
  t_ = d.t;
  ++step_;
  return diagnostics_;
}

}  // namespace vesicle
