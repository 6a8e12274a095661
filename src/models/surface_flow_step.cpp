#include "models/surface_flow_step.hpp"

#include <cmath>

#include "common/error.hpp"
#include "common/stopwatch.hpp"
#include "geometry/enclosed_volume.hpp"
#include "linalg/bordered_matrix.hpp"
#include "geometry/nodal_normals.hpp"
#include "linalg/make_linear_solver.hpp"
#include "models/bgn_defect.hpp"
#include "models/cahn_hilliard_terms.hpp"
#include "models/flow_terms.hpp"

namespace vesicle {

namespace {

std::vector<BlockCoupling> flow_couplings(const BlockLayout& layout,
                                          const SurfaceFlowStep::Fields& f) {
  std::vector<BlockCoupling> c = all_components(layout, f.u, f.u);
  auto append = [&c](const std::vector<BlockCoupling>& more) {
    c.insert(c.end(), more.begin(), more.end());
  };
  if (f.p >= 0) {
    append(all_components(layout, f.u, f.p));
    append(all_components(layout, f.p, f.u));
  }
  if (f.H >= 0) {
    append(all_components(layout, f.u, f.H));
    append(all_components(layout, f.H, f.u));
    append(all_components(layout, f.H, f.Y));
    append(all_components(layout, f.Y, f.H));
    append(diagonal_components(layout, f.Y, f.Y));
  }
  if (f.phi >= 0) {
    for (Index r : {f.phi, f.mu}) {
      for (Index s : {f.phi, f.mu}) append(all_components(layout, r, s));
    }
    append(all_components(layout, f.phi, f.u));
    append(all_components(layout, f.phi, f.Y));
    append(all_components(layout, f.u, f.mu));
  }
  if (f.lambda >= 0) {
    append(all_components(layout, f.u, f.lambda));
    append(all_components(layout, f.lambda, f.u));
  }
  return c;
}

BlockLayout make_layout(const ScalarSpace& p2, const ScalarSpace& p1,
                        const ModelParameters& parameters) {
  if (!parameters.surface_moves()) {
    return BlockLayout({{"u", &p2, 3}, {"p", &p1, 1}, {"lambda", &p2, 1}});
  }
  std::vector<FieldBlock> fields{{"u", &p2, 3}};
  // With the global area constraint the pressure is one multiplier, a border of the system.
  if (!SurfaceFlowStep::global_area_multiplier(parameters)) fields.push_back({"p", &p1, 1});
  fields.push_back({"H", &p2, 1});
  fields.push_back({"Y", &p2, 3});
  if (SurfaceFlowStep::solves_phase_field(parameters)) {
    fields.push_back({"phi", &p2, 1});
    fields.push_back({"mu", &p2, 1});
  }
  return BlockLayout(std::move(fields));
}

SurfaceFlowStep::Fields field_indices(const BlockLayout& layout) {
  SurfaceFlowStep::Fields f;
  for (Index i = 0; i < layout.n_fields(); ++i) {
    const std::string& name = layout.field(i).name;
    if (name == "u") f.u = i;
    if (name == "p") f.p = i;
    if (name == "H") f.H = i;
    if (name == "Y") f.Y = i;
    if (name == "phi") f.phi = i;
    if (name == "mu") f.mu = i;
    if (name == "lambda") f.lambda = i;
  }
  return f;
}

}  // namespace

SurfaceFlowStep::System::System(const TriangleMesh& mesh, const ModelParameters& parameters)
    : p2(mesh, LagrangeOrder::P2),
      p1(mesh, LagrangeOrder::P1),
      layout(make_layout(p2, p1, parameters)),
      fields(field_indices(layout)),
      matrix(layout, flow_couplings(layout, fields)) {}

SurfaceFlowStep::SurfaceFlowStep(const DiscreteSurface& surface,
                                 const ModelParameters& parameters,
                                 std::unique_ptr<LinearSolver> solver)
    : surface_(&surface),
      parameters_(parameters),
      moving_(parameters.surface_moves()),
      with_phase_(solves_phase_field(parameters)),
      system_(std::make_unique<System>(surface.mesh(), parameters)),
      topology_revision_(surface.topology_revision()),
      solver_(std::move(solver)) {
  VESICLE_CHECK(solver_ != nullptr, "surface flow step needs a linear solver");
}

void SurfaceFlowStep::follow_topology() {
  if (surface_->topology_revision() == topology_revision_) return;
  system_ = std::make_unique<System>(surface_->mesh(), parameters_);
  topology_revision_ = surface_->topology_revision();
  pattern_analyzed_ = false;
  last_solution_.resize(0);
  last_volume_response_.resize(0);
}

Index SurfaceFlowStep::system_size(const TriangleMesh& mesh, const ModelParameters& parameters) {
  const Index n2 = mesh.n_p2_nodes(), n1 = mesh.n_vertices();
  if (!parameters.surface_moves()) return 4 * n2 + n1 + 1;
  return (solves_phase_field(parameters) ? 9 : 7) * n2 +
         (global_area_multiplier(parameters) ? 0 : n1) + eliminable_constraints(parameters);
}

bool SurfaceFlowStep::global_area_multiplier(const ModelParameters& parameters) {
  return parameters.model == ReducedModel::overdamped &&
         parameters.area_constraint == AreaConstraint::global;
}

bool SurfaceFlowStep::solves_phase_field(const ModelParameters& parameters) {
  return parameters.has_phase_field() && !parameters.has_inertia();
}

int SurfaceFlowStep::eliminable_constraints(const ModelParameters& parameters) {
  if (!parameters.surface_moves()) return 0;
  return (parameters.conserve_momentum ? 6 : 0) + (global_area_multiplier(parameters) ? 1 : 0) +
         (parameters.volume_constraint ? 1 : 0);
}

void SurfaceFlowStep::assemble(const FlowStepInput& in) {
  const ModelParameters& par = parameters_;
  const SurfaceGeometry& geometry = surface_->geometry();
  const ShapeOperatorField& B = surface_->shape_operator();
  const ScalarSpace& p2 = system_->p2;
  const ScalarSpace& p1 = system_->p1;
  const BlockLayout& layout = system_->layout;
  SystemMatrix& matrix = system_->matrix;
  const Index n2 = p2.n_dofs();
  const bool phase = par.has_phase_field();
  const bool gl = par.gl_normal_force && phase;
  // First rows of the fields in the element matrix; -1 for a field the layout does not have.
  const Fields& F = system_->fields;
  const auto rows = [&layout](Index f) { return f >= 0 ? layout.element_offset(f) : -1; };
  const int u = rows(F.u), p = rows(F.p), H = rows(F.H), Y = rows(F.Y);
  const int lambda = rows(F.lambda), phi = rows(F.phi), mu = rows(F.mu);
  const bool bending_potential = with_phase_ && in.H_old != nullptr;
  const bool area_multiplier = global_area_multiplier(par);
  matrix.set_zero();
  rhs_ = VecX::Zero(layout.size());
  p1_mass_ = VecX::Zero(p1.n_dofs());
  area_variation_ = VecX::Zero(area_multiplier ? layout.field_size(F.u) : 0);

  for_each_element(surface_->coloring(), [&](Index t) {
    ElementMatrix L = ElementMatrix::Zero(layout.element_size(), layout.element_size());
    ElementVector r = ElementVector::Zero(layout.element_size());
    Eigen::Vector3d p1_local = Eigen::Vector3d::Zero();
    Eigen::Matrix<double, 6, 3> area_local = Eigen::Matrix<double, 6, 3>::Zero();
    const auto dofs = p2.element_dofs(t);
    const Vec6 phi_e = element_values(*in.phi, dofs);
    const Vec6 mu_e = element_values(*in.mu, dofs);
    const Eigen::Matrix<double, 6, 3> uold_e = element_vectors(*in.u_old, n2, dofs);
    const Eigen::Matrix<double, 6, 3> w_e = element_vectors(*in.w, n2, dofs);
    const Vec6 H_old_e = bending_potential ? element_values(*in.H_old, dofs) : Vec6::Zero();
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const BasisAtPoint x(geometry.at(t, q), geometry.tables(), q);
      PhaseAtPoint ph;
      ph.phi = x.N.dot(phi_e);
      ph.grad_phi = x.G * phi_e;
      ph.k = par.k.value(ph.phi);
      ph.dk = par.k.derivative(ph.phi);
      ph.H0 = par.H0.value(ph.phi);
      ph.dH0 = par.H0.derivative(ph.phi);
      if (par.has_inertia()) {
        add_material_derivative(L, r, x, u, in.tau, w_e.transpose() * x.N,
                                uold_e.transpose() * x.N);
        add_viscous(L, x, u, par.Re);
      }
      if (par.friction() != 0) add_friction(L, x, u, par.friction());
      if (area_multiplier) {
        // int div_P(phi_a e_i) = int d_i phi_a: the multiplier's column (solve()).
        area_local += x.JxW * x.G.transpose();
      } else {
        add_pressure(L, x, u, p);
      }
      if (with_phase_) {
        // Cahn-Hilliard (MODEL.md 3.2) about phi^{n-1}, transported by u^n - Y^n/tau, and b_T
        // with mu^n: the phase field's coupling to the flow is implicit on both sides.
        add_phase_transport(L, r, x, phi, in.tau, Vec3::Zero(), ph.phi);
        add_transport_coupling(L, x, phi, u, Y, in.tau, ph.grad_phi);
        add_mobility(L, x, phi, mu, in.tau * par.m);
        add_chemical_potential(L, x, mu);
        add_ginzburg_landau(L, r, x, mu, phi, par.s_tilde(), par.eps, ph.phi);
        if (bending_potential) {
          add_bending_potential(r, x, mu, ph.k, ph.dk, ph.H0, ph.dH0, x.N.dot(H_old_e));
        }
        add_phase_field_force_coupling(L, x, u, mu, ph.grad_phi);
      } else if (phase) {
        add_phase_field_force(r, x, u, x.N.dot(mu_e), ph.grad_phi);
      }
      if (moving_) {
        const Mat3& B_h = B.at(t, q);
        add_bending(L, r, x, u, H, ph, B_h);
        if (gl) add_gl_normal_force(L, r, x, u, H, par.s_tilde(), par.eps, ph, B_h);
        add_normal_velocity(L, x, H, u, in.tau);
        add_mesh_redistribution(L, r, x, H, Y);
      } else {
        add_normal_multiplier(L, x, u, lambda);
        p1_local += x.JxW * x.N1;
      }
    }
    matrix.add_element(t, L);
    add_element_vector(rhs_, layout, t, r);
    if (!moving_) {
      const auto& tri = p1.mesh().triangle(t);
      for (int c = 0; c < 3; ++c) p1_mass_[tri[c]] += p1_local[c];
    }
    if (area_multiplier) {
      for (int i = 0; i < 3; ++i) {
        for (int a = 0; a < 6; ++a) area_variation_[i * n2 + dofs[a]] += area_local(a, i);
      }
    }
  });
  if (moving_ && par.redistribution == MeshRedistribution::incremental) {
    // Keep the tangential defect of (H^{n-1}, X^{n-1}): Y = 0 then solves a step at rest, and
    // in motion the nodes keep the balance they had, to first order in Y.
    VESICLE_CHECK(in.H_old != nullptr, "surface flow step: incremental redistribution needs H^{n-1}");
    const Points defect =
        tangential_part(bgn_defect(geometry, *in.H_old), nodal_normals(geometry));
    rhs_.segment(layout.offset(system_->fields.Y), layout.field_size(system_->fields.Y)) +=
        to_blocked(defect);
  }
}

