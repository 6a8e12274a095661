// Runs with volume_constraint: the enclosed volume is held to round-off while the area and the
// energy balance r^n stay as without the constraint; a sphere is refused; an ellipsoid at
// constant phi relaxes at constant volume.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "common/error.hpp"
#include "run_fixtures.hpp"

namespace vesicle {
namespace {

using testing::coarse_settings;
using testing::energy_increase;
using testing::expect_volume_constraint_holds;
using testing::relax_at_constant_volume;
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

// phi constant (one_component): the prolate v = 0.9 spheroid relaxes at its volume. Without the
// constraint the same run goes to the sphere (by t = 3: v 0.9 -> 0.9996, E_H 30.60 -> 25.15, the
// sphere's 8 pi k = 25.13); with it the flow stops at a prolate shape of higher bending energy.
// Measured over 150 steps of tau 0.01: E_K peaks at 0.19 and falls to 9.3e-7; E_total falls by
// 0.683 with increases summing to 0.0128 (the O(tau) error of the energy law, halved with tau:
// VolumeConstraintValidation); E_H 29.920 at t = 1 and 29.916 at t = 1.5; the axis ratio
// 1.962 -> 1.939; lambda between -17.5 and -8.1. About 8 s of CPU on one thread.
TEST(VolumeConstraintRun, EllipsoidAtConstantPhiRelaxesAtConstantVolume) {
  const auto r = relax_at_constant_volume(0.01, 1.5);
  const std::vector<StepDiagnostics>& d = r.steps;
  Real max_volume_change = 0, max_E_K = 0, max_lambda = -INFINITY;
  for (std::size_t n = 1; n < d.size(); ++n) {
    max_volume_change = std::max(max_volume_change, std::abs(d[n].volume / d[0].volume - 1));
    max_E_K = std::max(max_E_K, d[n].E_K);
    max_lambda = std::max(max_lambda, d[n].osmotic_pressure);
  }
  const StepDiagnostics& last = d.back();
  const StepDiagnostics& at_one = d[d.size() * 2 / 3];  // t = 1
  const Real drop = d[0].E_total - last.E_total;
  std::printf("constant phi, prolate v = 0.9, level 2, 150 steps of 0.01: max |V/V0 - 1| %.2e; "
              "E_K max %.3e, final %.3e; E_total %.6f -> %.6f (increases %.3e); E_H(t=1) %.6f, "
              "E_H(1.5) %.6f; v %.6f; axis ratio %.4f -> %.4f; lambda max %.3f, final %.3f\n",
              max_volume_change, max_E_K, last.E_K, d[0].E_total, last.E_total, energy_increase(d),
              at_one.E_H, last.E_H, last.reduced_volume, r.axis_ratio0, r.axis_ratio, max_lambda,
              last.osmotic_pressure);
  EXPECT_LT(max_volume_change, 1e-10);
  // The flow starts, then dies out: E_K down by more than four orders of magnitude.
  EXPECT_GT(max_E_K, 0.1);
  EXPECT_LT(last.E_K, 1e-4 * max_E_K);
  // The energy falls; what it gains back in some steps is a few per cent of the fall.
  EXPECT_GT(drop, 0.5);
  EXPECT_LT(energy_increase(d), 0.05 * drop);
  // The shape has settled (E_H moves by under 2 % of its fall in the last third) at a prolate
  // shape well above the sphere's bending energy 8 pi k: the constraint stopped it there.
  EXPECT_LT(std::abs(last.E_H - at_one.E_H), 0.02 * (d[0].E_H - last.E_H));
  EXPECT_GT(last.E_H, 1.1 * 8 * M_PI);
  EXPECT_NEAR(last.reduced_volume, 0.9, 1e-3);
  EXPECT_GT(r.axis_ratio, 1.8);
  EXPECT_LT(r.axis_ratio, r.axis_ratio0);
  // Bending alone would round the spheroid and raise its volume: the osmotic pressure pushes in.
  EXPECT_LT(max_lambda, 0.0);
}

}  // namespace
}  // namespace vesicle
