// The discrete energy law of MODEL.md 3.3: the residual r^n = (E^n - E^{n-1})/tau + D^n of the
// full model (with the Ginzburg-Landau normal force) is small and shrinks as tau and h are
// refined; the variant without that force (the paper's printed Problem 4) leaves a residual of
// the size of the dissipation itself, namely the power of the missing force, which moves the
// interface normally without paying for it.
//
// Set-up (run_fixtures.hpp): the shifted ellipsoid with phi0 at its equilibrium steepness,
// eps = 0.2, m = 0.01, Re = 1, k = 0.1, run to t = 0.2; r^n is judged over t in (0.1, 0.2], after
// the initial transient in which D^n is still tiny (the flow starts from rest) and the discrete
// phase-field profile adjusts to the mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "run_fixtures.hpp"

namespace vesicle {
namespace {

using testing::EnergyLawRun;
using testing::run_energy_law;

// One coarse resolution (level 2, tau = 0.01) separates the two variants.
TEST(EnergyLaw, GlNormalForceClosesTheBalanceOnACoarseMesh) {
  const EnergyLawRun full = run_energy_law(2, 0.01, true);
  const EnergyLawRun printed = run_energy_law(2, 0.01, false);
  // Full model: the residual is the O(tau + h) error of the scheme, measured 0.1425 of D here
  // (mostly the numerical dissipation of backward Euler, r < 0; refinement_validation_test.cpp
  // shows it halving with tau and h); 0.25 leaves room for platform differences.
  EXPECT_LT(full.relative_residual, 0.25);
  // Without the GL normal force the residual is larger than the dissipation itself (measured
  // 1.358) ...
  EXPECT_GT(printed.relative_residual, 0.8);
  // ... and it is the power of the missing force (r = -int b_N^GL . u up to the O(tau + h)
  // residual of the full scheme; the power is evaluated on S^n with the lifted u^n; measured
  // mean r = +0.0550 against -0.0571).
  EXPECT_NEAR(printed.mean_residual, -printed.mean_gl_power,
              0.2 * std::abs(printed.mean_gl_power));
  // The force is what drives the furrow: without it the surface moves less (measured E_K(0.2)
  // 0.0427 with it, 0.0136 without).
  EXPECT_GT(full.final_kinetic, 2.0 * printed.final_kinetic);
}

}  // namespace
}  // namespace vesicle