FlowStepResult SurfaceFlowStep::solve(const FlowStepInput& input) {
  VESICLE_CHECK(input.phi && input.mu && input.u_old && input.w && input.tau > 0,
                "surface flow step: incomplete input");
  VESICLE_CHECK(!moving_ || !parameters_.volume_constraint || input.volume > 0,
                "surface flow step: volume_constraint needs the target volume V^0 > 0, got "
                    << input.volume);
  follow_topology();
  FlowStepResult result;
  auto start = Clock::now();
  assemble(input);
  result.assembly_seconds = seconds_since(start);

  start = Clock::now();
  const BlockLayout& layout = system_->layout;
  const Fields& F = system_->fields;
  const SparseMatrix& A = system_->matrix.matrix();
  const bool area_multiplier = global_area_multiplier(parameters_);
  const bool constrained = !moving_ || eliminable_constraints(parameters_) > 0;
  Eigen::MatrixXd C;  // the constraints C^T x = g on the rows of one field
  VecX g;
  if (moving_) {
    // Momentum and angular momentum of u^n held at their target: the multipliers are a uniform
    // force and a torque density (the rows of C^T are their test functions).
    if (parameters_.conserve_momentum) {
      C = momentum_functionals(surface_->geometry());
      g.resize(6);
      g << input.momenta.linear, input.momenta.angular;
    }
    // Global area: int div_P u^n = 0 on S^{n-1}, the row of the constant pressure test function
    // q = 1; the multiplier is that constant pressure, the force p (1, div_P v).
    if (area_multiplier) {
      C.conservativeResize(layout.field_size(F.u), C.cols() + 1);
      C.col(C.cols() - 1) = area_variation_;
      g.conservativeResize(g.size() + 1);
      g[g.size() - 1] = 0;
    }
    // Volume: int u^n . nu = (V^0 - V^{n-1}) / tau on the u rows, so that the multiplier is a
    // normal force lambda nu in the momentum equation. The kinematic rows (Y.nu, s) =
    // tau (u.nu, s) summed over the P2 basis (which sums to 1) give int Y^n . nu = tau int u^n . nu
    // exactly, so this is dV/dX^{n-1} Y^n = V^0 - V^{n-1}: the volume of S^n up to the
    // O(|Y|^2) remainder of the linearization, which enforce_volume removes.
    if (parameters_.volume_constraint) {
      const SurfaceGeometry& geometry = surface_->geometry();
      C.conservativeResize(layout.field_size(F.u), C.cols() + 1);
      C.col(C.cols() - 1) = volume_variation(geometry);
      g.conservativeResize(g.size() + 1);
      g[g.size() - 1] = (input.volume - geometry.volume()) / input.tau;
    }
  } else {
    // Zero mean pressure: (p, 1) = 0.
    C = p1_mass_;
    g = VecX::Zero(1);
  }
  SparseMatrix bordered;
  VecX b;
  if (constrained) {
    bordered = bordered_matrix(A, layout.offset(moving_ ? F.u : F.p), C);
    b.resize(A.rows() + g.size());
    b << rhs_, g;
  }
  const SparseMatrix& system = constrained ? bordered : A;
  // A new pattern gets a new symbolic analysis (of the assembled values: MUMPS scales with them).
  if (!pattern_analyzed_) solver_->analyze(system);
  pattern_analyzed_ = true;
  solver_->factorize(system);
  // The last solution is the initial guess of an iterative solver (direct solvers ignore it).
  VecX x = last_solution_;
  SolveStats stats = solver_->solve(constrained ? b : rhs_, x);
  if (moving_ && parameters_.volume_constraint) {
    stats.iterations += enforce_volume(b.size() - 1, C.col(C.cols() - 1), input.volume, x);
  }
  if (moving_ && parameters_.conserve_momentum) {
    const VecX lambda = x.segment(A.rows(), 6);
    const VecX g_momenta = g.head(6);
    result.constraint_force = lambda.head<3>().norm();
    result.constraint_torque = lambda.tail<3>().norm();
    // The multipliers' force -C lambda does the work -lambda . C^T u^n = -lambda . g.
    result.constraint_power = -lambda.dot(g_momenta);
  }
  if (moving_ && parameters_.volume_constraint) {
    // The border's force -C lambda_V is lambda nu with lambda = -lambda_V.
    result.osmotic_pressure = -x[x.size() - 1];
    const VecX u = x.segment(layout.offset(F.u), layout.field_size(F.u));
    result.osmotic_power = result.osmotic_pressure * C.col(C.cols() - 1).dot(u);
  }
  last_solution_ = x;
  result.solve_seconds = seconds_since(start);
  result.iterations = stats.iterations;
  result.relative_residual = stats.relative_residual;
  VESICLE_CHECK(x.allFinite(), "surface flow step: the solution contains NaN or Inf");

  const auto field = [&](Index f) {
    return f >= 0 ? VecX(x.segment(layout.offset(f), layout.field_size(f))) : VecX();
  };
  result.u = field(F.u);
  result.H = field(F.H);
  result.Y = field(F.Y);
  result.phi = field(F.phi);
  result.mu = field(F.mu);
  result.lambda = field(F.lambda);
  if (area_multiplier) {
    // The border's force -C lambda_A is p (1, div_P v) with p = -lambda_A: a constant P1 field.
    const Index row = A.rows() + (parameters_.conserve_momentum ? 6 : 0);
    result.p = VecX::Constant(system_->p1.n_dofs(), -x[row]);
  } else {
    result.p = field(F.p);
  }
  return result;
}

