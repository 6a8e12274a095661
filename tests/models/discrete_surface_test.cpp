// DiscreteSurface: one owner of the mesh, the geometry, the colouring and B_h. After a node move
// it must be the surface a fresh object on the moved nodes is; after a change of topology
// (MODEL.md 8's entry point) the steps built on it must solve on the new mesh exactly as steps
// built afresh do; and a move must not rebuild what depends on the connectivity alone.
#include "models/discrete_surface.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "common/error.hpp"
#include "linalg/make_linear_solver.hpp"
#include "linalg/umfpack_solver.hpp"
#include "mesh/icosphere.hpp"
#include "models/cahn_hilliard_step.hpp"
#include "models/initial_conditions.hpp"
#include "models/surface_flow_step.hpp"

namespace vesicle {
namespace {

const QuadratureRule& rule() { return triangle_quadrature(8); }

// A smooth displacement without symmetry: the moved surface is no longer a sphere.
Points bump(const Points& X) {
  Points Y(X.rows(), 3);
  for (Index i = 0; i < X.rows(); ++i) {
    const Vec3 x = X.row(i).transpose();
    Y.row(i) = 0.05 * Vec3(x[1] * x[2], x[0] * x[0] - 0.3, std::sin(2.0 * x[0] + x[2]))
                          .transpose();
  }
  return Y;
}

// The largest difference of everything the two surfaces hold per quadrature point (0: bitwise).
Real largest_difference(const DiscreteSurface& a, const DiscreteSurface& b) {
  const SurfaceGeometry& ga = a.geometry();
  const SurfaceGeometry& gb = b.geometry();
  Real d = (ga.nodes() - gb.nodes()).cwiseAbs().maxCoeff();
  for (Index t = 0; t < ga.n_elements(); ++t) {
    for (Index q = 0; q < ga.n_quadrature_points(); ++q) {
      const QuadraturePointGeometry& x = ga.at(t, q);
      const QuadraturePointGeometry& y = gb.at(t, q);
      d = std::max({d, (x.x - y.x).cwiseAbs().maxCoeff(), std::abs(x.JxW - y.JxW),
                    (x.nu - y.nu).cwiseAbs().maxCoeff(), (x.B - y.B).cwiseAbs().maxCoeff(),
                    std::abs(x.K - y.K), (x.grad_p2 - y.grad_p2).cwiseAbs().maxCoeff(),
                    (a.shape_operator().at(t, q) - b.shape_operator().at(t, q))
                        .cwiseAbs()
                        .maxCoeff()});
    }
  }
  return d;
}

class NodeMove : public ::testing::TestWithParam<ShapeOperatorMethod> {};

// B_h is read before the move, so afterwards it is an update of the old field, not a first
// computation: the test compares the refresh path with construction.
TEST_P(NodeMove, GivesTheSurfaceOfAFreshObjectOnTheMovedNodes) {
  const SurfaceMeshData data = make_icosphere(2);
  const DiscreteSurface original(data, rule(), GetParam());
  DiscreteSurface surface(data, rule(), GetParam());
  (void)surface.shape_operator();
  const Points Y = bump(data.nodes);
  surface.move_nodes(Y);
  const DiscreteSurface fresh({data.mesh, data.nodes + Y}, rule(), GetParam());
  EXPECT_EQ(largest_difference(surface, fresh), 0.0);
  EXPECT_EQ(surface.coloring().colors(), fresh.coloring().colors());
  EXPECT_GT(largest_difference(surface, original), 0.05)
      << "the move must change the surface, or the comparison shows nothing";

  surface.set_nodes(data.nodes);
  EXPECT_EQ(largest_difference(surface, original), 0.0);
  EXPECT_EQ(surface.topology_revision(), 0u);
}

INSTANTIATE_TEST_SUITE_P(BothShapeOperators, NodeMove,
                         ::testing::Values(ShapeOperatorMethod::p2_map,
                                           ShapeOperatorMethod::projected_normal));

// On the unit sphere B = -P. The projected normal's B_h (conjugate gradients for the L2
// projection) converges to it at second order in h, down to level 5.
TEST(ProjectedNormal, ConvergesToTheSphereShapeOperatorAtSecondOrder) {
  std::vector<Real> errors;
  for (const int level : {2, 3, 4, 5}) {
    const DiscreteSurface surface(make_icosphere(level), rule(),
                                  ShapeOperatorMethod::projected_normal);
    const SurfaceGeometry& g = surface.geometry();
    Real error = 0;
    for (Index t = 0; t < g.n_elements(); ++t) {
      for (Index q = 0; q < g.n_quadrature_points(); ++q) {
        const Mat3 exact = -g.at(t, q).P();
        error = std::max(error, (surface.shape_operator().at(t, q) - exact).norm());
      }
    }
    errors.push_back(error);
  }
  for (std::size_t k = 1; k < errors.size(); ++k) {
    EXPECT_GT(std::log2(errors[k - 1] / errors[k]), 1.8) << "levels " << k + 1 << " to " << k + 2;
  }
}

// The fields of one Cahn-Hilliard and one flow step from rest on `surface`.
struct StepFields {
  VecX phi, mu, u, p, H, Y;
  int ch_iterations, flow_iterations;  // a stale lagged factorization costs a failed GMRES
};

ModelParameters parameters() {
  ModelParameters par;
  par.eps = 0.2;  // resolved on levels 1 and 2
  par.k = {0.1, 0.02};
  return par;
}

StepFields solve_steps(const DiscreteSurface& surface, CahnHilliardStep& ch, SurfaceFlowStep& flow) {
  const Real tau = 1e-2;
  const Index n = surface.mesh().n_p2_nodes();
  const VecX phi = phi0(surface.geometry().nodes(), 5.0);
  const VecX H = discrete_mean_curvature(surface);
  const VecX zero = VecX::Zero(3 * n);
  const CahnHilliardResult c = ch.solve(phi, H, zero, tau);
  const FlowStepResult f = flow.solve({&c.phi, &c.mu, &zero, &zero, tau});
  return {c.phi, c.mu, f.u, f.p, f.H, f.Y, c.iterations, f.iterations};
}

void expect_bitwise_equal(const StepFields& a, const StepFields& b) {
  EXPECT_TRUE(a.phi == b.phi);
  EXPECT_TRUE(a.mu == b.mu);
  EXPECT_TRUE(a.u == b.u);
  EXPECT_TRUE(a.p == b.p);
  EXPECT_TRUE(a.H == b.H);
  EXPECT_TRUE(a.Y == b.Y);
  EXPECT_EQ(a.ch_iterations, b.ch_iterations);
  EXPECT_EQ(a.flow_iterations, b.flow_iterations);
}

// Level 1 replaced by level 2 under steps that have solved (and, with the lagged solvers, hold
// factors of) level 1: the next solves run on level 2 and equal those of new steps on a new
// level-2 surface bitwise.
TEST(TopologyChange, StepsSolveOnTheNewMeshAsFreshStepsDo) {
  const ModelParameters par = parameters();
  DiscreteSurface surface(make_icosphere(1), rule(), par.shape_operator);
  CahnHilliardStep ch(surface, par, make_linear_solver("lagged_umfpack"));
  SurfaceFlowStep flow(
      surface, par,
      make_linear_solver("lagged_umfpack", SurfaceFlowStep::eliminable_constraints(par)));
  solve_steps(surface, ch, flow);
  const std::uint64_t before = surface.topology_revision();

  const SurfaceMeshData level2 = make_icosphere(2);
  surface.replace(level2);
  EXPECT_EQ(surface.topology_revision(), before + 1);
  EXPECT_EQ(surface.mesh().n_triangles(), level2.mesh.n_triangles());
  const StepFields replaced = solve_steps(surface, ch, flow);
  EXPECT_EQ(flow.layout().size() + SurfaceFlowStep::eliminable_constraints(par),
            SurfaceFlowStep::system_size(level2.mesh, par));
  EXPECT_EQ(ch.layout().size(), CahnHilliardStep::system_size(level2.mesh));
  EXPECT_EQ(replaced.u.size(), 3 * level2.mesh.n_p2_nodes());

  const DiscreteSurface fresh(level2, rule(), par.shape_operator);
  EXPECT_EQ(largest_difference(surface, fresh), 0.0);
  CahnHilliardStep fresh_ch(fresh, par, make_linear_solver("lagged_umfpack"));
  SurfaceFlowStep fresh_flow(
      fresh, par,
      make_linear_solver("lagged_umfpack", SurfaceFlowStep::eliminable_constraints(par)));
  expect_bitwise_equal(replaced, solve_steps(fresh, fresh_ch, fresh_flow));
}

// A move keeps the revision, the layouts and the solvers' symbolic analyses (counted by the
// direct solvers); a change of topology makes each solver analyze the new pattern once.
TEST(TopologyChange, OnlyATopologyChangeReanalyzesThePatterns) {
  const ModelParameters par = parameters();
  const SurfaceMeshData level1 = make_icosphere(1);
  DiscreteSurface surface(level1, rule(), par.shape_operator);
  auto ch_solver = std::make_unique<UmfpackSolver>();
  auto flow_solver = std::make_unique<UmfpackSolver>();
  const UmfpackSolver& ch_direct = *ch_solver;
  const UmfpackSolver& flow_direct = *flow_solver;
  CahnHilliardStep ch(surface, par, std::move(ch_solver));
  SurfaceFlowStep flow(surface, par, std::move(flow_solver));
  const StepFields first = solve_steps(surface, ch, flow);
  EXPECT_EQ(ch_direct.analyze_count(), 1);
  EXPECT_EQ(flow_direct.analyze_count(), 1);

  surface.move_nodes(bump(level1.nodes));
  EXPECT_EQ(surface.topology_revision(), 0u);
  const StepFields moved = solve_steps(surface, ch, flow);
  EXPECT_FALSE(moved.u == first.u) << "the move must change the system";
  EXPECT_EQ(ch_direct.analyze_count(), 1);
  EXPECT_EQ(flow_direct.analyze_count(), 1);
  EXPECT_EQ(flow_direct.factorize_count(), 2);

  surface.replace(make_icosphere(2));
  solve_steps(surface, ch, flow);
  EXPECT_EQ(ch_direct.analyze_count(), 2);
  EXPECT_EQ(flow_direct.analyze_count(), 2);
}

// replace() builds the new surface before it drops the old one: a degenerate surface throws and
// leaves everything as it was.
TEST(TopologyChange, AFailedReplaceLeavesTheSurfaceUnchanged) {
  const SurfaceMeshData level1 = make_icosphere(1);
  DiscreteSurface surface(level1, rule(), ShapeOperatorMethod::projected_normal);
  SurfaceMeshData collapsed = make_icosphere(2);
  collapsed.nodes.setZero();
  EXPECT_THROW(surface.replace(collapsed), Error);
  EXPECT_EQ(surface.topology_revision(), 0u);
  const DiscreteSurface original(level1, rule(), ShapeOperatorMethod::projected_normal);
  EXPECT_EQ(largest_difference(surface, original), 0.0);
}

}  // namespace
}  // namespace vesicle
