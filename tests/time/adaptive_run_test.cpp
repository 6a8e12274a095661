// A run with mesh adaptation (MODEL.md 8): an interface carried across the mesh by a rigid
// rotation is followed by the band; the steps right after a modification have the energy
// residual of the steps without one (no BGN jolt, with the incremental redistribution and H
// recomputed); phi's integral and the area stay; a failed adaptation leaves the state as it was.
#include <gtest/gtest.h>

#include <cmath>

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

// Measured (12 steps): the mesh changes before steps 4, 7 and 10 (336 -> 356 triangles); |r^n|
// of those steps 0.48, 0.53, 0.58 against 0.44 to 0.62 in the steps between; |jump| up to 1e-4
// of E; phi's integral within 3e-12 of its initial value.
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
