// The tangential node motion of the mesh equation (MODEL.md 3.3): the BGN defect, and the two
// redistributions. The paper's balance moves the nodes of a surface that does not move normally
// by an amount that does not depend on tau (its P2 defect shrinks by only 0.985 to 0.998 per
// solve); the incremental redistribution keeps the previous step's tangential defect, so that
// such a surface keeps its nodes and the tangential motion scales with the normal motion.
#include <gtest/gtest.h>

#include <cmath>

#include "common/observed_order.hpp"
#include "flow_solver.hpp"
#include "geometry/nodal_normals.hpp"
#include "mesh/ellipsoid.hpp"
#include "models/bgn_defect.hpp"
#include "models/surface_flow_step.hpp"

namespace vesicle {
namespace {

// The defect is a sum of element integrals of (H nu phi_a + grad_S phi_a): over all nodes (the
// constant test function) it is int H nu, which vanishes for constant H on a closed surface,
// and against the position field Z = X it is c int x.nu + int |P|^2 = 3 c V + 2 A.
TEST(BgnDefect, SatisfiesTheIdentitiesOfTheConstantAndThePositionTestFunctions) {
  DiscreteSurface s(make_ellipsoid(2, 1.2, 1.0, 0.9), triangle_quadrature(8),
                    ShapeOperatorMethod::projected_normal);
  const SurfaceGeometry& g = s.geometry();
  const Real c = -1.7;
  const Points R = bgn_defect(g, VecX::Constant(s.mesh().n_p2_nodes(), c));
  EXPECT_LT(R.colwise().sum().norm(), 1e-12);
  const Real against_x = (R.array() * g.nodes().array()).sum();
  EXPECT_NEAR(against_x, 3 * c * g.volume() + 2 * g.area(), 1e-12);

  const Points n = nodal_normals(g);
  const Points Rt = tangential_part(R, n);
  EXPECT_LT((Rt.array() * n.array()).rowwise().sum().abs().maxCoeff(), 1e-15);
  EXPECT_LT((tangential_part(Rt, n) - Rt).cwiseAbs().maxCoeff(), 1e-15);
}

Real max_tangential(const SurfaceGeometry& g, const VecX& Y) {
  const Points y = to_points(Y);
  return tangential_part(y, nodal_normals(g)).rowwise().norm().maxCoeff();
}

// One-component vesicle (phi = 1, k 0.1) from rest on an ellipsoid whose mesh is relaxed only
// partly (20 solves), so it is out of BGN balance by about 3.5e-5 per node on level 1.
struct Ellipsoid {
  explicit Ellipsoid(MeshRedistribution redistribution)
      : surface(make_ellipsoid(1, 1.2, 1.0, 0.9), triangle_quadrature(8),
                ShapeOperatorMethod::projected_normal) {
    par.model = ReducedModel::one_component;
    par.k = {0.1, 0.1};
    par.Re = 1;
    par.redistribution = redistribution;
    H = relax_mesh(surface, 0, 20).H;
    const Index n = surface.mesh().n_p2_nodes();
    phi = VecX::Constant(n, 1.0);
    mu = VecX::Zero(n);
    zero = VecX::Zero(3 * n);
    step = std::make_unique<SurfaceFlowStep>(surface, par, testing::flow_solver(par));
  }
  FlowStepResult solve(Real tau) { return step->solve({&phi, &mu, &zero, &zero, tau, {}, &H}); }
  /// Solves with negligible normal motion, on the same nodes, each given the H of the one before.
  std::vector<Real> solves_at_rest(int n) {
    std::vector<Real> moved;
    for (int k = 0; k < n; ++k) {
      const FlowStepResult r = solve(1e-9);
      moved.push_back(r.Y.cwiseAbs().maxCoeff());
      H = r.H;
    }
    return moved;
  }
  ModelParameters par;
  DiscreteSurface surface;
  VecX H, phi, mu, zero;
  std::unique_ptr<SurfaceFlowStep> step;
};

// Incremental redistribution converges to Y = 0 (measured on level 1: max |Y| 9.1e-7, 3.8e-8,
// 1.7e-9, 7.3e-11, ..., a factor of about 24 per solve), the balance does not (3.5e-5 at every
// solve: its defect does not depend on H^{n-1}).
TEST(MeshRedistribution, IncrementalRedistributionKeepsTheNodesOfASurfaceAtRest) {
  const std::vector<Real> incremental =
      Ellipsoid(MeshRedistribution::incremental).solves_at_rest(9);
  for (std::size_t k = 1; k < incremental.size(); ++k) {
    if (incremental[k - 1] > 1e-13) EXPECT_LT(incremental[k], 0.1 * incremental[k - 1]) << k;
  }
  EXPECT_LT(incremental.back(), 1e-13);
  for (const Real moved : Ellipsoid(MeshRedistribution::balance).solves_at_rest(3)) {
    EXPECT_GT(moved, 1e-5);
  }
}

// From that rest state, one step of tau: the tangential node motion of incremental
// redistribution goes like tau^2 with the normal motion (measured 4.3e-7 at tau 1e-3, 4.4e-9 at
// 1e-4), that of the balance tends to its tau-independent jolt (4.0e-5 at both).
TEST(MeshRedistribution, IncrementalTangentialMotionScalesWithTheNormalMotion) {
  for (const MeshRedistribution redistribution :
       {MeshRedistribution::incremental, MeshRedistribution::balance}) {
    Ellipsoid e(redistribution);
    e.solves_at_rest(6);
    const std::vector<Real> taus{1e-3, 1e-4};
    std::vector<Real> tangential;
    for (const Real tau : taus) {
      tangential.push_back(max_tangential(e.surface.geometry(), e.solve(tau).Y));
    }
    const Real order = observed_orders(taus, tangential).back();
    if (redistribution == MeshRedistribution::incremental) {
      EXPECT_GT(order, 1.8);
    } else {
      EXPECT_LT(std::abs(order), 0.1);
      EXPECT_GT(tangential.back(), 1e-5);
    }
  }
}

}  // namespace
}  // namespace vesicle
