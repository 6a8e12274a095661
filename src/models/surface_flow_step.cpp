#include "models/surface_flow_step.hpp"

#include <cmath>

#include "common/error.hpp"
#include "common/stopwatch.hpp"
#include "geometry/enclosed_volume.hpp"
#include "linalg/bordered_matrix.hpp"
#include "geometry/nodal_normals.hpp"
#include "linalg/make_linear_solver.hpp"
#include "models/bgn_defect.hpp"
#include "models/material_functions.hpp"

namespace vesicle {

namespace {


// Field indices of the two layouts.
constexpr Index kU = 0, kP = 1, kH = 2, kY = 3;  // moving: u, p, H, Y
constexpr Index kLambda = 2;                     // stationary: u, p, lambda

// Local (element) numbering of the dense element matrix: u (i*6+a), p (c), H/lambda (b), Y.
constexpr int lu(int i, int a) { return 6 * i + a; }
constexpr int lp(int c) { return 18 + c; }
constexpr int lh(int b) { return 21 + b; }
constexpr int ly(int i, int a) { return 27 + 6 * i + a; }
constexpr int kLocalMoving = 45;
constexpr int kLocalStationary = 27;
// The mesh-only system of relax_mesh: H (b), Y (6 + i*6 + a).
constexpr int mh(int b) { return b; }
constexpr int my(int i, int a) { return 6 + 6 * i + a; }

using LocalMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic>;
using Mat66 = Eigen::Matrix<double, 6, 6>;

// The mesh equations (MODEL.md 3.3, last two lines) at one quadrature point:
//   rows s_c: (Y.nu, s) - tau_u (u.nu, s)     rows Z_(a,i): (H nu, Z) + (grad_C Y, grad_C Z)
//   rhs Z: -(grad_C X, grad_C Z) = -(P, grad_C Z) = -grad_S phi_a . e_i  (grad_C X = P exactly)
template <class RowS, class RowZ, class ColH, class ColY>
void add_mesh_equations(LocalMatrix& L, Eigen::VectorXd& r, const QuadraturePointGeometry& g,
                        const Eigen::Matrix<double, 6, 1>& N, RowS row_s, RowZ row_z, ColH col_h,
                        ColY col_y) {
  const Real w = g.JxW;
  for (int a = 0; a < 6; ++a) {
    for (int b = 0; b < 6; ++b) {
      const Real NN = w * N[a] * N[b];
      const Real GG = w * g.grad_p2.col(a).dot(g.grad_p2.col(b));
      for (int i = 0; i < 3; ++i) {
        L(row_s(a), col_y(i, b)) += NN * g.nu[i];
        L(row_z(i, a), col_h(b)) += NN * g.nu[i];
        L(row_z(i, a), col_y(i, b)) += GG;
      }
    }
    for (int i = 0; i < 3; ++i) r[row_z(i, a)] -= w * g.grad_p2(i, a);
  }
}

void scatter(SystemMatrix& A, Index t, const std::vector<BlockCoupling>& couplings,
             const std::vector<int>& field_start, const LocalMatrix& L) {
  const BlockLayout& layout = A.layout();
  for (const BlockCoupling& c : couplings) {
    const int nr = layout.field(c.row_field).space->dofs_per_element();
    const int nc = layout.field(c.col_field).space->dofs_per_element();
    const int r0 = field_start[c.row_field] + c.row_component * nr;
    const int c0 = field_start[c.col_field] + c.col_component * nc;
    A.add(t, c.row_field, c.row_component, c.col_field, c.col_component,
          L.block(r0, c0, nr, nc));
  }
}

void scatter_rhs(VecX& rhs, const BlockLayout& layout, Index t,
                 const std::vector<int>& field_start, const Eigen::VectorXd& r) {
  for (Index f = 0; f < layout.n_fields(); ++f) {
    const ScalarSpace& space = *layout.field(f).space;
    const auto dofs = space.element_dofs(t);
    for (int c = 0; c < layout.field(f).components; ++c) {
      for (int a = 0; a < space.dofs_per_element(); ++a) {
        rhs[layout.global(f, c, dofs[a])] +=
            r[field_start[f] + c * space.dofs_per_element() + a];
      }
    }
  }
}

std::vector<BlockCoupling> flow_couplings(const BlockLayout& layout, bool moving) {
  std::vector<BlockCoupling> c = all_components(layout, kU, kU);
  auto append = [&c](const std::vector<BlockCoupling>& more) {
    c.insert(c.end(), more.begin(), more.end());
  };
  append(all_components(layout, kU, kP));
  append(all_components(layout, kP, kU));
  if (moving) {
    append(all_components(layout, kU, kH));
    append(all_components(layout, kH, kU));
    append(all_components(layout, kH, kY));
    append(all_components(layout, kY, kH));
    append(diagonal_components(layout, kY, kY));
  } else {
    append(all_components(layout, kU, kLambda));
    append(all_components(layout, kLambda, kU));
  }
  return c;
}

BlockLayout make_layout(const ScalarSpace& p2, const ScalarSpace& p1, bool moving) {
  if (moving) return BlockLayout({{"u", &p2, 3}, {"p", &p1, 1}, {"H", &p2, 1}, {"Y", &p2, 3}});
  return BlockLayout({{"u", &p2, 3}, {"p", &p1, 1}, {"lambda", &p2, 1}});
}

}  // namespace

SurfaceFlowStep::System::System(const TriangleMesh& mesh, bool moving)
    : p2(mesh, LagrangeOrder::P2),
      p1(mesh, LagrangeOrder::P1),
      layout(make_layout(p2, p1, moving)),
      couplings(flow_couplings(layout, moving)),
      matrix(layout, couplings) {}

SurfaceFlowStep::SurfaceFlowStep(const DiscreteSurface& surface,
                                 const ModelParameters& parameters,
                                 std::unique_ptr<LinearSolver> solver)
    : surface_(&surface),
      parameters_(parameters),
      moving_(parameters.surface_moves()),
      system_(std::make_unique<System>(surface.mesh(), moving_)),
      topology_revision_(surface.topology_revision()),
      solver_(std::move(solver)) {
  VESICLE_CHECK(solver_ != nullptr, "surface flow step needs a linear solver");
}

void SurfaceFlowStep::follow_topology() {
  if (surface_->topology_revision() == topology_revision_) return;
  system_ = std::make_unique<System>(surface_->mesh(), moving_);
  topology_revision_ = surface_->topology_revision();
  pattern_analyzed_ = false;
  last_solution_.resize(0);
  last_volume_response_.resize(0);
}

Index SurfaceFlowStep::system_size(const TriangleMesh& mesh, const ModelParameters& parameters) {
  const Index n2 = mesh.n_p2_nodes(), n1 = mesh.n_vertices();
  return parameters.surface_moves() ? 7 * n2 + n1 + eliminable_constraints(parameters)
                                    : 4 * n2 + n1 + 1;
}

int SurfaceFlowStep::eliminable_constraints(const ModelParameters& parameters) {
  if (!parameters.surface_moves()) return 0;
  return (parameters.conserve_momentum ? 6 : 0) + (parameters.volume_constraint ? 1 : 0);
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
  const Real tau = in.tau;
  const Real s = par.s_tilde();
  const Real eps = par.eps;
  const bool phase = par.has_phase_field();
  const bool gl = par.gl_normal_force && phase;
  const std::vector<int> start = moving_ ? std::vector<int>{0, 18, 21, 27}
                                         : std::vector<int>{0, 18, 21};
  const int n_local = moving_ ? kLocalMoving : kLocalStationary;
  matrix.set_zero();
  rhs_ = VecX::Zero(layout.size());
  p1_mass_ = VecX::Zero(p1.n_dofs());

  for_each_element(surface_->coloring(), [&](Index t) {
    LocalMatrix L = LocalMatrix::Zero(n_local, n_local);
    Eigen::VectorXd r = Eigen::VectorXd::Zero(n_local);
    Eigen::Vector3d p1_local = Eigen::Vector3d::Zero();
    const auto dofs = p2.element_dofs(t);
    const auto phi_e = element_values(*in.phi, dofs);
    const auto mu_e = element_values(*in.mu, dofs);
    const auto uold_e = element_vectors(*in.u_old, n2, dofs);
    const auto w_e = element_vectors(*in.w, n2, dofs);
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const QuadraturePointGeometry& g = geometry.at(t, q);
      const Eigen::Matrix<double, 6, 1>& N = geometry.tables().p2_values[q];
      const Eigen::Matrix<double, 3, 1>& N1 = geometry.tables().p1_values[q];
      const auto& G = g.grad_p2;
      const Real JxW = g.JxW;
      const Mat3 P = g.P();
      const Real phi = N.dot(phi_e);
      const Vec3 grad_phi = G * phi_e;
      const Real mu = N.dot(mu_e);
      const Vec3 w = w_e.transpose() * N;
      const Vec3 u_old = uold_e.transpose() * N;
      const Mat3& Bm = B.at(t, q);
      const Real k = par.k.value(phi), dk = par.k.derivative(phi);
      const Real H0 = par.H0.value(phi), dH0 = par.H0.derivative(phi);
      const Real trB = Bm.trace();
      const Real beta = Bm.squaredNorm() - 0.5 * trB * (trB - H0);
      const Real g_gl = 0.5 * eps * grad_phi.squaredNorm() + double_well(phi) / eps;
      // f = k (H - H0) = k H + f0; grad f0 = -(H0 k' + k H0') grad phi.
      const Real f0 = -k * H0;
      const Vec3 grad_f0 = -(H0 * dk + k * dH0) * grad_phi;
      const Real normal_rhs_density = gl ? -s * eps * grad_phi.dot(Bm * grad_phi) : 0.0;

      // grad_S(v.nu) for v = phi_a e_i: nu_i grad phi_a - phi_a B e_i (geometric B of the map).
      Eigen::Matrix<double, 3, 18> grad_vn;
      for (int i = 0; i < 3; ++i) {
        for (int a = 0; a < 6; ++a) {
          grad_vn.col(lu(i, a)) = g.nu[i] * G.col(a) - N[a] * g.B.col(i);
        }
      }
      // The scalar 6 x 6 operators of this point, each used by several component blocks.
      const Eigen::Matrix<double, 6, 1> NJ = JxW * N;
      const Mat66 NN = NJ * N.transpose();                   // JxW phi_a phi_b
      const Mat66 GG = JxW * (G.transpose() * G);            // JxW grad phi_a . grad phi_b
      // time derivative, friction, advection grad_w u (componentwise): the same for all i
      const Mat66 uu_diagonal =
          (1.0 / tau + par.gamma) * NN + NJ * (G.transpose() * w).transpose();
      const Real inv_Re = 1.0 / par.Re;
      for (int i = 0; i < 3; ++i) {
        L.block<6, 6>(lu(i, 0), lu(i, 0)) += uu_diagonal;
        // (2/Re)(sigma(u), grad_P v) = (1/Re)[P_ij grad phi_a . grad phi_b + d_j phi_a d_i phi_b]
        for (int j = 0; j < 3; ++j) {
          L.block<6, 6>(lu(i, 0), lu(j, 0)) +=
              (P(i, j) * inv_Re) * GG + (JxW * inv_Re) * G.row(j).transpose() * G.row(i);
        }
        // pressure -(p, div_P v) and continuity -(div_P u, q), div_P(phi_a e_i) = d_i phi_a
        const Eigen::Matrix<double, 6, 3> d = -JxW * G.row(i).transpose() * N1.transpose();
        L.block<6, 3>(lu(i, 0), lp(0)) += d;
        L.block<3, 6>(lp(0), lu(i, 0)) += d.transpose();
      }
      for (int a = 0; a < 6; ++a) {
        for (int i = 0; i < 3; ++i) {
          r[lu(i, a)] += JxW * N[a] * u_old[i] / tau;
          if (phase) {
            r[lu(i, a)] += JxW * mu * grad_phi[i] * N[a];  // b_T = mu grad phi
          }
          if (moving_) {
            const int row = lu(i, a);
            r[row] += JxW * (grad_f0.dot(grad_vn.col(row)) - f0 * beta * N[a] * g.nu[i] +
                             normal_rhs_density * N[a] * g.nu[i]);
          }
        }
      }
      if (moving_) {
        // f = k H: grad(k phi_b) = k grad phi_b + phi_b k' grad phi (column b).
        const Eigen::Matrix<double, 3, 6> grad_kH = k * G + (dk * grad_phi) * N.transpose();
        const Real normal_density = k * beta - (gl ? s * g_gl : 0.0);
        Eigen::Matrix<double, 18, 1> nu_N;  // (v.nu) of v = phi_a e_i, row lu(i, a)
        for (int i = 0; i < 3; ++i) nu_N.segment<6>(lu(i, 0)) = g.nu[i] * N;
        L.block<18, 6>(lu(0, 0), lh(0)) +=
            JxW * (normal_density * nu_N * N.transpose() - grad_vn.transpose() * grad_kH);
        for (int i = 0; i < 3; ++i) {
          // kinematic row, scaled by tau: (Y.nu, s) - tau (u.nu, s)
          L.block<6, 6>(lh(0), lu(i, 0)) -= (tau * g.nu[i]) * NN;
        }
        add_mesh_equations(
            L, r, g, N, [](int a) { return lh(a); }, [](int i, int a) { return ly(i, a); },
            [](int b) { return lh(b); }, [](int i, int b) { return ly(i, b); });
      } else {
        for (int i = 0; i < 3; ++i) {
          L.block<6, 6>(lu(i, 0), lh(0)) += g.nu[i] * NN;  // (lambda, v.nu)
          L.block<6, 6>(lh(0), lu(i, 0)) += g.nu[i] * NN;  // (u.nu, s) = 0 (NN is symmetric)
        }
        p1_local += JxW * N1;
      }
    }
    scatter(matrix, t, system_->couplings, start, L);
    scatter_rhs(rhs_, layout, t, start, r);
    if (!moving_) {
      const auto& tri = p1.mesh().triangle(t);
      for (int c = 0; c < 3; ++c) p1_mass_[tri[c]] += p1_local[c];
    }
  });
  if (moving_ && par.redistribution == MeshRedistribution::incremental) {
    // Keep the tangential defect of (H^{n-1}, X^{n-1}): Y = 0 then solves a step at rest, and
    // in motion the nodes keep the balance they had, to first order in Y.
    VESICLE_CHECK(in.H_old != nullptr, "surface flow step: incremental redistribution needs H^{n-1}");
    const Points defect =
        tangential_part(bgn_defect(geometry, *in.H_old), nodal_normals(geometry));
    rhs_.segment(layout.offset(kY), layout.field_size(kY)) += to_blocked(defect);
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
  const SparseMatrix& A = system_->matrix.matrix();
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
    // Volume: int u^n . nu = (V^0 - V^{n-1}) / tau on the u rows, so that the multiplier is a
    // normal force lambda nu in the momentum equation. The kinematic rows (Y.nu, s) =
    // tau (u.nu, s) summed over the P2 basis (which sums to 1) give int Y^n . nu = tau int u^n . nu
    // exactly, so this is dV/dX^{n-1} Y^n = V^0 - V^{n-1}: the volume of S^n up to the
    // O(|Y|^2) remainder of the linearization, which enforce_volume removes.
    if (parameters_.volume_constraint) {
      const SurfaceGeometry& geometry = surface_->geometry();
      C.conservativeResize(layout.field_size(kU), C.cols() + 1);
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
    bordered = bordered_matrix(A, layout.offset(moving_ ? kU : kP), C);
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
    const VecX u = x.segment(layout.offset(kU), layout.field_size(kU));
    result.osmotic_power = result.osmotic_pressure * C.col(C.cols() - 1).dot(u);
  }
  last_solution_ = x;
  result.solve_seconds = seconds_since(start);
  result.iterations = stats.iterations;
  result.relative_residual = stats.relative_residual;
  VESICLE_CHECK(x.allFinite(), "surface flow step: the solution contains NaN or Inf");

  result.u = x.segment(layout.offset(kU), layout.field_size(kU));
  result.p = x.segment(layout.offset(kP), layout.field_size(kP));
  if (moving_) {
    result.H = x.segment(layout.offset(kH), layout.field_size(kH));
    result.Y = x.segment(layout.offset(kY), layout.field_size(kY));
  } else {
    result.lambda = x.segment(layout.offset(kLambda), layout.field_size(kLambda));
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
  SystemMatrix A(layout, couplings);
  VecX rhs = VecX::Zero(layout.size());
  const std::vector<int> start{0, 6};
  for_each_element(surface.coloring(), [&](Index t) {
    LocalMatrix L = LocalMatrix::Zero(24, 24);
    Eigen::VectorXd r = Eigen::VectorXd::Zero(24);
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      add_mesh_equations(
          L, r, geometry.at(t, q), geometry.tables().p2_values[q], [](int a) { return mh(a); },
          [](int i, int a) { return my(i, a); }, [](int b) { return mh(b); },
          [](int i, int b) { return my(i, b); });
    }
    scatter(A, t, couplings, start, L);
    scatter_rhs(rhs, layout, t, start, r);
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
