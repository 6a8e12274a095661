// The long runs of volume_constraint (issue 20): 500 steps of phi0 on a prolate spheroid of
// reduced volume 0.9, and a one-component spheroid relaxing at constant volume.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "run_fixtures.hpp"

namespace vesicle {
namespace {

using testing::coarse_settings;
using testing::run_steps;

Real max_relative_change(const std::vector<StepDiagnostics>& d, Real StepDiagnostics::*x) {
  Real m = 0;
  for (const StepDiagnostics& s : d) m = std::max(m, std::abs(s.*x - d[0].*x) / d[0].*x);
  return m;
}

// 500 steps of tau = 1e-3 (t = 0.5) with and without the constraint, r^n judged over t > 0.1.
TEST(VolumeConstraintValidation, FiveHundredStepsOfPhi0OnAProlateSpheroid) {
  testing::expect_volume_constraint_holds(testing::spheroid(0.9, SpheroidShape::prolate, 2),
                                          coarse_settings(1e-3), 500, 0.1);
}

// One component (phi constant): the spheroid relaxes towards a shape of the same area and
// volume, E_K rises from rest and falls back, the total energy decreases.
TEST(VolumeConstraintValidation, OneComponentSpheroidRelaxesAtConstantVolume) {
  SimulationSettings settings = coarse_settings(0.05);
  settings.model.model = ReducedModel::one_component;
  settings.model.k = {1.0, 1.0};
  settings.model.volume_constraint = true;
  const std::vector<StepDiagnostics> d = run_steps(testing::spheroid(0.8, SpheroidShape::prolate, 2), settings, 400);
  Real E_K_max = 0, rise = 0;
  for (std::size_t n = 1; n < d.size(); ++n) {
    E_K_max = std::max(E_K_max, d[n].E_K);
    rise = std::max(rise, d[n].E_total - d[n - 1].E_total);
  }
  const Real volume = max_relative_change(d, &StepDiagnostics::volume);
  std::printf("one component: max E_K %.3e, E_K(%.1f) %.3e, E_H %.5f -> %.5f, largest rise of "
              "E_total %.2e, volume %.2e, lambda %.5f\n",
              E_K_max, d.back().t, d.back().E_K, d[0].E_H, d.back().E_H, rise, volume,
              d.back().osmotic_pressure);
  EXPECT_LT(volume, 1e-10);
  EXPECT_LT(d.back().E_K, 1e-3 * E_K_max);
  EXPECT_LT(d.back().E_H, d[0].E_H);
  EXPECT_LT(rise, 1e-3 * (d[0].E_H - d.back().E_H));
}

}  // namespace
}  // namespace vesicle
