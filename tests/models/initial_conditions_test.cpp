// Initial phase fields of MODEL.md 5: phi0, the reproducible random Gaussians of phi1 and the
// automatic choice of their number.
#include "models/initial_conditions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "common/error.hpp"
#include "fe/quadrature.hpp"
#include "mesh/icosphere.hpp"

namespace vesicle {
namespace {

TEST(InitialConditions, Phi0IsTanhOfX) {
  const SurfaceMeshData data = make_icosphere(2);
  const VecX phi = phi0(data.nodes, 100.0);
  ASSERT_EQ(phi.size(), data.nodes.rows());
  for (Index i = 0; i < phi.size(); ++i) {
    EXPECT_EQ(phi[i], std::tanh(100.0 * data.nodes(i, 0)));
    EXPECT_LE(std::abs(phi[i]), 1.0);
  }
  // The icosphere has nodes with x = 0 up to round-off (phi0 ~ 0 there) and the poles of x
  // (phi0 = +-1 to double precision: tanh(100) = 1 - 3e-87).
  EXPECT_NEAR(phi.maxCoeff(), 1.0, 1e-15);
  EXPECT_NEAR(phi.minCoeff(), -1.0, 1e-15);
  EXPECT_LT(phi.array().abs().minCoeff(), 1e-12);
  Points probe(3, 3);
  probe << 0.01, 0, 0, -0.005, 0.3, 0.9, 0.2, 0.1, 0.1;
  const VecX p = phi0(probe, 100.0);
  EXPECT_DOUBLE_EQ(p[0], std::tanh(1.0));
  EXPECT_DOUBLE_EQ(p[1], std::tanh(-0.5));
  EXPECT_DOUBLE_EQ(p[2], std::tanh(20.0));
}

TEST(InitialConditions, ConstantPhase) {
  const VecX c = constant_phase(7, -0.25);
  ASSERT_EQ(c.size(), 7);
  EXPECT_TRUE((c.array() == -0.25).all());
  EXPECT_THROW(constant_phase(-1, 0.0), Error);
}

// The raw mapping is by hand, so the first point is fixed by the standard's mt19937_64 output:
// the 10000th output of the default-seeded engine is 9981545732273789042 ([rand.predef]).
TEST(InitialConditions, SpherePointsFromRawEngineOutputs) {
  std::mt19937_64 engine;  // default seed 5489
  for (int i = 1; i < 10000; ++i) engine();
  ASSERT_EQ(engine(), 9981545732273789042ULL);  // the platform's engine is the standard one

  std::mt19937_64 raw(1);
  const std::uint64_t r1 = raw(), r2 = raw();
  const Real u = static_cast<Real>(r1 >> 11) * 0x1.0p-53;
  const Real v = static_cast<Real>(r2 >> 11) * 0x1.0p-53;
  const Real z = 2 * u - 1, angle = 2 * std::numbers::pi * v;
  const std::vector<Vec3> points = uniform_sphere_points(5, 1);
  ASSERT_EQ(points.size(), 5u);
  EXPECT_EQ(points[0], Vec3(std::sqrt(1 - z * z) * std::cos(angle),
                            std::sqrt(1 - z * z) * std::sin(angle), z));
  for (const Vec3& x : points) EXPECT_NEAR(x.norm(), 1.0, 1e-15);
  // Prefix property: more points extend the sequence.
  const std::vector<Vec3> more = uniform_sphere_points(8, 1);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(more[i], points[i]);
}

// Uniform on the sphere: every coordinate has mean 0 and variance 1/3. For N = 10^4 points the
// standard deviation of the mean is sqrt(1/3)/sqrt(N) = 0.0058, so 3/sqrt(N) = 0.03 is a
// 5 sigma bound; z^2 has variance 1/5 - 1/9 = 4/45, so its mean is 1/3 within 5 * 0.003.
// (Uniform angles instead of uniform z would give mean z^2 = 1/2.)
TEST(InitialConditions, SpherePointsAreUniform) {
  const int N = 10000;
  const std::vector<Vec3> points = uniform_sphere_points(N, 1);
  Vec3 mean = Vec3::Zero(), second = Vec3::Zero();
  for (const Vec3& x : points) {
    mean += x;
    second += x.cwiseProduct(x);
  }
  mean /= N;
  second /= N;
  std::printf("mean (%.4f, %.4f, %.4f), second moments (%.4f, %.4f, %.4f)\n", mean[0], mean[1],
              mean[2], second[0], second[1], second[2]);
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(std::abs(mean[k]), 3.0 / std::sqrt(N));
    EXPECT_NEAR(second[k], 1.0 / 3.0, 0.015);
  }
}

TEST(InitialConditions, Phi1IsReproducible) {
  const SurfaceMeshData data = make_icosphere(2);
  const Phi1 a = phi1(data.nodes, nullptr, 100.0, 50, 1);
  const Phi1 b = phi1(data.nodes, nullptr, 100.0, 50, 1);
  const Phi1 c = phi1(data.nodes, nullptr, 100.0, 50, 2);
  EXPECT_EQ(a.n_gaussians, 50);
  ASSERT_EQ(a.centers.size(), 50u);
  EXPECT_TRUE(a.phi == b.phi);  // bitwise
  EXPECT_FALSE(a.phi == c.phi);
  EXPECT_NE(a.centers[0], c.centers[0]);
  const std::vector<Vec3> centers = uniform_sphere_points(50, 1);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(a.centers[i], centers[i]);
  for (Index i = 0; i < a.phi.size(); ++i) {
    EXPECT_EQ(a.phi[i], phi1_value(data.nodes.row(i).transpose(), centers, 100.0));
    EXPECT_GE(a.phi[i], -1.0);
    EXPECT_LE(a.phi[i], 1.0);
  }
  // At a centre far from the others the value is -1 + 1 + (small) > 0.
  EXPECT_GT(phi1_value(centers[0], centers, 100.0), 0.0);
}

TEST(InitialConditions, Phi1Errors) {
  const SurfaceMeshData data = make_icosphere(1);
  EXPECT_THROW(phi1(data.nodes, nullptr, 100.0, 0, 1), Error);  // automatic needs a geometry
  EXPECT_THROW(phi1(data.nodes, nullptr, 0.0, 10, 1), Error);
  EXPECT_THROW(phi1(data.nodes, nullptr, 100.0, -1, 1), Error);
}

// Automatic count on the level-4 sphere (the resolution of the paper's runs): N gives
// phi1 > 0 on at least half the area, N - 1 does not. MODEL.md estimates 217-222 Gaussians for
// equal area on average; one seed fluctuates around that (the count of Gaussians needed moves
// by about one per 0.3 % of area), so only a broad sanity range is asserted.
TEST(InitialConditions, Phi1AutomaticCountCoversHalfTheArea) {
  const SurfaceMeshData data = make_icosphere(4);
  const SurfaceGeometry geometry(data.mesh, data.nodes, triangle_quadrature(8));
  const Real half = 0.5 * geometry.area();
  for (const std::uint64_t seed : {1ULL, 2ULL}) {
    const Phi1 p = phi1(data.nodes, &geometry, 100.0, 0, seed);
    const Real area_n = phi1_positive_area(geometry, p.centers, 100.0);
    const std::vector<Vec3> fewer(p.centers.begin(), p.centers.end() - 1);
    const Real area_fewer = phi1_positive_area(geometry, fewer, 100.0);
    std::printf("seed %llu, level 4: %d Gaussians (N = %d); area(phi1 > 0) / |S| = %.5f, with "
                "one fewer %.5f\n",
                static_cast<unsigned long long>(seed), p.n_gaussians, p.n_gaussians - 1,
                area_n / (2 * half), area_fewer / (2 * half));
    EXPECT_GE(area_n, half);
    EXPECT_LT(area_fewer, half);
    EXPECT_GT(p.n_gaussians, 150);
    EXPECT_LT(p.n_gaussians, 300);
    // The nodal mean of phi1 is near zero at equal area (the clipped profile is antisymmetric
    // enough): a loose consistency check of the node values.
    EXPECT_LT(std::abs(p.phi.mean()), 0.2);
  }
}

}  // namespace
}  // namespace vesicle