int SurfaceFlowStep::enforce_volume(Index volume_row, const VecX& volume_variation_u, Real V0,
                                    VecX& x) {
  // The solutions for the volume row's value g_V + delta are x + delta d, d the response to a
  // unit g_V (one more substitution with the factorization). V(X^{n-1} + Y) is a cubic in Y
  // (geometry/enclosed_volume.hpp); the chord iteration with the slope int Y_d . nu at delta = 0
  // finds the delta with V(X^{n-1} + Y + delta Y_d) = V^0, its rate the relative change of the
  // slope over Y, O(|Y| |B|). So the volume of S^n is V^0 to round-off at every step, not only
  // up to the O(|Y|^2) of the linearized constraint, and the equations of the step hold as they
  // are with g_V + delta for the volume row (the drift of V^{n-1} stays 0).
  const BlockLayout& layout = system_->layout;
  VecX unit = VecX::Zero(x.size());
  unit[volume_row] = 1;
  // The last step's response is the initial guess of an iterative solver.
  VecX& d = last_volume_response_;
  const SolveStats stats = solver_->solve(unit, d);
  const Index kY = system_->fields.Y;
  const VecX Y = x.segment(layout.offset(kY), layout.field_size(kY));
  const VecX Y_d = d.segment(layout.offset(kY), layout.field_size(kY));
  const SurfaceGeometry& geometry = surface_->geometry();
  // int Y_d . nu = tau int u_d . nu = tau (the kinematic rows, as in solve()).
  const Real slope = volume_variation_u.dot(Y_d);
  constexpr int max_iterations = 20;
  Real delta = 0;
  for (int it = 0;; ++it) {
    const Real residual = volume_after(geometry, Y + delta * Y_d) - V0;
    if (std::abs(residual) <= 1e-12 * std::abs(V0)) break;
    VESICLE_CHECK(it < max_iterations,
                  "surface flow step: the volume constraint did not converge in "
                      << max_iterations << " corrections (V - V^0 = " << residual << ")");
    delta -= residual / slope;
  }
  x += delta * d;
  return stats.iterations;
}

