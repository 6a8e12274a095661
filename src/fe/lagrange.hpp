#pragma once
// P1 and P2 Lagrange shape functions on the reference triangle (0,0), (1,0), (0,1), with
// barycentric coordinates l0 = 1 - xi - eta, l1 = xi, l2 = eta.
// Node order (VTK/Gmsh): vertices 0, 1, 2; then P2 edge nodes on edges (0,1), (1,2), (2,0).
#include "common/types.hpp"

namespace vesicle {

/// Polynomial order of a scalar Lagrange space.
enum class LagrangeOrder { P1 = 1, P2 = 2 };

/// Number of shape functions on a triangle: 3 (P1) or 6 (P2).
constexpr int n_shape_functions(LagrangeOrder order) { return order == LagrangeOrder::P1 ? 3 : 6; }

/// Shape function values at (xi, eta); size n_shape_functions(order).
Eigen::VectorXd lagrange_values(LagrangeOrder order, const Vec2& point);

/// Reference gradients: row a = (d/dxi, d/deta) of shape function a.
Eigen::MatrixX2d lagrange_gradients(LagrangeOrder order, const Vec2& point);

/// Second reference derivatives of the P2 shape functions (constant on the triangle):
/// row a = (d2/dxi2, d2/dxi deta, d2/deta2). All zero for P1.
Eigen::Matrix<double, Eigen::Dynamic, 3> lagrange_hessians(LagrangeOrder order);

/// Reference coordinates of the nodes of the element, in node order.
Eigen::MatrixX2d lagrange_nodes(LagrangeOrder order);

}  // namespace vesicle
