// Tests for fe/quadrature.hpp: exactness (and tightness) of the degree, positivity, interior
// points, full S3 symmetry, and the out-of-range error.
#include "fe/quadrature.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <sstream>
#include <string>

#include "common/error.hpp"

namespace vesicle {
namespace {

/// Exact integral of xi^i eta^j over the reference triangle: i! j! / (i + j + 2)!
/// = 1 / ((n + 2)(n + 1) binomial(n, i)) with n = i + j (exact in double for n <= 50).
double exact_monomial_integral(int i, int j) {
  const int n = i + j;
  std::uint64_t binomial = 1;
  for (int k = 1; k <= i; ++k) binomial = binomial * (n - i + k) / k;
  return 1.0 / (static_cast<double>(n + 2) * (n + 1) * static_cast<double>(binomial));
}

double power(double x, int e) {
  double p = 1.0;
  for (int k = 0; k < e; ++k) p *= x;
  return p;
}

/// Relative error of the rule on xi^i eta^j.
double monomial_error(const QuadratureRule& rule, int i, int j) {
  double sum = 0.0;
  for (Index q = 0; q < rule.size(); ++q) {
    sum += rule.weights[q] * power(rule.points[q].x(), i) * power(rule.points[q].y(), j);
  }
  const double exact = exact_monomial_integral(i, j);
  return std::abs(sum - exact) / exact;
}

TEST(TriangleQuadrature, ExactMonomialIntegralsAreRight) {
  EXPECT_DOUBLE_EQ(exact_monomial_integral(0, 0), 0.5);
  EXPECT_DOUBLE_EQ(exact_monomial_integral(1, 0), 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(exact_monomial_integral(1, 1), 1.0 / 24.0);
  EXPECT_DOUBLE_EQ(exact_monomial_integral(2, 3), 2.0 * 6.0 / 5040.0);  // 2! 3! / 7!
}

TEST(TriangleQuadrature, AtLeastDegreeTwelveIsAvailable) {
  EXPECT_GE(max_triangle_quadrature_degree(), 12);
}

TEST(TriangleQuadrature, OutOfRangeDegreeThrowsNamingRequestedAndMaximum) {
  const int max_degree = max_triangle_quadrature_degree();
  EXPECT_THROW(triangle_quadrature(-1), Error);
  EXPECT_THROW(triangle_quadrature(max_degree + 1), Error);
  try {
    triangle_quadrature(max_degree + 7);
    FAIL() << "expected vesicle::Error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(std::to_string(max_degree + 7)), std::string::npos) << message;
    EXPECT_NE(message.find(std::to_string(max_degree)), std::string::npos) << message;
  }
}

TEST(TriangleQuadrature, PointCountNeverDecreasesWithDegree) {
  for (int d = 1; d <= max_triangle_quadrature_degree(); ++d) {
    EXPECT_GE(triangle_quadrature(d).size(), triangle_quadrature(d - 1).size()) << "degree " << d;
  }
}

TEST(TriangleQuadrature, ReturnsTheSameRuleObjectEachCall) {
  EXPECT_EQ(&triangle_quadrature(5), &triangle_quadrature(5));
}

TEST(TriangleQuadrature, MonomialTestDetectsAWrongRule) {
  // The exactness check below must be able to fail: the centroid rule is exact for linears only.
  QuadratureRule centroid;
  centroid.degree = 1;
  centroid.points = {Vec2(1.0 / 3.0, 1.0 / 3.0)};
  centroid.weights = {0.5};
  EXPECT_LT(monomial_error(centroid, 1, 0), 1e-15);
  EXPECT_GT(monomial_error(centroid, 2, 0), 0.1);
}

class TriangleQuadratureDegree : public ::testing::TestWithParam<int> {};

TEST_P(TriangleQuadratureDegree, IsExactToItsDegreeAndNoFurther) {
  const int requested = GetParam();
  const QuadratureRule& rule = triangle_quadrature(requested);
  ASSERT_GE(rule.degree, requested);
  ASSERT_EQ(rule.points.size(), rule.weights.size());
  double max_error = 0.0;
  for (int n = 0; n <= rule.degree; ++n) {
    for (int i = 0; i <= n; ++i) {
      const double error = monomial_error(rule, i, n - i);
      EXPECT_LT(error, 1e-14) << "xi^" << i << " eta^" << n - i;
      max_error = std::max(max_error, error);
    }
  }
  double error_above = 0.0;
  for (int i = 0; i <= rule.degree + 1; ++i) {
    error_above = std::max(error_above, monomial_error(rule, i, rule.degree + 1 - i));
  }
  EXPECT_GT(error_above, 1e-10) << "the rule claimed as degree " << rule.degree
                                << " also integrates degree " << rule.degree + 1;
  RecordProperty("points", std::to_string(rule.size()));
  std::ostringstream error_text;
  error_text << std::scientific << std::setprecision(2) << max_error;
  RecordProperty("max_relative_moment_error", error_text.str());
}

TEST_P(TriangleQuadratureDegree, WeightsArePositiveAndSumToTheArea) {
  const QuadratureRule& rule = triangle_quadrature(GetParam());
  double sum = 0.0;
  for (double w : rule.weights) {
    EXPECT_GT(w, 0.0);
    sum += w;
  }
  EXPECT_NEAR(sum, 0.5, 1e-15);
}

TEST_P(TriangleQuadratureDegree, PointsAreStrictlyInside) {
  const QuadratureRule& rule = triangle_quadrature(GetParam());
  for (const Vec2& p : rule.points) {
    EXPECT_GT(p.x(), 0.0);
    EXPECT_GT(p.y(), 0.0);
    EXPECT_GT(1.0 - p.x() - p.y(), 0.0);
  }
}

TEST_P(TriangleQuadratureDegree, IsInvariantUnderBarycentricPermutations) {
  const QuadratureRule& rule = triangle_quadrature(GetParam());
  constexpr std::array<std::array<int, 3>, 6> permutations = {
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (Index q = 0; q < rule.size(); ++q) {
    const Vec2& p = rule.points[q];
    const std::array<double, 3> l = {1.0 - p.x() - p.y(), p.x(), p.y()};
    for (const auto& s : permutations) {
      const Vec2 image(l[s[1]], l[s[2]]);
      Index matches = 0;
      for (Index r = 0; r < rule.size(); ++r) {
        if ((rule.points[r] - image).norm() < 1e-14) {
          ++matches;
          EXPECT_NEAR(rule.weights[r], rule.weights[q], 1e-16);
        }
      }
      EXPECT_EQ(matches, 1) << "point " << q << " (" << p.transpose() << ") permuted to ("
                            << image.transpose() << ")";
    }
  }
}

TEST_P(TriangleQuadratureDegree, PointsAreDistinct) {
  const QuadratureRule& rule = triangle_quadrature(GetParam());
  for (Index q = 0; q < rule.size(); ++q) {
    for (Index r = 0; r < q; ++r) EXPECT_GT((rule.points[q] - rule.points[r]).norm(), 1e-6);
  }
}

INSTANTIATE_TEST_SUITE_P(AllDegrees, TriangleQuadratureDegree,
                         ::testing::Range(0, max_triangle_quadrature_degree() + 1));

}  // namespace
}  // namespace vesicle
