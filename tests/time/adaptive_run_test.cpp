// A run with mesh adaptation (MODEL.md 8): an interface carried across the mesh by a rigid
// rotation is followed by the band; the steps right after a modification have the energy
// residual of the steps without one (no BGN jolt, with the incremental redistribution and H
// recomputed); phi's integral and the area stay; a failed adaptation leaves the state as it was.
#include <gtest/gtest.h>

#include <cmath>

#include "mesh/exact_surface.hpp"
#include "mesh/icosphere.hpp"
#include "run_fixtures.hpp"
#include "time/run_loop.hpp"

namespace vesicle {
namespace {

// Level-2 base sphere, band to generation 2 (level 3), phi0 with eps 0.05 (the band |x| < 0.1 and
// one layer), rotating about z at 2 rad/s: the interface turns by 0.48 rad in 12 steps of 0.02,
// through the band's buffer about every third step.
SimulationSettings rotating() {
  return testing::rotating_with_adaptation(testing::coarse_settings(0.02), 0.05, 2, 4, 1, 0.05);
}

// The largest |K - 1| of the P2 map over the elements t with in(t).
template <typename Predicate>
Real sphere_curvature_error(const SurfaceGeometry& g, Predicate in) {
  Real e = 0;
  for (Index t = 0; t < g.n_elements(); ++t) {
    if (!in(t)) continue;
    for (Index q = 0; q < g.n_quadrature_points(); ++q) e = std::max(e, std::abs(g.at(t, q).K - 1));
  }
  return e;
}

// ... over the finest (band) elements of an adapted mesh.
Real band_curvature_error(const Simulation& simulation) {
  const std::vector<int> generation = simulation.adaptation()->generations();
  const int finest = *std::max_element(generation.begin(), generation.end());
  return sphere_curvature_error(simulation.surface().geometry(), [&](Index t) {
    return generation[static_cast<std::size_t>(t)] == finest;
  });
}

// A level-1 sphere whose band is refined four times at t = 0 (to level 3 in the band): on the
// P2 surface of the base mesh the band keeps the base mesh's curvature error; with the initial
// surface given, its nodes are on the sphere and the error is of the size of the uniform level-3
// mesh's. Measured (after the pre-relaxation): 0.284 on the base mesh's P2 surface, 0.071 on the
// sphere (0.050 before the relaxation), 0.021 on the uniform level-3 icosphere, whose regular
// elements the bisected band's are not.
TEST(AdaptiveRun, TheInitialBandIsPlacedOnTheExactSurface) {
  SimulationSettings s =
      testing::rotating_with_adaptation(testing::coarse_settings(0.01), 0.05, 0, 10, 1, 0.2);
  s.adaptation->marking.max_generation = 4;
  Simulation on_p2(make_icosphere(1), s);
  on_p2.initialize();
  s.adaptation->initial_surface = sphere_retraction(1);
  Simulation on_sphere(make_icosphere(1), s);
  on_sphere.initialize();
  const DiscreteSurface level3(make_icosphere(3), triangle_quadrature(8),
                               ShapeOperatorMethod::p2_map);
  const Real uniform = sphere_curvature_error(level3.geometry(), [](Index) { return true; });
  const Real p2 = band_curvature_error(on_p2), exact = band_curvature_error(on_sphere);
  std::printf("max |K - 1| in the band: on the P2 surface %.3g, on the sphere %.3g, uniform %.3g\n",
              p2, exact, uniform);
  EXPECT_LT(exact, 0.35 * p2);
  EXPECT_LT(exact, 5 * uniform);
}

// Measured (12 steps): the mesh changes twice (752 -> 732 triangles); max |r^n| 5.12 over the
// steps right after a modification against 6.03 over the others; |jump| up to 6.8e-5 of E.
TEST(AdaptiveRun, FollowsARotatingInterfaceWithoutAJolt) {
  Simulation simulation(make_icosphere(2), rotating());
  const std::vector<StepDiagnostics> d = [&] {
    std::vector<StepDiagnostics> rows{simulation.initialize()};
    for (int n = 0; n < 12; ++n) {
      simulation.adapt_if_due();
      rows.push_back(simulation.step());
    }
    return rows;
  }();
  int modifications = 0;
  Real r_modified = 0, r_other = 0, jump = 0;
  for (std::size_t n = 2; n < d.size(); ++n) {
    const bool modified = d[n].adapt_energy_jump != 0;
    modifications += modified;
    (modified ? r_modified : r_other) =
        std::max(modified ? r_modified : r_other, std::abs(d[n].energy_residual));
    jump = std::max(jump, std::abs(d[n].adapt_energy_jump) / d[n - 1].E_total);
    EXPECT_NEAR(d[n].phi_integral, d[0].phi_integral, 1e-9) << "step " << n;
    EXPECT_NEAR(d[n].area, d[0].area, 1e-3 * d[0].area) << "step " << n;
  }
  std::printf("modifications %d, max |r| with %.3g, without %.3g, max |jump|/E %.3g, "
              "triangles %ld -> %ld\n",
              modifications, r_modified, r_other, jump, static_cast<long>(d[0].triangles),
              static_cast<long>(d.back().triangles));
  EXPECT_GE(modifications, 2);
  EXPECT_LT(r_modified, 2 * r_other);
  EXPECT_LT(jump, 1e-3);
  EXPECT_NE(d.back().triangles, d[0].triangles);
  // Right after an adaptation the interface is inside the refined band.
  simulation.adapt_if_due();
  EXPECT_FALSE(simulation.adaptation()->interface_outside_band(simulation.surface(),
                                                               simulation.fields().phi));
}

}  // namespace
}  // namespace vesicle
