// The long runs of volume_constraint (issue 20): 500 steps of phi0 on a prolate spheroid of
// reduced volume 0.9; the relaxation at constant phi with tau halved.
#include <gtest/gtest.h>

#include <cstdio>

#include "run_fixtures.hpp"

namespace vesicle {
namespace {

using testing::coarse_settings;

// 500 steps of tau = 1e-3 (t = 0.5) with and without the constraint, r^n judged over t > 0.1.
TEST(VolumeConstraintValidation, FiveHundredStepsOfPhi0OnAProlateSpheroid) {
  testing::expect_volume_constraint_holds(testing::spheroid(0.9, SpheroidShape::prolate, 2),
                                          coarse_settings(1e-3), 500, 0.1);
}

// VolumeConstraintRun.EllipsoidAtConstantPhiRelaxesAtConstantVolume with tau 0.01 and 0.005 to
// t = 1.5: the steps in which E_total rises are the time error of the energy law, not the
// constraint's work. Measured: the increases sum to 0.0128 and 0.0060 (ratio 2.14; the largest
// single one 8.4e-4 and 2.6e-4), for a fall of 0.683 and 0.690.
TEST(VolumeConstraintValidation, EnergyIncreasesAtConstantPhiShrinkWithTau) {
  const auto coarse = testing::relax_at_constant_volume(0.01, 1.5);
  const auto fine = testing::relax_at_constant_volume(0.005, 1.5);
  const Real rise_coarse = testing::energy_increase(coarse.steps);
  const Real rise_fine = testing::energy_increase(fine.steps);
  std::printf("constant phi at constant volume: E_total increases %.4e (tau 0.01), %.4e "
              "(tau 0.005), ratio %.2f\n",
              rise_coarse, rise_fine, rise_coarse / rise_fine);
  EXPECT_GT(rise_coarse / rise_fine, 1.8);
  for (const auto* run : {&coarse, &fine}) {
    for (const StepDiagnostics& s : run->steps) {
      EXPECT_NEAR(s.volume, run->steps[0].volume, 1e-10 * run->steps[0].volume);
    }
  }
}

}  // namespace
}  // namespace vesicle
