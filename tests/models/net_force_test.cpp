// Net force and momentum of the flow step (MODEL.md 3.3). b_T + b_N is minus the L2 gradient of
// the translation- and rotation-invariant energy E_GL + E_H, so in the continuous model it has no
// net force or torque, and (with gamma = 0) momentum and angular momentum are conserved. The
// discrete forces, tested with the rigid fields e_i and e_i x x, have a net force and torque
// that vanish only under refinement; conserve_momentum holds the momenta by Lagrange multipliers
// so that they cannot act on the vesicle as a whole.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "common/observed_order.hpp"
#include "linalg/make_linear_solver.hpp"
#include "mesh/ellipsoid.hpp"
#include "mesh/mesh_quality.hpp"
#include "models/cahn_hilliard_step.hpp"
#include "models/rigid_motion.hpp"
#include "models/surface_flow_step.hpp"

namespace vesicle {
namespace {

// A smooth state without any symmetry plane (a symmetric one would zero the net force by
// symmetry alone): a sheared ellipsoid, an interface along a curved line, H the discrete mean
// curvature and mu the L2 projection of the chemical potential (a Cahn-Hilliard step with m = 0
// keeps phi).
struct ForceState {
  ForceState(int level, const ModelParameters& par)
      : data(sheared_ellipsoid(level)),
        geometry(data.mesh, data.nodes, triangle_quadrature(8)),
        coloring(data.mesh),
        B(geometry, coloring, par.shape_operator),
        n(data.mesh.n_p2_nodes()),
        phi(n),
        H(discrete_mean_curvature(geometry, coloring)) {
    for (Index i = 0; i < n; ++i) {
      const Vec3 x = data.nodes.row(i).transpose();
      phi[i] = std::tanh((x[0] + 0.3 * x[1] * x[2] + 0.1) / (std::sqrt(2.0) * par.eps));
    }
    ModelParameters frozen = par;
    frozen.m = 0;
    CahnHilliardStep ch(data.mesh, frozen, make_linear_solver("umfpack"));
    mu = ch.solve(geometry, coloring, B, phi, H, VecX(), 1.0).mu;
  }
  static SurfaceMeshData sheared_ellipsoid(int level) {
    SurfaceMeshData d = make_ellipsoid(level, 1.2, 1.0, 0.8);
    for (Index i = 0; i < d.nodes.rows(); ++i) {
      const Vec3 x = d.nodes.row(i).transpose();
      d.nodes.row(i) += 0.15 * Vec3(x[1] * x[1], x[2] * x[0], x[0] * x[0] + x[1]).transpose();
    }
    return d;
  }
  SurfaceMeshData data;
  SurfaceGeometry geometry;
  ElementColoring coloring;
  ShapeOperatorField B;
  Index n;
  VecX phi, H, mu;
};

// The net force F_i = f(e_i) and torque T_i = f(e_i x (x - x_c)) of the forces f(v) = b_T(v) +
// b_N(v) of the last assembled flow system, for the curvature H: the momentum rows' right-hand
// side minus their H columns times H (u, p and Y do not enter the forces), applied to the nodal
// interpolants of the rigid fields (exact on the P2 surface).
struct NetLoad {
  Vec3 F, T;
};

NetLoad net_load(const SurfaceFlowStep& flow, const SurfaceGeometry& geometry, const VecX& H) {
  const Index n = H.size();
  VecX x = VecX::Zero(flow.layout().size());
  x.segment(flow.layout().offset(2), n) = H;
  const VecX force = flow.rhs() - flow.matrix() * x;
  const Vec3 c = centroid(geometry);
  NetLoad load{Vec3::Zero(), Vec3::Zero()};
  for (Index a = 0; a < n; ++a) {
    const Vec3 f(force[a], force[n + a], force[2 * n + a]);
    load.F += f;
    load.T += (geometry.nodes().row(a).transpose() - c).cross(f);
  }
  return load;
}

NetLoad net_load(const ForceState& s, const ModelParameters& par) {
  const VecX zero = VecX::Zero(3 * s.n);
  SurfaceFlowStep flow(s.data.mesh, par, make_linear_solver("umfpack"));
  flow.solve(s.geometry, s.coloring, s.B, {&s.phi, &s.mu, &zero, &zero, 1.0});
  return net_load(flow, s.geometry, s.H);
}

// Measured (levels 3 -> 4): GL force order 4.1, torque 3.8; phase-dependent Helfrich 2.0 and 2.0;
// constant-k Helfrich 1.95 and 2.0. H_h and B_h are second order, so 2 is what the Helfrich
// force can reach.
void expect_net_load_vanishes(const char* name, const ModelParameters& par) {
  std::vector<Real> h, F, T;
  for (int level = 1; level <= 4; ++level) {
    const ForceState s(level, par);
    const NetLoad load = net_load(s, par);
    h.push_back(mesh_quality(s.data.mesh, s.data.nodes).max_edge_length);
    F.push_back(load.F.norm());
    T.push_back(load.T.norm());
    std::printf("%s level %d h %.4e |F| %.3e |T| %.3e\n", name, level, h.back(), F.back(),
                T.back());
  }
  const Real order_F = observed_orders(h, F).back(), order_T = observed_orders(h, T).back();
  std::printf("%s: observed orders %.2f (force), %.2f (torque)\n", name, order_F, order_T);
  EXPECT_GT(order_F, 1.8);
  EXPECT_GT(order_T, 1.8);
}

ModelParameters force_parameters(Real sigma, Real k1, Real k2) {
  ModelParameters par;
  par.eps = 0.2;  // resolved from level 1 on
  par.sigma = sigma;
  par.k = {k1, k2};
  par.gamma = 0.5;  // friction only scales the momenta: tests run with it to cover the decay
  return par;
}

TEST(NetForce, GinzburgLandauVanishesUnderRefinement) {
  expect_net_load_vanishes("GL", force_parameters(1.0, 0.0, 0.0));
}

TEST(NetForce, PhaseDependentHelfrichVanishesUnderRefinement) {
  expect_net_load_vanishes("Helfrich k1 != k2", force_parameters(0.0, 0.02, 0.5));
}

TEST(NetForce, ConstantHelfrichVanishesUnderRefinement) {
  expect_net_load_vanishes("Helfrich k const", force_parameters(0.0, 0.1, 0.1));
}

// Nodal values of the rigid velocity v(x) = U + omega x x, component-blocked.
VecX rigid_field(const Points& x, const Vec3& U, const Vec3& omega) {
  const Index n = x.rows();
  VecX v(3 * n);
  for (Index a = 0; a < n; ++a) {
    const Vec3 va = U + omega.cross(x.row(a).transpose());
    for (int i = 0; i < 3; ++i) v[i * n + a] = va[i];
  }
  return v;
}

Real relative(const VecX& a, const VecX& e) { return (a - e).norm() / e.norm(); }

struct StepCase {
  StepCase() : par(force_parameters(1.0, 0.02, 0.5)), s(2, par) {}
  FlowStepResult step(bool conserve, const VecX& u_old, const VecX& w, const Momenta& target = {}) {
    ModelParameters p = par;
    p.conserve_momentum = conserve;
    flow = std::make_unique<SurfaceFlowStep>(s.data.mesh, p, make_linear_solver("umfpack"));
    return flow->solve(s.geometry, s.coloring, s.B, {&s.phi, &s.mu, &u_old, &w, tau, target});
  }
  ModelParameters par;
  ForceState s;
  Real tau = 0.01;
  std::unique_ptr<SurfaceFlowStep> flow;
};

// One step from rest (u^{n-1} = w = 0) tested with v = e_i reads (1/tau + gamma) int u^n = F:
// without conservation the vesicle gains exactly tau F / (1 + gamma tau), F with the new H^n.
TEST(MomentumConservation, WithoutItTheStepGainsTheNetForce) {
  StepCase c;
  const VecX zero = VecX::Zero(3 * c.s.n);
  const FlowStepResult r = c.step(false, zero, zero);
  const Vec3 gained = momenta(c.s.geometry, r.u).linear;
  const Vec3 expected = c.tau * net_load(*c.flow, c.s.geometry, r.H).F / (1 + c.par.gamma * c.tau);
  std::printf("momentum gained %.6e, tau F / (1 + gamma tau) %.6e\n", gained.norm(),
              expected.norm());
  EXPECT_LT((gained - expected).norm(), 1e-9 * expected.norm());
  EXPECT_EQ(r.constraint_force, 0.0);
}

// With the constraints, the same step from rest keeps int u^n = 0, so the momentum rows tested
// with v = e_i read lambda_i |S| = F_i: the multiplier is the uniform force density that
// cancels the net discrete force (F with the new H^n), and its power on u^n is zero.
TEST(MomentumConservation, TheMultiplierCancelsTheNetForce) {
  StepCase c;
  const VecX zero = VecX::Zero(3 * c.s.n);
  const FlowStepResult r = c.step(true, zero, zero);
  const Vec3 F = net_load(*c.flow, c.s.geometry, r.H).F;
  const Real area = c.s.geometry.area();
  std::printf("|lambda| |S| %.9e, |F| %.9e, momentum %.2e\n", r.constraint_force * area,
              F.norm(), momenta(c.s.geometry, r.u).linear.norm());
  EXPECT_LT(std::abs(r.constraint_force * area - F.norm()), 1e-9 * F.norm());
  EXPECT_LT(momenta(c.s.geometry, r.u).linear.norm(), 1e-12 * F.norm());
  EXPECT_EQ(r.constraint_power, 0.0);
}

// The translation part of the correction is the Lagrange-multiplier solution because the step is
// Galilean invariant: adding a constant c to u^{n-1} (w kept) adds c / (1 + gamma tau) to u^n
// and tau times that to Y^n, and changes neither p^n nor H^n.
TEST(MomentumConservation, TheStepIsGalileanInvariant) {
  StepCase c;
  const VecX zero = VecX::Zero(3 * c.s.n);
  const Vec3 shift(0.3, -0.2, 0.1);
  const VecX constant = rigid_field(c.s.data.nodes, shift, Vec3::Zero());
  const FlowStepResult base = c.step(false, zero, zero);
  const FlowStepResult moved = c.step(false, constant, zero);
  const Real d = 1.0 / (1.0 + c.par.gamma * c.tau);
  const Real du = relative(moved.u - base.u, d * constant);
  const Real dY = relative(moved.Y - base.Y, c.tau * d * constant);
  const Real dp = relative(moved.p, base.p), dH = relative(moved.H, base.H);
  std::printf("Galilean shift: u %.2e Y %.2e p %.2e H %.2e\n", du, dY, dp, dH);
  EXPECT_LT(std::max({du, dY, dp, dH}), 1e-9);
}

// With conservation and the target of a simulation, those of u^{n-1} times 1/(1 + gamma tau),
// the momenta of u^n are the target, from a start that has both momenta (a rigid motion on top
// of the flow of one step).
TEST(MomentumConservation, MomentaChangeOnlyByFriction) {
  StepCase c;
  const VecX zero = VecX::Zero(3 * c.s.n);
  const VecX u_old =
      c.step(false, zero, zero).u + rigid_field(c.s.data.nodes, {0.2, 0.1, -0.3}, {0.5, -0.4, 0.3});
  const Momenta before = momenta(c.s.geometry, u_old);
  const Real d = 1.0 / (1.0 + c.par.gamma * c.tau);
  const FlowStepResult free = c.step(false, u_old, u_old);
  const FlowStepResult held = c.step(true, u_old, u_old, {d * before.linear, d * before.angular});
  const Momenta after = momenta(c.s.geometry, held.u), drifted = momenta(c.s.geometry, free.u);
  const Real eP = (after.linear - d * before.linear).norm() / before.linear.norm();
  const Real eL = (after.angular - d * before.angular).norm() / before.angular.norm();
  const Real fP = (drifted.linear - d * before.linear).norm() / before.linear.norm();
  const Real fL = (drifted.angular - d * before.angular).norm() / before.angular.norm();
  std::printf("relative momentum error %.2e (free step %.2e), angular %.2e (free step %.2e)\n",
              eP, fP, eL, fL);
  EXPECT_LT(std::max(eP, eL), 1e-12);
  EXPECT_GT(std::min(fP, fL), 1e-6);  // the free step does change them: the test can fail
}

}  // namespace
}  // namespace vesicle
