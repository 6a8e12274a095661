// Refinement studies of the full model on the shifted ellipsoid (run_fixtures.hpp; eps = 0.2,
// m = 0.01, Re = 1, k = 0.1, phi0 at the equilibrium steepness), levels 2 and 3:
//  - the energy-balance residual r^n shrinks under refinement of tau and h together, and the
//    variant without the GL normal force does not converge (MODEL.md 3.3);
//  - the area error (inextensibility) shrinks, and the drift of int phi (not conserved exactly
//    with flow: w is lagged, div_P u_h vanishes only against P1, MODEL.md 7) shrinks.
// Label validation: the level-3 runs take minutes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/observed_order.hpp"
#include "run_fixtures.hpp"

namespace vesicle {
namespace {

using testing::coarse_settings;
using testing::EnergyLawRun;
using testing::mesh_size;
using testing::run_energy_law;
using testing::run_steps;
using testing::shifted_ellipsoid;

// tau halved with h (the scheme is first order in tau): level 2 with tau = 0.01, level 3 with
// tau = 0.005, both to t = 0.2, judged over t in (0.1, 0.2].
TEST(EnergyLawRefinement, ResidualShrinksOnlyWithGlNormalForce) {
  const std::vector<Real> h{mesh_size(shifted_ellipsoid(2)), mesh_size(shifted_ellipsoid(3))};
  const EnergyLawRun full2 = run_energy_law(2, 0.01, true);
  const EnergyLawRun full3 = run_energy_law(3, 0.005, true);
  const EnergyLawRun printed2 = run_energy_law(2, 0.01, false);
  const EnergyLawRun printed3 = run_energy_law(3, 0.005, false);
  const Real order_full =
      observed_orders(h, {full2.relative_residual, full3.relative_residual})[0];
  const Real order_printed =
      observed_orders(h, {printed2.relative_residual, printed3.relative_residual})[0];
  std::printf("mean|r|/mean D: full %.4f -> %.4f (order %.2f); without GL normal force %.4f -> "
              "%.4f (order %.2f)\n",
              full2.relative_residual, full3.relative_residual, order_full,
              printed2.relative_residual, printed3.relative_residual, order_printed);
  // Full model: measured 0.1425 -> 0.0707, order 1.0, the order of the backward-Euler scheme
  // (its numerical dissipation (tau/2)||d_t .||^2 and the one-step lag of w and of the geometry
  // are O(tau); the spatial part, estimated from tau-extrapolation, also shrinks about like h).
  // Asserting order > 0.7 leaves room for the pre-asymptotic mix of the two.
  EXPECT_GT(order_full, 0.7);
  EXPECT_LT(full3.relative_residual, 0.1);
  // Without the GL normal force: r^n ~ -int b_N^GL . u, an O(1) fraction of D that does not
  // depend on the resolution (measured 1.358 -> 1.367).
  EXPECT_GT(printed3.relative_residual, 0.8);
  EXPECT_LT(std::abs(order_printed), 0.3);
  EXPECT_NEAR(printed3.mean_residual, -printed3.mean_gl_power,
              0.2 * std::abs(printed3.mean_gl_power));
}

struct Drift {
  Real area = 0;  // |area(t) - area(0)| / area(0)
  Real phi = 0;   // |int phi(t) - int phi(0)| / |int phi(0)|
};

Drift drift_after(int level, Real tau, Real t_end) {
  const int steps = static_cast<int>(std::lround(t_end / tau));
  const std::vector<StepDiagnostics> d =
      run_steps(shifted_ellipsoid(level), coarse_settings(tau), steps);
  Drift drift;
  drift.area = std::abs(d.back().area - d[0].area) / d[0].area;
  drift.phi = std::abs(d.back().phi_integral - d[0].phi_integral) / std::abs(d[0].phi_integral);
  std::printf("level %d tau %.4f, t = %.2f: |area - area0|/area0 = %.4e, |int phi - int phi0| / "
              "|int phi0| = %.4e (int phi0 = %.10f)\n",
              level, tau, d.back().t, drift.area, drift.phi, d[0].phi_integral);
  return drift;
}

// Area error and int phi drift at t = 0.1 with tau ~ h^2 (level 2: tau = 0.01, level 3:
// tau = 0.0025). The extra level-2 run at tau = 0.0025 separates the time and space parts.
TEST(ConservationRefinement, AreaErrorAndPhiDriftShrink) {
  const Real t_end = 0.1;
  const std::vector<Real> h{mesh_size(shifted_ellipsoid(2)), mesh_size(shifted_ellipsoid(3))};
  const Drift coarse = drift_after(2, 0.01, t_end);
  const Drift coarse_small_tau = drift_after(2, 0.0025, t_end);
  const Drift fine = drift_after(3, 0.0025, t_end);
  const Real area_order = observed_orders(h, {coarse.area, fine.area})[0];
  const Real phi_order = observed_orders(h, {coarse.phi, fine.phi})[0];
  const Real area_tau_order = std::log(coarse.area / coarse_small_tau.area) / std::log(4.0);
  std::printf("area error: order in h (tau ~ h^2) %.2f, order in tau at level 2 %.2f, level 3 / "
              "level 2 at tau = 0.0025: %.3f\n",
              area_order, area_tau_order, fine.area / coarse_small_tau.area);
  std::printf("int phi drift: order in h (tau ~ h^2) %.2f, level 2 tau 0.01 -> 0.0025: %.3e -> "
              "%.3e\n",
              phi_order, coarse.phi, coarse_small_tau.phi);
  // Area: measured 1.01e-5 -> 2.67e-6, order 1.96. The error is the O(tau^2 |grad u|^2) area
  // change per step of the explicit update X^n = X^{n-1} + Y^n (div_P u^n = 0 holds on
  // S^{n-1}): first order in tau (measured order 1.00 at level 2) and, at these resolutions,
  // independent of h (level 3 / level 2 at equal tau: 1.06). With tau ~ h^2 that is order 2.
  EXPECT_GT(area_order, 1.0);
  EXPECT_GT(area_tau_order, 0.8);
  EXPECT_LT(fine.area, 1e-5);
  // int phi: measured 2.7e-5 -> 2.4e-6, order 3.5: both a spatial part (div_P u_h orthogonal
  // to P1 only) and a time part (w lagged by one step) shrink.
  EXPECT_GT(phi_order, 1.0);
  EXPECT_LT(fine.phi, 1e-5);
}

}  // namespace
}  // namespace vesicle
