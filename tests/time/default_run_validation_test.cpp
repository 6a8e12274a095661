// The first steps of the built-in default example of `vesicle run` (issue 3: phi0 with
// alpha = 100, eps = 0.02, m = 0.001, sigma = 1, Re = 3, k = 0.02, H0 = 0, tau = 1e-3, on the
// icosphere of level 4, the coarsest that resolves eps = 0.02, MODEL.md 3.3): the total energy
// decreases at every step and the minimum angle stays bounded. These are the SimulationSettings
// defaults (the paper's values) on make_icosphere(4), with the CLI's default linear solver.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "run_fixtures.hpp"

namespace vesicle {
namespace {

TEST(DefaultRun, FirstTenStepsDecreaseTheEnergyAndKeepTheMesh) {
  SimulationSettings settings;
  settings.linear_solver = "lagged_umfpack";
  const std::vector<StepDiagnostics> d = testing::run_steps(make_icosphere(4), settings, 10);
  Real lowest_angle = d[0].min_angle;
  for (std::size_t n = 1; n < d.size(); ++n) {
    std::printf("step %2d t %.3f E_K %.4e E_GL %.8f E_H %.8f E %.8f D %.4e r %+.4e area %.8f "
                "min angle %.2f\n",
                static_cast<int>(d[n].step), d[n].t, d[n].E_K, d[n].E_GL, d[n].E_H, d[n].E_total,
                d[n].dissipation, d[n].energy_residual, d[n].area, d[n].min_angle);
    // Strict decrease (round-off tolerance only): the Done-when criterion of issue 3 for
    // `vesicle run --set t_end=0.01`. The first steps dissipate fast (tanh(100 x) relaxes toward
    // the equilibrium profile tanh(x / (sqrt 2 eps))), so any rise would be a defect.
    EXPECT_LT(d[n].E_total, d[n - 1].E_total + 1e-12 * d[0].E_total) << "step " << n;
    lowest_angle = std::min(lowest_angle, d[n].min_angle);
  }
  std::printf("min angle %.2f -> lowest %.2f\n", d[0].min_angle, lowest_angle);
  EXPECT_GT(lowest_angle, 20.0);
  EXPECT_GT(lowest_angle, d[0].min_angle - 2.0);
}

}  // namespace
}  // namespace vesicle
