#include "fe/lagrange.hpp"

namespace vesicle {

Eigen::VectorXd lagrange_values(LagrangeOrder order, const Vec2& point) {
  const Real l1 = point.x();
  const Real l2 = point.y();
  const Real l0 = 1.0 - l1 - l2;
  Eigen::VectorXd n(n_shape_functions(order));
  if (order == LagrangeOrder::P1) {
    n << l0, l1, l2;
  } else {
    n << l0 * (2 * l0 - 1), l1 * (2 * l1 - 1), l2 * (2 * l2 - 1), 4 * l0 * l1, 4 * l1 * l2,
        4 * l2 * l0;
  }
  return n;
}

Eigen::MatrixX2d lagrange_gradients(LagrangeOrder order, const Vec2& point) {
  const Real l1 = point.x();
  const Real l2 = point.y();
  const Real l0 = 1.0 - l1 - l2;
  Eigen::MatrixX2d d(n_shape_functions(order), 2);
  if (order == LagrangeOrder::P1) {
    d << -1, -1, 1, 0, 0, 1;
  } else {
    // d l0 = (-1, -1), d l1 = (1, 0), d l2 = (0, 1).
    d << -(4 * l0 - 1), -(4 * l0 - 1),  //
        4 * l1 - 1, 0,                  //
        0, 4 * l2 - 1,                  //
        4 * (l0 - l1), -4 * l1,         //
        4 * l2, 4 * l1,                 //
        -4 * l2, 4 * (l0 - l2);
  }
  return d;
}

Eigen::Matrix<double, Eigen::Dynamic, 3> lagrange_hessians(LagrangeOrder order) {
  Eigen::Matrix<double, Eigen::Dynamic, 3> h =
      Eigen::Matrix<double, Eigen::Dynamic, 3>::Zero(n_shape_functions(order), 3);
  if (order == LagrangeOrder::P2) {
    h << 4, 4, 4,   //
        4, 0, 0,    //
        0, 0, 4,    //
        -8, -4, 0,  //
        0, 4, 0,    //
        0, -4, -8;
  }
  return h;
}

Eigen::MatrixX2d lagrange_nodes(LagrangeOrder order) {
  Eigen::MatrixX2d x(n_shape_functions(order), 2);
  if (order == LagrangeOrder::P1) {
    x << 0, 0, 1, 0, 0, 1;
  } else {
    x << 0, 0, 1, 0, 0, 1, 0.5, 0, 0.5, 0.5, 0, 0.5;
  }
  return x;
}

}  // namespace vesicle
