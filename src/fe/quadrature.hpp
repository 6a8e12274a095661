#pragma once
// Symmetric quadrature rules on the reference triangle {(xi, eta): xi, eta >= 0, xi + eta <= 1}.
// The rules are computed (not copied) by scripts/tools/generate_triangle_quadrature.py, which
// solves the moment equations for a chosen orbit structure in 60-digit arithmetic; the tables are
// in fe/triangle_quadrature_tables.cpp. Point counts by degree (those of the Xiao-Gimbutas and
// Witherden-Vincent fully symmetric positive interior rules):
//   degree  1  2  3  4  5  6  7  8  9 10 11 12 13 14 15 16 17
//   points  1  3  6  6  7 12 15 16 19 25 28 33 37 42 49 55 60   (degree 3 uses the degree-4 rule)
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

/// The rule with the fewest points among those exact to at least `degree` (so rule.degree may
/// exceed `degree`; degree 0 gives the centroid rule). The rules are built on first use and live
/// for the whole program: the reference stays valid and two calls with the same degree return the
/// same object. Thread-safe.
/// Throws vesicle::Error naming both degrees if degree < 0 or degree >
/// max_triangle_quadrature_degree().
const QuadratureRule& triangle_quadrature(int degree);

/// Highest degree available (17; at least 12 is guaranteed).
int max_triangle_quadrature_degree();

}  // namespace vesicle
