// The K columns of the diagnostics: K_min and K_max are the Gaussian curvature of the P2 surface,
// converging to the exact extremes of an ellipsoid; K_min_B and K_max_B are those of B_h, the same
// numbers when B_h is the P2 map's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "mesh/ellipsoid.hpp"
#include "models/discrete_surface.hpp"
#include "models/initial_conditions.hpp"
#include "time/step_diagnostics.hpp"

namespace vesicle {
namespace {

StepDiagnostics measured(int level, ShapeOperatorMethod method) {
  const DiscreteSurface s(make_ellipsoid(level, 1.2, 1.0, 0.8), triangle_quadrature(8), method);
  const Index n = s.mesh().n_p2_nodes();
  const SurfaceFields f{constant_phase(n, 1.0), VecX::Zero(n), VecX::Zero(3 * n),
                        VecX::Zero(s.mesh().n_vertices()), VecX(), VecX::Zero(3 * n)};
  ModelParameters par;
  StepDiagnostics d;
  measure_state(s.geometry(), s.shape_operator(), f, par, d);
  return d;
}

// K = 1 / (a^2 b^2 c^2 (x^2/a^4 + y^2/b^4 + z^2/c^4)^2) on the ellipsoid (1.2, 1, 0.8): smallest
// c^2 / (a^2 b^2) at (0, 0, +-c), largest a^2 / (b^2 c^2) at (+-a, 0, 0), both at P2 nodes.
// Measured errors of (K_min, K_max), levels 2 / 3 / 4: (0.0314, 0.113), (0.00802, 0.0286),
// (0.00202, 0.00718), order 1.97 to 1.99; the projected normal's B_h is closer on this smooth,
// regular mesh (0.00858 ... 0.000554 for K_min) but not on an adapted one.
TEST(CurvatureColumns, KIsTheP2SurfacesAndConvergesToTheEllipsoidsExtremes) {
  const Real K_min = 0.64 / 1.44, K_max = 1.44 / 0.64;
  Real previous_min = 0, previous_max = 0;
  for (int level = 2; level <= 4; ++level) {
    const StepDiagnostics d = measured(level, ShapeOperatorMethod::projected_normal);
    const Real e_min = std::abs(d.K_min - K_min), e_max = std::abs(d.K_max - K_max);
    std::printf("level %d: |K_min - exact| %.3g, |K_max - exact| %.3g (of B_h: %.3g, %.3g)\n",
                level, e_min, e_max, std::abs(d.K_min_B - K_min), std::abs(d.K_max_B - K_max));
    if (level > 2) {
      EXPECT_GT(std::log2(previous_min / e_min), 1.5) << "level " << level;
      EXPECT_GT(std::log2(previous_max / e_max), 1.5) << "level " << level;
    }
    previous_min = e_min;
    previous_max = e_max;
    const StepDiagnostics p2 = measured(level, ShapeOperatorMethod::p2_map);
    EXPECT_EQ(p2.K_min, d.K_min);
    EXPECT_EQ(p2.K_min_B, p2.K_min);
    EXPECT_EQ(p2.K_max_B, p2.K_max);
  }
}

}  // namespace
}  // namespace vesicle
