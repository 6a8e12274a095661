#pragma once
// Shape function tables at the points of a quadrature rule, computed once per rule and shared
// by every element (STYLE.md: reference-element tables precomputed once).
#include <vector>

#include "fe/lagrange.hpp"
#include "fe/quadrature.hpp"

namespace vesicle {

/// P1 and P2 values and reference gradients at every point of one quadrature rule.
struct ReferenceTables {
  explicit ReferenceTables(const QuadratureRule& rule);

  const QuadratureRule* rule;
  /// p2_values[q](a): value of P2 shape function a at point q; likewise for P1.
  std::vector<Eigen::Matrix<double, 6, 1>> p2_values;
  std::vector<Eigen::Matrix<double, 3, 1>> p1_values;
  /// p2_gradients[q].row(a) = (d/dxi, d/deta) of P2 shape function a at point q.
  std::vector<Eigen::Matrix<double, 6, 2>> p2_gradients;
  std::vector<Eigen::Matrix<double, 3, 2>> p1_gradients;
  /// Constant second derivatives of the P2 shape functions, rows (d2/dxi2, d2/dxideta, d2/deta2).
  Eigen::Matrix<double, 6, 3> p2_hessians;
};

}  // namespace vesicle
