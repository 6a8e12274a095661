// Runs with volume_constraint: the enclosed volume is held to round-off while the area and the
// energy balance r^n stay as without the constraint; a sphere is refused.
#include <gtest/gtest.h>

#include <string>

#include "common/error.hpp"
#include "run_fixtures.hpp"

namespace vesicle {
namespace {

using testing::coarse_settings;
using testing::expect_volume_constraint_holds;
using testing::spheroid;

// phi0 (the coarse settings of the energy-law tests: eps 0.2 on level 2) on a prolate spheroid,
// 15 steps of tau = 0.01 (the 500-step run is a validation test).
TEST(VolumeConstraintRun, HoldsTheVolumeWithAreaAndEnergyBalanceAsWithout) {
  expect_volume_constraint_holds(spheroid(0.9, SpheroidShape::prolate, 2), coarse_settings(0.01),
                                 15, 0.05);
}

TEST(VolumeConstraintRun, RefusesASphere) {
  SimulationSettings settings = coarse_settings(0.01);
  settings.model.volume_constraint = true;
  Simulation simulation(make_icosphere(2), settings);
  try {
    simulation.initialize();
    FAIL() << "a sphere with volume_constraint started";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("volume_constraint"), std::string::npos) << message;
    EXPECT_NE(message.find("reduced volume"), std::string::npos) << message;
    EXPECT_NE(message.find("v < 0.999"), std::string::npos) << message;
  }
  // Just below the threshold a spheroid starts.
  Simulation near(spheroid(0.998, SpheroidShape::oblate, 2), settings);
  EXPECT_NO_THROW(near.initialize());
}

}  // namespace
}  // namespace vesicle