namespace {

// One solve of the mesh equations with zero normal motion on the given surface: returns (H, Y).
std::pair<VecX, VecX> solve_mesh_equations(const DiscreteSurface& surface, LinearSolver& solver) {
  const SurfaceGeometry& geometry = surface.geometry();
  const ScalarSpace p2(surface.mesh(), LagrangeOrder::P2);
  const BlockLayout layout({{"H", &p2, 1}, {"Y", &p2, 3}});
  std::vector<BlockCoupling> couplings = all_components(layout, 0, 1);
  const auto yh = all_components(layout, 1, 0);
  const auto yy = diagonal_components(layout, 1, 1);
  couplings.insert(couplings.end(), yh.begin(), yh.end());
  couplings.insert(couplings.end(), yy.begin(), yy.end());
  SystemMatrix A(layout, couplings, ValuePositions::searched);  // assembled once
  VecX rhs = VecX::Zero(layout.size());
  const int H = layout.element_offset(0), Y = layout.element_offset(1);
  for_each_element(surface.coloring(), [&](Index t) {
    ElementMatrix L = ElementMatrix::Zero(layout.element_size(), layout.element_size());
    ElementVector r = ElementVector::Zero(layout.element_size());
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      add_mesh_redistribution(L, r, BasisAtPoint(geometry.at(t, q), geometry.tables(), q), H, Y);
    }
    A.add_element(t, L);
    add_element_vector(rhs, layout, t, r);
  });
  solver.factorize(A.matrix());
  VecX x;
  solver.solve(rhs, x);
  return {x.head(p2.n_dofs()), x.tail(3 * p2.n_dofs())};
}

}  // namespace

MeshRelaxation relax_mesh(DiscreteSurface& surface, Real tolerance, int max_iterations) {
  auto solver = make_linear_solver("mumps");
  MeshRelaxation result;
  for (int it = 0; it < max_iterations; ++it) {
    auto [H, Y] = solve_mesh_equations(surface, *solver);
    const Points update = to_points(Y);
    result.H = std::move(H);
    result.iterations = it + 1;
    result.last_max_update = update.rowwise().norm().maxCoeff();
    surface.move_nodes(update);
    if (result.last_max_update < tolerance) break;
  }
  return result;
}

VecX discrete_mean_curvature(const DiscreteSurface& surface) {
  auto solver = make_linear_solver("mumps");
  return solve_mesh_equations(surface, *solver).first;
}

}  // namespace vesicle
