#include "time/simulation.hpp"

#include <fmt/core.h>

#include <cmath>
#include <initializer_list>

#include "common/error.hpp"
#include "common/stopwatch.hpp"
#include "geometry/nodal_normals.hpp"
#include "linalg/make_linear_solver.hpp"
#include "mesh/newest_vertex_bisection.hpp"
#include "mesh/ellipsoid.hpp"
#include "mesh/mesh_quality.hpp"
#include "mesh/surface_folds.hpp"
#include "models/energies.hpp"
#include "models/initial_conditions.hpp"
#include "models/material_functions.hpp"

namespace vesicle {

namespace {
// volume_constraint refuses initial surfaces with 1 - v below this (v the reduced volume): the
// nearer the sphere, the nearer the volume multiplier to the constant pressure mode.
constexpr Real kMinimumSphereDistance = 1e-3;
// Rounds of refinement and relaxation of the initial mesh; the band moves by the relaxation's
// tangential motion only, so two or three suffice.
constexpr int kMaxInitialAdaptations = 5;

struct NamedField {
  const char* name;
  const VecX* values;
};
void check_finite(const StepDiagnostics& d, std::initializer_list<NamedField> fields) {
  for (const NamedField& f : fields) {
    for (Index i = 0; i < f.values->size(); ++i) {
      VESICLE_CHECK(std::isfinite((*f.values)[i]), "step " << d.step << " (t = " << d.t << "): "
                                                           << f.name << " is not finite (entry "
                                                           << i << " = " << (*f.values)[i] << ")");
    }
  }
}
}  // namespace

Simulation::Simulation(SurfaceMeshData surface, SimulationSettings settings)
    : settings_(std::move(settings)),
      surface_(std::move(surface), triangle_quadrature(settings_.quadrature_degree),
               settings_.model.shape_operator) {
  VESICLE_CHECK(settings_.tau > 0, "time step tau must be > 0, got " << settings_.tau);
  if (settings_.adaptation) {
    VESICLE_CHECK(settings_.adaptation->interval >= 1,
                  "mesh adaptation: the interval must be >= 1 step, got "
                      << settings_.adaptation->interval);
    adaptation_ = std::make_unique<SurfaceAdaptation>(surface_, settings_.adaptation->marking);
  }
  make_solvers();
}

void Simulation::make_solvers() {
  const ModelParameters& par = settings_.model;
  // Without inertia the flow step solves Cahn-Hilliard too (SurfaceFlowStep::solves_phase_field).
  if (par.has_phase_field() && !SurfaceFlowStep::solves_phase_field(par)) {
    cahn_hilliard_ = std::make_unique<CahnHilliardStep>(
        surface_, par, make_linear_solver(settings_.linear_solver));
  }
  flow_ = std::make_unique<SurfaceFlowStep>(
      surface_, par,
      make_linear_solver(settings_.linear_solver, SurfaceFlowStep::eliminable_constraints(par)));
}

void Simulation::refresh_solvers() { make_solvers(); }

std::optional<AdaptationReport> Simulation::adapt_if_due() {
  VESICLE_CHECK(has_state_, "Simulation::adapt_if_due called before initialize()");
  if (!adaptation_) return std::nullopt;
  const bool scheduled = step_ > 0 && step_ % settings_.adaptation->interval == 0;
  if (!scheduled && !adaptation_->interface_outside_band(surface_, fields_.phi)) {
    return std::nullopt;
  }
  const auto start = Clock::now();
  const SimulationState before = state();
  const std::vector<std::int64_t> history = adaptation_->bisection().history();
  AdaptationReport report;
  try {
    report = adaptation_->adapt(surface_, fields_);
  } catch (const Error&) {
    // A degenerate element in a later change of the same adaptation: go back whole.
    restore_mesh(history, before.nodes, "the mesh before the adaptation");
    restore(before);
    throw;
  }
  if (report.changed()) {
    before_adaptation_ = BeforeAdaptation{before, history};
    // w^{n-1} = u^{n-1} - Y^{n-1}/tau of the carried fields; the momenta and the volume keep
    // their targets, which the next step's constraints hold.
    w_ = settings_.model.surface_moves() ? VecX(fields_.u - fields_.Y / diagnostics_.tau)
                                         : fields_.u;
    const Real E_before = diagnostics_.E_total;
    measure_state(surface_.geometry(), surface_.shape_operator(), fields_, settings_.model,
                  diagnostics_);
    adapt_energy_jump_ = diagnostics_.E_total - E_before;
  }
  adapt_s_ = seconds_since(start);
  return report;
}

bool Simulation::undo_adaptation() {
  if (!before_adaptation_ || before_adaptation_->state.step != step_) return false;
  restore_mesh(before_adaptation_->history, before_adaptation_->state.nodes,
               "the mesh before the adaptation");
  restore(before_adaptation_->state);
  before_adaptation_.reset();
  adapt_energy_jump_ = adapt_s_ = 0;
  return true;
}

void Simulation::restore_mesh(const std::vector<std::int64_t>& history, const Points& nodes,
                              const std::string& what) {
  VESICLE_CHECK(adaptation_, what << ": holds an adapted mesh, but this run does not adapt");
  NewestVertexBisection forest = NewestVertexBisection::from_history(history, what);
  VESICLE_CHECK(nodes.rows() == forest.mesh().n_p2_nodes(),
                what << ": " << nodes.rows() << " nodes for a mesh of "
                     << forest.mesh().n_p2_nodes() << " P2 nodes");
  surface_.replace({forest.mesh(), nodes});
  adaptation_ = std::make_unique<SurfaceAdaptation>(std::move(forest), surface_,
                                                    settings_.adaptation->marking, what);
}

SimulationState Simulation::state() const {
  return {surface_.geometry().nodes(), fields_, w_, t_, step_, diagnostics_, relaxation_iterations_,
          n_gaussians_, momenta_, volume_};
}

void Simulation::restore(const SimulationState& state) {
  const Index n = surface_.mesh().n_p2_nodes();
  VESICLE_CHECK(state.nodes.rows() == n && state.fields.phi.size() == n &&
                    state.fields.u.size() == 3 * n && state.w.size() == 3 * n,
                "cannot restore a state of " << state.nodes.rows() << " nodes on a mesh of "
                                             << n << " P2 nodes");
  surface_.set_nodes(state.nodes);
  has_state_ = true;
  fields_ = state.fields;
  w_ = state.w;
  t_ = state.t;
  step_ = state.step;
  diagnostics_ = state.diagnostics;
  relaxation_iterations_ = state.relaxation_iterations;
  n_gaussians_ = state.n_gaussians;
  momenta_ = state.momenta;
  volume_ = state.volume;
}

void Simulation::set_initial_fields() {
  const ModelParameters& par = settings_.model;
  const Index n = surface_.mesh().n_p2_nodes();
  const SurfaceGeometry& geometry = surface_.geometry();
  if (par.surface_moves()) {
    // The node updates of the relaxation shrink slowly (P2 BGN is a heuristic, MODEL.md 3.3):
    // stop once they are a small fraction of the mesh size.
    const Real h = mesh_quality(surface_.mesh(), geometry.nodes()).max_edge_length;
    const MeshRelaxation relaxed =
        relax_mesh(surface_, settings_.relax_tolerance * h, settings_.relax_max_iterations);
    relaxation_iterations_ = relaxed.iterations;
    fields_.H = relaxed.H;
    fields_.Y = VecX::Zero(3 * n);
  } else {
    // Fixed surface: H enters only the Cahn-Hilliard bending terms; take the curvature identity.
    fields_.H = discrete_mean_curvature(surface_);
  }
  const Points& X = geometry.nodes();
  if (!par.has_phase_field() || settings_.initial_phase == InitialPhase::constant) {
    fields_.phi = constant_phase(n, settings_.phi_constant);
  } else if (settings_.initial_phase == InitialPhase::phi0) {
    fields_.phi = phi0(X, settings_.alpha);
  } else {
    const Phi1 p = phi1(X, &geometry, settings_.beta, settings_.n_gaussians, settings_.seed);
    fields_.phi = p.phi;
    n_gaussians_ = p.n_gaussians;
  }
  fields_.mu = VecX::Zero(n);
  fields_.u = VecX::Zero(3 * n);
  for (Index i = 0; i < n; ++i) {
    const Vec3 v = settings_.initial_rotation * Vec3::UnitZ().cross(X.row(i).transpose());
    for (int c = 0; c < 3; ++c) fields_.u[c * n + i] = v[c];
  }
  fields_.p = VecX::Zero(surface_.mesh().n_vertices());
  w_ = fields_.u;  // Y^0 = 0
}

const StepDiagnostics& Simulation::initialize() {
  const ModelParameters& par = settings_.model;
  set_initial_fields();
  // The refined mesh is put on the exact initial surface (if known), relaxed, and the fields set
  // again on its nodes, whose band may differ a little from the coarse one's: repeat while the
  // mesh changes.
  for (int round = 0; adaptation_ && round < kMaxInitialAdaptations; ++round) {
    if (!adaptation_->refine(surface_, fields_).changed()) break;
    if (const SurfaceRetraction& exact = settings_.adaptation->initial_surface) {
      surface_.set_nodes(place_on_surface(surface_.mesh(), surface_.geometry().nodes(), exact));
    }
    set_initial_fields();
  }
  const SurfaceGeometry& geometry = surface_.geometry();
  momenta_ = momenta(geometry, fields_.u);
  volume_ = geometry.volume();
  if (par.surface_moves() && par.volume_constraint) {
    // On a sphere the force lambda nu is the constant mode of the pressure term p H nu (H is
    // constant): the bordered system is singular, and at fixed area and volume no shape change
    // is possible anyway (tests/models/volume_constraint_test.cpp).
    const Real v = reduced_volume(volume_, geometry.area());
    VESICLE_CHECK(1.0 - v >= kMinimumSphereDistance,
                  "volume_constraint: the initial surface has the reduced volume v = 6 sqrt(pi) "
                  "V / A^(3/2) = "
                      << v << ", within " << kMinimumSphereDistance
                      << " of the sphere's 1; a sphere cannot change its shape at fixed area "
                         "and volume, and its volume multiplier is the constant pressure: start "
                         "from a shape with v < "
                      << 1.0 - kMinimumSphereDistance
                      << " (surface = \"ellipsoid\" with ellipsoid_reduced_volume, or a "
                         "mesh_file)");
  }
  has_state_ = true;
  diagnostics_ = StepDiagnostics{};
  diagnostics_.tau = settings_.tau;
  measure_state(geometry, surface_.shape_operator(), fields_, par, diagnostics_);
  return diagnostics_;
}

const StepDiagnostics& Simulation::step(Real tau) {
  VESICLE_CHECK(has_state_, "Simulation::step called before initialize()");
  VESICLE_CHECK(tau > 0, "time step tau must be > 0, got " << tau);
  const auto start = Clock::now();
  const ModelParameters& par = settings_.model;
  // The move below changes the geometry before the last checks: keep what restores it.
  const Points nodes_before = surface_.geometry().nodes();
  StepDiagnostics d;
  d.step = step_ + 1;
  d.t = t_ + tau;
  d.tau = tau;
  d.adapt_energy_jump = adapt_energy_jump_;
  d.adapt_s = adapt_s_;

  SurfaceFields next = fields_;
  const Real E_previous = diagnostics_.E_total;
  // (1) Cahn-Hilliard on S^{n-1}.
  if (cahn_hilliard_) {
    const CahnHilliardResult ch = cahn_hilliard_->solve(fields_.phi, fields_.H, w_, tau);
    next.phi = ch.phi;
    next.mu = ch.mu;
    d.ch_iterations = ch.iterations;
    d.ch_assembly_s = ch.assembly_seconds;
    d.ch_solve_s = ch.solve_seconds;
  }
  // (2) Flow, bending and surface update on S^{n-1}; the momenta decay by friction only.
  const Real decay = 1.0 / (1.0 + par.friction() * tau);
  const Momenta target{decay * momenta_.linear, decay * momenta_.angular};
  const FlowStepResult flow = flow_->solve(
      {&next.phi, &next.mu, &fields_.u, &w_, tau, target, &fields_.H, volume_});
  if (flow.phi.size()) {
    next.phi = flow.phi;
    next.mu = flow.mu;
  }
  // The energy split: each energy of the stages on S^{n-1} once, summed as total_energy does.
  const SurfaceGeometry& old_surface = surface_.geometry();
  const Real E_GL = par.has_phase_field() ? ginzburg_landau_energy(old_surface, next.phi, par) : 0;
  const auto E_H = [&](const VecX& H) {
    return H.size() ? helfrich_energy(old_surface, next.phi, H, par) : 0.0;
  };
  const Real E_H_old = E_H(fields_.H);
  const Real E_after_ch = kinetic_energy(old_surface, fields_.u, par) + E_GL + E_H_old;
  next.u = flow.u;
  next.p = flow.p;
  d.flow_iterations = flow.iterations;
  d.constraint_force = flow.constraint_force;
  d.constraint_torque = flow.constraint_torque;
  d.constraint_power = flow.constraint_power;
  d.osmotic_pressure = flow.osmotic_pressure;
  d.osmotic_power = flow.osmotic_power;
  d.flow_assembly_s = flow.assembly_seconds;
  d.flow_solve_s = flow.solve_seconds;
  measure_dissipation(surface_.geometry(), next, par, d);
  check_finite(d, {{"phi", &next.phi}, {"mu", &next.mu}, {"u", &next.u}, {"p", &next.p},
                   {"H", &flow.H}, {"Y", &flow.Y}});
  const Real E_K = kinetic_energy(old_surface, next.u, par);
  const Real E_after_u = E_K + E_GL + E_H_old;
  const bool moves = par.surface_moves();
  if (moves) next.H = flow.H;
  const Real E_H_after_flow = moves ? E_H(next.H) : E_H_old;
  const Real E_after_flow = E_K + E_GL + E_H_after_flow;
  const EnergyParts after_normal = moves ? energy_after_normal_motion(next, tau, flow.Y, d)
                                         : EnergyParts{E_K, E_GL, E_H_after_flow};
  // (3) Move the nodes, (4) lift: nodal values are kept as they are.
  try {
    const auto geometry_start = Clock::now();
    if (moves) {
      next.Y = flow.Y;
      surface_.move_nodes(to_points(flow.Y));
      check_moved_mesh(d);
      surface_.shape_operator();  // B_h of S^n now: geometry_s times the whole surface update
    }
    d.geometry_s = seconds_since(geometry_start);
    const auto measure_start = Clock::now();
    measure_state(surface_.geometry(), surface_.shape_operator(), next, par, d);
    d.measure_s = seconds_since(measure_start);
    VESICLE_CHECK(std::isfinite(d.E_total),
                  "step " << d.step << " (t = " << d.t << "): the total energy is not finite");
    VESICLE_CHECK(!moves || d.min_angle >= settings_.min_angle_limit,
                  "step " << d.step << " (t = " << d.t << "): mesh quality collapsed, min angle "
                          << d.min_angle << " deg < min_angle_limit "
                          << settings_.min_angle_limit << " deg");
  } catch (const Error&) {
    if (moves) surface_.set_nodes(nodes_before);
    throw;
  }
  w_ = moves ? VecX(next.u - next.Y / tau) : next.u;
  d.energy_residual = (d.E_total - E_previous) / tau + d.dissipation;
  d.E_rate_ch = (E_after_ch - E_previous) / tau;
  d.E_rate_kinetic = (E_after_u - E_after_ch) / tau;
  d.E_rate_curvature = (E_after_flow - E_after_u) / tau;
  d.E_rate_normal = (after_normal.total() - E_after_flow) / tau;
  d.E_rate_redistribution = (d.E_total - after_normal.total()) / tau;
  d.E_H_rate_ch = (E_H_old - diagnostics_.E_H) / tau;
  d.E_H_rate_normal = (after_normal.E_H - E_H_after_flow) / tau;
  d.E_H_rate_redistribution = (d.E_H - after_normal.E_H) / tau;
  d.step_s = seconds_since(start);
  fields_ = std::move(next);
  adapt_energy_jump_ = adapt_s_ = 0;
  momenta_ = target;
  diagnostics_ = d;
  t_ = d.t;
  ++step_;
  return diagnostics_;
}

EnergyParts Simulation::energy_after_normal_motion(const SurfaceFields& next,
                                                                Real tau, const VecX& Y,
                                                                StepDiagnostics& d) const {
  const SurfaceGeometry& geometry = surface_.geometry();
  const Points normals = nodal_normals(geometry);
  const VecX u_normal = (to_points(next.u).array() * normals.array()).rowwise().sum();
  const Points normal_update = normals.array().colwise() * (tau * u_normal).array();
  d.max_redistribution = (to_points(Y) - normal_update).rowwise().norm().maxCoeff();
  const SurfaceGeometry normally_moved(surface_.mesh(), geometry.nodes() + normal_update,
                                       geometry.rule(), GeometryCache::none);
  return energy_parts(normally_moved, next, settings_.model);
}

void Simulation::check_moved_mesh(const StepDiagnostics& d) const {
  const Points& X = surface_.geometry().nodes();
  check_surface_geometry(surface_.mesh(), X, fmt::format("step {} (t = {})", d.step, d.t));
  if (const auto fold = find_fold(surface_.mesh(), X)) {
    VESICLE_THROW("step " << d.step << " (t = " << d.t << "): the mesh folded at edge "
                          << fold->edge << " (triangles " << fold->triangles[0] << " and "
                          << fold->triangles[1] << " face opposite ways, normal cosine "
                          << fold->normal_cosine << ")");
  }
}

}  // namespace vesicle
