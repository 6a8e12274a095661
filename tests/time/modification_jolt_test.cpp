// The BGN jolt after a mesh modification (MODEL.md 8): a refined mesh is not in BGN balance, so
// with redistribution = balance the steps after a refinement move the nodes tangentially by an
// amount that does not scale with tau. The incremental redistribution keeps the refined mesh's
// tangential defect, but not its normal one: the first step still jolts unless H^{n-1} is made
// the curvature identity's H on the refined mesh. After that the solution still settles on the
// refined mesh for several steps, which the adaptive step must not take for a time error. About
// 3 min: validation.
#include <gtest/gtest.h>

#include <cmath>
#include <array>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "flow_solver.hpp"
#include "geometry/nodal_normals.hpp"
#include "linalg/make_linear_solver.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/newest_vertex_bisection.hpp"
#include "models/adaptation_marking.hpp"
#include "models/cahn_hilliard_step.hpp"
#include "models/energies.hpp"
#include "models/initial_conditions.hpp"
#include "models/surface_flow_step.hpp"
#include "models/surface_modification.hpp"
#include "time/step_diagnostics.hpp"
#include "time/time_step_controller.hpp"

namespace vesicle {
namespace {

// What one coupled step (MODEL.md 3.4) did: the tangential node motion max |Y - tau (u.n) n| (n
// the nodal normal on S^{n-1}) and r^n = (E^n - E^{n-1})/tau + D^n.
struct StepMeasures {
  Real tangential, residual;
};

// The pre-relaxed sphere of a level (20 relaxation solves) and its H^0, shared by every run.
struct RelaxedSphere {
  SurfaceMeshData data;
  VecX H;
};
const RelaxedSphere& relaxed_sphere(int level) {
  static std::map<int, RelaxedSphere> spheres;
  if (!spheres.contains(level)) {
    DiscreteSurface s(make_icosphere(level), triangle_quadrature(8),
                      ShapeOperatorMethod::projected_normal);
    VecX H = relax_mesh(s, 0, 20).H;
    spheres[level] = RelaxedSphere{{s.mesh(), s.geometry().nodes()}, std::move(H)};
  }
  return spheres[level];
}

// phi0 (eps 0.1) on the relaxed sphere, stepped by hand as time/Simulation does.
struct CoupledRun {
  explicit CoupledRun(MeshRedistribution redistribution, int level = 2)
      : par(parameters(redistribution)),
        surface(relaxed_sphere(level).data, triangle_quadrature(8), par.shape_operator) {
    fields.H = relaxed_sphere(level).H;
    const Index n = surface.mesh().n_p2_nodes();
    fields.phi = phi0(surface.geometry().nodes(), 1.0 / (std::sqrt(2.0) * par.eps));
    fields.mu = VecX::Zero(n);
    fields.u = VecX::Zero(3 * n);
    fields.p = VecX::Zero(surface.mesh().n_vertices());
    fields.Y = VecX::Zero(3 * n);
    ch = std::make_unique<CahnHilliardStep>(surface, par, make_linear_solver("umfpack"));
    flow = std::make_unique<SurfaceFlowStep>(surface, par, testing::flow_solver(par));
  }
  static ModelParameters parameters(MeshRedistribution redistribution) {
    ModelParameters par;
    par.eps = 0.1;
    par.k = {0.1, 0.02};
    par.redistribution = redistribution;
    return par;
  }
  Real energy() const { return total_energy(surface.geometry(), fields, par); }
  // The fields of one step of length tau from the current ones (not taken).
  SurfaceFields solve(Real tau) {
    const VecX w = fields.u - fields.Y / tau;
    const CahnHilliardResult c = ch->solve(fields.phi, fields.H, w, tau);
    const FlowStepResult f = flow->solve({&c.phi, &c.mu, &fields.u, &w, tau, {}, &fields.H});
    return {c.phi, c.mu, f.u, f.p, f.H, f.Y};
  }
  void take(const SurfaceFields& next) {
    surface.move_nodes(to_points(next.Y));
    fields = next;
  }
  StepMeasures step(Real tau) {
    const Real E_old = energy();
    const SurfaceFields next = solve(tau);
    StepDiagnostics d;
    measure_dissipation(surface.geometry(), next, par, d);
    const Points n = nodal_normals(surface.geometry());
    const Points Y = to_points(next.Y), u = to_points(next.u);
    Real tangential = 0;
    for (Index j = 0; j < Y.rows(); ++j) {
      const Vec3 normal = n.row(j).transpose();
      const Vec3 y = Y.row(j).transpose() - tau * normal.dot(u.row(j).transpose()) * normal;
      tangential = std::max(tangential, y.norm());
    }
    take(next);
    return {tangential, (energy() - E_old) / tau + d.dissipation};
  }
  // The interface band refined (delta 0.1, one buffer layer) until its elements are below h
  // (default 2 eps). recompute_H: then H^{n-1} is the curvature identity's H on the refined mesh.
  void refine_band(bool recompute_H, Real h = 0) {
    NewestVertexBisection bisection(surface.mesh(), surface.geometry().nodes());
    MarkingParameters marking;
    marking.interface_h = h > 0 ? h : 2 * par.eps;
    marking.curvature_bound = 1e9;
    for (;;) {
      std::vector<int> generation(surface.mesh().n_triangles());
      for (Index t = 0; t < surface.mesh().n_triangles(); ++t) {
        generation[t] = bisection.generation(t);
      }
      const AdaptationMarks marks = mark_adaptation(surface, fields.phi, generation, marking);
      if (marks.refine.empty()) break;
      modify_surface(surface, fields, bisection.refine(marks.refine));
    }
    if (recompute_H) fields.H = discrete_mean_curvature(surface);
  }
  ModelParameters par;
  DiscreteSurface surface;
  SurfaceFields fields;
  std::unique_ptr<CahnHilliardStep> ch;
  std::unique_ptr<SurfaceFlowStep> flow;
};

// Two steps at tau from phi0 on level 2, then the band refined (320 -> about 1150 triangles), then
// two more steps; the same run without the refinement alongside. Measured (tau 1e-3, 1e-4,
// 1e-5), |Y_t| of the first step after the refinement, uniform -> refined:
//   balance                     6.9e-6 -> 5.6e-6, 1.8e-6 -> 5.4e-6, 1.7e-6 -> 5.5e-6
//   incremental                 4.2e-6 -> 6.3e-6, 4.4e-8 -> 3.4e-6, 4.5e-10 -> 3.4e-6
//   incremental, H recomputed   4.2e-6 -> 4.5e-6, 4.4e-8 -> 1.6e-7, 4.5e-10 -> 3.1e-8
// and of the second step, incremental: 5.9e-6, 2.9e-7, 1.1e-8 (uniform 5.6e-6, 5.9e-8, 6.0e-10).
// So the balance jolts at every step on the refined mesh (its rest motion, 3 times the coarse
// one's); the incremental redistribution jolts once, by as much as the balance, because the H
// carried over from the coarse mesh is not the curvature identity's H on the refined one: H^n
// jumps to it and the nodes with it, and r^n takes the E_H jump divided by tau (r^n 103 at
// tau 1e-5, 1.0e-3 in E). Taking H^{n-1} = discrete_mean_curvature on the refined mesh moves that
// jump into the modification and takes the step's |Y_t| down by 20 (tau 1e-4) and 110 (1e-5);
// what is left of r^n (-8.1, -2.0) is the phase field's transient on the finer mesh (uniform:
// -1.3e-2, -1.3e-3), the same with every redistribution. The margins below are a factor of 2 to 5
// inside the measured ratios.
TEST(ModificationJolt, IncrementalRedistributionJoltsOnceUnlessHIsRecomputed) {
  struct Case {
    const char* name;
    MeshRedistribution redistribution;
    bool recompute_H;
  };
  const std::vector<Real> taus{1e-4, 1e-5};
  std::map<std::string, std::vector<std::array<StepMeasures, 4>>> measured;
  for (const Case& c : {Case{"balance", MeshRedistribution::balance, false},
                        Case{"incremental", MeshRedistribution::incremental, false},
                        Case{"recomputed", MeshRedistribution::incremental, true}}) {
    for (const Real tau : taus) {
      CoupledRun uniform(c.redistribution), refined(c.redistribution);
      for (int n = 0; n < 2; ++n) {
        uniform.step(tau);
        refined.step(tau);
      }
      const Index before = refined.surface.mesh().n_triangles();
      const Real E_before = refined.energy();
      refined.refine_band(c.recompute_H);
      const Real E_jump = refined.energy() - E_before;
      const StepMeasures u = uniform.step(tau), r = refined.step(tau);
      const StepMeasures u2 = uniform.step(tau), r2 = refined.step(tau);
      measured[c.name].push_back({u, r, u2, r2});
      std::printf("%s tau %.0e (%d -> %d triangles, E jump %.3e): |Y_t| %.3e uniform %.3e "
                  "refined, next %.3e %.3e; r^n %.3e uniform %.3e refined, next %.3e %.3e\n",
                  c.name, tau, before, refined.surface.mesh().n_triangles(), E_jump,
                  u.tangential, r.tangential, u2.tangential, r2.tangential, u.residual,
                  r.residual, u2.residual, r2.residual);
    }
  }
  enum { uniform, refined, uniform_next, refined_next };
  for (const char* name : {"balance", "incremental"}) {
    SCOPED_TRACE(name);
    const auto& m = measured[name];
    // The jolt: the same |Y_t| at both taus, well above the unrefined step's.
    const Real ratio = m[1][refined].tangential / m[0][refined].tangential;
    EXPECT_GT(ratio, 0.8);
    EXPECT_LT(ratio, 1.25);
    for (const auto& step : m) EXPECT_GT(step[refined].tangential, 2 * step[uniform].tangential);
  }
  const auto& balance = measured["balance"];
  const auto& incremental = measured["incremental"];
  const auto& recomputed = measured["recomputed"];
  // The balance keeps jolting; the incremental redistribution's next step scales with tau again.
  EXPECT_GT(balance[1][refined_next].tangential, 0.5 * balance[0][refined_next].tangential);
  EXPECT_LT(incremental[1][refined_next].tangential,
            0.1 * incremental[0][refined_next].tangential);
  for (std::size_t k = 0; k < taus.size(); ++k) {
    EXPECT_LT(recomputed[k][refined].tangential, 0.2 * incremental[k][refined].tangential) << k;
  }
  EXPECT_LT(recomputed[1][refined].tangential, 0.5 * recomputed[0][refined].tangential);
  // r^n: the E_H jump divided by tau with H carried over, not with H recomputed.
  EXPECT_GT(std::abs(incremental[1][refined].residual),
            10 * std::abs(recomputed[1][refined].residual));
}

// The adaptive step through a refinement of a resolved interface: level 3 (h_T about 0.15,
// 1.5 eps) with the band refined to h_T <= eps (1,280 -> about 3,700 triangles) after four steps.
// (a) The estimate of the second step after it, 0.5 max(|dphi_n - dphi_{n-1}|, |du_n -
// du_{n-1}|), is about the same at tau 1e-3 and 1e-4 (measured 5.1e-3 and 5.5e-3), where the
// unrefined run's falls by 11 (7.2e-4, 6.5e-5): not a time error, so cutting tau cannot meet
// the tolerance, it only slows the run. (b) From tau 1e-3 with tolerance 1e-3: without
// settling the second step after the refinement and its retry are rejected (tau cut to
// 3.05e-4; by t = 0.02, 3 rejections and tau down to 2.0e-4); with it (the default) none is, tau
// stays 1e-3 for 5 steps and then grows. Each run stops once it has shown its case. (On level 2,
// with the interface under-resolved before the refinement, the refined estimate falls by 2.8
// from tau 1e-3 to 1e-4 and outlasts the 10 settling steps: one rejection after them.)
TEST(ModificationJolt, TheAdaptiveStepSettlesAtItsTauAfterARefinement) {
  const int level = 3;
  const Real h = 0.1;
  std::map<Real, std::array<Real, 2>> estimate;  // tau -> {unrefined, refined}
  for (const Real tau : {1e-3, 1e-4}) {
    for (const bool refine : {false, true}) {
      CoupledRun run(MeshRedistribution::incremental, level);
      for (int n = 0; n < 4; ++n) run.step(tau);
      if (refine) run.refine_band(true, h);
      // The controller's estimate, every step accepted at this tau.
      TimeStepSettings ts;
      ts.adaptive = true;
      ts.tau = tau;
      ts.tolerance = 1e9;
      TimeStepController controller(ts);
      for (int k = 0; k < 2; ++k) {
        const SurfaceFields next = run.solve(tau);
        estimate[tau][refine] = controller.judge(run.fields, next, tau).error;
        run.take(next);
      }
    }
    std::printf("tau %.0e: estimate of the second step %.2e unrefined, %.2e refined\n", tau,
                estimate[tau][0], estimate[tau][1]);
  }
  EXPECT_GT(estimate[1e-3][0], 5 * estimate[1e-4][0]) << "unrefined: a time error";
  EXPECT_LT(estimate[1e-3][1], 2 * estimate[1e-4][1]) << "refined: not falling with tau";
  EXPECT_GT(estimate[1e-3][1], 3 * estimate[1e-3][0]);

  for (const int settling : {0, 10}) {
    TimeStepSettings ts;
    ts.adaptive = true;
    ts.tau = 1e-3;
    ts.tolerance = 1e-3;
    ts.settling_steps = settling;
    TimeStepController controller(ts);
    CoupledRun run(MeshRedistribution::incremental, level);
    Real t = 0, tau_at_refinement = 0, smallest_after = 1;
    int steps = 0, rejected_after = 0;
    // Until what is asserted below has happened (or t = 0.02).
    const auto decided = [&] {
      if (tau_at_refinement == 0) return false;
      return settling == 0 ? rejected_after > 0 && smallest_after < 0.5 * tau_at_refinement
                           : controller.tau() > tau_at_refinement;
    };
    while (t < 0.02 && !decided()) {
      if (steps == 8 && tau_at_refinement == 0) {
        run.refine_band(true, h);
        controller.mesh_modified();
        tau_at_refinement = controller.tau();
      }
      const Real tau = controller.tau();
      const SurfaceFields next = run.solve(tau);
      const bool accepted = controller.judge(run.fields, next, tau).accepted;
      if (tau_at_refinement > 0) {
        smallest_after = std::min(smallest_after, tau);
        rejected_after += accepted ? 0 : 1;
      }
      if (!accepted) continue;
      run.take(next);
      t += tau;
      ++steps;
    }
    std::printf("settling_steps %d: %d rejections after the refinement, tau %.2e there, "
                "smallest after %.2e, %.2e at t = %.3f\n",
                settling, rejected_after, tau_at_refinement, smallest_after, controller.tau(), t);
    if (settling == 0) {
      EXPECT_GT(rejected_after, 0);
      EXPECT_LT(smallest_after, 0.5 * tau_at_refinement);
    } else {
      EXPECT_EQ(rejected_after, 0);
      EXPECT_GE(smallest_after, tau_at_refinement);
      EXPECT_GT(controller.tau(), tau_at_refinement);
    }
  }
}

}  // namespace
}  // namespace vesicle
