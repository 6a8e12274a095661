#pragma once
// Material functions of MODEL.md 2: the double well W and the phase-dependent interpolation of
// the bending stiffness k(phi) and the spontaneous curvature H0(phi).
#include "common/types.hpp"

namespace vesicle {

/// W(phi) = (phi^2 - 1)^2 / 4.
inline Real double_well(Real phi) { return 0.25 * (phi * phi - 1.0) * (phi * phi - 1.0); }
/// W'(phi) = phi^3 - phi.
inline Real double_well_derivative(Real phi) { return phi * phi * phi - phi; }

/// f(phi) = (f1 + f2)/2 + (f1 - f2)/4 phi (3 - phi^2) on -1 < phi < 1, extended constantly
/// by f1 (phi >= 1) and f2 (phi <= -1): phi has no maximum principle (MODEL.md 2).
/// f1 belongs to the phase phi = +1, f2 to the phase phi = -1.
struct PhaseInterpolation {
  Real f1 = 0.0;
  Real f2 = 0.0;

  Real value(Real phi) const {
    if (phi >= 1.0) return f1;
    if (phi <= -1.0) return f2;
    return 0.5 * (f1 + f2) + 0.25 * (f1 - f2) * phi * (3.0 - phi * phi);
  }
  /// f'(phi) = 3 (f1 - f2)/4 (1 - phi^2), zero beyond [-1, 1] (f is C^1).
  Real derivative(Real phi) const {
    if (phi >= 1.0 || phi <= -1.0) return 0.0;
    return 0.75 * (f1 - f2) * (1.0 - phi * phi);
  }
  bool is_constant() const { return f1 == f2; }
};

}  // namespace vesicle
