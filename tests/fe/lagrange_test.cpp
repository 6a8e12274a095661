// Tests for fe/lagrange.hpp: Kronecker property, partition of unity, derivatives against finite
// differences, and polynomial reproduction.
#include "fe/lagrange.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace vesicle {
namespace {

const std::vector<Vec2>& sample_points() {
  static const std::vector<Vec2> points = {Vec2(0.2, 0.3), Vec2(0.05, 0.9), Vec2(0.6, 0.1),
                                           Vec2(1.0 / 3.0, 1.0 / 3.0), Vec2(0.0, 0.0),
                                           Vec2(0.45, 0.55)};
  return points;
}

class LagrangeBasis : public ::testing::TestWithParam<LagrangeOrder> {};

TEST_P(LagrangeBasis, SizesMatchTheNumberOfShapeFunctions) {
  const LagrangeOrder order = GetParam();
  const int n = n_shape_functions(order);
  EXPECT_EQ(n, order == LagrangeOrder::P1 ? 3 : 6);
  EXPECT_EQ(lagrange_values(order, Vec2(0.1, 0.2)).size(), n);
  EXPECT_EQ(lagrange_gradients(order, Vec2(0.1, 0.2)).rows(), n);
  EXPECT_EQ(lagrange_hessians(order).rows(), n);
  EXPECT_EQ(lagrange_nodes(order).rows(), n);
}

TEST_P(LagrangeBasis, IsKroneckerAtTheNodes) {
  const LagrangeOrder order = GetParam();
  const Eigen::MatrixX2d nodes = lagrange_nodes(order);
  for (Index b = 0; b < nodes.rows(); ++b) {
    const Eigen::VectorXd n = lagrange_values(order, nodes.row(b).transpose());
    for (Index a = 0; a < n.size(); ++a) {
      EXPECT_NEAR(n[a], a == b ? 1.0 : 0.0, 1e-15) << "shape " << a << " at node " << b;
    }
  }
}

TEST_P(LagrangeBasis, NodesFollowTheVtkOrder) {
  const Eigen::MatrixX2d nodes = lagrange_nodes(GetParam());
  EXPECT_EQ(nodes.row(0), Eigen::RowVector2d(0, 0));
  EXPECT_EQ(nodes.row(1), Eigen::RowVector2d(1, 0));
  EXPECT_EQ(nodes.row(2), Eigen::RowVector2d(0, 1));
  if (GetParam() == LagrangeOrder::P2) {
    // midpoints of edges (0,1), (1,2), (2,0)
    EXPECT_EQ(nodes.row(3), 0.5 * (nodes.row(0) + nodes.row(1)));
    EXPECT_EQ(nodes.row(4), 0.5 * (nodes.row(1) + nodes.row(2)));
    EXPECT_EQ(nodes.row(5), 0.5 * (nodes.row(2) + nodes.row(0)));
  }
}

TEST_P(LagrangeBasis, IsAPartitionOfUnity) {
  const LagrangeOrder order = GetParam();
  for (const Vec2& x : sample_points()) {
    EXPECT_NEAR(lagrange_values(order, x).sum(), 1.0, 1e-15);
    EXPECT_LT(lagrange_gradients(order, x).colwise().sum().norm(), 1e-14);
  }
  EXPECT_LT(lagrange_hessians(order).colwise().sum().norm(), 1e-14);
}

TEST_P(LagrangeBasis, GradientsMatchFiniteDifferences) {
  const LagrangeOrder order = GetParam();
  const double h = 1e-6;
  for (const Vec2& x : sample_points()) {
    const Eigen::MatrixX2d g = lagrange_gradients(order, x);
    for (int k = 0; k < 2; ++k) {
      const Vec2 e = h * Vec2::Unit(k);
      const Eigen::VectorXd fd =
          (lagrange_values(order, x + e) - lagrange_values(order, x - e)) / (2 * h);
      EXPECT_LT((g.col(k) - fd).cwiseAbs().maxCoeff(), 1e-9)
          << "d/dx" << k << " at " << x.transpose();
    }
  }
}

TEST_P(LagrangeBasis, HessiansMatchFiniteDifferencesOfGradients) {
  const LagrangeOrder order = GetParam();
  const Eigen::Matrix<double, Eigen::Dynamic, 3> hess = lagrange_hessians(order);
  const double h = 1e-6;
  for (const Vec2& x : sample_points()) {
    const Vec2 ex = h * Vec2::UnitX();
    const Vec2 ey = h * Vec2::UnitY();
    const Eigen::MatrixX2d dgx =
        (lagrange_gradients(order, x + ex) - lagrange_gradients(order, x - ex)) / (2 * h);
    const Eigen::MatrixX2d dgy =
        (lagrange_gradients(order, x + ey) - lagrange_gradients(order, x - ey)) / (2 * h);
    EXPECT_LT((hess.col(0) - dgx.col(0)).cwiseAbs().maxCoeff(), 1e-8);  // d2/dxi2
    EXPECT_LT((hess.col(1) - dgx.col(1)).cwiseAbs().maxCoeff(), 1e-8);  // d2/dxi deta
    EXPECT_LT((hess.col(1) - dgy.col(0)).cwiseAbs().maxCoeff(), 1e-8);  // symmetric
    EXPECT_LT((hess.col(2) - dgy.col(1)).cwiseAbs().maxCoeff(), 1e-8);  // d2/deta2
  }
}

INSTANTIATE_TEST_SUITE_P(P1AndP2, LagrangeBasis,
                         ::testing::Values(LagrangeOrder::P1, LagrangeOrder::P2),
                         [](const ::testing::TestParamInfo<LagrangeOrder>& info) {
                           return info.param == LagrangeOrder::P1 ? std::string("P1")
                                                                  : std::string("P2");
                         });

/// Interpolates f at the nodes and evaluates the interpolant, its gradient and hessian at x.
template <class F>
void check_reproduction(LagrangeOrder order, F f, double tolerance) {
  const Eigen::MatrixX2d nodes = lagrange_nodes(order);
  Eigen::VectorXd u(nodes.rows());
  for (Index a = 0; a < nodes.rows(); ++a) u[a] = f(nodes(a, 0), nodes(a, 1)).value;
  for (const Vec2& x : sample_points()) {
    const auto exact = f(x.x(), x.y());
    EXPECT_NEAR(lagrange_values(order, x).dot(u), exact.value, tolerance);
    const Vec2 grad = lagrange_gradients(order, x).transpose() * u;
    EXPECT_NEAR(grad.x(), exact.dx, tolerance);
    EXPECT_NEAR(grad.y(), exact.dy, tolerance);
    const Eigen::Vector3d hess = lagrange_hessians(order).transpose() * u;
    EXPECT_NEAR(hess[0], exact.dxx, tolerance);
    EXPECT_NEAR(hess[1], exact.dxy, tolerance);
    EXPECT_NEAR(hess[2], exact.dyy, tolerance);
  }
}

struct Jet {
  double value, dx, dy, dxx, dxy, dyy;
};

TEST(LagrangeReproduction, P1ReproducesLinears) {
  check_reproduction(
      LagrangeOrder::P1,
      [](double x, double y) { return Jet{1.5 - 2 * x + 3 * y, -2, 3, 0, 0, 0}; }, 1e-14);
}

TEST(LagrangeReproduction, P2ReproducesQuadratics) {
  // f = 1 + 2x - 3y + x^2 + 5xy - 2y^2
  check_reproduction(
      LagrangeOrder::P2,
      [](double x, double y) {
        return Jet{1 + 2 * x - 3 * y + x * x + 5 * x * y - 2 * y * y, 2 + 2 * x + 5 * y,
                   -3 + 5 * x - 4 * y, 2, 5, -4};
      },
      1e-13);
}

TEST(LagrangeReproduction, P2DoesNotReproduceCubics) {
  const Eigen::MatrixX2d nodes = lagrange_nodes(LagrangeOrder::P2);
  Eigen::VectorXd u(6);
  for (Index a = 0; a < 6; ++a) u[a] = nodes(a, 0) * nodes(a, 0) * nodes(a, 1);
  const Vec2 x(0.2, 0.3);
  EXPECT_GT(std::abs(lagrange_values(LagrangeOrder::P2, x).dot(u) - 0.2 * 0.2 * 0.3), 1e-3);
}

}  // namespace
}  // namespace vesicle
