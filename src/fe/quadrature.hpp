#pragma once
// Symmetric quadrature rules on the reference triangle {(xi, eta): xi, eta >= 0, xi + eta <= 1}.
#include <vector>

#include "common/types.hpp"

namespace vesicle {

/// A quadrature rule on the reference triangle. Weights sum to 1/2 (the reference area).
/// Rules are fully symmetric (invariant under the 6 permutations of barycentric coordinates),
/// with all points inside the triangle and all weights positive.
struct QuadratureRule {
  int degree = 0;              ///< integrates every polynomial of total degree <= degree exactly
  std::vector<Vec2> points;    ///< reference coordinates (xi, eta)
  std::vector<Real> weights;   ///< one per point
  Index size() const { return static_cast<Index>(points.size()); }
};

/// The rule with the fewest points among those exact to at least `degree`.
/// Throws vesicle::Error if degree < 0 or degree > max_triangle_quadrature_degree().
const QuadratureRule& triangle_quadrature(int degree);

/// Highest degree available (at least 12).
int max_triangle_quadrature_degree();

}  // namespace vesicle
