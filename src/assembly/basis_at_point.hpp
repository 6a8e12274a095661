#pragma once
// The P2 and P1 bases at one quadrature point of a curved element, with the weighted scalar
// 6 x 6 operators that the terms of the step systems share: formed once per point and passed
// to every term (the element kernels of models/flow_terms.hpp and cahn_hilliard_terms.hpp).
#include "fe/reference_tables.hpp"
#include "geometry/surface_geometry.hpp"

namespace vesicle {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat66 = Eigen::Matrix<double, 6, 6>;
using Mat36 = Eigen::Matrix<double, 3, 6>;

/// Shape functions at quadrature point q of an element with cached geometry g; refers to g and
/// to the tables, which must outlive it.
struct BasisAtPoint {
  BasisAtPoint(const QuadraturePointGeometry& geometry, const ReferenceTables& tables, Index q)
      : g(geometry),
        N(tables.p2_values[q]),
        N1(tables.p1_values[q]),
        G(geometry.grad_p2),
        JxW(geometry.JxW),
        NN((JxW * N) * N.transpose()),
        GG(JxW * (G.transpose() * G)) {}

  const QuadraturePointGeometry& g;  ///< the geometry of the point (nu, B, P, ...)
  const Vec6& N;                     ///< P2 shape function values phi_a
  const Eigen::Vector3d& N1;         ///< P1 shape function values q_c
  const Mat36& G;                    ///< P2 surface gradients, column a = grad_S phi_a
  Real JxW;                          ///< area element times quadrature weight
  Mat66 NN;                          ///< JxW phi_a phi_b (the P2 mass at the point)
  Mat66 GG;                          ///< JxW grad_S phi_a . grad_S phi_b (the P2 stiffness)
};

}  // namespace vesicle
