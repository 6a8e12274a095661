// The reduced models of MODEL.md 6 run through the full time loop: the two-phase flow on a
// stationary surface (nothing moves normally, area and volume exactly constant, energy
// decreasing) and the one-component fluid deformable surface (an ellipsoid relaxes toward a
// sphere at constant area with decreasing Helfrich energy).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/observed_order.hpp"
#include "run_fixtures.hpp"

namespace vesicle {
namespace {

using testing::axis_ratio;
using testing::coarse_settings;
using testing::run_steps;
using testing::shifted_ellipsoid;

// Two-phase flow on the fixed shifted ellipsoid (a curved surface that is not a sphere, so a
// tangential force has no reason to produce a tangential flow by symmetry). The interface
// x = 0 is not a geodesic: the Cahn-Hilliard step moves it and mu grad phi drives the flow.
// u.nu_h = 0 is imposed weakly by a P2 multiplier (u.nu_h orthogonal to P2), so the normal
// velocity is not zero pointwise (nu_h is discontinuous across edges) but must shrink under
// refinement.
TEST(StationaryTwoPhase, NothingMovesNormallyAndTheEnergyDecreases) {
  std::vector<Real> h, normal_ratio;
  for (int level = 2; level <= 3; ++level) {
    SimulationSettings settings = coarse_settings(0.01);
    settings.model.model = ReducedModel::stationary_two_phase;
    const SurfaceMeshData surface = shifted_ellipsoid(level);
    Simulation simulation(surface, settings);
    const std::vector<StepDiagnostics> d = run_steps(simulation, 10);

    // The nodes never move: the geometry is bitwise the initial one (no pre-relaxation either).
    EXPECT_EQ((simulation.surface().geometry().nodes() - surface.nodes).cwiseAbs().maxCoeff(), 0.0);
    // Step 1 has w^0 = u^0 = 0 and a fixed surface: the Cahn-Hilliard step conserves int phi
    // exactly (psi = 1 in its first row); 1e-10 relative allows for the direct solver.
    EXPECT_NEAR(d[1].phi_integral, d[0].phi_integral, 1e-10 * std::abs(d[0].phi_integral));
    Real max_normal_ratio = 0, max_u = 0, max_div_ratio = 0;
    for (std::size_t n = 1; n < d.size(); ++n) {
      // Area and volume are computed from identical nodes by identical sums: exactly equal.
      EXPECT_EQ(d[n].area, d[0].area) << "step " << n;
      EXPECT_EQ(d[n].volume, d[0].volume) << "step " << n;
      // The energy E_K + E_GL + E_H decreases at every step. E_H is constant (fixed surface,
      // constant k); the Cahn-Hilliard part is stable at this tau (0.01 is far below the bound
      // 8 eps^3 / (s~ m) = 6 of cahn_hilliard_step.hpp); the tolerance is round-off only.
      EXPECT_LE(d[n].E_total, d[n - 1].E_total + 1e-12 * d[0].E_total) << "step " << n;
      const Real u_l2 = std::sqrt(2.0 * d[n].E_K);
      max_u = std::max(max_u, u_l2);
      max_normal_ratio = std::max(max_normal_ratio, d[n].u_normal_l2 / u_l2);
      max_div_ratio = std::max(max_div_ratio, d[n].div_u_l2 / u_l2);
    }
    std::printf("stationary two-phase, level %d, 10 steps of 0.01: E %.6f -> %.6f, "
                "max ||u|| %.3e, max ||u.nu|| / ||u|| %.3e, max ||div_P u|| / ||u|| %.3e, "
                "int phi drift %.3e\n",
                level, d[0].E_total, d.back().E_total, max_u, max_normal_ratio, max_div_ratio,
                std::abs(d.back().phi_integral - d[0].phi_integral));
    // There is a flow to constrain ...
    EXPECT_GT(max_u, 1e-3);
    // ... and its normal part is a small fraction of it (measured 1.4e-2 on level 2).
    EXPECT_LT(max_normal_ratio, 3e-2);
    // The energy decreased by a visible amount (the interface relaxes).
    EXPECT_LT(d.back().E_total, d[0].E_total - 1e-4);
    h.push_back(testing::mesh_size(surface));
    normal_ratio.push_back(max_normal_ratio);
  }
  const Real order = observed_orders(h, normal_ratio)[0];
  std::printf("||u.nu|| / ||u||: observed order %.2f\n", order);
  // The normal velocity goes to zero under refinement (MODEL.md 3.3, stationary models).
  EXPECT_GT(order, 1.0);
}

// A one-component fluid ellipsoid relaxes toward a sphere (no phase field, no line tension):
// bending drives it, inextensibility keeps the area.
TEST(OneComponent, EllipsoidRelaxesTowardASphere) {
  SimulationSettings settings;
  settings.model.model = ReducedModel::one_component;
  settings.model.Re = 1.0;
  settings.model.k = {1.0, 1.0};
  settings.tau = 0.01;
  settings.linear_solver = "umfpack";
  Simulation simulation(make_ellipsoid(2, 1.2, 1.0, 0.8), settings);
  const std::vector<StepDiagnostics> d = run_steps(simulation, 20);
  const Real ratio0 = axis_ratio(make_ellipsoid(2, 1.2, 1.0, 0.8).nodes);
  const Real ratio = axis_ratio(simulation.surface().geometry().nodes());
  Real max_area_error = 0;
  for (std::size_t n = 1; n < d.size(); ++n) {
    max_area_error = std::max(max_area_error, std::abs(d[n].area / d[0].area - 1.0));
    EXPECT_LE(d[n].E_H, d[n - 1].E_H) << "step " << n;
  }
  std::printf("one component, level 2, 20 steps of 0.01: E_H %.6f -> %.6f, axis ratio %.4f -> "
              "%.4f, max |area/area0 - 1| %.3e, E_K %.3e\n",
              d[0].E_H, d.back().E_H, ratio0, ratio, max_area_error, d.back().E_K);
  EXPECT_LT(ratio, ratio0);
  EXPECT_LT(max_area_error, 3e-3);
  EXPECT_LT(d.back().E_H, d[0].E_H);
}

}  // namespace
}  // namespace vesicle
