// The long run of volume_constraint (issue 20): 500 steps of phi0 on a prolate spheroid of
// reduced volume 0.9.
#include <gtest/gtest.h>

#include "run_fixtures.hpp"

namespace vesicle {
namespace {

using testing::coarse_settings;

// 500 steps of tau = 1e-3 (t = 0.5) with and without the constraint, r^n judged over t > 0.1.
TEST(VolumeConstraintValidation, FiveHundredStepsOfPhi0OnAProlateSpheroid) {
  testing::expect_volume_constraint_holds(testing::spheroid(0.9, SpheroidShape::prolate, 2),
                                          coarse_settings(1e-3), 500, 0.1);
}

}  // namespace
}  // namespace vesicle
