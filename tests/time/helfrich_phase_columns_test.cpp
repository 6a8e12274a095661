// The per-phase Helfrich columns of the diagnostics: E_H_phase_minus and E_H_phase_plus split
// E_H by the sign of phi at the quadrature points, so they add up to E_H and trade places when
// the phases do. (A split by the sign at the quadrature points integrates an indicator, so its
// error against the continuous phase integrals does not fall regularly with h: on the sphere of
// these tests, phase phi >= 0, 2.6e-2, 2.9e-3, 5.1e-3 relative on levels 2, 3, 4; no order is
// asserted. H_int_phase_* split the same way.)
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mesh/icosphere.hpp"
#include "models/discrete_surface.hpp"
#include "models/initial_conditions.hpp"
#include "time/step_diagnostics.hpp"

namespace vesicle {
namespace {

constexpr Real kEps = 0.1;
constexpr Real kShift = 0.1;  // the interface x = 0.1: no quadrature point has phi = 0

Real interface_profile(Real x) { return std::tanh((x - kShift) / (std::sqrt(2.0) * kEps)); }

// The unit sphere of `level` with phi = sign * tanh((x - 0.1) / (sqrt 2 eps)) and the exact
// H = -2 at the nodes (the sign convention of MODEL.md 2), measured with `par`.
StepDiagnostics measured(int level, Real sign, const ModelParameters& par) {
  const DiscreteSurface s(make_icosphere(level), triangle_quadrature(8),
                          ShapeOperatorMethod::projected_normal);
  const Index n = s.mesh().n_p2_nodes();
  VecX phi(n);
  for (Index i = 0; i < n; ++i) phi[i] = sign * interface_profile(s.geometry().nodes()(i, 0));
  const SurfaceFields f{phi, VecX::Zero(n), VecX::Zero(3 * n), VecX::Zero(s.mesh().n_vertices()),
                        VecX::Constant(n, -2.0), VecX::Zero(3 * n)};
  StepDiagnostics d;
  measure_state(s.geometry(), s.shape_operator(), f, par, d);
  return d;
}

ModelParameters phase_dependent(Real k1, Real k2) {
  ModelParameters par;
  par.eps = kEps;
  par.k = {k1, k2};
  return par;
}

TEST(HelfrichPhaseColumns, TheySumToEHAndSwapWithThePhases) {
  const ModelParameters par = phase_dependent(0.02, 0.5);
  const StepDiagnostics d = measured(2, 1.0, par);
  EXPECT_NEAR(d.E_H_phase_minus + d.E_H_phase_plus, d.E_H, 1e-14 * d.E_H);
  // phi -> -phi with k1 <-> k2 leaves the density at every point and swaps the sets (negating
  // the nodal values negates phi at the quadrature points exactly).
  const StepDiagnostics swapped = measured(2, -1.0, phase_dependent(0.5, 0.02));
  EXPECT_NEAR(swapped.E_H_phase_minus, d.E_H_phase_plus, 1e-14 * d.E_H);
  EXPECT_NEAR(swapped.E_H_phase_plus, d.E_H_phase_minus, 1e-14 * d.E_H);
  EXPECT_GT(d.E_H_phase_minus, 10 * d.E_H_phase_plus);  // the stiff phase is phi = -1
}

// A single phase: its column holds all of E_H, exactly (the same sum), the other is zero; the
// sphere's E_H is then k/2 * 4 * 4 pi to the area error of the level-3 P2 sphere (6e-6).
TEST(HelfrichPhaseColumns, ASinglePhaseHoldsAllOfEH) {
  const ModelParameters par = phase_dependent(0.02, 0.5);
  for (const Real phase : {1.0, -1.0}) {
    const DiscreteSurface s(make_icosphere(3), triangle_quadrature(8),
                            ShapeOperatorMethod::projected_normal);
    const Index n = s.mesh().n_p2_nodes();
    const SurfaceFields f{constant_phase(n, phase), VecX::Zero(n), VecX::Zero(3 * n),
                          VecX::Zero(s.mesh().n_vertices()), VecX::Constant(n, -2.0),
                          VecX::Zero(3 * n)};
    StepDiagnostics d;
    measure_state(s.geometry(), s.shape_operator(), f, par, d);
    const Real k = phase > 0 ? 0.02 : 0.5;
    EXPECT_NEAR(d.E_H, 8 * std::numbers::pi * k, 1e-4 * d.E_H);
    EXPECT_EQ(phase > 0 ? d.E_H_phase_plus : d.E_H_phase_minus, d.E_H);
    EXPECT_EQ(phase > 0 ? d.E_H_phase_minus : d.E_H_phase_plus, 0.0);
  }
}

}  // namespace
}  // namespace vesicle
