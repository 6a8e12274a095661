#include "models/initial_conditions.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "common/error.hpp"

namespace vesicle {

namespace {

// Raw 64-bit output -> [0, 1) with 53 random bits, identical on every platform.
Real unit_interval(std::uint64_t r) { return static_cast<Real>(r >> 11) * 0x1.0p-53; }

// The next point of the uniform sequence on the unit sphere (two raw outputs).
Vec3 next_sphere_point(std::mt19937_64& engine) {
  const Real u = unit_interval(engine());
  const Real v = unit_interval(engine());
  const Real z = 2.0 * u - 1.0;
  const Real angle = 2.0 * std::numbers::pi * v;
  const Real r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {r * std::cos(angle), r * std::sin(angle), z};
}

constexpr int kMaxGaussians = 100000;

}  // namespace

VecX phi0(const Points& nodes, Real alpha) {
  VecX phi(nodes.rows());
  for (Index i = 0; i < nodes.rows(); ++i) phi[i] = std::tanh(alpha * nodes(i, 0));
  return phi;
}

std::vector<Vec3> uniform_sphere_points(int count, std::uint64_t seed) {
  VESICLE_CHECK(count >= 0, "uniform_sphere_points: count must be >= 0, got " << count);
  std::mt19937_64 engine(seed);
  std::vector<Vec3> points;
  points.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) points.push_back(next_sphere_point(engine));
  return points;
}

Real phi1_value(const Vec3& x, const std::vector<Vec3>& centers, Real beta) {
  Real sum = -1.0;
  for (const Vec3& c : centers) sum += std::exp(-0.5 * beta * (x - c).squaredNorm());
  return std::clamp(sum, -1.0, 1.0);
}

Real phi1_positive_area(const SurfaceGeometry& geometry, const std::vector<Vec3>& centers,
                        Real beta) {
  Real area = 0.0;
  for (Index t = 0; t < geometry.n_elements(); ++t) {
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const QuadraturePointGeometry& g = geometry.at(t, q);
      if (phi1_value(g.x, centers, beta) > 0.0) area += g.JxW;
    }
  }
  return area;
}

Phi1 phi1(const Points& nodes, const SurfaceGeometry* geometry_for_area, Real beta,
          int n_gaussians, std::uint64_t seed) {
  VESICLE_CHECK(beta > 0, "phi1: beta must be > 0, got " << beta);
  VESICLE_CHECK(n_gaussians >= 0, "phi1: n_gaussians must be >= 0 (0 = automatic), got "
                                      << n_gaussians);
  Phi1 result;
  if (n_gaussians > 0) {
    result.centers = uniform_sphere_points(n_gaussians, seed);
  } else {
    VESICLE_CHECK(geometry_for_area != nullptr,
                  "phi1: the automatic number of Gaussians needs a surface geometry for the area");
    const SurfaceGeometry& geometry = *geometry_for_area;
    const Real half_area = 0.5 * geometry.area();
    // Incremental: keep the unclipped sum -1 + sum_i exp(...) at every quadrature point and add
    // one Gaussian at a time; phi1 > 0 iff that sum > 0 (clipping keeps the sign).
    const Index nq = geometry.n_quadrature_points();
    const std::size_t n_points = static_cast<std::size_t>(geometry.n_elements()) * nq;
    std::vector<Vec3> x(n_points);
    std::vector<Real> weight(n_points), sum(n_points, -1.0);
    for (Index t = 0; t < geometry.n_elements(); ++t) {
      for (Index q = 0; q < nq; ++q) {
        const std::size_t k = static_cast<std::size_t>(t) * nq + q;
        x[k] = geometry.at(t, q).x;
        weight[k] = geometry.at(t, q).JxW;
      }
    }
    std::mt19937_64 engine(seed);
    const long long n = static_cast<long long>(n_points);
    for (int count = 1; count <= kMaxGaussians; ++count) {
      // Same sequence as uniform_sphere_points, so the centres are its prefix.
      const Vec3 c = next_sphere_point(engine);
      result.centers.push_back(c);
#pragma omp parallel for schedule(static)
      for (long long k = 0; k < n; ++k) sum[k] += std::exp(-0.5 * beta * (x[k] - c).squaredNorm());
      Real area = 0.0;  // serial, in point order: deterministic
      for (std::size_t k = 0; k < n_points; ++k) {
        if (sum[k] > 0.0) area += weight[k];
      }
      if (area >= half_area) break;
      VESICLE_CHECK(count < kMaxGaussians,
                    "phi1: " << kMaxGaussians << " Gaussians of beta = " << beta
                             << " do not cover half the area");
    }
  }
  result.n_gaussians = static_cast<int>(result.centers.size());
  result.phi.resize(nodes.rows());
  for (Index i = 0; i < nodes.rows(); ++i) {
    result.phi[i] = phi1_value(nodes.row(i).transpose(), result.centers, beta);
  }
  return result;
}

VecX constant_phase(Index n, Real value) {
  VESICLE_CHECK(n >= 0, "constant_phase: n must be >= 0, got " << n);
  return VecX::Constant(n, value);
}

}  // namespace vesicle
