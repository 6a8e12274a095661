// An adapted run against the uniform run of the same interface spacing (MODEL.md 8 "What stays
// true"): phi0 at the equilibrium steepness alpha = 1/(sqrt 2 eps), Re 3, k 0.02, eps 0.05 with
// the incremental redistribution, to t = 0.1, on the uniform level-4 icosphere (h/2 = 0.83 eps)
// and on a level-2 base adapted to h/2 <= 0.83 eps in the band (its nodes on the sphere at t = 0,
// as `vesicle run` places them). E_K, E_GL and the smallest K of the P2 surface (K_min, at the
// quadrature points; and at the nodes) agree to the uniform run's own discretization error; that
// of the projected-normal B_h (K_min_B) does not (docs/results/adaptive_meshes.md). Minutes:
// validation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "mesh/exact_surface.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/mesh_quality.hpp"
#include "time/simulation.hpp"
#include "time/simulation_output.hpp"

namespace vesicle {
namespace {

SimulationSettings paper_case() {
  SimulationSettings s;
  s.model.eps = 0.05;
  s.model.redistribution = MeshRedistribution::incremental;
  s.alpha = 1.0 / (std::sqrt(2.0) * s.model.eps);
  s.tau = 1e-3;
  return s;
}

struct Final {
  StepDiagnostics d;
  Index triangles = 0;
  Real nodal_K_min = 0;
};

Final run_to(Simulation& simulation, Real t_end) {
  simulation.initialize();
  while (simulation.time() < t_end - 1e-9) {
    simulation.adapt_if_due();
    simulation.step();
  }
  return {simulation.diagnostics(), simulation.surface().mesh().n_triangles(),
          nodal_normal_and_gaussian_curvature(simulation).K.minCoeff()};
}

Real relative(Real a, Real b) { return std::abs(a - b) / std::abs(b); }

TEST(AdaptedRunValidation, MatchesTheUniformRunOfTheSameInterfaceSpacing) {
  const SurfaceMeshData level4 = make_icosphere(4);
  const Real spacing = mesh_quality(level4.mesh, level4.nodes).max_edge_length / 2;
  Simulation uniform(level4, paper_case());
  SimulationSettings adapted_settings = paper_case();
  MeshAdaptationSettings a;
  a.marking.buffer_layers = 2;
  a.marking.interface_h = 2 * spacing;
  a.marking.curvature_bound = 1;
  a.marking.max_generation = 12;
  a.marking.min_angle_degrees = 15;
  a.initial_surface = sphere_retraction(1);
  adapted_settings.adaptation = a;
  Simulation adapted(make_icosphere(2), adapted_settings);
  const Final u = run_to(uniform, 0.1);
  const Final f = run_to(adapted, 0.1);
  std::printf("t = 0.1: uniform (%ld triangles) E_K %.6g E_GL %.6g min K nodes %.6g quadrature "
              "%.6g (B_h %.6g); adapted (%ld) E_K %.6g E_GL %.6g min K nodes %.6g quadrature %.6g "
              "(B_h %.6g)\n",
              static_cast<long>(u.triangles), u.d.E_K, u.d.E_GL, u.nodal_K_min, u.d.K_min,
              u.d.K_min_B, static_cast<long>(f.triangles), f.d.E_K, f.d.E_GL, f.nodal_K_min,
              f.d.K_min, f.d.K_min_B);
  EXPECT_LT(f.triangles, u.triangles);
  // From level 4 to 5 at t = 0.2, E_K moves by 0.5 %, E_GL by 0.12 % and min K by 0.05 (K of
  // the unit sphere is 1; docs/results/interface_resolution.md). Measured at t = 0.1 (3,064
  // triangles against 5,120): E_K -0.34 %, E_GL -0.06 %, K_min -0.588 against -0.553 (0.035),
  // nodal min K -0.561 against -0.547; B_h's K_min_B -0.798 against -0.660 (0.14).
  EXPECT_LT(relative(f.d.E_K, u.d.E_K), 0.01);
  EXPECT_LT(relative(f.d.E_GL, u.d.E_GL), 0.01);
  EXPECT_LT(std::abs(f.nodal_K_min - u.nodal_K_min), 0.05);
  EXPECT_LT(std::abs(f.d.K_min - u.d.K_min), 0.05);
}

}  // namespace
}  // namespace vesicle
