// An adapted run against the uniform run of the same interface spacing (MODEL.md 8 "What stays
// true"): phi0 at the equilibrium steepness alpha = 1/(sqrt 2 eps), Re 3, k 0.02, eps 0.05 with
// the incremental redistribution, to
// t = 0.2, on the uniform level-4 icosphere (h/2 = 0.83 eps) and on a level-2 base adapted to
// h/2 <= 0.83 eps in the band. E_K, E_GL and min K agree to the uniform run's own discretization
// error. Minutes: validation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "mesh/icosphere.hpp"
#include "mesh/mesh_quality.hpp"
#include "time/simulation.hpp"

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
};

Final run_to(Simulation& simulation, Real t_end) {
  simulation.initialize();
  while (simulation.time() < t_end - 1e-9) {
    simulation.adapt_if_due();
    simulation.step();
  }
  return {simulation.diagnostics(), simulation.surface().mesh().n_triangles()};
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
  adapted_settings.adaptation = a;
  Simulation adapted(make_icosphere(2), adapted_settings);
  const Final u = run_to(uniform, 0.2);
  const Final f = run_to(adapted, 0.2);
  std::printf("t = 0.2: uniform (%ld triangles) E_K %.6g E_GL %.6g min K %.6g; adapted (%ld) "
              "E_K %.6g E_GL %.6g min K %.6g\n",
              static_cast<long>(u.triangles), u.d.E_K, u.d.E_GL, u.d.K_min,
              static_cast<long>(f.triangles), f.d.E_K, f.d.E_GL, f.d.K_min);
  EXPECT_LT(f.triangles, u.triangles);
  EXPECT_LT(relative(f.d.E_K, u.d.E_K), 0.01);
  EXPECT_LT(relative(f.d.E_GL, u.d.E_GL), 0.01);
  EXPECT_LT(relative(f.d.K_min, u.d.K_min), 0.01);
}

}  // namespace
}  // namespace vesicle
